// texel/texture/sample.hpp — GLSL's texture lookup functions (OpenGL 4.6 §8.14, GLSL 4.60
// §8.9) for every target.
//
// Level of detail (§8.14.1): with u = s * width, v = t * height, w = r * depth of the base
// level,
//   rho = max( |(du/dx, dv/dx, dw/dx)|, |(du/dy, dv/dy, dw/dy)| )          (eq. 8.7, 8.8)
//   lambda_base = log2(rho)
//   lambda = clamp(lambda_base + samplerBias + shaderBias, minLod, maxLod)  (eq. 8.6)
// lambda <= 0 is magnification, lambda > 0 minification (the switch point c is 0 for every
// filter). Mipmapped filters then use level base + lambda (eq. 8.12, 8.13), clamped to the
// last level. With GL_TEXTURE_MAX_ANISOTROPY > 1 (EXT_texture_filter_anisotropic):
//   Px, Py = the two lengths above, N = min(ceil(Pmax / Pmin), maxAniso),
//   lambda_base = log2(Pmax / N), and N samples spaced along the major axis are averaged.
// Cube maps (§8.13): the face and (s, t) come from the direction; derivatives of (s, t) on
// that face follow from the direction's by the quotient rule; bilinear footprints that cross
// a face edge read the neighbouring face (seamless filtering), and a footprint's corner
// texel outside both edges is the average of the three texels that exist.
//
// The `texture(tex, sampler, f, coord)` forms take the derivatives from the fragment's 2x2
// quad, one lambda per quad as llvmpipe computes it.
#pragma once

#include <cstring>
#include <type_traits>

#include "texel/pipeline/fragment.hpp"
#include "texel/pipeline/lane_vec.hpp"
#include "texel/texture/sampler.hpp"
#include "texel/texture/texture.hpp"

