#include "texel/scene/render.hpp"

#include "texel/pipeline/draw.hpp"
#include "texel/shading/basic.hpp"

namespace texel {

namespace {

template <class Shader>
void drawParts(Context& ctx, Framebuffer& fb, const DrawState& st, const VertexArray& va, const Model& model,
               shaders::MaterialUniforms u) {
  const std::span<const uint32_t> indices(model.mesh.indices);
  for (const Submesh& part : model.mesh.drawParts()) {
    u.texture = model.textureFor(part.material);
    const size_t m = size_t(part.material);
    const bool hasMaterial = part.material >= 0 && m < model.mesh.materials.size();
    u.baseColor = hasMaterial ? model.mesh.materials[m].baseColor : vec4(1);
    u.sampler = hasMaterial && m < model.materialSamplers.size() && model.materialSamplers[m]
                    ? *model.materialSamplers[m] : model.sampler;
    u.uvTransform = hasMaterial ? model.mesh.materials[m].baseColorTexture.transform.matrix() : mat3(1);
    draw<Shader>(ctx, fb, st, va, u, DrawCall::elements(indices.subspan(part.firstIndex, part.indexCount)));
  }
}

}  // namespace

void renderModel(Context& ctx, Framebuffer& fb, const Model& model, const Camera& camera,
                 const RenderSettings& settings, bool clear) {
  const Mesh& mesh = model.mesh;
  if (clear) {
    fb.clearColor(vec4(settings.background, 1.0f));
    fb.clearDepth(1.0f);
  }
  VertexArray va;
  va.setAttrib<vec3>(shaders::kPosition, std::span<const vec3>(mesh.positions), 3);
  if (mesh.normals.size() == mesh.positions.size())
    va.setAttrib<vec3>(shaders::kNormal, std::span<const vec3>(mesh.normals), 3);
  else
    va.setCurrentValue(shaders::kNormal, vec4(0, 0, 1, 0));
  if (mesh.texcoords.size() == mesh.positions.size())
    va.setAttrib<vec2>(shaders::kTexCoord, std::span<const vec2>(mesh.texcoords), 2);

  DrawState st;
  st.cull = settings.cull;
  st.perspective = settings.interpolation;
  st.depth = {true, DepthFunc::Less, true};
  st.viewport = settings.panel;
  st.scissor = settings.panel;
  const float aspect = settings.panel.width > 0 ? float(settings.panel.width) / float(settings.panel.height)
                                                : float(fb.width()) / float(fb.height());

  shaders::MaterialUniforms u;
  u.modelView = camera.view();
  u.projection = camera.projection(aspect);
  u.normalMatrix = glm::transpose(glm::inverse(mat3(u.modelView)));
  u.sampler = model.sampler;
  u.light = settings.light;
  switch (settings.shading) {
    case Shading::Unlit: drawParts<shaders::Unlit>(ctx, fb, st, va, model, u); break;
    case Shading::Flat: drawParts<shaders::Flat>(ctx, fb, st, va, model, u); break;
    case Shading::Gouraud: drawParts<shaders::Gouraud>(ctx, fb, st, va, model, u); break;
    case Shading::Phong: drawParts<shaders::Phong>(ctx, fb, st, va, model, u); break;
  }
}

}  // namespace texel
