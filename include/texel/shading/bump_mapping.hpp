// texel/shading/bump_mapping.hpp — the scene shaders of the slides' "Bump Mapping (Blinn)",
// "Image Processing" and "Bump mapping" slides: Blinn's bump mapping from a height map
// (ShaderKind::Bump) and tangent-space normal mapping (ShaderKind::NormalMap), lit like
// PhongLit (illuminate() over the scene's lights, Phong's R.V specular) and textured
// through the material's combine mode (shadeSurface()).
//
// ---- Bump: the derivation and its sign conventions -----------------------------------------
// The slides: p' = p + d(u,v) n, n' = p'_u x p'_v with p'_u = p_u + d_u n (+ d n_u, dropped
// because |d| << 1) and p'_v = p_v + d_v n. Expanding the cross product (n x n = 0):
//   p'_u x p'_v = p_u x p_v + d_u (n x p_v) + d_v (p_u x n)
//               = p_u x p_v + d_u (n x p_v) - d_v (n x p_u).
// The slide prints "+ (dd/dv) n x p_u"; the expansion gives the minus sign (p_u x n =
// -(n x p_u)), used here.
// The mesh's tangent frame gives the directions: T = normalize(tangent.xyz) (dP/du),
// B = w cross(N, T) (dP/dv, w = tangent.w, the handedness), N the mesh normal, so
// p_u = |p_u| T, p_v = |p_v| B and p_u x p_v = w |p_u||p_v| N. With N x T = w B and
// N x B = -w T, and after dividing by w |p_u| |p_v|:
//   n' = N - (d_u / |p_u|) T - (d_v / |p_v|) B                                    (1)
// which is N minus the surface gradient of d: the handedness cancels, and on a slope where d
// grows along T the normal leans back towards -T, away from the top: larger d looks raised
// (the normal of the displaced surface p + d N, which displace() in geometry/displacement.hpp
// builds; the tests check the two agree).
//
// Units. d(u,v) = material.bumpStrength * height(u,v).r: the height texture's red channel
// (0..1) times bumpStrength, in the object's units, as displace()'s `scale` (so bump and
// displacement mapping with the same number show the same relief). |p_u| and |p_v| are the
// object-space lengths of dP/du and dP/dv; the tangent attribute is a unit vector, so they
// come from the triangle itself: its eye-space dP/du and dP/dv, solved from the quad's
// derivatives dFdx/dFdy of the eye position and of (u, v) (dP = p_u du + p_v dv on the
// triangle's plane), divided by the model-view's scale cbrt|det mat3(ModelView)| (exact
// for rotations, translations and uniform scales).
//
// The derivatives (the slides' "Image Processing"): with D = [d_ij] the level-0 texels
// (i along u, j along v, W x H of them),
//   d_u ~ (d_ij - d_i-1,j) / (1/W) = W (d(u, v) - d(u - 1/W, v))
//   d_v ~ (d_ij - d_i,j-1) / (1/H) = H (d(u, v) - d(u, v - 1/H))
// the backward differences one level-0 texel apart, multiplied by the texture size so that a
// difference per texel becomes a derivative per unit u (and v). The three heights are read
// with the material's sampler and the fragment's derivatives (one level of detail for all
// three): at a texel centre under magnification the difference is exactly d_ij - d_i-1,j; on a
// minified, mipmapped level the same step reads the slope of that level's (prefiltered)
// reconstruction, so a far-away bump map is smoothed rather than aliased.
// Without a height texture, or where both differences are zero, n' = N: the shader is PhongLit.
//
// ---- NormalMap ---------------------------------------------------------------------------
// material.normalMap holds tangent-space normals as (n + 1) / 2 in RGB (OpenGL's / glTF's
// convention: +x along T = dP/du, +y along B = dP/dv, +z along N). n_t = rgb * 2 - 1, its xy
// scaled by bumpStrength (glTF's normalTexture.scale), and
//   n' = normalize(n_t.x T + n_t.y B + n_t.z N)      (the TBN matrix times n_t).
// Without a normal map, or where n_t.xy = 0 (after scaling), n' = N: the shader is PhongLit.
//
// Both: back faces (two-sided lighting) use -n'. The vertex stage is surfaceVertex() (so wave
// and morph motion apply); meshes need texture coordinates and tangents (renderScene computes
// the tangents when a mesh has none).
#pragma once

