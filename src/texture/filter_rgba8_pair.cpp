// Several quads at once on AVX-512, sixteen lanes to a 512-bit register (see filter_rgba8.hpp):
// GL_LINEAR_MIPMAP_LINEAR for two quads — a 4x2 stamp — (trilinearQuadPair,
// trilinearQuadPairCube), lane 4 m + k lane k of the quad on level m of `levels` (quad 0's
// lower and upper level, then quad 1's, made from the texture's own TextureLevels);
// GL_LINEAR for up to four quads on one level
// (bilinearQuadBatch) and GL_NEAREST for up to four, each on a level of its own
// (nearestQuadBatch), lane 4 m + k lane k of quad m. The coordinate arithmetic, the wrap or
// the face's texel offset and the Q15 filter run once for all, each lane exactly as the
// one-quad kernels (trilinearQuad, trilinearQuadCube, bilinearQuad) or the scalar GL_NEAREST
// compute it; the texels are loaded lane by lane (loadTexelPairs, loadTexels16), which this
// core does faster than it gathers. Compiled with -ffp-contract=off, like filter_rgba8.cpp, so
// that no multiply-add is fused.
#include "filter_rgba8.hpp"

#include <bit>
#include <cstring>

#if defined(__x86_64__)
// GCC 12's AVX-512 headers start many intrinsics from _mm512_undefined_*, which its
// uninitialized-use warnings flag wherever they are inlined: off for this file.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#endif

namespace texel::filter {

#if defined(__x86_64__)

#define TEXEL_AVX512 __attribute__((target("avx512f,avx512bw,avx512vl,avx512dq")))

namespace {

// Each level's value in its four lanes: v[m] in lanes 4 m .. 4 m + 3.
[[gnu::always_inline]] TEXEL_AVX512 inline __m512i perLevel(int v0, int v1, int v2, int v3) {
  const __m512i spread = _mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3);
  return _mm512_permutexvar_epi32(spread, _mm512_castsi128_si512(_mm_setr_epi32(v0, v1, v2, v3)));
}

// Quad 0's four values (v0) in lanes 0-7, twice, then quad 1's (v1) in lanes 8-15: each
// 128-bit quarter loaded on its own.
[[gnu::always_inline]] TEXEL_AVX512 inline __m512 perLevelPair(const float v0[4], const float v1[4]) {
  const __m512 quad0 = _mm512_insertf32x4(_mm512_castps128_ps512(_mm_loadu_ps(v0)), _mm_loadu_ps(v0), 1);
  return _mm512_insertf32x4(_mm512_insertf32x4(quad0, _mm_loadu_ps(v1), 2), _mm_loadu_ps(v1), 3);
}

// Q15 lerps on 16-bit lanes, x + mulhrs(y - x, w) (filter_rgba8.hpp's lerpFixed).
[[gnu::always_inline]] TEXEL_AVX512 inline __m512i lerpQ15(__m512i x, __m512i y, __m512i w) {
  return _mm512_add_epi16(x, _mm512_mulhrs_epi16(_mm512_sub_epi16(y, x), w));
}

// The bytes of each 128-bit quarter's dwords 0, 1 (low) or 2, 3 (high) as Q15 values.
[[gnu::always_inline]] TEXEL_AVX512 inline __m512i q15Low(__m512i t) {
  return _mm512_slli_epi16(_mm512_unpacklo_epi8(t, _mm512_setzero_si512()), 7);
}
[[gnu::always_inline]] TEXEL_AVX512 inline __m512i q15High(__m512i t) {
  return _mm512_slli_epi16(_mm512_unpackhi_epi8(t, _mm512_setzero_si512()), 7);
}

// Sixteen Q15 values (four footprints' RGBA) as floats: v / 32640 as kFixedToFloat computes it.
[[gnu::always_inline]] TEXEL_AVX512 inline __m512 q15ToFloat(__m256i q) {
  return _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_cvtepu16_epi32(q)), _mm512_set1_ps(kFixedToFloat));
}

// Eq. 8.13's blend of a filtered register (sumLow or sumHigh): as floats, its first half is
// quad 0's two footprints on its lower level, then on its upper; its second half quad 1's.
// (1 - w) lower + w upper, as sample.cpp writes it; the lanes' colours in the quarters' order
// (quad 0's two lanes, then quad 1's).
[[gnu::always_inline]] TEXEL_AVX512 inline __m512 q15Blend(__m512i sum, __m512 weightLower, __m512 weightUpper) {
  const __m512 quad0 = q15ToFloat(_mm512_castsi512_si256(sum)), quad1 = q15ToFloat(_mm512_extracti64x4_epi64(sum, 1));
  const __m512 lower = _mm512_shuffle_f32x4(quad0, quad1, _MM_SHUFFLE(1, 0, 1, 0));
  const __m512 upper = _mm512_shuffle_f32x4(quad0, quad1, _MM_SHUFFLE(3, 2, 3, 2));
  return _mm512_add_ps(_mm512_mul_ps(weightLower, lower), _mm512_mul_ps(weightUpper, upper));
}

// The texels at offsets o[k] of level `level`, four lanes.
[[gnu::always_inline]] TEXEL_AVX512 inline __m128i loadTexels4(const uint32_t* level, const uint32_t o[4]) {
  return _mm_setr_epi32(int(level[o[0]]), int(level[o[1]]), int(level[o[2]]), int(level[o[3]]));
}
// Each lane's texel at its offset o (in texels, lanes 4 m .. 4 m + 3 on texels[m]), loaded one
// by one rather than gathered (see loadTexelPairs8).
[[gnu::always_inline]] TEXEL_AVX512 inline __m512i loadTexels16(const uint32_t* const texels[4], __m512i o) {
  alignas(64) uint32_t k[16];
  _mm512_store_si512(k, o);
  const __m256i low = _mm256_inserti128_si256(_mm256_castsi128_si256(loadTexels4(texels[0], k)),
                                              loadTexels4(texels[1], k + 4), 1);
  const __m256i high = _mm256_inserti128_si256(_mm256_castsi128_si256(loadTexels4(texels[2], k + 8)),
                                               loadTexels4(texels[3], k + 12), 1);
  return _mm512_inserti64x4(_mm512_castsi256_si512(low), high, 1);
}

