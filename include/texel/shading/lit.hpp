// texel/shading/lit.hpp — the scene shaders of the slides' shading comparison, lit by the
// scene's lights (shading/light_model.hpp) and textured through the material's combine mode:
//   UnlitSurface    the texture (or base colour) as it is
//   FlatLit         one normal per triangle, from the derivatives of the eye position
//   GouraudLit      lighting at the vertices, interpolated ("computed at each vertex"),
//                   two-sided as GL_LIGHT_MODEL_TWO_SIDE
//   PhongLit        normals interpolated, lighting per fragment
//   BlinnPhongLit   as PhongLit with Blinn's half vector
#pragma once

#include "texel/shading/light_model.hpp"
#include "texel/texture/sample.hpp"

namespace texel::shaders {

// The material's colour texture at the fragment's uv, combined with the lit terms.
template <class V>
vec4 shadeSurface(const SceneUniforms& u, const Fragment<V>& f, vec2 V::*uv, const LitTerms& t) {
  const ShaderMaterial& m = *u.material;
  if (!m.color) return combine(m.combine, t, m.baseColor, nullptr);
  const vec4 ct = texture(*m.color.texture, m.color.sampler, f, uv);
  return combine(m.combine, t, m.baseColor, &ct);
}

// A unit normal facing the viewer side the fragment is on (two-sided lighting).
inline vec3 faceForward(vec3 n, bool frontFacing) {
  const float len = length(n);
  const vec3 N = len > 0.0f ? n / len : vec3(0, 0, 1);
  return frontFacing ? N : -N;
}

struct UnlitSurface {
  using Uniforms = SceneUniforms;
  struct Varyings {
    vec2 uv;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    return {surfaceVertex(u, in, gl).uv};
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    LitTerms unlit;
    unlit.diffuse = vec3(1);
    return shadeSurface(u, f, &Varyings::uv, unlit);
  }
};

// The slides' flat shading ("only the first normal of the triangle is used"): one normal
// per triangle. Here it is the triangle's own plane normal, from the derivatives of the eye
// position (exact: the interpolated eye position is affine over the triangle), rather than
// a provoking vertex's normal, so every facet is lit as the plane it is.
struct FlatLit {
  using Uniforms = SceneUniforms;
  struct Varyings {
    vec3 eyePos;
    vec2 uv;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    const SurfaceVertex s = surfaceVertex(u, in, gl);
    return {s.eyePos, s.uv};
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const vec3 p = f.in().eyePos;
    // The face normal: the surface's tangents along window x and y.
    vec3 N = cross(f.dFdx(&Varyings::eyePos), f.dFdy(&Varyings::eyePos));
    const float len = length(N);
    N = len > 0.0f ? N / len : vec3(0, 0, 1);
    if (dot(N, p) > 0.0f) N = -N;  // face the viewer
    return shadeSurface(u, f, &Varyings::uv, illuminate(u, *u.material, p, N, normalize(-p)));
  }
};

// Lighting at the vertices (GL's fixed-function path), interpolated. Two-sided as GL's
// GL_LIGHT_MODEL_TWO_SIDE: each vertex is lit twice, with N for front faces and -N for back
// faces, and the fragment takes the pair its triangle's facing selects (so an open mesh's
// inside is lit from the inside, and a front triangle's vertex whose normal turns slightly
// away from the eye keeps its front lighting).
struct GouraudLit {
  using Uniforms = SceneUniforms;
  struct Varyings {
    vec2 uv;
    vec3 frontDiffuse, frontSpecular, backDiffuse, backSpecular;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    const SurfaceVertex s = surfaceVertex(u, in, gl);
    const vec3 N = faceForward(s.eyeNormal, true), V = normalize(-s.eyePos);
    const LitTerms front = illuminate(u, *u.material, s.eyePos, N, V);
    const LitTerms back = illuminate(u, *u.material, s.eyePos, -N, V);
    return {s.uv, front.diffuse, front.specular, back.diffuse, back.specular};
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const Varyings& v = f.in();
    const LitTerms t = f.frontFacing ? LitTerms{v.frontDiffuse, v.frontSpecular} : LitTerms{v.backDiffuse, v.backSpecular};
    return shadeSurface(u, f, &Varyings::uv, t);
  }
};

// Normals interpolated, lit per fragment (the slides' Phong shading), two-sided by facing.
template <Specular Model>
struct PerFragmentLit {
  using Uniforms = SceneUniforms;
  using Varyings = SurfaceVaryings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return surfaceVaryings(u, in, gl); }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const Varyings& v = f.in();
    const vec3 N = faceForward(v.normal, f.frontFacing);
    return shadeSurface(u, f, &Varyings::uv, illuminate(u, *u.material, v.eyePos, N, normalize(-v.eyePos), Model));
  }
};
using PhongLit = PerFragmentLit<Specular::Phong>;
using BlinnPhongLit = PerFragmentLit<Specular::Blinn>;

}  // namespace texel::shaders
