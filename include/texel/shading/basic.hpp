// texel/shading/basic.hpp — the shaders `texel render --shading` chooses from:
//   Unlit   the fragment colour is exactly the texture sample (or the base colour)
//   Flat    one normal per triangle: the face's, from the derivatives of the eye position
//   Gouraud lighting at the vertices, interpolated
//   Phong   normals interpolated, lighting per fragment
// Vertex attributes: 0 = position, 1 = normal, 2 = texture coordinate.
#pragma once

#include "texel/pipeline/fragment.hpp"
#include "texel/pipeline/vertex_array.hpp"
#include "texel/shading/lighting.hpp"
#include "texel/texture/sample.hpp"

namespace texel::shaders {

inline constexpr int kPosition = 0, kNormal = 1, kTexCoord = 2;

struct MaterialUniforms {
  mat4 modelView{1}, projection{1};
  mat3 normalMatrix{1};              // inverse transpose of modelView's upper 3x3
  const Texture2D* texture = nullptr;  // base colour; nullptr = baseColor alone
  SamplerState sampler;
  vec4 baseColor{1};
  mat3 uvTransform{1};  // the corresponder (KHR_texture_transform) applied to the texture coordinate
  PhongLight light;
};

// The material's colour at a fragment: the texture sample, or the base colour without one.
template <class V>
vec4 baseColor(const MaterialUniforms& u, const Fragment<V>& f, vec2 V::*uv) {
  return u.texture ? texture(*u.texture, u.sampler, f, uv) : u.baseColor;
}
// The same for each running lane of a quad.
template <class V>
void baseColor(const MaterialUniforms& u, const QuadFragment<V>& q, vec2 V::*uv, vec4 color[4]) {
  if (u.texture) {
    texture(*u.texture, u.sampler, q, uv, color);
  } else {
    for (int l = 0; l < 4; ++l) color[l] = u.baseColor;
  }
}

// The same for each running lane of a pair of quads (QuadPair): both quads' lookups at once.
template <class V>
void baseColor(const MaterialUniforms& u, const QuadPair<V>& p, vec2 V::*uv, vec4 color[8]) {
  if (u.texture) {
    texture(*u.texture, u.sampler, p, uv, color);
  } else {
    for (int l = 0; l < 8; ++l) color[l] = u.baseColor;
  }
}

// The same for each running lane of two pairs (QuadPairs): all four quads' lookups at once.
template <class V>
void baseColor(const MaterialUniforms& u, const QuadPairs<V>& p, vec2 V::*uv, vec4 color[16]) {
  if (u.texture) {
    texture(*u.texture, u.sampler, p, uv, color);
  } else {
    for (int l = 0; l < 16; ++l) color[l] = u.baseColor;
  }
}

// The quad and pair forms of a shader that lights the material's colour quad by quad
// (Shader::light, on one quad's four lanes at once): the colours looked up, then lit.
template <class Shader, class V>
void litQuad(const MaterialUniforms& u, const QuadFragment<V>& q, vec4 color[4]) {
  baseColor(u, q, &V::uv, color);
  Shader::light(u, q, color);
}
template <class Shader, class V>
void litQuadPair(const MaterialUniforms& u, const QuadPair<V>& p, vec4 color[8]) {
  baseColor(u, p, &V::uv, color);  // both quads' lookups at once
  Shader::light(u, p.quad[0], color);
  Shader::light(u, p.quad[1], color + 4);
}
template <class Shader, class V>
void litQuadPairs(const MaterialUniforms& u, const QuadPairs<V>& p, vec4 color[16]) {
  baseColor(u, p, &V::uv, color);  // all four quads' lookups at once
  for (int q = 0; q < 4; ++q) Shader::light(u, p.quad(q), color + 4 * q);
}

// The lit colour of each running lane of a quad, as the shaders' lit() makes it:
// vec4(vec3(c) * diffuse + specular, c.a).
template <class V>
void applyPhong(const PhongTerms4& t, const QuadFragment<V>& q, vec4 color[4]) {
  q.forEachLane([&](int l) { color[l] = vec4(vec3(color[l]) * t.diffuse[l] + t.specular[l], color[l].a); });
}

struct Unlit {
  using Uniforms = MaterialUniforms;
  struct Varyings {
    vec2 uv;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    gl.position = u.projection * (u.modelView * in[kPosition]);
    return {vec2(u.uvTransform * vec3(vec2(in[kTexCoord]), 1.0f))};
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static constexpr bool varyingsAcrossLanes = true;    // the quad forms: inLanes only
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) { return baseColor(u, f, &Varyings::uv); }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 color[4]) {
    baseColor(u, q, &Varyings::uv, color);
  }
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 color[8]) {
    baseColor(u, p, &Varyings::uv, color);
  }
  static void fragmentQuadPairs(const Uniforms& u, QuadPairs<Varyings>& p, vec4 color[16]) {
    baseColor(u, p, &Varyings::uv, color);
  }
};

