// The bilinear RGBA8 kernel in its three versions (see filter_rgba8.hpp). This file is
// compiled with -ffp-contract=off, so that no multiply-add is fused in the AVX versions
// where the scalar one cannot fuse it.
#include "filter_rgba8.hpp"

#include <cstring>

#if defined(__x86_64__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"  // GCC 12's AVX-512 headers (_mm512_undefined_*)
#include <immintrin.h>
#pragma GCC diagnostic pop
#endif

namespace texel::filter {

vec4 bilinearQ15(const int q[4][4], float a, float b) {
  const int wa = fixedFraction(a), wb = fixedFraction(b);
  float out[4];
  for (int c = 0; c < 4; ++c) {
    const int top = lerpFixed(q[0][c], q[1][c], wa), bottom = lerpFixed(q[2][c], q[3][c], wa);
    out[c] = float(lerpFixed(top, bottom, wb)) * kFixedToFloat;
  }
  return vec4(out[0], out[1], out[2], out[3]);
}

vec4 bilinearRgba8Scalar(const uint32_t t[4], float a, float b) {
  int q[4][4];
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 4; ++c) q[k][c] = int((t[k] >> (8 * c)) & 0xffu) << 7;
  return bilinearQ15(q, a, b);
}

void bilinearQuadRgba8Scalar(const uint32_t texels[16], const float a[4], const float b[4], unsigned lanes,
                             vec4 out[4]) {
  for (int k = 0; k < 4; ++k)
    if (lanes & (1u << k)) out[k] = bilinearRgba8Scalar(texels + 4 * k, a[k], b[k]);
}

#if defined(__x86_64__)

// Q15 lerps on 16-bit lanes, x + mulhrs(y - x, w) (lerpFixed); w holds each lane's weight.
#define TEXEL_LERP_Q15_128(x, y, w) _mm_add_epi16((x), _mm_mulhrs_epi16(_mm_sub_epi16((y), (x)), (w)))
#define TEXEL_LERP_Q15_256(x, y, w) _mm256_add_epi16((x), _mm256_mulhrs_epi16(_mm256_sub_epi16((y), (x)), (w)))

// One footprint: the rows' lerps side by side in the 16-bit lanes of one register, (t00, t01)
// against (t10, t11), then the lerp of the two halves. The AVX-512 level runs the same
// instructions, EVEX-encoded.
#define TEXEL_BILINEAR_RGBA8                                                                                   \
  const __m128i px = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t)); /* t00 t10 t01 t11 */               \
  const __m128i zero = _mm_setzero_si128();                                                                   \
  const __m128i row0 = _mm_slli_epi16(_mm_unpacklo_epi8(px, zero), 7); /* t00, t10 as Q15 */                  \
  const __m128i row1 = _mm_slli_epi16(_mm_unpackhi_epi8(px, zero), 7); /* t01, t11 */                         \
  const __m128i left = _mm_unpacklo_epi64(row0, row1), right = _mm_unpackhi_epi64(row0, row1);               \
  const __m128i rows = TEXEL_LERP_Q15_128(left, right, _mm_set1_epi16(short(fixedFraction(a))));               \
  const __m128i sum = TEXEL_LERP_Q15_128(rows, _mm_srli_si128(rows, 8), _mm_set1_epi16(short(fixedFraction(b)))); \
  vec4 out;                                                                                                   \
  _mm_storeu_ps(&out.x, _mm_mul_ps(_mm_cvtepi32_ps(_mm_cvtepu16_epi32(sum)), _mm_set1_ps(kFixedToFloat)));     \
  return out;

__attribute__((target("avx2"))) vec4 bilinearRgba8Avx2(const uint32_t t[4], float a, float b) {
  TEXEL_BILINEAR_RGBA8
}

__attribute__((target("avx512f,avx512bw,avx512vl"))) vec4 bilinearRgba8Avx512(const uint32_t t[4], float a,
                                                                               float b) {
  TEXEL_BILINEAR_RGBA8
}

#undef TEXEL_BILINEAR_RGBA8

__attribute__((target("avx2"))) void bilinearQuadRgba8Avx2(const uint32_t texels[16], const float a[4],
                                                            const float b[4], unsigned lanes, vec4 out[4]) {
  for (int k = 0; k < 4; ++k)
    if (lanes & (1u << k)) out[k] = bilinearRgba8Avx2(texels + 4 * k, a[k], b[k]);
}

__attribute__((target("avx512f,avx512bw,avx512vl"))) void bilinearQuadRgba8Avx512(const uint32_t texels[16],
                                                                                  const float a[4], const float b[4],
                                                                                  unsigned lanes, vec4 out[4]) {
  for (int k = 0; k < 4; ++k)
    if (lanes & (1u << k)) out[k] = bilinearRgba8Avx512(texels + 4 * k, a[k], b[k]);
}

// --- wrapTexel (table 8.20) on the lanes of a register ---------------------------------------
// Every mode but GL_CLAMP_TO_BORDER, exactly as texel/texture/wrap.hpp computes it. The
// remainder of GL_REPEAT on a side that is not a power of two, and of GL_MIRRORED_REPEAT,
// divides in float: for |i| <= 2^22, i is exact and floor(i * fl(1 / n)) is the quotient, or
// one off where the two roundings (2^-24 each) carry the product onto or off an integer; one
// step each way makes the remainder exact (kRemainderRange, filter_rgba8.hpp).

// i mod n in [0, n), n > 0 (invN = 1 / n), for |i| <= 2^22.
[[gnu::always_inline]] __attribute__((target("avx2"))) inline __m128i remainder4(__m128i i, __m128i n, __m128 invN) {
  const __m128i q = _mm_cvttps_epi32(_mm_floor_ps(_mm_mul_ps(_mm_cvtepi32_ps(i), invN)));
  __m128i m = _mm_sub_epi32(i, _mm_mullo_epi32(q, n));
  m = _mm_add_epi32(m, _mm_and_si128(_mm_cmpgt_epi32(_mm_setzero_si128(), m), n));  // m < 0: + n
  return _mm_sub_epi32(m, _mm_andnot_si128(_mm_cmpgt_epi32(n, m), n));               // m >= n: - n
}
[[gnu::always_inline]] __attribute__((target("avx2"))) inline __m256i remainder8(__m256i i, __m256i n, __m256 invN) {
  const __m256i q = _mm256_cvttps_epi32(_mm256_floor_ps(_mm256_mul_ps(_mm256_cvtepi32_ps(i), invN)));
  __m256i m = _mm256_sub_epi32(i, _mm256_mullo_epi32(q, n));
  m = _mm256_add_epi32(m, _mm256_and_si256(_mm256_cmpgt_epi32(_mm256_setzero_si256(), m), n));
  return _mm256_sub_epi32(m, _mm256_andnot_si256(_mm256_cmpgt_epi32(n, m), n));
}

// One axis of a kernel's levels: each lane's side n, and what wrapping it needs.
struct WrapAxis4 {
  Wrap mode;
  bool remainder;   // wrapping takes the remainder: GL_MIRRORED_REPEAT, or GL_REPEAT on a side not a power of two
  __m128i n, last;  // n, n - 1
  __m128i period;   // 2 n, for GL_MIRRORED_REPEAT
  __m128 inverse;   // 1 / n, or 1 / (2 n) for GL_MIRRORED_REPEAT; 0 without a remainder
};
struct WrapAxis8 {  // lanes 0-3 on the lower level, 4-7 on the upper
  Wrap mode;
  bool remainder;
  __m256i n, last, period;
  __m256 inverse;
};

[[gnu::always_inline]] __attribute__((target("avx2"))) inline WrapAxis4 wrapAxis4(Wrap mode, int n) {
  WrapAxis4 a{mode, takesRemainder(mode, isPow2(n)), _mm_set1_epi32(n), _mm_set1_epi32(n - 1), _mm_setzero_si128(),
              _mm_setzero_ps()};
  if (a.remainder) {
    const int divisor = mode == Wrap::MirroredRepeat ? 2 * n : n;
    a.period = _mm_set1_epi32(2 * n);
    a.inverse = _mm_set1_ps(1.0f / float(divisor));
  }
  return a;
}
[[gnu::always_inline]] __attribute__((target("avx2"))) inline __m256i halves(int lower, int upper) {
  return _mm256_setr_epi32(lower, lower, lower, lower, upper, upper, upper, upper);
}
// Lanes 0-3 on a level of side nLower, 4-7 on one of side nUpper.
[[gnu::always_inline]] __attribute__((target("avx2"))) inline WrapAxis8 wrapAxis8(Wrap mode, int nLower, int nUpper) {
  WrapAxis8 a{mode, takesRemainder(mode, isPow2(nLower) && isPow2(nUpper)),
              halves(nLower, nUpper), halves(nLower - 1, nUpper - 1), _mm256_setzero_si256(), _mm256_setzero_ps()};
  if (a.remainder) {
    const int k = mode == Wrap::MirroredRepeat ? 2 : 1;
    const float il = 1.0f / float(k * nLower), iu = 1.0f / float(k * nUpper);
    a.period = halves(2 * nLower, 2 * nUpper);
    a.inverse = _mm256_setr_ps(il, il, il, il, iu, iu, iu, iu);
  }
  return a;
}

