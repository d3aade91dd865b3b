// texel/shading/bump.hpp — Blinn's bump mapping (the slides' "Bump Mapping (Blinn)"): the
// height map d(u, v) perturbs the normal, n' = n - k (dd/du T + dd/dv B), with the partial
// derivatives taken as forward differences of the sampled heights one texel apart; then
// Blinn-Phong lighting from a point light.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>

#include "texel/pipeline/fragment.hpp"
#include "texel/pipeline/vertex_array.hpp"
#include "texel/shading/blinn_bump_pair.hpp"
#include "texel/shading/specular_pow.hpp"
#include "texel/texture/sample.hpp"

namespace texel::shaders {

struct BlinnBump {
  struct Uniforms {
    mat4 mvp{1};
    const Texture2D* height = nullptr;  // R channel = d(u, v)
    SamplerState sampler;
    float texelStep = 1.0f / 512.0f;  // D: the forward difference's step, one level-0 texel
    float strength = 1.5f;            // k
    vec3 baseColor{1.0f, 0.45f, 0.05f};
    vec3 light{-3, 4, 5}, eye{0, 0, 3};  // world space
    float ambient = 0.12f, diffuse = 0.88f, specular = 0.45f, shininess = 48.0f;
  };
  struct Varyings {
    vec3 posW, normalW, tangentW;
    vec2 uv;
  };
  // Attributes: 0 = position, 1 = normal, 2 = tangent (unit dP/du), 3 = uv.
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    gl.position = u.mvp * vec4(vec3(in[0]), 1.0f);
    return {vec3(in[0]), vec3(in[1]), vec3(in[2]), vec2(in[3])};
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static constexpr bool varyingsAcrossLanes = true;    // the quad and pair forms: inQuad and inLanes only
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const float D = u.texelStep;
    const float h0 = texture(*u.height, u.sampler, f, &Varyings::uv).r;
    const float hu = texture(*u.height, u.sampler, f, [&](const Varyings& w) { return w.uv + vec2(D, 0); }).r;
    const float hv = texture(*u.height, u.sampler, f, [&](const Varyings& w) { return w.uv + vec2(0, D); }).r;
    return lit(u, f.in(), h0, hu, hv);
  }
  // The quad form: the three heights of every lane in one batch (textureQuadsRed: d is the
  // red channel), then lit() on the four lanes at once.
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 color[4]) {
    vec2 at[12];  // uv, uv + (D, 0), uv + (0, D) of the four lanes
    q.inLanes(&Varyings::uv, at);
    offsetLookups(u, at, at + 4, at + 8, 4);
    float heights[12];
    for (unsigned idle = ~q.lanes & 0xfu; idle; idle &= idle - 1) {  // read by litTerms, never written
      const int l = std::countr_zero(idle);
      heights[l] = heights[4 + l] = heights[8 + l] = 0.0f;
    }
    textureQuadsRed(*u.height, u.sampler, at, 3, 0.0f, heights, q.lanes * 0x111u);
    const QuadTerms t = litTerms(u, q, heights, heights + 4, heights + 8);
    litColor(u, q, t.diff, specularPow(t.nh, u.shininess, q.lanes), color);
  }
  // The pair form: both quads' six lookups (their red channels) in two batches (uv and
  // uv + (D, 0) of both, then uv + (0, D) of both), then the light: both quads' eight lanes at once on AVX2
  // (blinn_bump_pair.hpp), else each quad's terms, the two independent chains side by side,
  // the specular powers in one loop and each quad's colours.
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 color[8]) {
    vec2 at[24];  // uv of quad 0 and 1, uv + (D, 0) of both, uv + (0, D) of both
    p.quad[0].inLanes(&Varyings::uv, at);
    p.quad[1].inLanes(&Varyings::uv, at + 4);
    offsetLookups(u, at, at + 8, at + 16, 8);
    const unsigned lanes = p.lanes();
    alignas(32) float heights[24];
    for (unsigned idle = ~lanes & 0xffu; idle; idle &= idle - 1) {  // read by litTerms, never written
      const int l = std::countr_zero(idle);
      heights[l] = heights[8 + l] = heights[16 + l] = 0.0f;
    }
    const BlinnBumpPairInputs in{{reinterpret_cast<const float*>(p.quad[0].varyingLanes),
                                  reinterpret_cast<const float*>(p.quad[1].varyingLanes)},
                                 int(offsetof(Varyings, posW) / sizeof(float)),
                                 int(offsetof(Varyings, normalW) / sizeof(float)),
                                 int(offsetof(Varyings, tangentW) / sizeof(float)),
                                 heights,
                                 u.light,
                                 u.eye,
                                 u.strength,
                                 u.baseColor,
                                 u.ambient,
                                 u.diffuse,
                                 u.specular,
                                 u.shininess};
    BlinnBumpPairFrame frame;
    const bool eightLanes = blinnBumpFramePair(in, frame);  // before the lookups, which it overlaps
    textureQuadsRed(*u.height, u.sampler, at, 4, 0.0f, heights, lanes | lanes << 8);
    textureQuadsRed(*u.height, u.sampler, at + 16, 2, 0.0f, heights + 16, lanes);
    if (eightLanes) {  // both quads' eight lanes at once (AVX2)
      blinnBumpLitPair(in, frame, lanes, color);
      return;
    }
    const QuadTerms t[2] = {litTerms(u, p.quad[0], heights, heights + 8, heights + 16),
                            litTerms(u, p.quad[1], heights + 4, heights + 12, heights + 20)};
    const std::array<Lanes4, 2> spec = specularPow(std::array<Lanes4, 2>{t[0].nh, t[1].nh}, u.shininess, lanes);
    litColor(u, p.quad[0], t[0].diff, spec[0], color);
    litColor(u, p.quad[1], t[1].diff, spec[1], color + 4);
  }
  // uv + (D, 0) and uv + (0, D) of n lanes' uv.
  static void offsetLookups(const Uniforms& u, const vec2* uv, vec2* du, vec2* dv, int n) {
    const float D = u.texelStep;
    for (int k = 0; k < n; ++k) {
      du[k] = uv[k] + vec2(D, 0);
      dv[k] = uv[k] + vec2(0, D);
    }
  }
  // lit() on the four lanes of a quad at once, in two steps around the specular power (which a
  // pair takes for both quads together): the same operations in the same order (lane_vec.hpp).
  // First, from each lane's heights at uv (h0), uv + (D, 0) (hu) and uv + (0, D) (hv): the
  // diffuse term max(N'.L, 0) and max(N'.H, 0).
  struct QuadTerms {
    Lanes4 diff, nh;
  };
  [[gnu::always_inline]] static QuadTerms litTerms(const Uniforms& u, const QuadFragment<Varyings>& q,
                                                   const float h0[4], const float hu[4], const float hv[4]) {
    const Lanes4 r0 = Lanes4::load(h0), du = Lanes4::load(hu) - r0, dv = Lanes4::load(hv) - r0,
                 zero = Lanes4::splat(0.0f);
    const Vec3x4 N = normalize(q.inQuad(&Varyings::normalW)), t = q.inQuad(&Varyings::tangentW);
    const Vec3x4 T = normalize(t - N * dot(N, t));
    const Vec3x4 Np = normalize(N - (T * du + cross(T, N) * dv) * Lanes4::splat(u.strength));
    const Vec3x4 P = q.inQuad(&Varyings::posW);
    const Vec3x4 L = normalize(Vec3x4::splat(u.light) - P), V = normalize(Vec3x4::splat(u.eye) - P);
    return {raster::maxOf(dot(Np, L), zero), raster::maxOf(dot(Np, normalize(L + V)), zero)};
  }
  // Then, with the power spec = max(N'.H, 0)^shininess, the clamped colour of each running lane.
  [[gnu::always_inline]] static void litColor(const Uniforms& u, const QuadFragment<Varyings>& q, Lanes4 diff,
                                              Lanes4 spec, vec4 color[4]) {
    const Lanes4 s = spec * Lanes4::splat(u.specular), one = Lanes4::splat(1.0f);
    const Vec3x4 c = Vec3x4::splat(u.baseColor) * (Lanes4::splat(u.ambient) + Lanes4::splat(u.diffuse) * diff) +
                     Vec3x4{s, s, s};
    const Vec3x4 clamped{raster::minOf(c.x, one), raster::minOf(c.y, one), raster::minOf(c.z, one)};
    q.forEachLane([&](int l) { color[l] = vec4(clamped.lane(l), 1.0f); });
  }
  // The perturbed normal from the heights at uv, uv + (D, 0) and uv + (0, D), then the light.
  static vec4 lit(const Uniforms& u, const Varyings& v, float h0, float hu, float hv) {
    const vec3 N = normalize(v.normalW);
    const vec3 T = normalize(v.tangentW - N * dot(N, v.tangentW));  // Gram-Schmidt
    const vec3 B = cross(T, N);                                     // direction of increasing v
    const vec3 Np = normalize(N - u.strength * ((hu - h0) * T + (hv - h0) * B));
    const vec3 L = normalize(u.light - v.posW);
    const vec3 V = normalize(u.eye - v.posW);
    const vec3 H = normalize(L + V);
    const float diff = std::max(dot(Np, L), 0.0f);
    const float spec = specularPow(std::max(dot(Np, H), 0.0f), u.shininess);
    const vec3 c = u.baseColor * (u.ambient + u.diffuse * diff) + vec3(u.specular) * spec;
    return vec4(min(c, vec3(1.0f)), 1.0f);
  }
};

}  // namespace texel::shaders