// Stores one 128-bit quarter of v to out[lane] where lane runs.
[[gnu::always_inline]] TEXEL_AVX512 inline void storeQuarters(__m512 v, const int lane[4], unsigned lanes, vec4 out[8]) {
  alignas(64) float f[16];
  _mm512_store_ps(f, v);
  for (int i = 0; i < 4; ++i)
    if (lanes & (1u << lane[i])) _mm_storeu_ps(&out[lane[i]].x, _mm_load_ps(f + 4 * i));
}

// Eight lanes' two texels (i, j) and (i + 1, j), neighbours in memory, at texel offsets o[k]:
// lanes 0-3 of level `low`, 4-7 of level `high`, each as one 64-bit element. Loaded one by one
// rather than gathered: on the AMD cores measured, a 64-bit gather of eight elements took
// 1.5 times as long as eight loads and inserts, its indices stored and reloaded included.
[[gnu::always_inline]] TEXEL_AVX512 inline __m512i loadTexelPairs8(const uint32_t* low, const uint32_t* high,
                                                                   const uint32_t o[8]) {
  auto pairAt = [](const uint32_t* level, uint32_t offset) {
    long long both;
    std::memcpy(&both, level + offset, sizeof both);
    return both;
  };
  const __m128i q0 = _mm_insert_epi64(_mm_cvtsi64_si128(pairAt(low, o[0])), pairAt(low, o[1]), 1);
  const __m128i q1 = _mm_insert_epi64(_mm_cvtsi64_si128(pairAt(low, o[2])), pairAt(low, o[3]), 1);
  const __m128i q2 = _mm_insert_epi64(_mm_cvtsi64_si128(pairAt(high, o[4])), pairAt(high, o[5]), 1);
  const __m128i q3 = _mm_insert_epi64(_mm_cvtsi64_si128(pairAt(high, o[6])), pairAt(high, o[7]), 1);
  const __m256i lanes03 = _mm256_inserti128_si256(_mm256_castsi128_si256(q0), q1, 1);
  const __m256i lanes47 = _mm256_inserti128_si256(_mm256_castsi128_si256(q2), q3, 1);
  return _mm512_inserti64x4(_mm512_castsi256_si512(lanes03), lanes47, 1);
}

// Each lane's two texels (i0, j) and (i0 + 1, j), neighbours in memory, of the rows at
// offsets row0 and row1 (in texels, from each lane's level: lanes 4 m .. 4 m + 3 on
// texels[m]): t00, t10 from row0, t01, t11 from row1. One 64-bit element brings both texels.
[[gnu::always_inline]] TEXEL_AVX512 inline void loadTexelPairs(const uint32_t* const texels[4], __m512i row0,
                                                                 __m512i row1, __m512i& t00, __m512i& t10,
                                                                 __m512i& t01, __m512i& t11) {
  alignas(64) uint32_t o[32];
  _mm512_store_si512(o, row0);
  _mm512_store_si512(o + 16, row1);
  const __m512i r0Low = loadTexelPairs8(texels[0], texels[1], o);
  const __m512i r0High = loadTexelPairs8(texels[2], texels[3], o + 8);
  const __m512i r1Low = loadTexelPairs8(texels[0], texels[1], o + 16);
  const __m512i r1High = loadTexelPairs8(texels[2], texels[3], o + 24);
  // Even dwords are the left texels, odd the right.
  const __m512i evens = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
  const __m512i odds = _mm512_add_epi32(evens, _mm512_set1_epi32(1));
  t00 = _mm512_permutex2var_epi32(r0Low, evens, r0High);
  t10 = _mm512_permutex2var_epi32(r0Low, odds, r0High);
  t01 = _mm512_permutex2var_epi32(r1Low, evens, r1High);
  t11 = _mm512_permutex2var_epi32(r1Low, odds, r1High);
}

// Eq. 8.11 in Q15 on the sixteen footprints' texels t00, t10, t01, t11 and fractions a, b, each
// 128-bit quarter of a texel register one level (or quad): sumLow holds each quarter's
// footprints 0 and 1, sumHigh its footprints 2 and 3, four 16-bit channels each.
[[gnu::always_inline]] TEXEL_AVX512 inline void filterQ15(__m512i t00, __m512i t10, __m512i t01, __m512i t11,
                                                          __m512 a, __m512 b, __m512i& sumLow, __m512i& sumHigh) {
  const __m512i spreadLow = _mm512_broadcast_i32x4(_mm_setr_epi8(0, 1, 0, 1, 0, 1, 0, 1, 4, 5, 4, 5, 4, 5, 4, 5));
  const __m512i spreadHigh =
      _mm512_broadcast_i32x4(_mm_setr_epi8(8, 9, 8, 9, 8, 9, 8, 9, 12, 13, 12, 13, 12, 13, 12, 13));
  const __m512 scale = _mm512_set1_ps(32768.0f);
  const __m512i wa = _mm512_cvttps_epi32(_mm512_mul_ps(a, scale)), wb = _mm512_cvttps_epi32(_mm512_mul_ps(b, scale));
  const __m512i faLow = _mm512_shuffle_epi8(wa, spreadLow), faHigh = _mm512_shuffle_epi8(wa, spreadHigh);
  sumLow = lerpQ15(lerpQ15(q15Low(t00), q15Low(t10), faLow), lerpQ15(q15Low(t01), q15Low(t11), faLow),
                   _mm512_shuffle_epi8(wb, spreadLow));
  sumHigh = lerpQ15(lerpQ15(q15High(t00), q15High(t10), faHigh), lerpQ15(q15High(t01), q15High(t11), faHigh),
                    _mm512_shuffle_epi8(wb, spreadHigh));
}

