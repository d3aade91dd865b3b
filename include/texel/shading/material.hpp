// texel/shading/material.hpp — what a scene object's surface is: which shader of the
// library draws it and that shader's parameters and textures. One struct for every shader
// so that a scene file can name any of them; each shader reads the fields it documents.
#pragma once

#include <memory>
#include <vector>

#include "texel/math.hpp"
#include "texel/texture/sampler.hpp"
#include "texel/texture/texture2d.hpp"

namespace texel {

// The shaders a scene object can be drawn with (the slides' names).
enum class ShaderKind {
  Unlit,       // the texture (or base colour) as it is
  Flat,        // one normal per triangle
  Gouraud,     // lighting at the vertices, interpolated
  Phong,       // normals interpolated, Phong's R.V specular per fragment
  BlinnPhong,  // as Phong with Blinn's half vector N.H
  Toon,        // the slides' four tones from the cosine of the light angle
  Silhouette,  // dark where |v.n| is small, Phong-lit elsewhere
  Reflect,     // environment map along R = reflect(I, N)
  Refract,     // environment map along refract(I, N, 1/ior)
  Fresnel,     // reflection and refraction mixed by Schlick's Fresnel term
  Bump,        // Blinn's bump mapping from the height map
  NormalMap,   // tangent-space normal map
  Emboss,      // the height map's finite difference along the light direction, as grey relief
};

// Whether the shader reads the mesh's tangent frame (attribute 3): the bump and normal
// maps' (T, B, N), and emboss, which projects the light into (T, B).
inline bool usesTangents(ShaderKind k) {
  return k == ShaderKind::Bump || k == ShaderKind::NormalMap || k == ShaderKind::Emboss;
}

// How the texture colour combines with the lit colour (GL's texture environment modes,
// GL 2.1 table 3.22): modulate C = Ct * Cf, replace C = Ct, decal C = mix(Cf, Ct, At).
enum class CombineMode { Modulate, Replace, Decal };

// A texture and the sampler state it is read with.
struct TextureBinding {
  std::shared_ptr<const Texture2D> texture;
  SamplerState sampler;
  explicit operator bool() const { return texture != nullptr; }
};

struct ShaderMaterial {
  ShaderKind shader = ShaderKind::Phong;
  vec4 baseColor{1};  // the surface colour where there is no colour texture
  // The lighting model: I = ka Ia + kd Id max(N.L, 0) + ks Is max(R.V, 0)^shininess
  float ambient = 0.15f, diffuse = 0.85f, specular = 0.4f, shininess = 32.0f;
  vec3 specularColor{1};
  CombineMode combine = CombineMode::Modulate;

  TextureBinding color;      // the colour texture (Ct)
  TextureBinding height;     // bump/emboss/displacement: d(u, v) in the red channel, 0..1
  TextureBinding normalMap;  // tangent-space normals, (n + 1) / 2 in RGB
  float bumpStrength = 1.0f; // scales d(u, v) (bump, emboss) and the normal map's xy

  // Toon: tone i is used where the intensity max(L.N, 0) > thresholds[i] (checked in
  // order, thresholds descending); the last tone below every threshold. The slides'.
  std::vector<float> toonThresholds{0.98f, 0.5f, 0.25f};
  std::vector<vec3> toonTones{{0.8f, 0.8f, 0.8f}, {0.4f, 0.4f, 0.8f}, {0.2f, 0.2f, 0.4f}, {0.1f, 0.1f, 0.1f}};

  // Silhouette: |V.N| below the threshold is drawn in silhouetteColor.
  float silhouetteThreshold = 0.3f;
  vec3 silhouetteColor{0};

  // Environment mapping: the index of refraction (water 1.33, glass 1.5), how much of the
  // reflection shows over the lit surface colour (Reflect), and the colour a refracted ray
  // is tinted with.
  float ior = 1.5f;
  float reflectivity = 1.0f;
  vec3 refractionTint{1};
};

}  // namespace texel
