// texel/scene/model.hpp — a mesh with its textures loaded, ready to draw.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "texel/geometry/mesh.hpp"
#include "texel/scene/camera.hpp"
#include "texel/texture/sampler.hpp"
#include "texel/texture/texture2d.hpp"

namespace texel {

struct Model {
  Mesh mesh;
  // One per mesh material (nullptr: no texture); `texture` is used for parts without a material.
  std::vector<std::shared_ptr<const Texture2D>> materialTextures;
  std::shared_ptr<const Texture2D> texture;
  // One per mesh material: the model's own sampler state for it (glTF's samplers), or none
  // for `sampler` below.
  std::vector<std::optional<SamplerState>> materialSamplers;
  SamplerState sampler;  // glTF's defaults: linear-mipmap-linear, linear, repeat
  std::optional<Camera> camera;  // a builtin's own view; otherwise framed from the bounds
  std::optional<vec3> background;

  // Mip chains loadModel built on its worker thread (when `sampler` uses mipmaps): a texture
  // and the same texture with its full chain, for ensureMipmaps to take.
  std::vector<std::pair<std::shared_ptr<const Texture2D>, std::shared_ptr<const Texture2D>>> builtMipmaps;

  const Texture2D* textureFor(int material) const;
  // `t` with a full mip chain (glGenerateMipmap): t itself when it has levels already, the
  // chain in builtMipmaps when the loader made one, else a new one.
  std::shared_ptr<const Texture2D> withMipmaps(const std::shared_ptr<const Texture2D>& t) const;
  // Gives every texture a full mip chain (withMipmaps, each shared texture once).
  void ensureMipmaps();
};

// Loads an OBJ (rows flipped: vt (0,0) is the image's bottom-left) or a glTF 2.0 model
// (.gltf, .glb: rows as they are, glTF's UV origin being the top-left) and the textures its
// materials name or embed. Throws texel::Error naming the file and the reason. (An OBJ's
// textures named by the .mtl files on its top are decoded on a worker thread while its
// geometry parses; what it gives and throws is the same.)
Model loadModel(const std::string& path);

// Replaces every texture of the model with the image in `path` (`texel render --texture`).
void overrideTexture(Model& model, const std::string& path);

}  // namespace texel