// The sixteen footprints' texels t00, t10, t01, t11 and fractions a, b filtered (eq. 8.11, in
// Q15) and blended (eq. 8.13) into out. Each 128-bit quarter of a texel register is one level;
// "low" holds footprints 0 and 1 of the level, "high" footprints 2 and 3, each fraction spread
// over its texel's four channels. upperLow / upperHigh: the upper level's weight of each float
// of q15Blend's results for the low and high footprints (lanes 0, 1, 4, 5 and 2, 3, 6, 7).
[[gnu::always_inline]] TEXEL_AVX512 inline void filterAndStore(__m512i t00, __m512i t10, __m512i t01, __m512i t11,
                                                               __m512 a, __m512 b, __m512 upperLow,
                                                               __m512 upperHigh, unsigned lanes, vec4 out[8]) {
  __m512i sumLow, sumHigh;
  filterQ15(t00, t10, t01, t11, a, b, sumLow, sumHigh);
  const __m512 one = _mm512_set1_ps(1.0f);
  const __m512 low = q15Blend(sumLow, _mm512_sub_ps(one, upperLow), upperLow);
  const __m512 high = q15Blend(sumHigh, _mm512_sub_ps(one, upperHigh), upperHigh);
  if ((lanes & 0xffu) == 0xffu) {
    _mm256_storeu_ps(&out[0].x, _mm512_castps512_ps256(low));
    _mm256_storeu_ps(&out[4].x, _mm512_extractf32x8_ps(low, 1));
    _mm256_storeu_ps(&out[2].x, _mm512_castps512_ps256(high));
    _mm256_storeu_ps(&out[6].x, _mm512_extractf32x8_ps(high, 1));
  } else {
    static constexpr int kLowLanes[4] = {0, 1, 4, 5}, kHighLanes[4] = {2, 3, 6, 7};
    storeQuarters(low, kLowLanes, lanes, out);
    storeQuarters(high, kHighLanes, lanes, out);
  }
}

// The lanes that run, as a mask of the sixteen: quad 0's lanes (bits 0-3 of lanes) on levels
// 0 and 1, quad 1's (bits 4-7) on levels 2 and 3.
inline unsigned runningLanes(unsigned lanes) {
  const unsigned quad0 = lanes & 0xfu, quad1 = (lanes >> 4) & 0xfu;
  return quad0 | quad0 << 4 | quad1 << 8 | quad1 << 12;
}

// floorToInt and fracOf on every lane: the floor i0 (truncated, then stepped down where that
// went up) and x - i0 where it lies in [0, 1), else 0.
[[gnu::always_inline]] TEXEL_AVX512 inline void floorAndFraction(__m512 x, __m512i& i0, __m512& a) {
  const __m512i tx = _mm512_cvttps_epi32(x);
  i0 = _mm512_mask_sub_epi32(tx, _mm512_cmp_ps_mask(x, _mm512_cvtepi32_ps(tx), _CMP_LT_OQ), tx, _mm512_set1_epi32(1));
  a = _mm512_sub_ps(x, _mm512_cvtepi32_ps(i0));
  a = _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(a, _mm512_setzero_ps(), _CMP_GE_OQ) &
                              _mm512_cmp_ps_mask(a, _mm512_set1_ps(1.0f), _CMP_LT_OQ),
                          a);
}

// The lanes where |x|, |y| < limit (false for NaN): floorToInt's range, 2^30, or the
// remainders', kRemainderRange.
[[gnu::always_inline]] TEXEL_AVX512 inline unsigned rangeLanes(__m512 x, __m512 y, float limit) {
  const __m512 range = _mm512_set1_ps(limit);
  return _mm512_cmp_ps_mask(_mm512_abs_ps(x), range, _CMP_LT_OQ) &
         _mm512_cmp_ps_mask(_mm512_abs_ps(y), range, _CMP_LT_OQ);
}
// rangeLanes holds on every lane in `running`.
[[gnu::always_inline]] TEXEL_AVX512 inline bool inRange(__m512 x, __m512 y, unsigned running, float limit) {
  return (rangeLanes(x, y, limit) & running) == running;
}

// One axis of the sixteen lanes, each on its own level: table 8.20's wrap in `mode` (every
// mode but GL_CLAMP_TO_BORDER), as filter_rgba8.cpp's wrapTexels computes it lane by lane.
struct WrapAxis16 {
  Wrap mode;
  bool remainder;            // takesRemainder: GL_MIRRORED_REPEAT, or GL_REPEAT on a side not a power of two
  __m512i n, last, period;   // n, n - 1, 2 n
  __m512 inverse;            // 1 / n, or 1 / (2 n) for GL_MIRRORED_REPEAT
};
[[gnu::always_inline]] TEXEL_AVX512 inline WrapAxis16 wrapAxis16(Wrap mode, const int side[4]) {
  const bool pow2 = isPow2(side[0]) && isPow2(side[1]) && isPow2(side[2]) && isPow2(side[3]);
  const __m512i n = perLevel(side[0], side[1], side[2], side[3]);
  WrapAxis16 a{mode, takesRemainder(mode, pow2), n, _mm512_sub_epi32(n, _mm512_set1_epi32(1)), _mm512_add_epi32(n, n),
               _mm512_setzero_ps()};
  if (a.remainder) {
    const float k = mode == Wrap::MirroredRepeat ? 2.0f : 1.0f;
    a.inverse = _mm512_castsi512_ps(perLevel(
        std::bit_cast<int>(1.0f / (k * float(side[0]))), std::bit_cast<int>(1.0f / (k * float(side[1]))),
        std::bit_cast<int>(1.0f / (k * float(side[2]))), std::bit_cast<int>(1.0f / (k * float(side[3])))));
  }
  return a;
}

