// renderScene (scene.hpp): the time-dependent parts of a scene (orbits, spins, morph weights)
// resolved at t, the lights brought into eye space, then each object drawn with the shader
// its material names, its edge lines, and last the particles.
#include <cmath>

#include "texel/error.hpp"
#include "texel/geometry/tangents.hpp"
#include "texel/pipeline/draw.hpp"
#include "texel/scene/scene.hpp"
#include "texel/scene/scene_passes.hpp"
#include "texel/shading/bump_mapping.hpp"
#include "texel/shading/emboss.hpp"
#include "texel/shading/lit.hpp"
#include "texel/shading/reflection.hpp"
#include "texel/shading/silhouette.hpp"
#include "texel/shading/toon.hpp"

namespace texel {

namespace {

// Rotation about the world y axis, degrees.
mat4 orbitY(float degrees) { return glm::rotate(mat4(1), glm::radians(degrees), vec3(0, 1, 0)); }

Camera cameraAt(const Scene& scene, float t) {
  Camera c = scene.camera;
  if (scene.animation.cameraOrbit != 0.0f) {
    const vec4 offset = orbitY(scene.animation.cameraOrbit * t) * vec4(c.eye - c.target, 0.0f);
    c.eye = c.target + vec3(offset);
  }
  return c;
}

// The scene's lights in eye space at time t (one default point light when it has none).
void eyeLights(const Scene& scene, float t, const mat4& view, shaders::SceneUniforms& u) {
  std::vector<Light> lights = scene.lights;
  if (lights.empty()) lights.push_back(Light{});
  if (lights.size() > size_t(shaders::kMaxLights))
    throw Error("scene: " + std::to_string(lights.size()) + " lights, at most " +
                std::to_string(shaders::kMaxLights) + " are supported");
  const mat4 orbit = orbitY(scene.animation.lightOrbit * t);
  u.lightCount = int(lights.size());
  for (size_t i = 0; i < lights.size(); ++i) {
    const Light& l = lights[i];
    shaders::EyeLight& e = u.lights[i];
    e.type = l.type;
    e.position = vec3(view * (orbit * vec4(l.position, 1.0f)));
    const vec3 d = vec3(view * (orbit * vec4(l.direction, 0.0f)));
    e.direction = length(d) > 0.0f ? normalize(d) : vec3(0, 0, -1);
    e.color = l.color * l.intensity;
    e.attenuation = l.attenuation;
    e.cosCutoff = std::cos(glm::radians(l.spotCutoff));
    e.exponent = l.spotExponent;
  }
}

template <class Shader>
void drawWith(Context& ctx, Framebuffer& fb, const DrawState& st, const VertexArray& va, const Mesh& mesh,
              const shaders::SceneUniforms& u) {
  draw<Shader>(ctx, fb, st, va, u, DrawCall::elements(std::span<const uint32_t>(mesh.indices)));
}

void drawObject(Context& ctx, Framebuffer& fb, const DrawState& st, const SceneObject& object,
                const shaders::SceneUniforms& u) {
  const Mesh* mesh = object.mesh.get();
  if (!mesh) throw Error("scene: object '" + object.name + "' has no mesh");
  Mesh withTangents;
  if (usesTangents(object.material.shader) && mesh->tangents.size() != mesh->positions.size()) {
    withTangents = *mesh;  // scene loaders compute them once; this is for hand-built scenes
    computeTangents(withTangents);
    mesh = &withTangents;
  }
  const size_t n = mesh->positions.size();
  VertexArray va;
  va.setAttrib<vec3>(shaders::kAttribPosition, std::span<const vec3>(mesh->positions), 3);
  if (mesh->normals.size() == n)
    va.setAttrib<vec3>(shaders::kAttribNormal, std::span<const vec3>(mesh->normals), 3);
  else
    va.setCurrentValue(shaders::kAttribNormal, vec4(0, 0, 1, 0));
  if (mesh->texcoords.size() == n)
    va.setAttrib<vec2>(shaders::kAttribTexCoord, std::span<const vec2>(mesh->texcoords), 2);
  if (mesh->tangents.size() == n)
    va.setAttrib<vec4>(shaders::kAttribTangent, std::span<const vec4>(mesh->tangents), 4);
  else
    va.setCurrentValue(shaders::kAttribTangent, vec4(1, 0, 0, 1));
  if (u.morph) {
    const Mesh& target = *object.morph->target;
    va.setAttrib<vec3>(shaders::kAttribMorphPosition, std::span<const vec3>(target.positions), 3);
    va.setAttrib<vec3>(shaders::kAttribMorphNormal, std::span<const vec3>(target.normals), 3);
  }

  using namespace shaders;
  switch (object.material.shader) {
    case ShaderKind::Unlit: drawWith<UnlitSurface>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::Flat: drawWith<FlatLit>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::Gouraud: drawWith<GouraudLit>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::Phong: drawWith<PhongLit>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::BlinnPhong: drawWith<BlinnPhongLit>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::Toon: validateToon(object.material); drawWith<ToonShader>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::Silhouette: drawWith<SilhouetteShader>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::Reflect: drawWith<ReflectSurface>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::Refract: drawWith<RefractSurface>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::Fresnel: drawWith<FresnelSurface>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::Bump: drawWith<BlinnBumpLit>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::NormalMap: drawWith<NormalMapLit>(ctx, fb, st, va, *mesh, u); break;
    case ShaderKind::Emboss: drawWith<EmbossRelief>(ctx, fb, st, va, *mesh, u); break;
  }
}

}  // namespace

void renderScene(Context& ctx, Framebuffer& fb, const Scene& scene, float t) {
  fb.clearColor(vec4(scene.background, 1.0f));
  fb.clearDepth(1.0f);
  const Camera camera = cameraAt(scene, t);
  const mat4 view = camera.view();
  const mat4 projection = camera.projection(float(fb.width()) / float(fb.height()));
  if (scene.skybox && scene.environment.kind != EnvironmentKind::None)
    drawSkybox(ctx, fb, scene.environment, view, projection);

  shaders::SceneUniforms u;
  u.view = view;
  u.projection = projection;
  u.eyeToWorld = glm::transpose(mat3(view));  // view's rotation is orthonormal
  u.environment = scene.environment.kind != EnvironmentKind::None ? &scene.environment : nullptr;
  u.time = t;
  eyeLights(scene, t, view, u);

  DrawState st;
  st.depth = {true, DepthFunc::Less, true};
  for (const SceneObject& object : scene.objects) {
    u.model = object.transform;
    if (object.spin.degreesPerSecond != 0.0f)
      u.model = u.model * glm::rotate(mat4(1), glm::radians(object.spin.degreesPerSecond * t), normalize(object.spin.axis));
    u.modelView = view * u.model;
    u.normalMatrix = glm::transpose(glm::inverse(mat3(u.modelView)));
    u.material = &object.material;
    u.wave = object.wave.has_value();
    if (u.wave) u.waveParams = *object.wave;
    u.morph = object.morph.has_value() && object.morph->target;
    if (u.morph) {
      const Morph& m = *object.morph;
      if (m.target->positions.size() == object.mesh->positions.size() &&
          m.target->normals.size() != m.target->positions.size())
        throw Error("scene: object '" + object.name + "': the morph target has " +
                    std::to_string(m.target->normals.size()) + " normals for " +
                    std::to_string(m.target->positions.size()) + " positions (it needs one per position)");
      if (m.target->positions.size() != object.mesh->positions.size())
        throw Error("scene: object '" + object.name + "': the morph target's vertex count (" +
                    std::to_string(m.target->positions.size()) + ") differs from the mesh's (" +
                    std::to_string(object.mesh->positions.size()) + ")");
      u.morphWeight = m.period > 0.0f ? 0.5f - 0.5f * std::cos(2.0f * 3.14159265f * t / m.period) : m.weight;
    }
    drawObject(ctx, fb, st, object, u);
    if (object.edges.enabled) drawEdgeLines(ctx, fb, object, u);
  }
  for (const ParticleEmitter& e : scene.particles) drawParticles(ctx, fb, e, t, view, projection);
}

}  // namespace texel