// The common case's axes: GL_REPEAT on sides that are all powers of two, a mask. Built from
// constants, so that the kernels compiled for it fold every question of wrapTexels away.
[[gnu::always_inline]] __attribute__((target("avx2"))) inline WrapAxis4 repeatPow2Axis4(int n) {
  return {Wrap::Repeat, false, _mm_set1_epi32(n), _mm_set1_epi32(n - 1), _mm_setzero_si128(), _mm_setzero_ps()};
}
[[gnu::always_inline]] __attribute__((target("avx2"))) inline WrapAxis8 repeatPow2Axis8(int nLower, int nUpper) {
  return {Wrap::Repeat, false, halves(nLower, nUpper), halves(nLower - 1, nUpper - 1), _mm256_setzero_si256(),
          _mm256_setzero_ps()};
}
// wrapTexel(a.mode, i, n) on every lane.
[[gnu::always_inline]] __attribute__((target("avx2"))) inline __m128i wrapTexels(const WrapAxis4& a, __m128i i) {
  switch (a.mode) {
    case Wrap::Repeat: return a.remainder ? remainder4(i, a.n, a.inverse) : _mm_and_si128(i, a.last);
    case Wrap::MirroredRepeat: {  // m = i mod 2n; m < n ? m : 2n - 1 - m
      const __m128i m = remainder4(i, a.period, a.inverse);
      const __m128i mirrored = _mm_sub_epi32(_mm_sub_epi32(a.period, _mm_set1_epi32(1)), m);
      return _mm_blendv_epi8(m, mirrored, _mm_cmpgt_epi32(m, a.last));
    }
    case Wrap::MirrorClampToEdge:  // min(i < 0 ? -(1 + i) : i, n - 1), and -(1 + i) is ~i
      return _mm_min_epi32(_mm_xor_si128(i, _mm_srai_epi32(i, 31)), a.last);
    default:  // GL_CLAMP_TO_EDGE: clamp(i, 0, n - 1)
      return _mm_min_epi32(_mm_max_epi32(i, _mm_setzero_si128()), a.last);
  }
}
[[gnu::always_inline]] __attribute__((target("avx2"))) inline __m256i wrapTexels(const WrapAxis8& a, __m256i i) {
  switch (a.mode) {
    case Wrap::Repeat: return a.remainder ? remainder8(i, a.n, a.inverse) : _mm256_and_si256(i, a.last);
    case Wrap::MirroredRepeat: {
      const __m256i m = remainder8(i, a.period, a.inverse);
      const __m256i mirrored = _mm256_sub_epi32(_mm256_sub_epi32(a.period, _mm256_set1_epi32(1)), m);
      return _mm256_blendv_epi8(m, mirrored, _mm256_cmpgt_epi32(m, a.last));
    }
    case Wrap::MirrorClampToEdge: return _mm256_min_epi32(_mm256_xor_si256(i, _mm256_srai_epi32(i, 31)), a.last);
    default: return _mm256_min_epi32(_mm256_max_epi32(i, _mm256_setzero_si256()), a.last);
  }
}

// The bytes of a register's dwords 0, 1 (LOW) or 2, 3 (HIGH) in each 128-bit half as Q15 values
// in 16-bit lanes; eight Q15 values (two texels) as floats (kFixedToFloat).
#define TEXEL_Q15_LOW(x) _mm256_slli_epi16(_mm256_unpacklo_epi8((x), _mm256_setzero_si256()), 7)
#define TEXEL_Q15_HIGH(x) _mm256_slli_epi16(_mm256_unpackhi_epi8((x), _mm256_setzero_si256()), 7)
#define TEXEL_Q15_TO_FLOAT(q) _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(q)), _mm256_set1_ps(kFixedToFloat))

// GL_CLAMP_TO_BORDER (table 8.20): the lanes whose texel coordinate i lies outside the level,
// i < 0 or i > n - 1, whose texel is the border colour; no lane in the other modes.
[[gnu::always_inline]] __attribute__((target("avx2"))) inline __m128i outsideLevel(const WrapAxis4& a, __m128i i) {
  if (a.mode != Wrap::ClampToBorder) return _mm_setzero_si128();
  return _mm_or_si128(_mm_cmpgt_epi32(_mm_setzero_si128(), i), _mm_cmpgt_epi32(i, a.last));
}
[[gnu::always_inline]] __attribute__((target("avx2"))) inline __m256i outsideLevel(const WrapAxis8& a, __m256i i) {
  if (a.mode != Wrap::ClampToBorder) return _mm256_setzero_si256();
  return _mm256_or_si256(_mm256_cmpgt_epi32(_mm256_setzero_si256(), i), _mm256_cmpgt_epi32(i, a.last));
}

// The shuffles that spread each dword's 15-bit fraction over the 16-bit lanes of its texel's
// four channels: dwords 0, 1 of each 128-bit half for the unpacklo layout, 2, 3 for unpackhi.
#define TEXEL_SPREAD_LOW                                                                                        \
  _mm256_setr_epi8(0, 1, 0, 1, 0, 1, 0, 1, 4, 5, 4, 5, 4, 5, 4, 5, 0, 1, 0, 1, 0, 1, 0, 1, 4, 5, 4, 5, 4, 5, 4, 5)
#define TEXEL_SPREAD_HIGH                                                                                       \
  _mm256_setr_epi8(8, 9, 8, 9, 8, 9, 8, 9, 12, 13, 12, 13, 12, 13, 12, 13, 8, 9, 8, 9, 8, 9, 8, 9, 12, 13, 12, 13, \
                   12, 13, 12, 13)

// Where `outside` (dword masks, one per texel) is set, the texel's Q15 values q (spread by
// `spread`, as its fraction is) become the border colour's.
#define TEXEL_BORDER_SELECT(q, outside, spread) \
  q = _mm256_blendv_epi8(q, borderColor, _mm256_shuffle_epi8((outside), (spread)))

// Stores a quad's filtered lanes, out[0], out[1] from the 256-bit register v01 and out[2],
// out[3] from v23: the lanes in `lanes` only.
#define TEXEL_STORE_LANES(v01, v23)                                                                             \
  {                                                                                                           \
    const __m256 lanes01 = (v01), lanes23 = (v23);                                                            \
    if (lanes == 0xfu) {                                                                                      \
      _mm256_storeu_ps(&out[0].x, lanes01);                                                                   \
      _mm256_storeu_ps(&out[2].x, lanes23);                                                                   \
    } else {                                                                                                  \
      const __m128 lane[4] = {_mm256_castps256_ps128(lanes01), _mm256_extractf128_ps(lanes01, 1),              \
                              _mm256_castps256_ps128(lanes23), _mm256_extractf128_ps(lanes23, 1)};             \
      for (int l = 0; l < 4; ++l)                                                                             \
        if (lanes & (1u << l)) _mm_storeu_ps(&out[l].x, lane[l]);                                             \
    }                                                                                                         \
  }