// i mod n in [0, n), n > 0 (invN = 1 / n), for |i| <= 2^22 (filter_rgba8.cpp's remainder4).
[[gnu::always_inline]] TEXEL_AVX512 inline __m512i remainder16(__m512i i, __m512i n, __m512 invN) {
  const __m512 quotient = _mm512_roundscale_ps(_mm512_mul_ps(_mm512_cvtepi32_ps(i), invN), _MM_FROUND_TO_NEG_INF);
  __m512i m = _mm512_sub_epi32(i, _mm512_mullo_epi32(_mm512_cvttps_epi32(quotient), n));
  m = _mm512_mask_add_epi32(m, _mm512_cmpgt_epi32_mask(_mm512_setzero_si512(), m), m, n);  // m < 0: + n
  return _mm512_mask_sub_epi32(m, _mm512_cmpge_epi32_mask(m, n), m, n);                     // m >= n: - n
}

// wrapTexel(a.mode, i, n) on every lane.
[[gnu::always_inline]] TEXEL_AVX512 inline __m512i wrapTexels(const WrapAxis16& a, __m512i i) {
  switch (a.mode) {
    case Wrap::Repeat: return a.remainder ? remainder16(i, a.n, a.inverse) : _mm512_and_si512(i, a.last);
    case Wrap::MirroredRepeat: {  // m = i mod 2n; m < n ? m : 2n - 1 - m
      const __m512i m = remainder16(i, a.period, a.inverse);
      const __m512i mirrored = _mm512_sub_epi32(_mm512_sub_epi32(a.period, _mm512_set1_epi32(1)), m);
      return _mm512_mask_blend_epi32(_mm512_cmpgt_epi32_mask(m, a.last), m, mirrored);
    }
    case Wrap::MirrorClampToEdge:  // min(i < 0 ? -(1 + i) : i, n - 1), and -(1 + i) is ~i
      return _mm512_min_epi32(_mm512_xor_si512(i, _mm512_srai_epi32(i, 31)), a.last);
    default:  // GL_CLAMP_TO_EDGE: clamp(i, 0, n - 1)
      return _mm512_min_epi32(_mm512_max_epi32(i, _mm512_setzero_si512()), a.last);
  }
}

// The sixteen footprints of texel coordinates (cx, cy), lane 4 m + k on levels[m]: their texels
// t00, t10, t01, t11 and fractions a, b, exactly as trilinearQuad's kernel computes each lane's.
// GL_REPEAT on sides that are powers of two (RepeatPow2: masks and shifts), or in the modes s
// and t (WrapAxis16; not GL_CLAMP_TO_BORDER). Returns false (nothing set) where a lane in
// `running` is outside the kernel's range.
template <bool RepeatPow2>
[[gnu::always_inline]] TEXEL_AVX512 inline bool footprints16(const LevelRgba8 levels[4], Wrap s, Wrap t, __m512 cx,
                                                             __m512 cy, unsigned running, __m512i& t00, __m512i& t10,
                                                             __m512i& t01, __m512i& t11, __m512& a, __m512& b) {
  const int widths[4] = {levels[0].width, levels[1].width, levels[2].width, levels[3].width};
  const int heights[4] = {levels[0].height, levels[1].height, levels[2].height, levels[3].height};
  const __m512i width = perLevel(widths[0], widths[1], widths[2], widths[3]);
  const __m512i height = perLevel(heights[0], heights[1], heights[2], heights[3]);
  const __m512 half = _mm512_set1_ps(0.5f);
  __m512 x = _mm512_sub_ps(_mm512_mul_ps(cx, _mm512_cvtepi32_ps(width)), half);
  __m512 y = _mm512_sub_ps(_mm512_mul_ps(cy, _mm512_cvtepi32_ps(height)), half);
  __m512i ia, ib, ja, jb, ra, rb;
  __m512i i0, j0;
  const __m512i ones = _mm512_set1_epi32(1);
  if constexpr (RepeatPow2) {
    if (!inRange(x, y, running, 1073741824.0f)) return false;
    // (A lane that does not run may hold any index: the wrap's masks make it a texel.)
    floorAndFraction(x, i0, a);
    floorAndFraction(y, j0, b);
    // GL_REPEAT on sides that are powers of two: a mask (table 8.20); rows by a shift.
    const __m512i lastX = _mm512_sub_epi32(width, ones), lastY = _mm512_sub_epi32(height, ones);
    ia = _mm512_and_si512(i0, lastX), ib = _mm512_and_si512(_mm512_add_epi32(i0, ones), lastX);
    ja = _mm512_and_si512(j0, lastY), jb = _mm512_and_si512(_mm512_add_epi32(j0, ones), lastY);
    const __m512i shift = perLevel(__builtin_ctz(unsigned(widths[0])), __builtin_ctz(unsigned(widths[1])),
                                   __builtin_ctz(unsigned(widths[2])), __builtin_ctz(unsigned(widths[3])));
    ra = _mm512_sllv_epi32(ja, shift), rb = _mm512_sllv_epi32(jb, shift);
  } else {
    const WrapAxis16 wrapX = wrapAxis16(s, widths), wrapY = wrapAxis16(t, heights);
    if (!inRange(x, y, running, wrapX.remainder || wrapY.remainder ? kRemainderRange : 1073741824.0f)) return false;
    // The lanes that do not run at 0, so that every wrapped index is a texel.
    x = _mm512_maskz_mov_ps(__mmask16(running), x);
    y = _mm512_maskz_mov_ps(__mmask16(running), y);
    floorAndFraction(x, i0, a);
    floorAndFraction(y, j0, b);
    ia = wrapTexels(wrapX, i0), ib = wrapTexels(wrapX, _mm512_add_epi32(i0, ones));
    ja = wrapTexels(wrapY, j0), jb = wrapTexels(wrapY, _mm512_add_epi32(j0, ones));
    ra = _mm512_mullo_epi32(ja, width), rb = _mm512_mullo_epi32(jb, width);
  }
  const uint32_t* const texels[4] = {levels[0].texels, levels[1].texels, levels[2].texels, levels[3].texels};
  if (_mm512_cmpeq_epi32_mask(ib, _mm512_add_epi32(ia, ones)) == 0xffff) {  // no lane wraps between its texels
    loadTexelPairs(texels, _mm512_add_epi32(ra, ia), _mm512_add_epi32(rb, ia), t00, t10, t01, t11);
  } else {
    t00 = loadTexels16(texels, _mm512_add_epi32(ra, ia));
    t10 = loadTexels16(texels, _mm512_add_epi32(ra, ib));
    t01 = loadTexels16(texels, _mm512_add_epi32(rb, ia));
    t11 = loadTexels16(texels, _mm512_add_epi32(rb, ib));
  }
  return true;
}