namespace texel {

// --- explicit derivatives (textureGrad) ---------------------------------------------------
vec4 textureGrad(const Texture1D& tex, const SamplerState& s, float coord, float dPdx, float dPdy, float bias = 0.0f);
vec4 textureGrad(const Texture2D& tex, const SamplerState& s, vec2 coord, vec2 dPdx, vec2 dPdy, float bias = 0.0f);
vec4 textureGrad(const Texture3D& tex, const SamplerState& s, vec3 coord, vec3 dPdx, vec3 dPdy, float bias = 0.0f);
// coord = (s, t, layer); the layer is rounded to the nearest and clamped (§8.14.2).
vec4 textureGrad(const Texture2DArray& tex, const SamplerState& s, vec3 coord, vec2 dPdx, vec2 dPdy,
                 float bias = 0.0f);
vec4 textureGrad(const TextureCube& tex, const SamplerState& s, vec3 direction, vec3 dPdx, vec3 dPdy,
                 float bias = 0.0f);

// --- explicit level of detail (textureLod): lambda_base = lod, derivatives zero ------------
vec4 textureLod(const Texture1D& tex, const SamplerState& s, float coord, float lod);
vec4 textureLod(const Texture2D& tex, const SamplerState& s, vec2 coord, float lod);
vec4 textureLod(const Texture3D& tex, const SamplerState& s, vec3 coord, float lod);
vec4 textureLod(const Texture2DArray& tex, const SamplerState& s, vec3 coord, float lod);
vec4 textureLod(const TextureCube& tex, const SamplerState& s, vec3 direction, float lod);

// --- textureGradOffset / textureLodOffset: a constant texel offset added to (u, v) on every
// level (§8.14.2); GLSL limits it to [-8, 7]. ---------------------------------------------
vec4 textureGradOffset(const Texture2D& tex, const SamplerState& s, vec2 coord, vec2 dPdx, vec2 dPdy, ivec2 offset,
                       float bias = 0.0f);
vec4 textureLodOffset(const Texture2D& tex, const SamplerState& s, vec2 coord, float lod, ivec2 offset);

// --- texelFetch: one texel, no filtering or wrapping; outside the level it reads (0,0,0,0)
// (the robust-access result), as do levels outside base..last. -------------------------------
vec4 texelFetch(const Texture1D& tex, int coord, int level);
vec4 texelFetch(const Texture2D& tex, ivec2 coord, int level);
vec4 texelFetch(const Texture3D& tex, ivec3 coord, int level);
vec4 texelFetch(const Texture2DArray& tex, ivec3 coord, int level);

// --- textureSize: the size of level base + lod ---------------------------------------------
int textureSize(const Texture1D& tex, int lod);
ivec2 textureSize(const Texture2D& tex, int lod);
ivec3 textureSize(const Texture3D& tex, int lod);
ivec3 textureSize(const Texture2DArray& tex, int lod);  // (w, h, layers)
ivec2 textureSize(const TextureCube& tex, int lod);

// --- textureQueryLod: x = the mipmap level accessed (relative to the base; 0 without
// mipmaps, the rounded level for *_MIPMAP_NEAREST), y = lambda' (bias added, before clamps).
vec2 textureQueryLod(const Texture2D& tex, const SamplerState& s, vec2 dPdx, vec2 dPdy);
vec2 textureQueryLod(const TextureCube& tex, const SamplerState& s, vec3 direction, vec3 dPdx, vec3 dPdy);

// --- a 2D lookup for the four lanes of a quad at once ---------------------------------------
// out[k] == textureGrad(tex, s, c[k], c[1] - c[0], c[0] - c[2], bias) bit for bit (one
// lambda per quad), with what the lanes share computed once; only the lanes in `lanes` (bit
// k: lane k) are written.
void textureQuad(const Texture2D& tex, const SamplerState& s, const vec2 c[4], float bias, vec4 out[4],
                 unsigned lanes = 0xfu);
// Two quads at once (a 4x2 stamp): c[0..3] and c[4..7], lanes bits 0-3 and 4-7;
// out[4 q + k] == textureQuad(tex, s, c + 4 q, bias, ...)'s out[k] bit for bit.
void textureQuadPair(const Texture2D& tex, const SamplerState& s, const vec2 c[8], float bias, vec4 out[8],
                     unsigned lanes = 0xffu);
// One to four quads' lookups at once on one 2D texture and sampler — a shader's lookups of one
// quad at several coordinates (a height map's at uv and one texel beside it), or several
// quads': quad q's coordinates c[4q .. 4q + 3] and lanes bits 4q .. 4q + 3 (count in 1..4,
// else texel::Error); out[4 q + k] == textureQuad(tex, s, c + 4 q, bias, ...)'s out[k] bit for
// bit. Three or four quads that read one level alone run in one kernel, two that blend two
// levels in the pair kernel, GL_NEAREST quads sixteen lanes at once; the rest quad by quad.
void textureQuads(const Texture2D& tex, const SamplerState& s, const vec2* c, int count, float bias, vec4* out,
                  unsigned lanes = 0xffffu);
// textureQuads' red channel alone, for a shader that reads no other (a height map):
// red[4 q + k] == out[4 q + k].r bit for bit, written for the lanes that run. Quads that all
// read one level alone filter that channel alone, sixteen lanes at once.
void textureQuadsRed(const Texture2D& tex, const SamplerState& s, const vec2* c, int count, float bias, float* red,
                     unsigned lanes = 0xffffu);
// Two quads of a cube map at once, out[4 q + k] == textureQuad(tex, s, r + 4 q, bias, ...)'s out[k].
void textureQuadPair(const TextureCube& tex, const SamplerState& s, const vec3 r[8], float bias, vec4 out[8],
                     unsigned lanes = 0xffu);
// The same on a cube map: out[k] == textureGrad(tex, s, r[k], r[1] - r[0], r[0] - r[2], bias)
// bit for bit (each lane its own lambda, from its own direction).
void textureQuad(const TextureCube& tex, const SamplerState& s, const vec3 r[4], float bias, vec4 out[4],
                 unsigned lanes = 0xfu);
// The same with the directions across the lanes, as a quad form computes them (lane_vec.hpp):
// lane k's direction is r.lane(k) (quad q's of a pair: r[q].lane(k)), the same bits as the
// overloads above, without the directions' trip through memory one lane at a time.
void textureQuad(const TextureCube& tex, const SamplerState& s, const Vec3x4& r, float bias, vec4 out[4],
                 unsigned lanes = 0xfu);
void textureQuadPair(const TextureCube& tex, const SamplerState& s, const Vec3x4 r[2], float bias,
                     vec4 out[8], unsigned lanes = 0xffu);

namespace detail {

// A quad's 2D lookup, kept in its QuadScratch: valid for a lane whose texture, sampler state,
// bias and coordinates (its own and those of lanes 0-2, which give the derivatives) match bit
// for bit, whatever the shader computed them from.
struct QuadLookup2D {
  const Texture2D* tex;
  SamplerState state;
  float bias;
  vec2 c[4];
  vec4 out[4];
};

inline bool sameBits(const void* a, const void* b, size_t n) { return std::memcmp(a, b, n) == 0; }

// The lane's lookup from the quad's scratch, or all four computed now and kept. c[0..2] and
// c[lane] are given; lane3(c[3]) fills in lane 3's coordinate when it is needed.
template <class Lane3>
vec4 quadLookup2D(const Texture2D& tex, const SamplerState& s, vec2 c[4], int lane, float bias, QuadScratch& scratch,
                  Lane3&& lane3) {
  auto* entries = reinterpret_cast<QuadLookup2D*>(scratch.bytes);
  const size_t count = scratch.used / sizeof(QuadLookup2D);
  for (size_t i = 0; i < count; ++i) {
    const QuadLookup2D& e = entries[i];
    if (sameBits(e.c, c, 3 * sizeof(vec2)) && sameBits(&e.c[lane], &c[lane], sizeof(vec2)) && e.tex == &tex &&
        sameBits(&e.bias, &bias, sizeof bias) && sameBits(&e.state, &s, sizeof s))
      return e.out[lane];
  }
  if (lane != 3 && (scratch.lanes & 8u)) lane3(c[3]);
  vec4 out[4];
  textureQuad(tex, s, c, bias, out, scratch.lanes | (1u << lane));
  if (scratch.used + sizeof(QuadLookup2D) <= QuadScratch::kBytes) {
    QuadLookup2D& e = entries[count];
    e.tex = &tex;
    std::memcpy(&e.state, &s, sizeof s);
    e.bias = bias;
    std::memcpy(e.c, c, sizeof e.c);
    std::memcpy(e.out, out, sizeof e.out);
    scratch.used += sizeof(QuadLookup2D);
  }
  return out[lane];
}

}  // namespace detail

// --- in a fragment shader: derivatives from the 2x2 quad -----------------------------------
// texture(tex, sampler, f, &Varyings::uv): the coordinate is a varying.
template <class Tex, class V, class C>
vec4 texture(const Tex& tex, const SamplerState& s, const Fragment<V>& f, C V::*coord, float bias = 0.0f) {
  if constexpr (std::is_same_v<Tex, Texture2D> && std::is_same_v<C, vec2>) {
    if (f.scratch) {
      vec2 c[4] = {f.laneIn(0).*coord, f.laneIn(1).*coord, f.laneIn(2).*coord, f.laneIn(3).*coord};
      return detail::quadLookup2D(tex, s, c, f.lane, bias, *f.scratch, [](vec2&) {});
    }
  }
  return textureGrad(tex, s, f.in().*coord, f.dFdx(coord), f.dFdy(coord), bias);
}
// texture(tex, sampler, f, [&](const Varyings& v) { return ...; }): the coordinate is any
// expression of the varyings, evaluated on the quad's lanes (GLSL's implicit derivatives).
template <class Tex, class V, class Fn>
  requires std::is_invocable_v<Fn, const V&>
vec4 texture(const Tex& tex, const SamplerState& s, const Fragment<V>& f, Fn&& coord, float bias = 0.0f) {
  using C = std::decay_t<std::invoke_result_t<Fn, const V&>>;
  if constexpr (std::is_same_v<Tex, Texture2D> && std::is_same_v<C, vec2>) {
    if (f.scratch) {  // lane 3's coordinate is needed only to compute the quad's lookups
      vec2 c[4] = {coord(f.laneIn(0)), coord(f.laneIn(1)), coord(f.laneIn(2)), vec2(0)};
      if (f.lane == 3) c[3] = coord(f.in());
      return detail::quadLookup2D(tex, s, c, f.lane, bias, *f.scratch, [&](vec2& c3) { c3 = coord(f.laneIn(3)); });
    }
  }
  // Each lane's coordinate once: lanes 0-2 give the derivatives, the fragment's lane its own.
  const auto c0 = coord(f.laneIn(0)), c1 = coord(f.laneIn(1)), c2 = coord(f.laneIn(2));
  const auto c = f.lane == 0 ? c0 : f.lane == 1 ? c1 : f.lane == 2 ? c2 : coord(f.in());
  return textureGrad(tex, s, c, c1 - c0, c0 - c2, bias);
}
// texture() in a shader's quad form, the coordinate any expression of the varyings evaluated
// once on every lane (helpers included: lanes 0-2 give the derivatives): out[k] for each
// running lane k, exactly what the per-lane texture(tex, s, f, coord, bias) gives that lane.
// A 2D texture's or a cube map's lanes are looked up together (textureQuad); other targets go lane by lane.
template <class Tex, class V, class Fn>
  requires std::is_invocable_v<Fn, const V&>
void texture(const Tex& tex, const SamplerState& s, const QuadFragment<V>& q, Fn&& coord, vec4 out[4],
             float bias = 0.0f) {
  using C = std::decay_t<std::invoke_result_t<Fn, const V&>>;
  const C c[4] = {coord(q.in(0)), coord(q.in(1)), coord(q.in(2)), coord(q.in(3))};
  if constexpr ((std::is_same_v<Tex, Texture2D> && std::is_same_v<C, vec2>) ||
                (std::is_same_v<Tex, TextureCube> && std::is_same_v<C, vec3>)) {
    textureQuad(tex, s, c, bias, out, q.lanes);
  } else {
    q.forEachLane([&](int l) { out[l] = textureGrad(tex, s, c[l], c[1] - c[0], c[0] - c[2], bias); });
  }
}
// The same with the coordinate a varying: texture(tex, sampler, q, &Varyings::uv, out).
// A 2D texture's vec2 varying is read across the lanes (QuadFragment::inLanes), stored as
// the quad kernels load it, 16 bytes at a time; a pair's too, each quad's, so that a shader
// whose forms read nothing else needs no lane structs (varyingsAcrossLanes, rasterizer.hpp).
// (Taken from the structs while prepareQuad still wrote them, a pair's coordinates were
// faster on `plane`; without the structs written, reading them across the lanes is 1 % faster
// with trilinear filtering, 3 % with GL_NEAREST.)
template <class Tex, class V, class C>
void texture(const Tex& tex, const SamplerState& s, const QuadFragment<V>& q, C V::*coord, vec4 out[4],
             float bias = 0.0f) {
  if constexpr (std::is_same_v<Tex, Texture2D> && std::is_same_v<C, vec2>) {
    vec2 c[4];
    q.inLanes(coord, c);
    textureQuad(tex, s, c, bias, out, q.lanes);
  } else {
    texture(tex, s, q, [coord](const V& v) { return v.*coord; }, out, bias);
  }
}
// texture() in a shader's pair form (QuadPair, fragment.hpp): out[4 q + k] for each running
// lane k of quad q, exactly what the quad form's texture() gives it. A 2D texture's two quads
// or a cube map's are looked up together (textureQuadPair); other targets quad by quad.
template <class Tex, class V, class Fn>
  requires std::is_invocable_v<Fn, const V&>
void texture(const Tex& tex, const SamplerState& s, const QuadPair<V>& p, Fn&& coord, vec4 out[8],
             float bias = 0.0f) {
  using C = std::decay_t<std::invoke_result_t<Fn, const V&>>;
  if constexpr ((std::is_same_v<Tex, Texture2D> && std::is_same_v<C, vec2>) ||
                (std::is_same_v<Tex, TextureCube> && std::is_same_v<C, vec3>)) {
    C c[8];
    for (int l = 0; l < 8; ++l) c[l] = coord(p.in(l));
    textureQuadPair(tex, s, c, bias, out, p.lanes());
  } else {
    texture(tex, s, p.quad[0], coord, out, bias);
    texture(tex, s, p.quad[1], coord, out + 4, bias);
  }
}
template <class Tex, class V, class C>
void texture(const Tex& tex, const SamplerState& s, const QuadPair<V>& p, C V::*coord, vec4 out[8],
             float bias = 0.0f) {
  if constexpr (std::is_same_v<Tex, Texture2D> && std::is_same_v<C, vec2>) {
    vec2 c[8];
    p.quad[0].inLanes(coord, c);
    p.quad[1].inLanes(coord, c + 4);
    textureQuadPair(tex, s, c, bias, out, p.lanes());
  } else {
    texture(tex, s, p, [coord](const V& v) { return v.*coord; }, out, bias);
  }
}
// texture() in a shader's two-pair form (QuadPairs, fragment.hpp): out[8 h + l] for each
// running lane l of pair h, exactly what the pair form's texture() gives it. A 2D texture's
// four quads are looked up in one call (textureQuads: their levels chosen side by side, then
// the pair kernels); other targets pair by pair.
template <class Tex, class V, class Fn>
  requires std::is_invocable_v<Fn, const V&>
void texture(const Tex& tex, const SamplerState& s, const QuadPairs<V>& p, Fn&& coord, vec4 out[16],
             float bias = 0.0f) {
  using C = std::decay_t<std::invoke_result_t<Fn, const V&>>;
  if constexpr (std::is_same_v<Tex, Texture2D> && std::is_same_v<C, vec2>) {
    vec2 c[16];
    for (int l = 0; l < 16; ++l) c[l] = coord(p.in(l));
    textureQuads(tex, s, c, 4, bias, out, p.lanes());
  } else {
    texture(tex, s, p.pair[0], coord, out, bias);
    texture(tex, s, p.pair[1], coord, out + 8, bias);
  }
}
template <class Tex, class V, class C>
void texture(const Tex& tex, const SamplerState& s, const QuadPairs<V>& p, C V::*coord, vec4 out[16],
             float bias = 0.0f) {
  if constexpr (std::is_same_v<Tex, Texture2D> && std::is_same_v<C, vec2>) {
    vec2 c[16];
    for (int q = 0; q < 4; ++q) p.quad(q).inLanes(coord, c + 4 * q);
    textureQuads(tex, s, c, 4, bias, out, p.lanes());
  } else {
    texture(tex, s, p.pair[0], coord, out, bias);
    texture(tex, s, p.pair[1], coord, out + 8, bias);
  }
}
// textureQueryLod in a fragment shader.
template <class V>
vec2 textureQueryLod(const Texture2D& tex, const SamplerState& s, const Fragment<V>& f, vec2 V::*coord) {
  return textureQueryLod(tex, s, f.dFdx(coord), f.dFdy(coord));
}

// Overloads that let the generic texture() above pass vec3 derivatives to an array texture.
inline vec4 textureGrad(const Texture2DArray& tex, const SamplerState& s, vec3 coord, vec3 dPdx, vec3 dPdy,
                        float bias = 0.0f) {
  return textureGrad(tex, s, coord, vec2(dPdx), vec2(dPdy), bias);
}

}  // namespace texel
