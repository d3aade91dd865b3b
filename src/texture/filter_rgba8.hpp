// src/texture/filter_rgba8.hpp — the bilinear filter of 8-bit UNORM texels (eq. 8.10, 8.11),
// the sampler's innermost kernel, with a scalar reference and AVX2 / AVX-512 versions chosen
// at run time (texel/pipeline/simd.hpp). All three give the same bits. The filter runs in
// Q15 fixed point, as a GPU's filter runs in fixed point (llvmpipe's in 8 bits): a texel's
// byte c is c << 7 (so that 32640 is 1.0, c / 255 of §2.3.5), a fraction a is its 15 bits
// floor(a 2^15), and eq. 8.11's sum is written as lerps along i and then j,
//   tau = lerp(lerp(t00, t10, a), lerp(t01, t11, a), b),
//   lerp(x, y, w) = x + (((y - x) w + 2^14) >> 15),
// which is within 1e-4 of the float sum (docs/textures.md), gives four equal texels exactly
// back, and takes less than half the float sum's instructions, on 16-bit lanes.
#pragma once

#include <cstdint>

#include "texel/math.hpp"
#include "texel/pipeline/simd.hpp"
#include "texel/texture/sampler.hpp"
#include "texel/texture/texture.hpp"

namespace texel::filter {

// One RGBA8 texel (R in the low byte) as UNORM floats.
inline vec4 decodeRgba8(uint32_t p) {
  return vec4(float(p & 0xff), float((p >> 8) & 0xff), float((p >> 16) & 0xff), float(p >> 24)) * (1.0f / 255.0f);
}

// The Q15 filter's parts. A fraction in [0, 1) as its 15 bits, in [0, 32767].
inline int fixedFraction(float a) { return int(a * 32768.0f); }
// lerp(x, y, w) on Q15 values: the rounded high half of the product, as _mm_mulhrs_epi16.
inline int lerpFixed(int x, int y, int w) { return x + (((y - x) * w + 16384) >> 15); }
// A filtered Q15 value v as a float: v / 32640, computed as (v / 128) * fl(1 / 255), so that
// v = c << 7 gives decodeRgba8's c * fl(1 / 255) exactly (the factor 2^-7 is exact).
inline constexpr float kFixedToFloat = (1.0f / 255.0f) / 128.0f;

// texels: t00, t10, t01, t11 (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1); a, b: the
// fractions along i and j.
vec4 bilinearRgba8Scalar(const uint32_t texels[4], float a, float b);
vec4 bilinearRgba8Avx2(const uint32_t texels[4], float a, float b);
vec4 bilinearRgba8Avx512(const uint32_t texels[4], float a, float b);

// The footprints of the lanes in `lanes` (bit k: lane k) of a quad at once: texels[4k..4k+3],
// a[k], b[k] -> out[k], each exactly bilinearRgba8(texels + 4k, a[k], b[k]).
void bilinearQuadRgba8Scalar(const uint32_t texels[16], const float a[4], const float b[4], unsigned lanes,
                             vec4 out[4]);
void bilinearQuadRgba8Avx2(const uint32_t texels[16], const float a[4], const float b[4], unsigned lanes,
                           vec4 out[4]);
void bilinearQuadRgba8Avx512(const uint32_t texels[16], const float a[4], const float b[4], unsigned lanes,
                             vec4 out[4]);

inline void bilinearQuadRgba8(const uint32_t texels[16], const float a[4], const float b[4], unsigned lanes,
                              vec4 out[4]) {
#if defined(__x86_64__)
  switch (simd::active()) {
    case simd::Level::AVX512: return bilinearQuadRgba8Avx512(texels, a, b, lanes, out);
    case simd::Level::AVX2: return bilinearQuadRgba8Avx2(texels, a, b, lanes, out);
    case simd::Level::Scalar: break;
  }
#endif
  bilinearQuadRgba8Scalar(texels, a, b, lanes, out);
}

// GL_CLAMP_TO_BORDER's border colour (clamped to [0, 1], §8.14.2) as the Q15 values of a
// texel: four 16-bit lanes, R in the low ones. The nearest Q15 value, within 1/65280.
inline int borderQ15(float c) { return !(c > 0.0f) ? 0 : c >= 1.0f ? 32640 : int(c * 32640.0f + 0.5f); }
inline uint64_t borderQ15(vec4 c) {
  uint64_t packed = 0;
  for (int i = 0; i < 4; ++i) packed |= uint64_t(borderQ15(c[i])) << (16 * i);
  return packed;
}
// bilinearRgba8's filter on four texels already in Q15, q[k][channel] for t00, t10, t01, t11:
// the footprints that read the border colour (GL_CLAMP_TO_BORDER).
vec4 bilinearQ15(const int q[4][4], float a, float b);

// How a quad kernel wraps: the modes of s and t (all of table 8.20's), whether both are
// GL_REPEAT on levels whose sides are all powers of two — the common case, a mask, for which
// the kernels are compiled apart (the caller knows it for free: Texture::pow2Levels()) — and,
// where either mode is GL_CLAMP_TO_BORDER, the border colour (borderQ15).
struct QuadWrap {
  Wrap s, t;
  bool repeatPow2;
  uint64_t border;
};
inline bool isPow2(int n) { return (n & (n - 1)) == 0; }

// Whether wrapping sides that are all powers of two (pow2) or not in `mode` takes a remainder.
inline bool takesRemainder(Wrap mode, bool pow2) {
  return mode == Wrap::MirroredRepeat || (mode == Wrap::Repeat && !pow2);
}
// The kernels' range of texel coordinates where wrapping takes a remainder, |i| <= 2^22: i is
// exact in float and floor(i * fl(1 / n)) is the quotient, or one off where the two roundings
// carry the product onto or off an integer, which one step each way corrects.
inline constexpr float kRemainderRange = 4194304.0f;  // 2^22
inline QuadWrap quadWrap(Wrap s, Wrap t, bool pow2, vec4 borderColor) {
  const bool border = s == Wrap::ClampToBorder || t == Wrap::ClampToBorder;
  return {s, t, s == Wrap::Repeat && t == Wrap::Repeat && pow2, border ? borderQ15(borderColor) : 0};
}

// The whole GL_LINEAR step for a quad on one level of any size, wrapped as `wrap` says:
// texel coordinates, floors, fractions, wrapping, the gather and the filter, four lanes per
// register — exactly what sample.cpp's scalar loop computes lane by lane
// (floorToInt, fracOf, wrapTexel, bilinearRgba8). Writes the lanes in `lanes` and returns
// true, or returns false (nothing written) when a lane's coordinate is outside the kernel's
// range (floorToInt's plain range |x| < 2^30, or 2^22 where wrapping takes a remainder: GL_REPEAT
// on a side that is not a power of two, and GL_MIRRORED_REPEAT; NaN is outside) or the CPU has
// no SIMD version.
// channels: those the format stores. A format of fewer channels stores 0 in the others and
// 255 in alpha (table 15.1's (R, 0, 0, 1)), which filter to exactly 0 and 1, so the kernel
// filters all four; an R8 texture without GL_CLAMP_TO_BORDER has its red channel filtered
// alone and (R, 0, 0, 1) given, the same bits.
bool bilinearQuadAvx2(const uint32_t* texels, int width, int height, int channels, const QuadWrap& wrap,
                      const vec2 c[4], unsigned lanes, vec4 out[4]);
bool bilinearQuadAvx512(const uint32_t* texels, int width, int height, int channels, const QuadWrap& wrap,
                        const vec2 c[4], unsigned lanes, vec4 out[4]);

inline bool bilinearQuad(const uint32_t* texels, int width, int height, int channels, const QuadWrap& wrap,
                         const vec2 c[4], unsigned lanes, vec4 out[4]) {
#if defined(__x86_64__)
  switch (simd::active()) {
    case simd::Level::AVX512: return bilinearQuadAvx512(texels, width, height, channels, wrap, c, lanes, out);
    case simd::Level::AVX2: return bilinearQuadAvx2(texels, width, height, channels, wrap, c, lanes, out);
    case simd::Level::Scalar: break;
  }
#endif
  return false;  // the scalar loop in sample.cpp is the reference
}

// GL_LINEAR_MIPMAP_LINEAR's two levels at once (eq. 8.13), wrapped as `wrap` says:
// out[k] = (1 - weight) * bilinear(lower, c[k]) + weight * bilinear(upper, c[k]), the very
// operations of bilinearQuad on each level followed by sample.cpp's blend,
// but both levels' four footprints run side by side, eight lanes to a 256-bit register.
// Returns false (nothing written) where bilinearQuad would on either level.
struct LevelRgba8 {
  const uint32_t* texels;
  int width, height;
};
bool trilinearQuadAvx2(LevelRgba8 lower, LevelRgba8 upper, const QuadWrap& wrap, float weight, const vec2 c[4],
                       unsigned lanes, vec4 out[4]);
bool trilinearQuadAvx512(LevelRgba8 lower, LevelRgba8 upper, const QuadWrap& wrap, float weight,
                         const vec2 c[4], unsigned lanes, vec4 out[4]);

inline bool trilinearQuad(LevelRgba8 lower, LevelRgba8 upper, const QuadWrap& wrap, float weight,
                          const vec2 c[4], unsigned lanes, vec4 out[4]) {
#if defined(__x86_64__)
  switch (simd::active()) {
    case simd::Level::AVX512: return trilinearQuadAvx512(lower, upper, wrap, weight, c, lanes, out);
    case simd::Level::AVX2: return trilinearQuadAvx2(lower, upper, wrap, weight, c, lanes, out);
    case simd::Level::Scalar: break;
  }
#endif
  return false;  // the scalar loop in sample.cpp is the reference
}

// GL_LINEAR_MIPMAP_LINEAR for two quads at once (a 4x2 stamp), each on its own two levels:
// quad q (lanes c[4q .. 4q + 3], bits 4q .. 4q + 3 of `lanes`) on the texture's consecutive
// levels quadQ[0] (lower) and quadQ[1] (upper), blended with weight[q]. The levels are read
// where the texture keeps them (&tex.levelInUse(level)) rather than copied into LevelRgba8s
// first: on `plane` the copies' stores and reloads cost 4 %. out[4q + k] is exactly what
// trilinearQuad(lower, upper, wrap, weight[q], c + 4q, ...) gives lane k, all
// sixteen footprints in 512-bit registers (filter_rgba8_pair.cpp). In every wrap mode but
// GL_CLAMP_TO_BORDER (GL_REPEAT on levels whose sides are powers of two, the common case, in a
// kernel of its own), and only with AVX-512; returns false (nothing written) otherwise, or
// where trilinearQuad would return false for either quad.
bool trilinearQuadPairAvx512(const TextureLevel* quad0, const TextureLevel* quad1, const float weight[2],
                             const vec2 c[8], unsigned lanes, vec4 out[8]);
bool trilinearQuadPairWrapAvx512(const TextureLevel* quad0, const TextureLevel* quad1, Wrap s, Wrap t,
                                 const float weight[2], const vec2 c[8], unsigned lanes, vec4 out[8]);

[[gnu::always_inline]] inline bool trilinearQuadPair(const TextureLevel* quad0, const TextureLevel* quad1,
                                                    const QuadWrap& wrap, const float weight[2], const vec2 c[8],
                                                    unsigned lanes, vec4 out[8]) {
#if defined(__x86_64__)
  if (simd::active() == simd::Level::AVX512) {
    if (wrap.repeatPow2) return trilinearQuadPairAvx512(quad0, quad1, weight, c, lanes, out);
    if (wrap.s != Wrap::ClampToBorder && wrap.t != Wrap::ClampToBorder)
      return trilinearQuadPairWrapAvx512(quad0, quad1, wrap.s, wrap.t, weight, c, lanes, out);
  }
#endif
  return false;
}

// GL_LINEAR for two quads at once, each on its own level: quad q (lanes c[4q .. 4q + 3], bits
// 4q .. 4q + 3 of `lanes`) on the texture's level quadQ, read where the texture keeps it (as
// trilinearQuadPair's). out[4q + k] is exactly what bilinearQuad(quadQ's texels and size,
// any channel count, wrap, c + 4q, ...) gives lane k, the eight footprints in 256-bit
// registers (trilinearQuad's front half, without its blend): two magnified quads of a pair,
// or two on a texture without mipmaps. In every wrap mode; returns false (nothing written)
// without AVX2, or where a running lane's coordinate is outside bilinearQuad's range (the
// remainder's, 2^22, for both quads where either level takes one).
bool bilinearQuadPairAvx2(const TextureLevel* quad0, const TextureLevel* quad1, const QuadWrap& wrap, const vec2 c[8],
                          unsigned lanes, vec4 out[8]);
bool bilinearQuadPairAvx512(const TextureLevel* quad0, const TextureLevel* quad1, const QuadWrap& wrap,
                            const vec2 c[8], unsigned lanes, vec4 out[8]);

[[gnu::always_inline]] inline bool bilinearQuadPair(const TextureLevel* quad0, const TextureLevel* quad1,
                                                   const QuadWrap& wrap, const vec2 c[8], unsigned lanes,
                                                   vec4 out[8]) {
#if defined(__x86_64__)
  switch (simd::active()) {
    case simd::Level::AVX512: return bilinearQuadPairAvx512(quad0, quad1, wrap, c, lanes, out);
    case simd::Level::AVX2: return bilinearQuadPairAvx2(quad0, quad1, wrap, c, lanes, out);
    case simd::Level::Scalar: break;
  }
#endif
  return false;
}

// GL_LINEAR on one level for `count` quads at once (1 to 4): quad q (lanes c[4q .. 4q + 3], bits
// 4q .. 4q + 3 of `lanes`) on `level`. out[4q + k] is exactly what bilinearQuad(level, any
// channel count, wrap, c + 4q, ...) gives lane k (a format of fewer channels filters to the
// same bits on all four), all sixteen footprints in 512-bit registers (filter_rgba8_pair.cpp):
// a shader's several lookups of one quad (a height map's at uv and one texel beside it). In
// every wrap mode but GL_CLAMP_TO_BORDER (GL_REPEAT on sides that are powers of two,
// wrap.repeatPow2, in a kernel of its own), and only with AVX-512; returns false (nothing
// written) otherwise, or where bilinearQuad would return false for any quad. For two quads,
// two bilinearQuad calls were measured faster (a third more time on bump's two-quad batch).
bool bilinearQuadBatchAvx512(LevelRgba8 level, const vec2* c, int count, unsigned lanes, vec4* out);
bool bilinearQuadBatchWrapAvx512(LevelRgba8 level, Wrap s, Wrap t, const vec2* c, int count, unsigned lanes,
                                 vec4* out);
// bilinearQuadBatch's red channel alone: red[4q + k] is exactly out[4q + k].r, written where
// the lane runs; the same cases (AVX-512, no GL_CLAMP_TO_BORDER) and the same false. A shader
// that reads one channel (a height map) so skips the other three's lerps, conversions and
// stores.
bool bilinearQuadBatchRedAvx512(LevelRgba8 level, const vec2* c, int count, unsigned lanes, float* red);
bool bilinearQuadBatchRedWrapAvx512(LevelRgba8 level, Wrap s, Wrap t, const vec2* c, int count, unsigned lanes,
                                    float* red);
// GL_NEAREST (eq. 8.9) for `count` quads at once (1 to 4), quad q on levels[q]: out[4q + k] is
// exactly the texel that sample.cpp's filterQuadRgba8 decodes for lane k of quad q, sixteen
// lanes at once. Returns
// false (nothing written) for GL_CLAMP_TO_BORDER, without AVX-512, or where a running lane's
// u = s w or v = t h is outside floorToInt's plain range (2^30; 2^22 where wrapping takes a
// remainder) or NaN.
bool nearestQuadBatchAvx512(const LevelRgba8* levels, const vec2* c, int count, unsigned lanes, vec4* out);
bool nearestQuadBatchWrapAvx512(const LevelRgba8* levels, Wrap s, Wrap t, const vec2* c, int count, unsigned lanes,
                                vec4* out);

[[gnu::always_inline]] inline bool bilinearQuadBatch(LevelRgba8 level, const QuadWrap& wrap, const vec2* c,
                                                    int count, unsigned lanes, vec4* out) {
#if defined(__x86_64__)
  if (simd::active() == simd::Level::AVX512) {
    if (wrap.repeatPow2) return bilinearQuadBatchAvx512(level, c, count, lanes, out);
    if (wrap.s != Wrap::ClampToBorder && wrap.t != Wrap::ClampToBorder)
      return bilinearQuadBatchWrapAvx512(level, wrap.s, wrap.t, c, count, lanes, out);
  }
#endif
  return false;
}
[[gnu::always_inline]] inline bool bilinearQuadBatchRed(LevelRgba8 level, const QuadWrap& wrap, const vec2* c,
                                                       int count, unsigned lanes, float* red) {
#if defined(__x86_64__)
  if (simd::active() == simd::Level::AVX512) {
    if (wrap.repeatPow2) return bilinearQuadBatchRedAvx512(level, c, count, lanes, red);
    if (wrap.s != Wrap::ClampToBorder && wrap.t != Wrap::ClampToBorder)
      return bilinearQuadBatchRedWrapAvx512(level, wrap.s, wrap.t, c, count, lanes, red);
  }
#endif
  return false;
}
[[gnu::always_inline]] inline bool nearestQuadBatch(const LevelRgba8* levels, const QuadWrap& wrap, const vec2* c,
                                                   int count, unsigned lanes, vec4* out) {
#if defined(__x86_64__)
  if (simd::active() == simd::Level::AVX512) {
    if (wrap.repeatPow2) return nearestQuadBatchAvx512(levels, c, count, lanes, out);
    if (wrap.s != Wrap::ClampToBorder && wrap.t != Wrap::ClampToBorder)
      return nearestQuadBatchWrapAvx512(levels, wrap.s, wrap.t, c, count, lanes, out);
  }
#endif
  return false;
}

// GL_LINEAR_MIPMAP_LINEAR on a cube map's two levels for a quad's lanes whose footprints all
// lie inside their faces: out[k] = (1 - weight[k]) * bilinear(lower, face[k], s[k], t[k]) +
// weight[k] * bilinear(upper, ...), exactly sample.cpp's filterCubeLevel on each level and
// sampleChosen's blend, eight footprints to a register. Returns false (nothing written) when
// a running lane's footprint crosses a face edge on either level or its coordinate is out of
// floorToInt's plain range.
struct CubeLevelRgba8 {
  const uint32_t* texels;  // the six faces, face-major
  int size;
};
bool trilinearQuadCubeAvx2(CubeLevelRgba8 lower, CubeLevelRgba8 upper, const int face[4],
                           const float s[4], const float t[4], const float weight[4], unsigned lanes, vec4 out[4]);
bool trilinearQuadCubeAvx512(CubeLevelRgba8 lower, CubeLevelRgba8 upper, const int face[4],
                             const float s[4], const float t[4], const float weight[4], unsigned lanes, vec4 out[4]);

inline bool trilinearQuadCube(CubeLevelRgba8 lower, CubeLevelRgba8 upper, const int face[4],
                              const float s[4], const float t[4], const float weight[4], unsigned lanes,
                              vec4 out[4]) {
#if defined(__x86_64__)
  switch (simd::active()) {
    case simd::Level::AVX512: return trilinearQuadCubeAvx512(lower, upper, face, s, t, weight, lanes, out);
    case simd::Level::AVX2: return trilinearQuadCubeAvx2(lower, upper, face, s, t, weight, lanes, out);
    case simd::Level::Scalar: break;
  }
#endif
  return false;  // the scalar loop in sample.cpp is the reference
}

// One quad's four lanes on a cube map: each lane's face, face coordinates s, t and the upper
// level's weight (arrays of four, each as the caller stored it: the kernel loads each array
// whole, so that no load spans two of the caller's stores).
struct CubeQuadLanes {
  const int* face;
  const float *s, *t, *weight;
};

// trilinearQuadCube for two quads at once: quad q (quads[q]; bits 4q .. 4q + 3 of `lanes`)
// on the cube map's consecutive levels quadQ[0] (lower) and quadQ[1] (upper), read where the
// texture keeps them, as trilinearQuadPair's. out[4q + k] is exactly what
// trilinearQuadCube gives that lane, all sixteen footprints in 512-bit registers
// (filter_rgba8_pair.cpp). Returns the quads written, bit q for quad q, with
// kCubePairKernelRan where the kernel ran (AVX-512): then a quad not written (nothing of it)
// is one that trilinearQuadCube refuses too (a footprint across its face's edge, or a
// coordinate out of range). Without AVX-512, 0: nothing written.
inline constexpr unsigned kCubePairKernelRan = 4u;
unsigned trilinearQuadPairCubeAvx512(const TextureLevel* quad0, const TextureLevel* quad1,
                                     const CubeQuadLanes quads[2], unsigned lanes, vec4 out[8]);

inline unsigned trilinearQuadPairCube(const TextureLevel* quad0, const TextureLevel* quad1,
                                      const CubeQuadLanes quads[2], unsigned lanes, vec4 out[8]) {
#if defined(__x86_64__)
  if (simd::active() == simd::Level::AVX512) return trilinearQuadPairCubeAvx512(quad0, quad1, quads, lanes, out);
#endif
  return 0;
}

// GL_LINEAR on one level of a cube map for two quads' lanes whose footprints all lie inside
// their faces: quad q (quads[q]'s faces and coordinates; its weight is not read; bits 4q ..
// 4q + 3 of `lanes`) on levels[q]. out[4q + k] is exactly sample.cpp's filterCubeLevel for
// lane k of quad q (bilinearRgba8 of its footprint), eight footprints to a register; only the
// running lanes are written (out may hold four vec4 where bits 4-7 are clear). Returns false
// (nothing written) where trilinearQuadCube would, or without AVX2.
bool bilinearQuadPairCubeAvx2(const CubeLevelRgba8 levels[2], const CubeQuadLanes quads[2], unsigned lanes,
                              vec4* out);
bool bilinearQuadPairCubeAvx512(const CubeLevelRgba8 levels[2], const CubeQuadLanes quads[2], unsigned lanes,
                                vec4* out);

inline bool bilinearQuadPairCube(const CubeLevelRgba8 levels[2], const CubeQuadLanes quads[2], unsigned lanes,
                                 vec4* out) {
#if defined(__x86_64__)
  switch (simd::active()) {
    case simd::Level::AVX512: return bilinearQuadPairCubeAvx512(levels, quads, lanes, out);
    case simd::Level::AVX2: return bilinearQuadPairCubeAvx2(levels, quads, lanes, out);
    case simd::Level::Scalar: break;
  }
#endif
  return false;  // filterCubeLevel in sample.cpp is the reference
}
// GL_NEAREST (eq. 8.9) on one level of a cube map for two quads' lanes whose texels lie
// inside their faces, as bilinearQuadPairCube: out[4q + k] is exactly sample.cpp's
// filterCubeLevel (its texel (floor(s n), floor(t n)), decodeRgba8'd) for lane k of quad q.
// Returns false (nothing written) where a running lane's texel is outside its face (the seam
// rule) or its coordinate out of floorToInt's plain range, or without AVX2.
bool nearestQuadPairCubeAvx2(const CubeLevelRgba8 levels[2], const CubeQuadLanes quads[2], unsigned lanes,
                             vec4* out);
bool nearestQuadPairCubeAvx512(const CubeLevelRgba8 levels[2], const CubeQuadLanes quads[2], unsigned lanes,
                               vec4* out);

inline bool nearestQuadPairCube(const CubeLevelRgba8 levels[2], const CubeQuadLanes quads[2], unsigned lanes,
                                vec4* out) {
#if defined(__x86_64__)
  switch (simd::active()) {
    case simd::Level::AVX512: return nearestQuadPairCubeAvx512(levels, quads, lanes, out);
    case simd::Level::AVX2: return nearestQuadPairCubeAvx2(levels, quads, lanes, out);
    case simd::Level::Scalar: break;
  }
#endif
  return false;  // filterCubeLevel in sample.cpp is the reference
}

// The same for one quad (lanes 0-3).
inline bool bilinearQuadCube(CubeLevelRgba8 level, const CubeQuadLanes& quad, unsigned lanes, vec4 out[4]) {
  const CubeLevelRgba8 levels[2] = {level, level};
  const CubeQuadLanes quads[2] = {quad, quad};
  return bilinearQuadPairCube(levels, quads, lanes & 0xfu, out);
}
inline bool nearestQuadCube(CubeLevelRgba8 level, const CubeQuadLanes& quad, unsigned lanes, vec4 out[4]) {
  const CubeLevelRgba8 levels[2] = {level, level};
  const CubeQuadLanes quads[2] = {quad, quad};
  return nearestQuadPairCube(levels, quads, lanes & 0xfu, out);
}


inline vec4 bilinearRgba8(const uint32_t texels[4], float a, float b) {
#if defined(__x86_64__)
  switch (simd::active()) {
    case simd::Level::AVX512: return bilinearRgba8Avx512(texels, a, b);
    case simd::Level::AVX2: return bilinearRgba8Avx2(texels, a, b);
    case simd::Level::Scalar: break;
  }
#endif
  return bilinearRgba8Scalar(texels, a, b);
}

}  // namespace texel::filter