// The coordinates of a quad (x0 y0 x1 y1 x2 y2 x3 y3), sixteen bytes to a load: the shader
// has just stored them so (QuadFragment::inLanes), and a load that spans several stores
// waits for them to reach the cache instead of taking their data.
[[gnu::always_inline]] TEXEL_AVX512 inline __m256 quadCoordinates(const vec2 c[4]) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(&c[0].x)), _mm_loadu_ps(&c[2].x), 1);
}
// Quad c[0 .. 3]'s coordinates, then c[4 .. 7]'s where `second`, else zeros.
[[gnu::always_inline]] TEXEL_AVX512 inline __m512 quadPairCoordinates(const vec2* c, bool second) {
  const __m512 first = _mm512_zextps256_ps512(quadCoordinates(c));
  return second ? _mm512_insertf32x8(first, quadCoordinates(c + 4), 1) : first;
}

// The pair's sixteen footprints filtered and blended: quad q's on levels 2 q and 2 q + 1.
template <bool RepeatPow2>
[[gnu::always_inline]] TEXEL_AVX512 inline bool trilinearPair(const LevelRgba8 levels[4], Wrap s, Wrap t,
                                                              const float weight[2], const vec2 c[8], unsigned lanes,
                                                              vec4 out[8]) {
  // Each lane's coordinate: lanes 4 m + k take quad (m / 2)'s c[k].
  const __m512 xy = quadPairCoordinates(c, true);  // x0 y0 x1 y1 ... x7 y7
  const __m512i xIndex = _mm512_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6, 8, 10, 12, 14, 8, 10, 12, 14);
  const __m512 cx = _mm512_permutexvar_ps(xIndex, xy);
  const __m512 cy = _mm512_permutexvar_ps(_mm512_add_epi32(xIndex, _mm512_set1_epi32(1)), xy);
  __m512i t00, t10, t01, t11;
  __m512 a, b;
  if (!footprints16<RepeatPow2>(levels, s, t, cx, cy, runningLanes(lanes), t00, t10, t01, t11, a, b)) return false;
  // Eq. 8.13's weights: quad 0's in the first half of q15Blend's results, quad 1's in the second.
  const __m512 upper = _mm512_setr_ps(weight[0], weight[0], weight[0], weight[0], weight[0], weight[0], weight[0],
                                      weight[0], weight[1], weight[1], weight[1], weight[1], weight[1], weight[1],
                                      weight[1], weight[1]);
  filterAndStore(t00, t10, t01, t11, a, b, upper, upper, lanes, out);
  return true;
}

// One quad's coordinates in both halves.
[[gnu::always_inline]] TEXEL_AVX512 inline __m512 twice(__m256 quad) {
  return _mm512_insertf32x8(_mm512_castps256_ps512(quad), quad, 1);
}
// The coordinates of `count` quads (1 to 4; c holds 4 count elements),
// lane 4 m + k being quad m's lane k: cx, cy. The slots past `count` repeat a quad that is
// there (2 for 3, else 0): their texels are never stored, but a slot of zeros would wrap
// between its two texels (i0 = -1) and so cost the whole batch its texel pairs by one load.
[[gnu::always_inline]] TEXEL_AVX512 inline void batchCoordinates(const vec2* c, int count, __m512& cx, __m512& cy) {
  const __m512 xy0 = count >= 2 ? quadPairCoordinates(c, true) : twice(quadCoordinates(c));  // quads 0, 1
  const __m512 xy1 = count == 4 ? quadPairCoordinates(c + 8, true)
                     : count == 3 ? twice(quadCoordinates(c + 8))
                                  : xy0;  // 2, 3
  const __m512i evens = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
  cx = _mm512_permutex2var_ps(xy0, evens, xy1);
  cy = _mm512_permutex2var_ps(xy0, _mm512_add_epi32(evens, _mm512_set1_epi32(1)), xy1);
}

// Quad m's level in slot m of four (the slots past `count` take quad 0's). Each field is read
// on its own: the caller has just stored them so, and a load that spans several stores waits
// for them to reach the cache instead of taking their data (the structs copied whole, with
// such loads, made the GL_NEAREST batch of two quads twice as slow).
struct BatchLevels {
  const uint32_t* texels[4];
  int width[4], height[4];
  BatchLevels(const LevelRgba8* levels, int count) {
    for (int m = 0; m < 4; ++m) {
      const LevelRgba8& l = levels[m < count ? m : 0];
      texels[m] = l.texels;
      width[m] = l.width;
      height[m] = l.height;
    }
  }
};

// The footprints of `count` quads (1 to 4) on one level, lane 4 m + k being quad m's lane k:
// `lanes` narrowed to the batch's, then footprints16 with the level in every quarter.
template <bool RepeatPow2>
[[gnu::always_inline]] TEXEL_AVX512 inline bool batchFootprints(LevelRgba8 level, Wrap s, Wrap t, const vec2* c,
                                                                int count, unsigned& lanes, __m512i& t00,
                                                                __m512i& t10, __m512i& t01, __m512i& t11, __m512& a,
                                                                __m512& b) {
  __m512 cx, cy;
  batchCoordinates(c, count, cx, cy);
  const LevelRgba8 levels[4] = {level, level, level, level};
  lanes &= count == 4 ? 0xffffu : (1u << (4 * count)) - 1;
  return footprints16<RepeatPow2>(levels, s, t, cx, cy, lanes, t00, t10, t01, t11, a, b);
}