// The body of bilinearQuad for both AVX targets (the same instructions; AVX-512 only
// encodes them differently). Four lanes across each register.
#define TEXEL_BILINEAR_QUAD                                                                                     \
  const __m128 cx = _mm_setr_ps(c[0].x, c[1].x, c[2].x, c[3].x), cy = _mm_setr_ps(c[0].y, c[1].y, c[2].y, c[3].y); \
  const __m128 half = _mm_set1_ps(0.5f);                                                                      \
  const __m128 x0 = _mm_sub_ps(_mm_mul_ps(cx, _mm_set1_ps(float(width))), half);                              \
  const __m128 y0 = _mm_sub_ps(_mm_mul_ps(cy, _mm_set1_ps(float(height))), half);                             \
  /* floorToInt's range, |x| < 2^30 (false for NaN), or the remainder's, on every lane that runs; */         \
  /* the lanes that do not run and lie outside it are moved to 0, so that every index is a texel */           \
  const WrapAxis4 wrapX = RepeatPow2 ? repeatPow2Axis4(width) : wrapAxis4(wrap.s, width);                     \
  const WrapAxis4 wrapY = RepeatPow2 ? repeatPow2Axis4(height) : wrapAxis4(wrap.t, height);                   \
  const bool remainders = wrapX.remainder || wrapY.remainder;                                                 \
  const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));                                        \
  const __m128 range = _mm_set1_ps(remainders ? kRemainderRange : 1073741824.0f);                             \
  const __m128 inside = _mm_and_ps(_mm_cmplt_ps(_mm_and_ps(x0, absMask), range), _mm_cmplt_ps(_mm_and_ps(y0, absMask), range)); \
  if ((unsigned(_mm_movemask_ps(inside)) & lanes) != lanes) return false;                                      \
  /* (a mask makes any index a texel) */                                                                      \
  const __m128 x = RepeatPow2 ? x0 : _mm_and_ps(x0, inside), y = RepeatPow2 ? y0 : _mm_and_ps(y0, inside);    \
  /* floor: truncate, then step down where that went up (x < float(int(x))) */                               \
  const __m128i tx = _mm_cvttps_epi32(x), ty = _mm_cvttps_epi32(y);                                           \
  const __m128i i0 = _mm_add_epi32(tx, _mm_castps_si128(_mm_cmplt_ps(x, _mm_cvtepi32_ps(tx))));               \
  const __m128i j0 = _mm_add_epi32(ty, _mm_castps_si128(_mm_cmplt_ps(y, _mm_cvtepi32_ps(ty))));               \
  /* fracOf: x - floor(x) where it lies in [0, 1), else 0 */                                                  \
  const __m128 one = _mm_set1_ps(1.0f), zero = _mm_setzero_ps();                                              \
  __m128 a = _mm_sub_ps(x, _mm_cvtepi32_ps(i0)), b = _mm_sub_ps(y, _mm_cvtepi32_ps(j0));                      \
  a = _mm_and_ps(a, _mm_and_ps(_mm_cmpge_ps(a, zero), _mm_cmplt_ps(a, one)));                                 \
  b = _mm_and_ps(b, _mm_and_ps(_mm_cmpge_ps(b, zero), _mm_cmplt_ps(b, one)));                                 \
  /* the wrapped texel coordinates (table 8.20); then the four texels of each footprint */                    \
  const __m128i ones = _mm_set1_epi32(1), w = _mm_set1_epi32(width);                                          \
  const __m128i ia = wrapTexels(wrapX, i0), ib = wrapTexels(wrapX, _mm_add_epi32(i0, ones));                   \
  /* the rows' first texels: j * width, a shift where the width is a power of two */                         \
  const __m128i widthShift = _mm_cvtsi32_si128(__builtin_ctz(unsigned(width)));                               \
  const __m128i ja = wrapTexels(wrapY, j0), jb = wrapTexels(wrapY, _mm_add_epi32(j0, ones));                   \
  const __m128i ra = RepeatPow2 ? _mm_sll_epi32(ja, widthShift) : _mm_mullo_epi32(ja, w);                     \
  const __m128i rb = RepeatPow2 ? _mm_sll_epi32(jb, widthShift) : _mm_mullo_epi32(jb, w);                     \
  const int* base = reinterpret_cast<const int*>(texels);                                                     \
  __m128i t00, t10, t01, t11;                                                                                 \
  if (_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(ib, _mm_add_epi32(ia, ones)))) == 0xf) {                \
    /* every lane's (i0, j) and (i0 + 1, j) are neighbours: one 64-bit element brings both */                 \
    const auto* pairs = reinterpret_cast<const long long*>(texels);                                           \
    const __m256i split = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7); /* left texels low, right high */        \
    const __m256i row0 = _mm256_permutevar8x32_epi32(_mm256_i32gather_epi64(pairs, _mm_add_epi32(ra, ia), 4), split); \
    const __m256i row1 = _mm256_permutevar8x32_epi32(_mm256_i32gather_epi64(pairs, _mm_add_epi32(rb, ia), 4), split); \
    t00 = _mm256_castsi256_si128(row0), t10 = _mm256_extracti128_si256(row0, 1);                              \
    t01 = _mm256_castsi256_si128(row1), t11 = _mm256_extracti128_si256(row1, 1);                              \
  } else {                                                                                                    \
    t00 = _mm_i32gather_epi32(base, _mm_add_epi32(ra, ia), 4);                                                \
    t10 = _mm_i32gather_epi32(base, _mm_add_epi32(ra, ib), 4);                                                \
    t01 = _mm_i32gather_epi32(base, _mm_add_epi32(rb, ia), 4);                                                \
    t11 = _mm_i32gather_epi32(base, _mm_add_epi32(rb, ib), 4);                                                \
  }                                                                                                           \
  if constexpr (Red) { /* R8 without a border: G, B hold 0 and A 255 in every texel, which filter to 0, 1 */  \
    const __m128i redBytes = _mm_setr_epi8(0, -1, 4, -1, 8, -1, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1);          \
    /* the four footprints' red channels in 16-bit lanes: row j0 in the low half, j0 + 1 in the high */          \
    const __m128i left = _mm_slli_epi16(                                                                      \
        _mm_unpacklo_epi64(_mm_shuffle_epi8(t00, redBytes), _mm_shuffle_epi8(t01, redBytes)), 7);             \
    const __m128i right = _mm_slli_epi16(                                                                     \
        _mm_unpacklo_epi64(_mm_shuffle_epi8(t10, redBytes), _mm_shuffle_epi8(t11, redBytes)), 7);             \
    const __m128 scale = _mm_set1_ps(32768.0f);                                                               \
    const __m128i wa4 = _mm_cvttps_epi32(_mm_mul_ps(a, scale)), wb4 = _mm_cvttps_epi32(_mm_mul_ps(b, scale));   \
    const __m128i twice = _mm_setr_epi8(0, 1, 4, 5, 8, 9, 12, 13, 0, 1, 4, 5, 8, 9, 12, 13);                   \
    const __m128i rows = TEXEL_LERP_Q15_128(left, right, _mm_shuffle_epi8(wa4, twice));                       \
    const __m128i sum = TEXEL_LERP_Q15_128(rows, _mm_srli_si128(rows, 8), _mm_shuffle_epi8(wb4, twice));      \
    const __m128 red = _mm_mul_ps(_mm_cvtepi32_ps(_mm_cvtepu16_epi32(sum)), _mm_set1_ps(kFixedToFloat));       \
    const __m128 opaque = _mm_setr_ps(0.0f, 0.0f, 0.0f, 1.0f); /* (R, 0, 0, 1): lane l's red into x */       \
    const __m128 lane[4] = {_mm_insert_ps(opaque, red, 0x00), _mm_insert_ps(opaque, red, 0x40),              \
                            _mm_insert_ps(opaque, red, 0x80), _mm_insert_ps(opaque, red, 0xc0)};             \
    for (int l = 0; l < 4; ++l)                                                                               \
      if (lanes & (1u << l)) _mm_storeu_ps(&out[l].x, lane[l]);                                               \
    return true;                                                                                              \
  }                                                                                                           \
  /* bilinearRgba8's lerps: the rows' along i on 16-bit lanes, row j0 in the low half of a */              \
  /* register and j0 + 1 in the high half, then the halves' along j */                                         \
  const __m256i left = _mm256_set_m128i(t01, t00), right = _mm256_set_m128i(t11, t10);                          \
  const __m256i spreadLow = TEXEL_SPREAD_LOW, spreadHigh = TEXEL_SPREAD_HIGH;                                  \
  __m256i leftLow = TEXEL_Q15_LOW(left), leftHigh = TEXEL_Q15_HIGH(left);                                      \
  __m256i rightLow = TEXEL_Q15_LOW(right), rightHigh = TEXEL_Q15_HIGH(right);                                  \
  if (!RepeatPow2 && (wrap.s == Wrap::ClampToBorder || wrap.t == Wrap::ClampToBorder)) {                      \
    const __m128i outI0 = outsideLevel(wrapX, i0), outI1 = outsideLevel(wrapX, _mm_add_epi32(i0, ones));        \
    const __m128i outJ0 = outsideLevel(wrapY, j0), outJ1 = outsideLevel(wrapY, _mm_add_epi32(j0, ones));        \
    const __m256i outLeft = _mm256_set_m128i(_mm_or_si128(outI0, outJ1), _mm_or_si128(outI0, outJ0));          \
    const __m256i outRight = _mm256_set_m128i(_mm_or_si128(outI1, outJ1), _mm_or_si128(outI1, outJ0));         \
    const __m256i borderColor = _mm256_set1_epi64x((long long)wrap.border);                                   \
    TEXEL_BORDER_SELECT(leftLow, outLeft, spreadLow);                                                         \
    TEXEL_BORDER_SELECT(leftHigh, outLeft, spreadHigh);                                                       \
    TEXEL_BORDER_SELECT(rightLow, outRight, spreadLow);                                                       \
    TEXEL_BORDER_SELECT(rightHigh, outRight, spreadHigh);                                                     \
  }                                                                                                           \
  const __m128 scale = _mm_set1_ps(32768.0f);                                                                 \
  const __m128i wa4 = _mm_cvttps_epi32(_mm_mul_ps(a, scale)), wb4 = _mm_cvttps_epi32(_mm_mul_ps(b, scale));     \
  const __m256i wa = _mm256_set_m128i(wa4, wa4);                                                              \
  const __m256i rows01 = TEXEL_LERP_Q15_256(leftLow, rightLow, _mm256_shuffle_epi8(wa, spreadLow));            \
  const __m256i rows23 = TEXEL_LERP_Q15_256(leftHigh, rightHigh, _mm256_shuffle_epi8(wa, spreadHigh));         \
  const __m128i sum01 = TEXEL_LERP_Q15_128(_mm256_castsi256_si128(rows01), _mm256_extracti128_si256(rows01, 1), \
                                           _mm_shuffle_epi8(wb4, _mm256_castsi256_si128(spreadLow)));          \
  const __m128i sum23 = TEXEL_LERP_Q15_128(_mm256_castsi256_si128(rows23), _mm256_extracti128_si256(rows23, 1), \
                                           _mm_shuffle_epi8(wb4, _mm256_castsi256_si128(spreadHigh)));         \
  /* lanes 0, 1 and 2, 3 as floats, each lane's vec4 in turn */                                               \
  TEXEL_STORE_LANES(TEXEL_Q15_TO_FLOAT(sum01), TEXEL_Q15_TO_FLOAT(sum23))                                      \
  return true;