#include <cmath>

#include "texel/shading/lit.hpp"
#include "texel/texture/sample.hpp"

namespace texel::shaders {

// The mesh's tangent frame at a fragment: N unit; T unit and perpendicular to N
// (Gram-Schmidt of the interpolated tangent); B = w cross(N, T).
struct TangentFrame {
  vec3 T, B, N;
};

// N: the unit normal; tangent: the interpolated tangent attribute (xyz dP/du, w handedness).
inline TangentFrame tangentFrame(vec3 N, vec4 tangent) {
  vec3 T = vec3(tangent) - N * dot(N, vec3(tangent));
  float len = length(T);
  if (!(len > 1e-12f)) {  // no usable tangent: any unit vector perpendicular to N
    T = std::abs(N.x) < 0.9f ? cross(N, vec3(1, 0, 0)) : cross(N, vec3(0, 1, 0));
    len = length(T);
  }
  T /= len;
  const float w = tangent.w < 0.0f ? -1.0f : 1.0f;
  return {T, w * cross(N, T), N};
}

// The slides' d_u and d_v: partial derivatives of d = strength * height.r per unit u and v,
// from the backward differences one level-0 texel apart (see the file comment).
struct HeightGradient {
  float du = 0.0f, dv = 0.0f;
};

template <class V>
HeightGradient heightGradient(const Texture2D& height, const SamplerState& sampler, float strength,
                              const Fragment<V>& f, vec2 V::*uv) {
  const float W = float(height.width(height.baseLevel())), H = float(height.height(height.baseLevel()));
  const float d = texture(height, sampler, f, uv).r;                                                   // d_ij
  const float dl = texture(height, sampler, f, [&](const V& v) { return v.*uv - vec2(1.0f / W, 0); }).r;  // d_i-1,j
  const float db = texture(height, sampler, f, [&](const V& v) { return v.*uv - vec2(0, 1.0f / H); }).r;  // d_i,j-1
  return {strength * W * (d - dl), strength * H * (d - db)};
}

// |p_u| and |p_v| in object units at the fragment: the triangle's eye-space dP/du and dP/dv
// solved from the quad's derivatives, divided by the model-view's scale. (1, 1) where the
// texture coordinates do not span the quad (a degenerate mapping).
struct ParameterLengths {
  float u = 1.0f, v = 1.0f;
};

template <class V>
ParameterLengths parameterLengths(const SceneUniforms& u, const Fragment<V>& f, vec3 V::*eyePos, vec2 V::*uv) {
  const vec3 dPdx = f.dFdx(eyePos), dPdy = f.dFdy(eyePos);
  const vec2 dTdx = f.dFdx(uv), dTdy = f.dFdy(uv);
  // dPdx = p_u du/dx + p_v dv/dx, dPdy = p_u du/dy + p_v dv/dy, solved by Cramer's rule.
  const float det = dTdx.x * dTdy.y - dTdy.x * dTdx.y;
  if (!(std::abs(det) > 0.0f) || !std::isfinite(det)) return {};
  const vec3 pu = (dPdx * dTdy.y - dPdy * dTdx.y) / det;
  const vec3 pv = (dPdy * dTdx.x - dPdx * dTdy.x) / det;
  const float scale = std::cbrt(std::abs(glm::determinant(mat3(u.modelView))));
  const float lu = length(pu) / scale, lv = length(pv) / scale;
  if (!(lu > 0.0f) || !(lv > 0.0f) || !std::isfinite(lu) || !std::isfinite(lv)) return {};
  return {lu, lv};
}

// Equation (1): Blinn's perturbed normal (not normalised).
inline vec3 bumpNormal(const TangentFrame& fr, HeightGradient g, ParameterLengths l) {
  return fr.N - (g.du / l.u) * fr.T - (g.dv / l.v) * fr.B;
}

// Tangent-space normal n_t (xy already scaled) to eye space: the TBN matrix times n_t.
inline vec3 tangentToEye(const TangentFrame& fr, vec3 nt) { return nt.x * fr.T + nt.y * fr.B + nt.z * fr.N; }

// The varyings both shaders (and EmbossRelief) share.
struct TangentSpaceVaryings {
  vec3 eyePos, normal;
  vec4 tangent;  // xyz eye space, w handedness
  vec2 uv;
};

inline TangentSpaceVaryings tangentSpaceVertex(const SceneUniforms& u, const VertexIn& in, VertexOut& gl) {
  const SurfaceVertex s = surfaceVertex(u, in, gl);
  return {s.eyePos, s.eyeNormal, s.eyeTangent, s.uv};
}

// The frame both shaders below share: N from the interpolated normal (faced forward), the
// shader's perturbed normal perturb(material, varyings, N), turned for back faces, then lit
// and combined with the surface colour as PhongLit does.
template <class Perturb>
vec4 shadePerturbed(const SceneUniforms& u, Fragment<TangentSpaceVaryings>& f, Perturb&& perturb) {
  const ShaderMaterial& m = *u.material;
  const TangentSpaceVaryings& v = f.in();
  vec3 Np = perturb(m, v, faceForward(v.normal, true));
  if (!f.frontFacing) Np = -Np;
  return shadeSurface(u, f, &TangentSpaceVaryings::uv, illuminate(u, m, v.eyePos, Np, normalize(-v.eyePos)));
}

// ShaderKind::Bump. Reads material.height (red channel, with material.height.sampler),
// material.bumpStrength, and PhongLit's fields (lighting, baseColor, color, combine).
struct BlinnBumpLit {
  using Uniforms = SceneUniforms;
  using Varyings = TangentSpaceVaryings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return tangentSpaceVertex(u, in, gl); }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    return shadePerturbed(u, f, [&](const ShaderMaterial& m, const Varyings& v, vec3 N) {
      if (!m.height) return N;
      const HeightGradient g = heightGradient(*m.height.texture, m.height.sampler, m.bumpStrength, f, &Varyings::uv);
      if (g.du == 0.0f && g.dv == 0.0f) return N;
      const TangentFrame fr = tangentFrame(N, v.tangent);
      return normalize(bumpNormal(fr, g, parameterLengths(u, f, &Varyings::eyePos, &Varyings::uv)));
    });
  }
};

// ShaderKind::NormalMap. Reads material.normalMap (RGB, with its sampler),
// material.bumpStrength (scales n_t.xy), and PhongLit's fields.
struct NormalMapLit {
  using Uniforms = SceneUniforms;
  using Varyings = TangentSpaceVaryings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return tangentSpaceVertex(u, in, gl); }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    return shadePerturbed(u, f, [&](const ShaderMaterial& m, const Varyings& v, vec3 N) {
      if (!m.normalMap) return N;
      vec3 nt = vec3(texture(*m.normalMap.texture, m.normalMap.sampler, f, &Varyings::uv)) * 2.0f - 1.0f;
      nt.x *= m.bumpStrength;
      nt.y *= m.bumpStrength;
      // n_t = +z is N itself (skipping a normalisation that could round it by an ulp).
      if (nt.x == 0.0f && nt.y == 0.0f) return N;
      const vec3 n = tangentToEye(tangentFrame(N, v.tangent), nt);
      const float len = length(n);
      return len > 0.0f && std::isfinite(len) ? n / len : N;
    });
  }
};

}  // namespace texel::shaders