// GL_LINEAR on one level for `count` quads (1 to 4), lane 4 m + k being quad m's lane k
// (bilinearQuadBatch): batchFootprints, then eq. 8.11's Q15 sum as floats, each lane's own,
// as bilinearQuad's kernel gives them.
template <bool RepeatPow2>
[[gnu::always_inline]] TEXEL_AVX512 inline bool bilinearBatch(LevelRgba8 level, Wrap s, Wrap t, const vec2* c,
                                                              int count, unsigned lanes, vec4* out) {
  __m512i t00, t10, t01, t11;
  __m512 a, b;
  if (!batchFootprints<RepeatPow2>(level, s, t, c, count, lanes, t00, t10, t01, t11, a, b)) return false;
  __m512i sumLow, sumHigh;
  filterQ15(t00, t10, t01, t11, a, b, sumLow, sumHigh);
  // As floats: quarters 0, 1 of sumLow are lanes 0, 1 and 4, 5; quarters 2, 3 lanes 8, 9 and
  // 12, 13; sumHigh's the lanes after each. Each lane's vec4 stored where it runs.
  const __m512 lanesOf[4] = {
      q15ToFloat(_mm512_castsi512_si256(sumLow)), q15ToFloat(_mm512_extracti64x4_epi64(sumLow, 1)),
      q15ToFloat(_mm512_castsi512_si256(sumHigh)), q15ToFloat(_mm512_extracti64x4_epi64(sumHigh, 1))};
  static constexpr int kFirstLane[4][2] = {{0, 4}, {8, 12}, {2, 6}, {10, 14}};
  for (int i = 0; i < 4; ++i)
    for (int h = 0; h < 2; ++h) {
      const int lane = kFirstLane[i][h];
      const unsigned two = (lanes >> lane) & 3u;
      const __m256 v = h ? _mm512_extractf32x8_ps(lanesOf[i], 1) : _mm512_castps512_ps256(lanesOf[i]);
      if (two == 3u) {
        _mm256_storeu_ps(&out[lane].x, v);
      } else if (two != 0u) {
        _mm256_mask_storeu_ps(&out[lane].x, __mmask8(two & 1u ? 0x0f : 0xf0), v);
      }
    }
  return true;
}

// The red byte of each lane's texel as a Q15 value in the low 16 bits of its 32-bit lane, the
// high 16 bits 0: q15Low's channel 0.
[[gnu::always_inline]] TEXEL_AVX512 inline __m512i q15Red(__m512i t) {
  return _mm512_slli_epi32(_mm512_and_si512(t, _mm512_set1_epi32(0xff)), 7);
}

// bilinearBatch's red channel alone (bilinearQuadBatchRed): the same footprints and the same
// 16-bit Q15 lerps, one channel a lane in the low 16 bits of its 32-bit lane (the high 16 bits
// stay 0 through every lerp), then v / 32640 as q15ToFloat computes it.
template <bool RepeatPow2>
[[gnu::always_inline]] TEXEL_AVX512 inline bool bilinearBatchRed(LevelRgba8 level, Wrap s, Wrap t, const vec2* c,
                                                                 int count, unsigned lanes, float* red) {
  __m512i t00, t10, t01, t11;
  __m512 a, b;
  if (!batchFootprints<RepeatPow2>(level, s, t, c, count, lanes, t00, t10, t01, t11, a, b)) return false;
  // filterQ15's fractions: a and b in [0, 1) times 2^15, below 2^15, so the low 16 bits alone.
  const __m512 scale = _mm512_set1_ps(32768.0f);
  const __m512i wa = _mm512_cvttps_epi32(_mm512_mul_ps(a, scale)), wb = _mm512_cvttps_epi32(_mm512_mul_ps(b, scale));
  const __m512i sum = lerpQ15(lerpQ15(q15Red(t00), q15Red(t10), wa), lerpQ15(q15Red(t01), q15Red(t11), wa), wb);
  _mm512_mask_storeu_ps(red, __mmask16(lanes),
                        _mm512_mul_ps(_mm512_cvtepi32_ps(sum), _mm512_set1_ps(kFixedToFloat)));
  return true;
}