// RepeatPow2: both axes GL_REPEAT on sides that are powers of two (QuadWrap::repeatPow2),
// compiled apart so that it pays nothing for the other modes; Red: an R8 texture without
// GL_CLAMP_TO_BORDER, whose red channel alone is filtered (a height map's case).
template <bool RepeatPow2, bool Red>
__attribute__((target("avx2"))) bool bilinearQuadAvx2W(const uint32_t* texels, int width, int height, const vec2 c[4],
                                                        unsigned lanes, vec4 out[4], const QuadWrap& wrap) {
  TEXEL_BILINEAR_QUAD
}

template <bool RepeatPow2, bool Red>
__attribute__((target("avx512f,avx512bw,avx512vl"))) bool bilinearQuadAvx512W(const uint32_t* texels, int width,
                                                                                int height, const vec2 c[4],
                                                                                unsigned lanes, vec4 out[4],
                                                                                const QuadWrap& wrap) {
  TEXEL_BILINEAR_QUAD
}

// The kernel compiled for the wrap case: Kernel<wrap.repeatPow2>(args..., wrap).
#define TEXEL_KERNEL_FOR(Kernel, wrap, ...) \
  return (wrap).repeatPow2 ? Kernel<true>(__VA_ARGS__, wrap) : Kernel<false>(__VA_ARGS__, wrap);

// The bilinear kernel for the wrap case and the format: Kernel<wrap.repeatPow2, red>.
#define TEXEL_BILINEAR_KERNEL_FOR(Kernel, ...)                                                                 \
  const bool red = channels == 1 && wrap.s != Wrap::ClampToBorder && wrap.t != Wrap::ClampToBorder;           \
  if (wrap.repeatPow2) return red ? Kernel<true, true>(__VA_ARGS__) : Kernel<true, false>(__VA_ARGS__);         \
  return red ? Kernel<false, true>(__VA_ARGS__) : Kernel<false, false>(__VA_ARGS__);

bool bilinearQuadAvx2(const uint32_t* texels, int width, int height, int channels, const QuadWrap& wrap,
                      const vec2 c[4], unsigned lanes, vec4 out[4]) {
  TEXEL_BILINEAR_KERNEL_FOR(bilinearQuadAvx2W, texels, width, height, c, lanes, out, wrap)
}

bool bilinearQuadAvx512(const uint32_t* texels, int width, int height, int channels, const QuadWrap& wrap,
                        const vec2 c[4], unsigned lanes, vec4 out[4]) {
  TEXEL_BILINEAR_KERNEL_FOR(bilinearQuadAvx512W, texels, width, height, c, lanes, out, wrap)
}

#undef TEXEL_BILINEAR_KERNEL_FOR
#undef TEXEL_BILINEAR_QUAD

// The texel pairs of rows 0 and 1 (l0, l1 on the lower level, u0, u1 on the upper, each
// 64-bit element a texel and its right-hand neighbour) as t00, t10, t01, t11 in the kernels'
// lane order: even dwords are the left texels, odd the right, and the shuffle leaves lanes
// 0 1 4 5 2 3 6 7.
#define TEXEL_SPLIT_TEXEL_PAIRS(l0, u0, l1, u1)                                                                 \
  {                                                                                                           \
    constexpr int evens = _MM_SHUFFLE(2, 0, 2, 0), odds = _MM_SHUFFLE(3, 1, 3, 1), order = _MM_SHUFFLE(3, 1, 2, 0); \
    t00 = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(l0, u0, evens)), order);             \
    t10 = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(l0, u0, odds)), order);              \
    t01 = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(l1, u1, evens)), order);             \
    t11 = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(l1, u1, odds)), order);              \
  }

// Both trilinear kernels' gather where each footprint's two texels of a row are neighbours in
// memory: row0, row1 (lanes 0-3 into the lower level, 4-7 into the upper) index t00 and t01,
// and one 64-bit element brings each with its right-hand neighbour, t10 and t11 — half the
// elements of four 32-bit gathers. Sets t00, t10, t01, t11 in the kernels' lane order.
#define TEXEL_GATHER_TEXEL_PAIRS(row0, row1)                                                                    \
  {                                                                                                           \
    const __m256i r0 = (row0), r1 = (row1);                                                                   \
    const auto* lowerPairs = reinterpret_cast<const long long*>(baseLower);                                   \
    const auto* upperPairs = reinterpret_cast<const long long*>(baseUpper);                                   \
    const __m256 l0 = _mm256_castsi256_ps(_mm256_i32gather_epi64(lowerPairs, _mm256_castsi256_si128(r0), 4));   \
    const __m256 u0 = _mm256_castsi256_ps(_mm256_i32gather_epi64(upperPairs, _mm256_extracti128_si256(r0, 1), 4)); \
    const __m256 l1 = _mm256_castsi256_ps(_mm256_i32gather_epi64(lowerPairs, _mm256_castsi256_si128(r1), 4));   \
    const __m256 u1 = _mm256_castsi256_ps(_mm256_i32gather_epi64(upperPairs, _mm256_extracti128_si256(r1, 1), 4)); \
    TEXEL_SPLIT_TEXEL_PAIRS(l0, u0, l1, u1)                                                                   \
  }

// TEXEL_GATHER_TEXEL_PAIRS's elements loaded one by one rather than gathered, as the AVX-512
// pair kernels load theirs (filter_rgba8_pair.cpp): the pair kernels' choice
// (kTexelPairsByLoads), where plane with GL_LINEAR took 1.05 times as long with the gathers
// and envmap with GL_LINEAR 1.07 times; the one-quad kernels keep them (bump was 1 % slower
// with loads in the 2D one, envmap no faster in the cube one).
#define TEXEL_LOAD_TEXEL_PAIRS(row0, row1)                                                                      \
  {                                                                                                           \
    alignas(32) int o[16];                                                                                    \
    _mm256_store_si256(reinterpret_cast<__m256i*>(o), (row0));                                                \
    _mm256_store_si256(reinterpret_cast<__m256i*>(o + 8), (row1));                                            \
    auto pairAt = [](const int* level, int offset) { /* scalars only: a lambda takes no target */            \
      long long both;                                                                                         \
      std::memcpy(&both, level + offset, sizeof both);                                                        \
      return both;                                                                                            \
    };                                                                                                        \
    const __m256 l0 = _mm256_castsi256_ps(_mm256_setr_epi64x(pairAt(baseLower, o[0]), pairAt(baseLower, o[1]),   \
                                                             pairAt(baseLower, o[2]), pairAt(baseLower, o[3])));  \
    const __m256 u0 = _mm256_castsi256_ps(_mm256_setr_epi64x(pairAt(baseUpper, o[4]), pairAt(baseUpper, o[5]),   \
                                                             pairAt(baseUpper, o[6]), pairAt(baseUpper, o[7])));  \
    const __m256 l1 = _mm256_castsi256_ps(_mm256_setr_epi64x(pairAt(baseLower, o[8]), pairAt(baseLower, o[9]),   \
                                                             pairAt(baseLower, o[10]), pairAt(baseLower, o[11]))); \
    const __m256 u1 = _mm256_castsi256_ps(_mm256_setr_epi64x(pairAt(baseUpper, o[12]), pairAt(baseUpper, o[13]), \
                                                             pairAt(baseUpper, o[14]), pairAt(baseUpper, o[15]))); \
    TEXEL_SPLIT_TEXEL_PAIRS(l0, u0, l1, u1)                                                                   \
  }

// Both trilinear kernels' texels t00, t10, t01, t11 (lanes 0-3 the quad's lanes on the lower
// level, 4-7 on the upper) in Q15 on 16-bit lanes: q00Low holds t00's footprints 0, 1 of each
// level (the register's halves), q00High its footprints 2, 3, and so on.
#define TEXEL_TRILINEAR_Q15_TEXELS                                                                              \
  const __m256i spreadLow = TEXEL_SPREAD_LOW, spreadHigh = TEXEL_SPREAD_HIGH;                                  \
  __m256i q00Low = TEXEL_Q15_LOW(t00), q00High = TEXEL_Q15_HIGH(t00);                                          \
  __m256i q10Low = TEXEL_Q15_LOW(t10), q10High = TEXEL_Q15_HIGH(t10);                                          \
  __m256i q01Low = TEXEL_Q15_LOW(t01), q01High = TEXEL_Q15_HIGH(t01);                                          \
  __m256i q11Low = TEXEL_Q15_LOW(t11), q11High = TEXEL_Q15_HIGH(t11);

