// texel/shading/environment.hpp — environment (reflection) mapping with a cube map, as the
// slides' "Reflection Map Vertex/Fragment Shader" do it: R = reflect(I, N) in eye space,
// turned back into world space for the lookup (the cube map is defined in world space).
#pragma once

#include "texel/pipeline/fragment.hpp"
#include "texel/pipeline/lane_vec.hpp"
#include "texel/pipeline/vertex_array.hpp"
#include "texel/texture/sample.hpp"

namespace texel::shaders {

struct ReflectionMap {
  struct Uniforms {
    mat4 view{1}, projection{1};  // model = identity
    mat3 invViewRotation{1};      // transpose(mat3(view))
    const TextureCube* environment = nullptr;
    SamplerState sampler;
  };
  struct Varyings {
    vec3 posEye, normalEye;
  };
  // Attributes: 0 = position, 1 = normal.
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    const vec4 pe = u.view * vec4(vec3(in[0]), 1.0f);
    gl.position = u.projection * pe;
    return {vec3(pe), mat3(u.view) * vec3(in[1])};
  }
  static vec3 reflectedWorld(const Uniforms& u, const Varyings& v) {
    const vec3 I = normalize(v.posEye);  // eye -> surface
    const vec3 N = normalize(v.normalEye);
    return u.invViewRotation * reflect(I, N);  // I - 2 dot(N, I) N
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static constexpr bool varyingsAcrossLanes = true;    // the quad and pair forms: inQuad only
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const vec4 c = texture(*u.environment, u.sampler, f, [&](const Varyings& v) { return reflectedWorld(u, v); });
    return vec4(vec3(c), 1.0f);
  }
  // The quad form: R of all four lanes at once (lane_vec.hpp, glm's operations in glm's order).
  static Vec3x4 reflected(const Uniforms& u, const QuadFragment<Varyings>& q) {
    const Vec3x4 I = normalize(q.inQuad(&Varyings::posEye)), N = normalize(q.inQuad(&Varyings::normalEye));
    return u.invViewRotation * reflect(I, N);
  }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 color[4]) {
    textureQuad(*u.environment, u.sampler, reflected(u, q), 0.0f, color, q.lanes);
    q.forEachLane([&](int l) { color[l] = vec4(vec3(color[l]), 1.0f); });
  }
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 color[8]) {
    const Vec3x4 r[2] = {reflected(u, p.quad[0]), reflected(u, p.quad[1])};
    textureQuadPair(*u.environment, u.sampler, r, 0.0f, color, p.lanes());
    p.forEachLane([&](int l) { color[l] = vec4(vec3(color[l]), 1.0f); });
  }
};

}  // namespace texel::shaders