// GL_NEAREST (eq. 8.9) for `count` quads (1 to 4), quad m on levels[m], lane 4 m + k being quad
// m's lane k (nearestQuadBatch): i = wrap(floor(u)), j = wrap(floor(v)) with u = s w, v = t h,
// as sample.cpp's filterQuadRgba8 computes them lane by lane, and the texel decoded as
// decodeRgba8 decodes it (each byte as a float times fl(1 / 255)).
template <bool RepeatPow2>
[[gnu::always_inline]] TEXEL_AVX512 inline bool nearestBatch(const LevelRgba8* levels, Wrap s, Wrap t, const vec2* c,
                                                             int count, unsigned lanes, vec4* out) {
  __m512 cx, cy;
  batchCoordinates(c, count, cx, cy);
  const BatchLevels slots(levels, count);
  lanes &= count == 4 ? 0xffffu : (1u << (4 * count)) - 1;
  const int* widths = slots.width;
  const int* heights = slots.height;
  const __m512i width = perLevel(widths[0], widths[1], widths[2], widths[3]);
  const __m512i height = perLevel(heights[0], heights[1], heights[2], heights[3]);
  __m512 x = _mm512_mul_ps(cx, _mm512_cvtepi32_ps(width)), y = _mm512_mul_ps(cy, _mm512_cvtepi32_ps(height));
  __m512i i, j, row;
  __m512 unused;
  if constexpr (RepeatPow2) {
    if (!inRange(x, y, lanes, 1073741824.0f)) return false;
    floorAndFraction(x, i, unused);
    floorAndFraction(y, j, unused);
    const __m512i ones = _mm512_set1_epi32(1);
    i = _mm512_and_si512(i, _mm512_sub_epi32(width, ones));
    j = _mm512_and_si512(j, _mm512_sub_epi32(height, ones));
    const __m512i shift = perLevel(__builtin_ctz(unsigned(widths[0])), __builtin_ctz(unsigned(widths[1])),
                                   __builtin_ctz(unsigned(widths[2])), __builtin_ctz(unsigned(widths[3])));
    row = _mm512_sllv_epi32(j, shift);
  } else {
    const WrapAxis16 wrapX = wrapAxis16(s, widths), wrapY = wrapAxis16(t, heights);
    if (!inRange(x, y, lanes, wrapX.remainder || wrapY.remainder ? kRemainderRange : 1073741824.0f)) return false;
    x = _mm512_maskz_mov_ps(__mmask16(lanes), x);  // the lanes that do not run at texel 0
    y = _mm512_maskz_mov_ps(__mmask16(lanes), y);
    floorAndFraction(x, i, unused);
    floorAndFraction(y, j, unused);
    i = wrapTexels(wrapX, i);
    j = wrapTexels(wrapY, j);
    row = _mm512_mullo_epi32(j, width);
  }
  alignas(64) uint32_t offset[16];
  _mm512_store_si512(offset, _mm512_add_epi32(row, i));
  const __m512 scale = _mm512_set1_ps(1.0f / 255.0f);
  for (int m = 0; m < 4; ++m) {  // quad m's four texels, loaded one by one, each lane's vec4 in turn
    const unsigned quad = (lanes >> (4 * m)) & 0xfu;
    if (quad == 0) continue;
    const __m128i texel = loadTexels4(slots.texels[m], offset + 4 * m);
    const __m512 v = _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_cvtepu8_epi32(texel)), scale);
    if (quad == 0xfu) {
      _mm512_storeu_ps(&out[4 * m].x, v);
    } else {
      const __mmask16 floats = __mmask16((quad & 1u ? 0x000f : 0) | (quad & 2u ? 0x00f0 : 0) |
                                         (quad & 4u ? 0x0f00 : 0) | (quad & 8u ? 0xf000 : 0));
      _mm512_mask_storeu_ps(&out[4 * m].x, floats, v);
    }
  }
  return true;
}

}  // namespace

namespace {
// The pair kernels' four levels: quad 0's lower and upper, then quad 1's.
struct PairLevels {
  LevelRgba8 levels[4];
  PairLevels(const TextureLevel* quad0, const TextureLevel* quad1)
      : levels{{quad0[0].texels.data(), quad0[0].width, quad0[0].height},
               {quad0[1].texels.data(), quad0[1].width, quad0[1].height},
               {quad1[0].texels.data(), quad1[0].width, quad1[0].height},
               {quad1[1].texels.data(), quad1[1].width, quad1[1].height}} {}
};
}  // namespace

TEXEL_AVX512 bool trilinearQuadPairAvx512(const TextureLevel* quad0, const TextureLevel* quad1, const float weight[2],
                                          const vec2 c[8], unsigned lanes, vec4 out[8]) {
  const PairLevels pair(quad0, quad1);
  return trilinearPair<true>(pair.levels, Wrap::Repeat, Wrap::Repeat, weight, c, lanes, out);
}
TEXEL_AVX512 bool trilinearQuadPairWrapAvx512(const TextureLevel* quad0, const TextureLevel* quad1, Wrap s, Wrap t,
                                              const float weight[2], const vec2 c[8], unsigned lanes, vec4 out[8]) {
  const PairLevels pair(quad0, quad1);
  return trilinearPair<false>(pair.levels, s, t, weight, c, lanes, out);
}

TEXEL_AVX512 bool bilinearQuadBatchAvx512(LevelRgba8 level, const vec2* c, int count, unsigned lanes, vec4* out) {
  return bilinearBatch<true>(level, Wrap::Repeat, Wrap::Repeat, c, count, lanes, out);
}
TEXEL_AVX512 bool bilinearQuadBatchWrapAvx512(LevelRgba8 level, Wrap s, Wrap t, const vec2* c, int count,
                                              unsigned lanes, vec4* out) {
  return bilinearBatch<false>(level, s, t, c, count, lanes, out);
}
TEXEL_AVX512 bool bilinearQuadBatchRedAvx512(LevelRgba8 level, const vec2* c, int count, unsigned lanes, float* red) {
  return bilinearBatchRed<true>(level, Wrap::Repeat, Wrap::Repeat, c, count, lanes, red);
}
TEXEL_AVX512 bool bilinearQuadBatchRedWrapAvx512(LevelRgba8 level, Wrap s, Wrap t, const vec2* c, int count,
                                                 unsigned lanes, float* red) {
  return bilinearBatchRed<false>(level, s, t, c, count, lanes, red);
}
TEXEL_AVX512 bool nearestQuadBatchAvx512(const LevelRgba8* levels, const vec2* c, int count, unsigned lanes,
                                         vec4* out) {
  return nearestBatch<true>(levels, Wrap::Repeat, Wrap::Repeat, c, count, lanes, out);
}
TEXEL_AVX512 bool nearestQuadBatchWrapAvx512(const LevelRgba8* levels, Wrap s, Wrap t, const vec2* c, int count,
                                             unsigned lanes, vec4* out) {
  return nearestBatch<false>(levels, s, t, c, count, lanes, out);
}

