// texel/shading/scene_uniforms.hpp — the uniforms every scene shader shares (the slides'
// ModelView, Projection, NormalMatrix and LightPosition, and the material), and the vertex
// stage they share: wave and morph motion, then the transforms to eye and clip space.
#pragma once

#include <array>

#include "texel/pipeline/fragment.hpp"
#include "texel/pipeline/vertex_array.hpp"
#include "texel/shading/deform.hpp"
#include "texel/shading/light.hpp"
#include "texel/shading/material.hpp"

namespace texel {

struct EnvironmentMap;  // shading/environment_map.hpp

namespace shaders {

// Vertex attributes of scene objects.
inline constexpr int kAttribPosition = 0, kAttribNormal = 1, kAttribTexCoord = 2, kAttribTangent = 3,
                     kAttribMorphPosition = 4, kAttribMorphNormal = 5;

inline constexpr int kMaxLights = 8;

// A light as the shaders see it: eye space, colour times intensity, cos of the spot cutoff.
struct EyeLight {
  LightType type = LightType::Point;
  vec3 position{0};
  vec3 direction{0, 0, -1};  // unit, the way the light travels
  vec3 color{1};
  vec3 attenuation{1, 0, 0};
  float cosCutoff = -1.0f, exponent = 0.0f;
};

struct SceneUniforms {
  mat4 model{1}, view{1}, modelView{1}, projection{1};
  mat3 normalMatrix{1};  // inverse transpose of mat3(modelView)
  mat3 eyeToWorld{1};    // inverse of mat3(view): eye-space directions to world space
  std::array<EyeLight, kMaxLights> lights{};
  int lightCount = 0;
  const ShaderMaterial* material = nullptr;
  const EnvironmentMap* environment = nullptr;
  float time = 0.0f;
  bool wave = false;
  Wave waveParams;
  bool morph = false;
  float morphWeight = 0.0f;
};

// The shared vertex stage's result.
struct SurfaceVertex {
  vec3 eyePos;     // eye space
  vec3 eyeNormal;  // eye space, not normalised
  vec4 eyeTangent; // xyz eye space, w = handedness
  vec2 uv;
};

inline SurfaceVertex surfaceVertex(const SceneUniforms& u, const VertexIn& in, VertexOut& gl) {
  vec3 p(in[kAttribPosition]), n(in[kAttribNormal]);
  if (u.morph) applyMorph(u.morphWeight, vec3(in[kAttribMorphPosition]), vec3(in[kAttribMorphNormal]), p, n);
  if (u.wave) applyWave(u.waveParams, u.time, p, n);
  const vec4 eye = u.modelView * vec4(p, 1.0f);
  gl.position = u.projection * eye;
  const vec4 t = in[kAttribTangent];
  return {vec3(eye), u.normalMatrix * n, vec4(mat3(u.modelView) * vec3(t), t.w), vec2(in[kAttribTexCoord])};
}

// The varyings of the shaders that light every fragment (Phong, toon, silhouette, the
// environment shaders): eye-space position and normal, and the texture coordinate.
struct SurfaceVaryings {
  vec3 eyePos, normal;
  vec2 uv;
};
inline SurfaceVaryings surfaceVaryings(const SceneUniforms& u, const VertexIn& in, VertexOut& gl) {
  const SurfaceVertex s = surfaceVertex(u, in, gl);
  return {s.eyePos, s.eyeNormal, s.uv};
}

}  // namespace shaders
}  // namespace texel