// Eq. 8.11 in Q15 on the eight footprints of a 256-bit kernel: from their fractions a, b and
// Q15 texels (TEXEL_TRILINEAR_Q15_TEXELS), sumLow (each half's footprints 0, 1) and sumHigh
// (footprints 2, 3), four 16-bit channels each.
#define TEXEL_FILTER_Q15_SUMS                                                                                 \
  const __m256 scale = _mm256_set1_ps(32768.0f);                                                              \
  const __m256i wa = _mm256_cvttps_epi32(_mm256_mul_ps(a, scale));                                            \
  const __m256i wb = _mm256_cvttps_epi32(_mm256_mul_ps(b, scale));                                            \
  const __m256i faLow = _mm256_shuffle_epi8(wa, spreadLow), faHigh = _mm256_shuffle_epi8(wa, spreadHigh);     \
  const __m256i sumLow = TEXEL_LERP_Q15_256(TEXEL_LERP_Q15_256(q00Low, q10Low, faLow),                        \
                                            TEXEL_LERP_Q15_256(q01Low, q11Low, faLow),                        \
                                            _mm256_shuffle_epi8(wb, spreadLow));                              \
  const __m256i sumHigh = TEXEL_LERP_Q15_256(TEXEL_LERP_Q15_256(q00High, q10High, faHigh),                    \
                                             TEXEL_LERP_Q15_256(q01High, q11High, faHigh),                    \
                                             _mm256_shuffle_epi8(wb, spreadHigh));

// The second half of both trilinear kernels: from the eight footprints' fractions a, b, their
// Q15 texels (TEXEL_TRILINEAR_Q15_TEXELS) and the blend weights wLower, wUpper of each lane,
// the filtered colours in out[lane].
#define TEXEL_TRILINEAR_FILTER_AND_BLEND                                                                        \
  TEXEL_FILTER_Q15_SUMS                                                                                       \
  /* as floats, each lane's vec4 in turn; eq. 8.13's blend, as sample.cpp writes it: */                       \
  /* (1 - w) lower + w upper, lanes 0, 1 in one register and 2, 3 in the other */                             \
  const __m256 lower01 = TEXEL_Q15_TO_FLOAT(_mm256_castsi256_si128(sumLow));                                 \
  const __m256 upper01 = TEXEL_Q15_TO_FLOAT(_mm256_extracti128_si256(sumLow, 1));                             \
  const __m256 lower23 = TEXEL_Q15_TO_FLOAT(_mm256_castsi256_si128(sumHigh));                                 \
  const __m256 upper23 = TEXEL_Q15_TO_FLOAT(_mm256_extracti128_si256(sumHigh, 1));                            \
  /* lane l's weight in the four floats of its vec4 */                                                         \
  const __m256i pair01 = _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1);                                            \
  const __m256i pair23 = _mm256_setr_epi32(2, 2, 2, 2, 3, 3, 3, 3);                                            \
  const __m256 weightL = _mm256_castps128_ps256(wLower), weightU = _mm256_castps128_ps256(wUpper);            \
  const __m256 blendedLow = _mm256_add_ps(_mm256_mul_ps(_mm256_permutevar8x32_ps(weightL, pair01), lower01),   \
                                          _mm256_mul_ps(_mm256_permutevar8x32_ps(weightU, pair01), upper01));  \
  const __m256 blendedHigh = _mm256_add_ps(_mm256_mul_ps(_mm256_permutevar8x32_ps(weightL, pair23), lower23),  \
                                           _mm256_mul_ps(_mm256_permutevar8x32_ps(weightU, pair23), upper23)); \
  TEXEL_STORE_LANES(blendedLow, blendedHigh)                                                                  \
  return true;

// The front half of the two-level kernels (trilinearQuad, bilinearQuadPair): from the
// coordinates cx, cy (lanes 0-3 on `lower`, 4-7 on `upper`) and the lanes running8 that run
// (bits 0-7), the footprints' fractions a, b and their Q15 texels (TEXEL_TRILINEAR_Q15_TEXELS),
// the border colour put in for GL_CLAMP_TO_BORDER; returns false where a running lane is out
// of range.
#define TEXEL_TWO_LEVEL_FOOTPRINTS                                                                            \
  const float wl = float(lower.width), wu = float(upper.width), hl = float(lower.height), hu = float(upper.height); \
  const __m256 half = _mm256_set1_ps(0.5f);                                                                   \
  const __m256 x0 = _mm256_sub_ps(_mm256_mul_ps(cx, _mm256_setr_ps(wl, wl, wl, wl, wu, wu, wu, wu)), half);   \
  const __m256 y0 = _mm256_sub_ps(_mm256_mul_ps(cy, _mm256_setr_ps(hl, hl, hl, hl, hu, hu, hu, hu)), half);   \
  /* floorToInt's range, |x| < 2^30 (false for NaN), or the remainder's, on every lane that runs, on */       \
  /* both levels; the lanes that do not run and lie outside it are moved to 0 */                              \
  const WrapAxis8 wrapX = RepeatPow2 ? repeatPow2Axis8(lower.width, upper.width)                              \
                                     : wrapAxis8(wrap.s, lower.width, upper.width);                           \
  const WrapAxis8 wrapY = RepeatPow2 ? repeatPow2Axis8(lower.height, upper.height)                            \
                                     : wrapAxis8(wrap.t, lower.height, upper.height);                         \
  const bool remainders = wrapX.remainder || wrapY.remainder;                                                 \
  const __m256 absMask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));                                  \
  const __m256 range = _mm256_set1_ps(remainders ? kRemainderRange : 1073741824.0f);                          \
  const __m256 inside = _mm256_and_ps(_mm256_cmp_ps(_mm256_and_ps(x0, absMask), range, _CMP_LT_OQ),           \
                                      _mm256_cmp_ps(_mm256_and_ps(y0, absMask), range, _CMP_LT_OQ));          \
  if ((unsigned(_mm256_movemask_ps(inside)) & running8) != running8) return false;                            \
  const __m256 x = RepeatPow2 ? x0 : _mm256_and_ps(x0, inside), y = RepeatPow2 ? y0 : _mm256_and_ps(y0, inside); \
  /* floor: truncate, then step down where that went up */                                                    \
  const __m256i tx = _mm256_cvttps_epi32(x), ty = _mm256_cvttps_epi32(y);                                     \
  const __m256i i0 = _mm256_add_epi32(tx, _mm256_castps_si256(_mm256_cmp_ps(x, _mm256_cvtepi32_ps(tx), _CMP_LT_OQ))); \
  const __m256i j0 = _mm256_add_epi32(ty, _mm256_castps_si256(_mm256_cmp_ps(y, _mm256_cvtepi32_ps(ty), _CMP_LT_OQ))); \
  /* fracOf: x - floor(x) where it lies in [0, 1), else 0 */                                                  \
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();                                        \
  __m256 a = _mm256_sub_ps(x, _mm256_cvtepi32_ps(i0)), b = _mm256_sub_ps(y, _mm256_cvtepi32_ps(j0));          \
  a = _mm256_and_ps(a, _mm256_and_ps(_mm256_cmp_ps(a, zero, _CMP_GE_OQ), _mm256_cmp_ps(a, one, _CMP_LT_OQ))); \
  b = _mm256_and_ps(b, _mm256_and_ps(_mm256_cmp_ps(b, zero, _CMP_GE_OQ), _mm256_cmp_ps(b, one, _CMP_LT_OQ))); \
  /* the wrapped texel coordinates on each level (table 8.20); then the four texels of each footprint */      \
  const __m256i ones = _mm256_set1_epi32(1);                                                                  \
  const __m256i ia = wrapTexels(wrapX, i0), ib = wrapTexels(wrapX, _mm256_add_epi32(i0, ones));               \
  /* the rows' first texels: j * width, a shift where the widths are powers of two */                         \
  const __m256i widthShift = halves(__builtin_ctz(unsigned(lower.width)), __builtin_ctz(unsigned(upper.width))); \
  const __m256i ja = wrapTexels(wrapY, j0), jb = wrapTexels(wrapY, _mm256_add_epi32(j0, ones));               \
  const __m256i ra = RepeatPow2 ? _mm256_sllv_epi32(ja, widthShift) : _mm256_mullo_epi32(ja, wrapX.n);        \
  const __m256i rb = RepeatPow2 ? _mm256_sllv_epi32(jb, widthShift) : _mm256_mullo_epi32(jb, wrapX.n);        \
  const int* baseLower = reinterpret_cast<const int*>(lower.texels);                                          \
  const int* baseUpper = reinterpret_cast<const int*>(upper.texels);                                          \
  __m256i t00, t10, t01, t11; /* the lower level's texels in lanes 0-3, the upper's in 4-7 */                 \
  if (unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(ib, _mm256_add_epi32(ia, ones))))) == 0xffu) { \
    /* every lane's (i0, j) and (i0 + 1, j) are neighbours in memory */                                       \
    if constexpr (kTexelPairsByLoads) {                                                                      \
      TEXEL_LOAD_TEXEL_PAIRS(_mm256_add_epi32(ra, ia), _mm256_add_epi32(rb, ia))                              \
    } else {                                                                                                  \
      TEXEL_GATHER_TEXEL_PAIRS(_mm256_add_epi32(ra, ia), _mm256_add_epi32(rb, ia))                            \
    }                                                                                                         \
  } else {                                                                                                    \
    __m256i t[4];                                                                                             \
    const __m256i index[4] = {_mm256_add_epi32(ra, ia), _mm256_add_epi32(ra, ib), _mm256_add_epi32(rb, ia),   \
                              _mm256_add_epi32(rb, ib)};                                                      \
    for (int n = 0; n < 4; ++n)                                                                               \
      t[n] = _mm256_set_m128i(_mm_i32gather_epi32(baseUpper, _mm256_extracti128_si256(index[n], 1), 4),       \
                              _mm_i32gather_epi32(baseLower, _mm256_castsi256_si128(index[n]), 4));           \
    t00 = t[0], t10 = t[1], t01 = t[2], t11 = t[3];                                                           \
  }                                                                                                           \
  TEXEL_TRILINEAR_Q15_TEXELS                                                                                  \
  if (!RepeatPow2 && (wrap.s == Wrap::ClampToBorder || wrap.t == Wrap::ClampToBorder)) {                      \
    /* GL_CLAMP_TO_BORDER: a texel outside its level (i or j outside [0, n)) is the border colour */          \
    const __m256i outI0 = outsideLevel(wrapX, i0), outI1 = outsideLevel(wrapX, _mm256_add_epi32(i0, ones));   \
    const __m256i outJ0 = outsideLevel(wrapY, j0), outJ1 = outsideLevel(wrapY, _mm256_add_epi32(j0, ones));   \
    const __m256i out00 = _mm256_or_si256(outI0, outJ0), out10 = _mm256_or_si256(outI1, outJ0);               \
    const __m256i out01 = _mm256_or_si256(outI0, outJ1), out11 = _mm256_or_si256(outI1, outJ1);               \
    const __m256i borderColor = _mm256_set1_epi64x((long long)wrap.border);                                   \
    TEXEL_BORDER_SELECT(q00Low, out00, spreadLow);                                                            \
    TEXEL_BORDER_SELECT(q00High, out00, spreadHigh);                                                          \
    TEXEL_BORDER_SELECT(q10Low, out10, spreadLow);                                                            \
    TEXEL_BORDER_SELECT(q10High, out10, spreadHigh);                                                          \
    TEXEL_BORDER_SELECT(q01Low, out01, spreadLow);                                                            \
    TEXEL_BORDER_SELECT(q01High, out01, spreadHigh);                                                          \
    TEXEL_BORDER_SELECT(q11Low, out11, spreadLow);                                                            \
    TEXEL_BORDER_SELECT(q11High, out11, spreadHigh);                                                          \
  }