struct Flat {
  using Uniforms = MaterialUniforms;
  struct Varyings {
    vec3 eyePos;
    vec2 uv;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    const vec4 eye = u.modelView * in[kPosition];
    gl.position = u.projection * eye;
    return {vec3(eye), vec2(u.uvTransform * vec3(vec2(in[kTexCoord]), 1.0f))};
  }
  // The face normal: the surface's tangents along window x and y.
  static vec3 faceNormal(vec3 dPdx, vec3 dPdy) {
    const vec3 N = cross(dPdx, dPdy);
    const float len = length(N);
    return len > 0.0f ? N / len : vec3(0, 0, 1);
  }
  static vec4 lit(const Uniforms& u, vec3 N, vec3 p, vec4 c) {
    if (dot(N, p) > 0.0f) N = -N;  // two-sided: face the viewer
    const PhongTerms t = phong(u.light, N, normalize(-p));
    return vec4(vec3(c) * t.diffuse + t.specular, c.a);
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const vec3 N = faceNormal(f.dFdx(&Varyings::eyePos), f.dFdy(&Varyings::eyePos));
    return lit(u, N, f.in().eyePos, baseColor(u, f, &Varyings::uv));
  }
  // lit() on the four lanes of a quad at once: the face normal turned towards each lane's viewer.
  static void light(const Uniforms& u, const QuadFragment<Varyings>& q, vec4 color[4]) {
    const vec3 n = faceNormal(q.dFdx(&Varyings::eyePos), q.dFdy(&Varyings::eyePos));
    const Vec3x4 p = q.inQuad(&Varyings::eyePos), N = Vec3x4::splat(n);
    const Vec3x4 facing = select(dot(N, p) > Lanes4::splat(0.0f), -N, N);
    applyPhong(phong(u.light, facing, normalize(-p), q.lanes), q, color);
  }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 color[4]) {
    litQuad<Flat>(u, q, color);
  }
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 color[8]) {
    litQuadPair<Flat>(u, p, color);
  }
  static void fragmentQuadPairs(const Uniforms& u, QuadPairs<Varyings>& p, vec4 color[16]) {
    litQuadPairs<Flat>(u, p, color);
  }
};

struct Gouraud {
  using Uniforms = MaterialUniforms;
  struct Varyings {
    vec2 uv;
    float diffuse, specular;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    const vec4 eye = u.modelView * in[kPosition];
    gl.position = u.projection * eye;
    const vec3 p(eye);
    vec3 N = normalize(u.normalMatrix * vec3(in[kNormal]));
    if (dot(N, p) > 0.0f) N = -N;  // two-sided
    const PhongTerms t = phong(u.light, N, normalize(-p));
    return {vec2(u.uvTransform * vec3(vec2(in[kTexCoord]), 1.0f)), t.diffuse, t.specular};
  }
  static vec4 lit(const Varyings& v, vec4 c) { return vec4(vec3(c) * v.diffuse + v.specular, c.a); }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) { return lit(f.in(), baseColor(u, f, &Varyings::uv)); }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 color[4]) {
    baseColor(u, q, &Varyings::uv, color);
    q.forEachLane([&](int l) { color[l] = lit(q.in(l), color[l]); });
  }
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 color[8]) {
    baseColor(u, p, &Varyings::uv, color);
    p.forEachLane([&](int l) { color[l] = lit(p.in(l), color[l]); });
  }
  static void fragmentQuadPairs(const Uniforms& u, QuadPairs<Varyings>& p, vec4 color[16]) {
    baseColor(u, p, &Varyings::uv, color);
    p.forEachLane([&](int l) { color[l] = lit(p.in(l), color[l]); });
  }
};

struct Phong {
  using Uniforms = MaterialUniforms;
  struct Varyings {
    vec3 eyePos, normal;
    vec2 uv;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    const vec4 eye = u.modelView * in[kPosition];
    gl.position = u.projection * eye;
    return {vec3(eye), u.normalMatrix * vec3(in[kNormal]), vec2(u.uvTransform * vec3(vec2(in[kTexCoord]), 1.0f))};
  }
  static vec4 lit(const Uniforms& u, const Varyings& v, bool frontFacing, vec4 c) {
    const float len = length(v.normal);
    vec3 N = len > 0.0f ? v.normal / len : vec3(0, 0, 1);
    if (!frontFacing) N = -N;
    const PhongTerms t = phong(u.light, N, normalize(-v.eyePos));
    return vec4(vec3(c) * t.diffuse + t.specular, c.a);
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static constexpr bool varyingsAcrossLanes = true;    // the quad forms: inQuad and inLanes only
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    return lit(u, f.in(), f.frontFacing, baseColor(u, f, &Varyings::uv));
  }
  // lit() on the four lanes of a quad at once.
  static void light(const Uniforms& u, const QuadFragment<Varyings>& q, vec4 color[4]) {
    const Vec3x4 n = q.inQuad(&Varyings::normal);
    const Lanes4 len = length(n);
    Vec3x4 N = select(len > Lanes4::splat(0.0f), n / len, Vec3x4::splat(vec3(0, 0, 1)));
    if (!q.frontFacing) N = -N;
    applyPhong(phong(u.light, N, normalize(-q.inQuad(&Varyings::eyePos)), q.lanes), q, color);
  }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 color[4]) {
    litQuad<Phong>(u, q, color);
  }
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 color[8]) {
    litQuadPair<Phong>(u, p, color);
  }
  static void fragmentQuadPairs(const Uniforms& u, QuadPairs<Varyings>& p, vec4 color[16]) {
    litQuadPairs<Phong>(u, p, color);
  }
};

}  // namespace texel::shaders