TEXEL_AVX512 unsigned trilinearQuadPairCubeAvx512(const TextureLevel* quad0, const TextureLevel* quad1,
                                                  const CubeQuadLanes quads[2], unsigned lanes, vec4 out[8]) {
  const CubeLevelRgba8 levels[4] = {{quad0[0].texels.data(), quad0[0].width},
                                    {quad0[1].texels.data(), quad0[1].width},
                                    {quad1[0].texels.data(), quad1[0].width},
                                    {quad1[1].texels.data(), quad1[1].width}};
  // Each lane's face coordinate: lanes 4 m + k take quad (m / 2)'s lane k.
  const __m512 s16 = perLevelPair(quads[0].s, quads[1].s), t16 = perLevelPair(quads[0].t, quads[1].t);
  const __m512i n = perLevel(levels[0].size, levels[1].size, levels[2].size, levels[3].size);
  const __m512 half = _mm512_set1_ps(0.5f);
  const __m512 x = _mm512_sub_ps(_mm512_mul_ps(s16, _mm512_cvtepi32_ps(n)), half);
  const __m512 y = _mm512_sub_ps(_mm512_mul_ps(t16, _mm512_cvtepi32_ps(n)), half);
  unsigned running = runningLanes(lanes);
  const unsigned inRangeLanes = rangeLanes(x, y, 1073741824.0f);
  __m512i i0, j0;
  __m512 a, b;
  floorAndFraction(x, i0, a);
  floorAndFraction(y, j0, b);
  // Inside the face on each level: 0 <= i0, j0 and i0 + 1, j0 + 1 < n.
  const __m512i ones = _mm512_set1_epi32(1), last = _mm512_sub_epi32(n, ones), origin = _mm512_setzero_si512();
  const unsigned outside = _mm512_cmpgt_epi32_mask(origin, i0) | _mm512_cmpgt_epi32_mask(origin, j0) |
                           _mm512_cmpgt_epi32_mask(_mm512_add_epi32(i0, ones), last) |
                           _mm512_cmpgt_epi32_mask(_mm512_add_epi32(j0, ones), last);
  // A quad with a footprint across its face's edge or a coordinate out of floorToInt's range
  // (bits 0-7: quad 0's lanes on both levels, 8-15 quad 1's) is left to the caller; the other
  // is filtered alone.
  const unsigned refused = (outside | ~inRangeLanes) & running;
  const unsigned taken = (refused & 0xffu ? 0u : 1u) | (refused & 0xff00u ? 0u : 2u);
  if (taken != 3u) {
    lanes &= (taken & 1u ? 0x0fu : 0u) | (taken & 2u ? 0xf0u : 0u);
    if (lanes == 0) return kCubePairKernelRan | taken;
    running = runningLanes(lanes);
  }
  // Texel (i, j) of a face is texel (face n + j) n + i of the level; inside the face, (i0, j)
  // and (i0 + 1, j) are neighbours in memory. Lanes that do not run read texels 0 and 1.
  const __m512i faces = _mm512_castps_si512(perLevelPair(reinterpret_cast<const float*>(quads[0].face),
                                                        reinterpret_cast<const float*>(quads[1].face)));
  const __m512i row = _mm512_add_epi32(_mm512_mullo_epi32(faces, n), j0);
  const __m512i index00 = _mm512_maskz_mov_epi32(__mmask16(running), _mm512_add_epi32(_mm512_mullo_epi32(row, n), i0));
  const __m512i index01 = _mm512_maskz_mov_epi32(__mmask16(running), _mm512_add_epi32(index00, n));
  const uint32_t* const texels[4] = {levels[0].texels, levels[1].texels, levels[2].texels, levels[3].texels};
  __m512i t00, t10, t01, t11;
  loadTexelPairs(texels, index00, index01, t00, t10, t01, t11);
  // Eq. 8.13's weights, each lane's own: q15Blend's low results are lanes 0, 1, 4, 5, its high
  // ones lanes 2, 3, 6, 7, each over its four channels.
  const __m512 w = _mm512_insertf32x4(_mm512_castps128_ps512(_mm_loadu_ps(quads[0].weight)),
                                      _mm_loadu_ps(quads[1].weight), 1);  // quad 0's lanes, then quad 1's
  const __m512 upperLow =
      _mm512_permutexvar_ps(_mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 4, 4, 4, 4, 5, 5, 5, 5), w);
  const __m512 upperHigh =
      _mm512_permutexvar_ps(_mm512_setr_epi32(2, 2, 2, 2, 3, 3, 3, 3, 6, 6, 6, 6, 7, 7, 7, 7), w);
  filterAndStore(t00, t10, t01, t11, a, b, upperLow, upperHigh, lanes, out);
  return kCubePairKernelRan | taken;
}

#undef TEXEL_AVX512

#else

bool trilinearQuadPairAvx512(const TextureLevel*, const TextureLevel*, const float*, const vec2*, unsigned, vec4*) {
  return false;
}
bool trilinearQuadPairWrapAvx512(const TextureLevel*, const TextureLevel*, Wrap, Wrap, const float*, const vec2*,
                                 unsigned, vec4*) {
  return false;
}
bool bilinearQuadBatchAvx512(LevelRgba8, const vec2*, int, unsigned, vec4*) { return false; }
bool bilinearQuadBatchWrapAvx512(LevelRgba8, Wrap, Wrap, const vec2*, int, unsigned, vec4*) { return false; }
bool bilinearQuadBatchRedAvx512(LevelRgba8, const vec2*, int, unsigned, float*) { return false; }
bool bilinearQuadBatchRedWrapAvx512(LevelRgba8, Wrap, Wrap, const vec2*, int, unsigned, float*) { return false; }
bool nearestQuadBatchAvx512(const LevelRgba8*, const vec2*, int, unsigned, vec4*) { return false; }
bool nearestQuadBatchWrapAvx512(const LevelRgba8*, Wrap, Wrap, const vec2*, int, unsigned, vec4*) { return false; }
unsigned trilinearQuadPairCubeAvx512(const TextureLevel*, const TextureLevel*, const CubeQuadLanes*, unsigned,
                                     vec4*) {
  return 0;
}

#endif

}  // namespace texel::filter