// The body of trilinearQuad for both AVX targets: lanes 0-3 of each 256-bit register are
// the quad's lanes on the lower level, lanes 4-7 the same lanes on the upper.
#define TEXEL_TRILINEAR_QUAD                                                                                  \
  const __m128 cx4 = _mm_setr_ps(c[0].x, c[1].x, c[2].x, c[3].x), cy4 = _mm_setr_ps(c[0].y, c[1].y, c[2].y, c[3].y); \
  const __m256 cx = _mm256_set_m128(cx4, cx4), cy = _mm256_set_m128(cy4, cy4);                                \
  const unsigned running8 = (lanes & 0xfu) | (lanes & 0xfu) << 4;                                             \
  constexpr bool kTexelPairsByLoads = false;                                                                  \
  TEXEL_TWO_LEVEL_FOOTPRINTS                                                                                  \
  const __m128 wLower = _mm_set1_ps(1.0f - weight), wUpper = _mm_set1_ps(weight);                             \
  TEXEL_TRILINEAR_FILTER_AND_BLEND

template <bool RepeatPow2>
__attribute__((target("avx2"))) bool trilinearQuadAvx2W(LevelRgba8 lower, LevelRgba8 upper, float weight,
                                                         const vec2 c[4], unsigned lanes, vec4 out[4],
                                                         const QuadWrap& wrap) {
  TEXEL_TRILINEAR_QUAD
}

template <bool RepeatPow2>
__attribute__((target("avx512f,avx512bw,avx512vl"))) bool trilinearQuadAvx512W(LevelRgba8 lower, LevelRgba8 upper,
                                                                                 float weight, const vec2 c[4],
                                                                                 unsigned lanes, vec4 out[4],
                                                                                 const QuadWrap& wrap) {
  TEXEL_TRILINEAR_QUAD
}

bool trilinearQuadAvx2(LevelRgba8 lower, LevelRgba8 upper, const QuadWrap& wrap, float weight, const vec2 c[4],
                       unsigned lanes, vec4 out[4]) {
  TEXEL_KERNEL_FOR(trilinearQuadAvx2W, wrap, lower, upper, weight, c, lanes, out)
}

bool trilinearQuadAvx512(LevelRgba8 lower, LevelRgba8 upper, const QuadWrap& wrap, float weight, const vec2 c[4],
                         unsigned lanes, vec4 out[4]) {
  TEXEL_KERNEL_FOR(trilinearQuadAvx512W, wrap, lower, upper, weight, c, lanes, out)
}

// The second half of the kernels of two quads on one level each (bilinearQuadPair,
// bilinearQuadPairCube): the eight footprints filtered as TEXEL_TRILINEAR_FILTER_AND_BLEND
// filters each level, without the blend: quad 0's lanes from the registers' low halves, quad
// 1's from the high, written to pairOut[0..3] and pairOut[4..7] for the lanes of pairLanes.
#define TEXEL_FILTER_AND_STORE_PAIR                                                                           \
  TEXEL_FILTER_Q15_SUMS                                                                                       \
  if (const unsigned lanes = pairLanes & 0xfu) {                                                              \
    vec4* const out = pairOut;                                                                                \
    TEXEL_STORE_LANES(TEXEL_Q15_TO_FLOAT(_mm256_castsi256_si128(sumLow)),                                     \
                      TEXEL_Q15_TO_FLOAT(_mm256_castsi256_si128(sumHigh)))                                    \
  }                                                                                                           \
  if (const unsigned lanes = pairLanes >> 4) {                                                                \
    vec4* const out = pairOut + 4;                                                                            \
    TEXEL_STORE_LANES(TEXEL_Q15_TO_FLOAT(_mm256_extracti128_si256(sumLow, 1)),                                \
                      TEXEL_Q15_TO_FLOAT(_mm256_extracti128_si256(sumHigh, 1)))                               \
  }                                                                                                           \
  return true;

// A quad's coordinates c[0 .. 3] as four x and four y lanes, sixteen bytes to a load: the
// shader has just stored them so (QuadFragment::inLanes), and a load that spans two stores
// waits for both to reach the cache instead of taking their data (the compiler made the pair's
// eight coordinates two 32-byte loads, which made plane with GL_LINEAR 1.1 times as slow).
[[gnu::always_inline]] inline void quadCoordinates(const vec2 c[4], __m128& x, __m128& y) {
  const __m128 c01 = _mm_loadu_ps(&c[0].x), c23 = _mm_loadu_ps(&c[2].x);  // x0 y0 x1 y1, x2 y2 x3 y3
  x = _mm_shuffle_ps(c01, c23, _MM_SHUFFLE(2, 0, 2, 0));
  y = _mm_shuffle_ps(c01, c23, _MM_SHUFFLE(3, 1, 3, 1));
}

// The body of bilinearQuadPair for both AVX targets: lanes 0-3 quad 0's on level quad0, 4-7
// quad 1's on quad1, each with its own coordinates.
#define TEXEL_BILINEAR_QUAD_PAIR                                                                              \
  const LevelRgba8 lower{quad0->texels.data(), quad0->width, quad0->height},                                  \
      upper{quad1->texels.data(), quad1->width, quad1->height};                                               \
  __m128 cx0, cy0, cx1, cy1;                                                                                  \
  quadCoordinates(c, cx0, cy0);                                                                               \
  quadCoordinates(c + 4, cx1, cy1);                                                                           \
  const __m256 cx = _mm256_set_m128(cx1, cx0), cy = _mm256_set_m128(cy1, cy0);                                \
  const unsigned running8 = pairLanes & 0xffu;                                                                \
  constexpr bool kTexelPairsByLoads = true;                                                                   \
  TEXEL_TWO_LEVEL_FOOTPRINTS                                                                                  \
  TEXEL_FILTER_AND_STORE_PAIR

template <bool RepeatPow2>
__attribute__((target("avx2"))) bool bilinearQuadPairAvx2W(const TextureLevel* quad0, const TextureLevel* quad1,
                                                            const vec2 c[8], unsigned pairLanes, vec4 pairOut[8],
                                                            const QuadWrap& wrap) {
  TEXEL_BILINEAR_QUAD_PAIR
}

template <bool RepeatPow2>
__attribute__((target("avx512f,avx512bw,avx512vl"))) bool bilinearQuadPairAvx512W(const TextureLevel* quad0,
                                                                                   const TextureLevel* quad1,
                                                                                   const vec2 c[8], unsigned pairLanes,
                                                                                   vec4 pairOut[8],
                                                                                   const QuadWrap& wrap) {
  TEXEL_BILINEAR_QUAD_PAIR
}

bool bilinearQuadPairAvx2(const TextureLevel* quad0, const TextureLevel* quad1, const QuadWrap& wrap, const vec2 c[8],
                          unsigned lanes, vec4 out[8]) {
  TEXEL_KERNEL_FOR(bilinearQuadPairAvx2W, wrap, quad0, quad1, c, lanes, out)
}

bool bilinearQuadPairAvx512(const TextureLevel* quad0, const TextureLevel* quad1, const QuadWrap& wrap,
                            const vec2 c[8], unsigned lanes, vec4 out[8]) {
  TEXEL_KERNEL_FOR(bilinearQuadPairAvx512W, wrap, quad0, quad1, c, lanes, out)
}

#undef TEXEL_BILINEAR_QUAD_PAIR
#undef TEXEL_TRILINEAR_QUAD
#undef TEXEL_KERNEL_FOR

// The front half of the cube kernels of two levels or two quads (trilinearQuadCube,
// bilinearQuadPairCube): from each lane's face coordinates s8, t8 and face face8 (lanes 0-3 on
// `lower`, 4-7 on `upper`) and the lanes running8 that run, the footprints' fractions a, b and
// their Q15 texels (TEXEL_TRILINEAR_Q15_TEXELS); a lane's texel (i, j) on its face is texel
// (face n + j) n + i of its level (sample.cpp's filterCubeLevel, inside the face). Returns false
// where a running lane's footprint crosses its face's edge or is out of floorToInt's range.
#define TEXEL_CUBE_FOOTPRINTS                                                                                 \
  const float nl = float(lower.size), nu = float(upper.size);                                                 \
  const __m256 n = _mm256_setr_ps(nl, nl, nl, nl, nu, nu, nu, nu);                                            \
  const __m256 half = _mm256_set1_ps(0.5f);                                                                   \
  const __m256 x = _mm256_sub_ps(_mm256_mul_ps(s8, n), half), y = _mm256_sub_ps(_mm256_mul_ps(t8, n), half);  \
  /* floorToInt's range, |x| < 2^30 (false for NaN), on every lane that runs */                               \
  const __m256 absMask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));                                  \
  const __m256 range = _mm256_set1_ps(1073741824.0f);                                                         \
  const int inRange = _mm256_movemask_ps(_mm256_and_ps(_mm256_cmp_ps(_mm256_and_ps(x, absMask), range, _CMP_LT_OQ), \
                                                       _mm256_cmp_ps(_mm256_and_ps(y, absMask), range, _CMP_LT_OQ))); \
  if ((unsigned(inRange) & running8) != running8) return false;                                               \
  const __m256i tx = _mm256_cvttps_epi32(x), ty = _mm256_cvttps_epi32(y);                                     \
  const __m256i i0 = _mm256_add_epi32(tx, _mm256_castps_si256(_mm256_cmp_ps(x, _mm256_cvtepi32_ps(tx), _CMP_LT_OQ))); \
  const __m256i j0 = _mm256_add_epi32(ty, _mm256_castps_si256(_mm256_cmp_ps(y, _mm256_cvtepi32_ps(ty), _CMP_LT_OQ))); \
  /* inside the face: 0 <= i0, j0 and i0 + 1, j0 + 1 < n */                                                   \
  const __m256i ni = _mm256_setr_epi32(lower.size, lower.size, lower.size, lower.size, upper.size, upper.size, \
                                       upper.size, upper.size);                                               \
  const __m256i last = _mm256_sub_epi32(ni, _mm256_set1_epi32(1)), origin = _mm256_setzero_si256();           \
  const __m256i outside = _mm256_or_si256(_mm256_or_si256(_mm256_cmpgt_epi32(origin, i0), _mm256_cmpgt_epi32(origin, j0)), \
                                          _mm256_or_si256(_mm256_cmpgt_epi32(_mm256_add_epi32(i0, _mm256_set1_epi32(1)), last), \
                                                          _mm256_cmpgt_epi32(_mm256_add_epi32(j0, _mm256_set1_epi32(1)), last))); \
  if (unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(outside))) & running8) return false;                    \
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();                                        \
  __m256 a = _mm256_sub_ps(x, _mm256_cvtepi32_ps(i0)), b = _mm256_sub_ps(y, _mm256_cvtepi32_ps(j0));          \
  a = _mm256_and_ps(a, _mm256_and_ps(_mm256_cmp_ps(a, zero, _CMP_GE_OQ), _mm256_cmp_ps(a, one, _CMP_LT_OQ))); \
  b = _mm256_and_ps(b, _mm256_and_ps(_mm256_cmp_ps(b, zero, _CMP_GE_OQ), _mm256_cmp_ps(b, one, _CMP_LT_OQ))); \
  const __m256i row = _mm256_add_epi32(_mm256_mullo_epi32(face8, ni), j0);                                    \
  const __m256i index00 = _mm256_add_epi32(_mm256_mullo_epi32(row, ni), i0);                                  \
  const int* baseLower = reinterpret_cast<const int*>(lower.texels);                                          \
  const int* baseUpper = reinterpret_cast<const int*>(upper.texels);                                          \
  /* inside the face, (i0, j) and (i0 + 1, j) are neighbours in memory; lanes that do not run */              \
  /* read texels 0 and 1 */                                                                                   \
  const __m256i running = _mm256_cmpgt_epi32(                                                                 \
      _mm256_and_si256(_mm256_set1_epi32(int(running8)), _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128)),     \
      _mm256_setzero_si256());                                                                                \
  __m256i t00, t10, t01, t11;                                                                                 \
  if constexpr (kTexelPairsByLoads) {                                                                         \
    TEXEL_LOAD_TEXEL_PAIRS(_mm256_and_si256(index00, running),                                                \
                           _mm256_and_si256(_mm256_add_epi32(index00, ni), running))                          \
  } else {                                                                                                    \
    TEXEL_GATHER_TEXEL_PAIRS(_mm256_and_si256(index00, running),                                              \
                             _mm256_and_si256(_mm256_add_epi32(index00, ni), running))                        \
  }                                                                                                           \
  TEXEL_TRILINEAR_Q15_TEXELS

// The body of trilinearQuadCube for both AVX targets: lanes 0-3 are the quad's lanes on the
// lower level, 4-7 on the upper.
#define TEXEL_TRILINEAR_QUAD_CUBE                                                                             \
  const __m128 s4 = _mm_loadu_ps(s), t4 = _mm_loadu_ps(t);                                                    \
  const __m256 s8 = _mm256_set_m128(s4, s4), t8 = _mm256_set_m128(t4, t4);                                    \
  const __m128i f4 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(face));                                 \
  const __m256i face8 = _mm256_set_m128i(f4, f4);                                                             \
  const unsigned running8 = (lanes & 0xfu) | (lanes & 0xfu) << 4;                                             \
  constexpr bool kTexelPairsByLoads = false;                                                                  \
  TEXEL_CUBE_FOOTPRINTS                                                                                       \
  const __m128 wUpper = _mm_loadu_ps(weight), wLower = _mm_sub_ps(_mm_set1_ps(1.0f), wUpper);                 \
  TEXEL_TRILINEAR_FILTER_AND_BLEND

__attribute__((target("avx2"))) bool trilinearQuadCubeAvx2(CubeLevelRgba8 lower, CubeLevelRgba8 upper, const int face[4],
                                                           const float s[4], const float t[4], const float weight[4],
                                                           unsigned lanes, vec4 out[4]) {
  TEXEL_TRILINEAR_QUAD_CUBE
}

__attribute__((target("avx512f,avx512bw,avx512vl"))) bool trilinearQuadCubeAvx512(
    CubeLevelRgba8 lower, CubeLevelRgba8 upper, const int face[4], const float s[4], const float t[4],
    const float weight[4], unsigned lanes, vec4 out[4]) {
  TEXEL_TRILINEAR_QUAD_CUBE
}

// A kernel of two cube quads, Name##Avx2 and Name##Avx512, with Body (a macro) as both bodies.
#define TEXEL_PAIR_CUBE_KERNELS(Name, Body)                                                                   \
  __attribute__((target("avx2"))) bool Name##Avx2(const CubeLevelRgba8 levels[2], const CubeQuadLanes quads[2], \
                                                  unsigned pairLanes, vec4* pairOut) {                        \
    Body                                                                                                      \
  }                                                                                                           \
  __attribute__((target("avx512f,avx512bw,avx512vl"))) bool Name##Avx512(                                     \
      const CubeLevelRgba8 levels[2], const CubeQuadLanes quads[2], unsigned pairLanes, vec4* pairOut) {      \
    Body                                                                                                      \
  }

// The body of bilinearQuadPairCube for both AVX targets: lanes 0-3 are quad 0's lanes on
// levels[0], 4-7 quad 1's on levels[1], each lane on its own face, filtered as
// TEXEL_TRILINEAR_QUAD_CUBE filters each level (the same operations), without the blend.
#define TEXEL_BILINEAR_QUAD_PAIR_CUBE                                                                         \
  const __m256 s8 = _mm256_set_m128(_mm_loadu_ps(quads[1].s), _mm_loadu_ps(quads[0].s));                      \
  const __m256 t8 = _mm256_set_m128(_mm_loadu_ps(quads[1].t), _mm_loadu_ps(quads[0].t));                      \
  const __m256i face8 = _mm256_set_m128i(_mm_loadu_si128(reinterpret_cast<const __m128i*>(quads[1].face)),    \
                                         _mm_loadu_si128(reinterpret_cast<const __m128i*>(quads[0].face)));   \
  const CubeLevelRgba8 lower = levels[0], upper = levels[1];                                                  \
  const unsigned running8 = pairLanes;                                                                        \
  constexpr bool kTexelPairsByLoads = true;                                                                   \
  TEXEL_CUBE_FOOTPRINTS                                                                                       \
  TEXEL_FILTER_AND_STORE_PAIR

TEXEL_PAIR_CUBE_KERNELS(bilinearQuadPairCube, TEXEL_BILINEAR_QUAD_PAIR_CUBE)

#undef TEXEL_BILINEAR_QUAD_PAIR_CUBE
#undef TEXEL_FILTER_AND_STORE_PAIR

// The body of nearestQuadPairCube for both AVX targets: lanes 0-3 quad 0's on levels[0], 4-7
// quad 1's on levels[1]; each lane's texel (floor(s n), floor(t n)) of its face, as sample.cpp's
// filterCubeLevel takes it inside the face, decoded as decodeRgba8 decodes it.
#define TEXEL_NEAREST_QUAD_PAIR_CUBE                                                                          \
  const __m256 s8 = _mm256_set_m128(_mm_loadu_ps(quads[1].s), _mm_loadu_ps(quads[0].s));                      \
  const __m256 t8 = _mm256_set_m128(_mm_loadu_ps(quads[1].t), _mm_loadu_ps(quads[0].t));                      \
  const int n0 = levels[0].size, n1 = levels[1].size;                                                         \
  const __m256 n = _mm256_setr_ps(float(n0), float(n0), float(n0), float(n0), float(n1), float(n1), float(n1), \
                                  float(n1));                                                                 \
  const __m256 u = _mm256_mul_ps(s8, n), v = _mm256_mul_ps(t8, n);                                            \
  /* floorToInt's range, |u| < 2^30 (false for NaN), on every lane that runs */                               \
  const __m256 absMask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));                                  \
  const __m256 range = _mm256_set1_ps(1073741824.0f);                                                         \
  const int inRange = _mm256_movemask_ps(_mm256_and_ps(_mm256_cmp_ps(_mm256_and_ps(u, absMask), range, _CMP_LT_OQ), \
                                                       _mm256_cmp_ps(_mm256_and_ps(v, absMask), range, _CMP_LT_OQ))); \
  if ((unsigned(inRange) & pairLanes) != pairLanes) return false;                                             \
  const __m256i tu = _mm256_cvttps_epi32(u), tv = _mm256_cvttps_epi32(v);                                     \
  const __m256i i = _mm256_add_epi32(tu, _mm256_castps_si256(_mm256_cmp_ps(u, _mm256_cvtepi32_ps(tu), _CMP_LT_OQ))); \
  const __m256i j = _mm256_add_epi32(tv, _mm256_castps_si256(_mm256_cmp_ps(v, _mm256_cvtepi32_ps(tv), _CMP_LT_OQ))); \
  /* inside the face: 0 <= i, j < n (else the seam rule, lane by lane) */                                     \
  const __m256i ni = _mm256_setr_epi32(n0, n0, n0, n0, n1, n1, n1, n1);                                       \
  const __m256i last = _mm256_sub_epi32(ni, _mm256_set1_epi32(1)), origin = _mm256_setzero_si256();           \
  const __m256i outside = _mm256_or_si256(_mm256_or_si256(_mm256_cmpgt_epi32(origin, i), _mm256_cmpgt_epi32(origin, j)), \
                                          _mm256_or_si256(_mm256_cmpgt_epi32(i, last), _mm256_cmpgt_epi32(j, last))); \
  if (unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(outside))) & pairLanes) return false;                   \
  const __m256i face8 = _mm256_set_m128i(_mm_loadu_si128(reinterpret_cast<const __m128i*>(quads[1].face)),    \
                                         _mm_loadu_si128(reinterpret_cast<const __m128i*>(quads[0].face)));   \
  alignas(32) uint32_t index[8];                                                                              \
  _mm256_store_si256(reinterpret_cast<__m256i*>(index),                                                       \
                     _mm256_add_epi32(_mm256_mullo_epi32(_mm256_add_epi32(_mm256_mullo_epi32(face8, ni), j), ni), i)); \
  /* each running lane's texel, loaded on its own (lanes that do not run: 0); two lanes' bytes */             \
  /* at a time widened to floats, in decodeRgba8's c * (1 / 255) */                                           \
  const __m256 unorm = _mm256_set1_ps(1.0f / 255.0f);                                                         \
  for (int k = 0; k < 8; k += 2) {                                                                            \
    const unsigned two = (pairLanes >> k) & 3u;                                                               \
    if (!two) continue;                                                                                       \
    const uint32_t* level = k < 4 ? levels[0].texels : levels[1].texels;                                      \
    const __m128i texels = _mm_setr_epi32(int(two & 1u ? level[index[k]] : 0u),                               \
                                          int(two & 2u ? level[index[k + 1]] : 0u), 0, 0);                    \
    const __m256 rgba = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(texels)), unorm);               \
    if (two == 3u) {                                                                                          \
      _mm256_storeu_ps(&pairOut[k].x, rgba);                                                                  \
    } else {                                                                                                  \
      const int lane = two == 1u ? k : k + 1;                                                                 \
      _mm_storeu_ps(&pairOut[lane].x, two == 1u ? _mm256_castps256_ps128(rgba) : _mm256_extractf128_ps(rgba, 1)); \
    }                                                                                                         \
  }                                                                                                           \
  return true;

TEXEL_PAIR_CUBE_KERNELS(nearestQuadPairCube, TEXEL_NEAREST_QUAD_PAIR_CUBE)

#undef TEXEL_NEAREST_QUAD_PAIR_CUBE
#undef TEXEL_PAIR_CUBE_KERNELS

#undef TEXEL_TRILINEAR_QUAD_CUBE
#undef TEXEL_CUBE_FOOTPRINTS
#undef TEXEL_TRILINEAR_FILTER_AND_BLEND
#undef TEXEL_FILTER_Q15_SUMS
#undef TEXEL_TRILINEAR_Q15_TEXELS
#undef TEXEL_BORDER_SELECT
#undef TEXEL_GATHER_TEXEL_PAIRS
#undef TEXEL_LOAD_TEXEL_PAIRS
#undef TEXEL_SPLIT_TEXEL_PAIRS
#undef TEXEL_STORE_LANES
#undef TEXEL_SPREAD_LOW
#undef TEXEL_SPREAD_HIGH
#undef TEXEL_Q15_TO_FLOAT
#undef TEXEL_Q15_HIGH
#undef TEXEL_Q15_LOW
#undef TEXEL_LERP_Q15_256
#undef TEXEL_LERP_Q15_128

#else

bool bilinearQuadAvx2(const uint32_t*, int, int, int, const QuadWrap&, const vec2*, unsigned, vec4*) { return false; }
bool bilinearQuadAvx512(const uint32_t*, int, int, int, const QuadWrap&, const vec2*, unsigned, vec4*) { return false; }
bool trilinearQuadAvx2(LevelRgba8, LevelRgba8, const QuadWrap&, float, const vec2*, unsigned, vec4*) { return false; }
bool trilinearQuadAvx512(LevelRgba8, LevelRgba8, const QuadWrap&, float, const vec2*, unsigned, vec4*) { return false; }
bool trilinearQuadCubeAvx2(CubeLevelRgba8, CubeLevelRgba8, const int*, const float*, const float*, const float*,
                           unsigned, vec4*) {
  return false;
}
bool trilinearQuadCubeAvx512(CubeLevelRgba8, CubeLevelRgba8, const int*, const float*, const float*, const float*,
                             unsigned, vec4*) {
  return false;
}

bool bilinearQuadPairCubeAvx2(const CubeLevelRgba8*, const CubeQuadLanes*, unsigned, vec4*) { return false; }
bool nearestQuadPairCubeAvx2(const CubeLevelRgba8*, const CubeQuadLanes*, unsigned, vec4*) { return false; }
bool nearestQuadPairCubeAvx512(const CubeLevelRgba8*, const CubeQuadLanes*, unsigned, vec4*) { return false; }
bool bilinearQuadPairAvx2(const TextureLevel*, const TextureLevel*, const QuadWrap&, const vec2*, unsigned, vec4*) {
  return false;
}
bool bilinearQuadPairAvx512(const TextureLevel*, const TextureLevel*, const QuadWrap&, const vec2*, unsigned, vec4*) {
  return false;
}
bool bilinearQuadPairCubeAvx512(const CubeLevelRgba8*, const CubeQuadLanes*, unsigned, vec4*) { return false; }

void bilinearQuadRgba8Avx2(const uint32_t texels[16], const float a[4], const float b[4], unsigned lanes,
                           vec4 out[4]) {
  bilinearQuadRgba8Scalar(texels, a, b, lanes, out);
}
void bilinearQuadRgba8Avx512(const uint32_t texels[16], const float a[4], const float b[4], unsigned lanes,
                             vec4 out[4]) {
  bilinearQuadRgba8Scalar(texels, a, b, lanes, out);
}
vec4 bilinearRgba8Avx2(const uint32_t t[4], float a, float b) { return bilinearRgba8Scalar(t, a, b); }
vec4 bilinearRgba8Avx512(const uint32_t t[4], float a, float b) { return bilinearRgba8Scalar(t, a, b); }

#endif

}  // namespace texel::filter
