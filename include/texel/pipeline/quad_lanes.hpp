// texel/pipeline/quad_lanes.hpp — four floats, one per lane of a 2x2 quad, computed together.
//
// The rasterizer interpolates, depth-tests and packs the four lanes of a quad at once with
// these. On x86-64 they are SSE registers (SSE2 is part of the baseline target, so no run-time
// choice is needed); elsewhere plain arrays. Each operation is the IEEE operation the scalar
// code performs, lane by lane (no fused multiply-add exists at the baseline), so a lane's
// value is bit for bit what one-lane code computes.
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace texel::raster {

#if defined(__SSE2__)

struct Lanes4 {
  __m128 v;

  static Lanes4 splat(float x) { return {_mm_set1_ps(x)}; }
  static Lanes4 load(const float* p) { return {_mm_loadu_ps(p)}; }
  static Lanes4 set(float l0, float l1, float l2, float l3) { return {_mm_setr_ps(l0, l1, l2, l3)}; }
  // Each lane's int64 as the nearest float (cvtsi2ss, as the scalar float(int64_t)).
  static Lanes4 fromInt64(const int64_t x[4]) {
    return {_mm_setr_ps(float(x[0]), float(x[1]), float(x[2]), float(x[3]))};
  }
  // Each lane's base + offset[l] as the nearest float, where every sum lies in [-2^51, 2^51):
  // the same bits as fromInt64, two lanes to an instruction. The sum is exact as a double
  // (added to the bits of 1.5 * 2^52, whose ulp is 1, and subtracted from it as a double),
  // so cvtpd2ps rounds it once, as cvtsi2ss does. offset: 16-byte aligned.
  static Lanes4 fromInt64Below2p51(int64_t base, const int64_t offset[4]) {
    const __m128d magic = _mm_set1_pd(6755399441055744.0);  // 1.5 * 2^52
    const __m128i b = _mm_set1_epi64x(base), m = _mm_castpd_si128(magic);
    const __m128i lo = _mm_add_epi64(b, _mm_load_si128(reinterpret_cast<const __m128i*>(offset)));
    const __m128i hi = _mm_add_epi64(b, _mm_load_si128(reinterpret_cast<const __m128i*>(offset + 2)));
    const __m128d dlo = _mm_sub_pd(_mm_castsi128_pd(_mm_add_epi64(lo, m)), magic);
    const __m128d dhi = _mm_sub_pd(_mm_castsi128_pd(_mm_add_epi64(hi, m)), magic);
    return {_mm_movelh_ps(_mm_cvtpd_ps(dlo), _mm_cvtpd_ps(dhi))};
  }
  void store(float* p) const { _mm_storeu_ps(p, v); }
  // Lane L's value in all four lanes.
  template <int L>
  Lanes4 broadcast() const { return {_mm_shuffle_ps(v, v, _MM_SHUFFLE(L, L, L, L))}; }
  // Each lane truncated to an int (as int(float), in its range), the four in one store.
  void storeTruncated(int* p) const { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm_cvttps_epi32(v)); }

  friend Lanes4 operator+(Lanes4 a, Lanes4 b) { return {_mm_add_ps(a.v, b.v)}; }
  friend Lanes4 operator-(Lanes4 a, Lanes4 b) { return {_mm_sub_ps(a.v, b.v)}; }
  friend Lanes4 operator*(Lanes4 a, Lanes4 b) { return {_mm_mul_ps(a.v, b.v)}; }
  friend Lanes4 operator/(Lanes4 a, Lanes4 b) { return {_mm_div_ps(a.v, b.v)}; }
  friend Lanes4 operator-(Lanes4 a) { return {_mm_xor_ps(a.v, _mm_set1_ps(-0.0f))}; }  // the sign bit, as -x
  friend Lanes4 sqrt(Lanes4 a) { return {_mm_sqrt_ps(a.v)}; }  // correctly rounded, as sqrtf
  friend Lanes4 abs(Lanes4 a) { return {_mm_andnot_ps(_mm_set1_ps(-0.0f), a.v)}; }  // the sign bit cleared, as fabsf
  float operator[](int lane) const {
    float f[4];
    store(f);
    return f[lane];
  }
};

// Four values of each of four lanes, v[j] holding value j of every lane: stores lane l's four
// values at out[l][0..3] (a 4x4 transpose).
inline void storeTransposed(const Lanes4 v[4], float out[4][4]) {
  __m128 a = v[0].v, b = v[1].v, c = v[2].v, d = v[3].v;
  _MM_TRANSPOSE4_PS(a, b, c, d);
  _mm_storeu_ps(out[0], a);
  _mm_storeu_ps(out[1], b);
  _mm_storeu_ps(out[2], c);
  _mm_storeu_ps(out[3], d);
}

// The lanes of a and b interleaved, a0 b0 a1 b1 a2 b2 a3 b3, in two 16-byte stores.
inline void storeInterleaved(Lanes4 a, Lanes4 b, float out[8]) {
  _mm_storeu_ps(out, _mm_unpacklo_ps(a.v, b.v));
  _mm_storeu_ps(out + 4, _mm_unpackhi_ps(a.v, b.v));
}

// A per-lane condition: all ones where it holds.
struct Mask4 {
  __m128 m;
  friend Mask4 operator&(Mask4 a, Mask4 b) { return {_mm_and_ps(a.m, b.m)}; }
  friend Mask4 operator|(Mask4 a, Mask4 b) { return {_mm_or_ps(a.m, b.m)}; }
  friend Mask4 operator!(Mask4 a) { return {_mm_xor_ps(a.m, _mm_castsi128_ps(_mm_set1_epi32(-1)))}; }
  unsigned bits() const { return unsigned(_mm_movemask_ps(m)); }  // bit k: lane k
};

inline Mask4 operator<(Lanes4 a, Lanes4 b) { return {_mm_cmplt_ps(a.v, b.v)}; }
inline Mask4 operator>(Lanes4 a, Lanes4 b) { return {_mm_cmpgt_ps(a.v, b.v)}; }
inline Mask4 operator<=(Lanes4 a, Lanes4 b) { return {_mm_cmple_ps(a.v, b.v)}; }
inline Mask4 operator>=(Lanes4 a, Lanes4 b) { return {_mm_cmpge_ps(a.v, b.v)}; }
inline Mask4 operator==(Lanes4 a, Lanes4 b) { return {_mm_cmpeq_ps(a.v, b.v)}; }
inline Mask4 operator!=(Lanes4 a, Lanes4 b) { return {_mm_cmpneq_ps(a.v, b.v)}; }  // true for NaN, as !=

// m ? a : b, lane by lane.
inline Lanes4 select(Mask4 m, Lanes4 a, Lanes4 b) {
  return {_mm_or_ps(_mm_and_ps(m.m, a.v), _mm_andnot_ps(m.m, b.v))};
}

// x > 0 ? (x < 1 ? x : 1) : 0, NaN -> 0 (maxps returns its second operand when one is NaN).
inline Lanes4 clamp01(Lanes4 x) { return {_mm_min_ps(_mm_max_ps(x.v, _mm_setzero_ps()), _mm_set1_ps(1.0f))}; }

#else  // any other target: the same operations one lane at a time

struct Lanes4 {
  float v[4];

  static Lanes4 splat(float x) { return {{x, x, x, x}}; }
  static Lanes4 load(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
  static Lanes4 set(float l0, float l1, float l2, float l3) { return {{l0, l1, l2, l3}}; }
  static Lanes4 fromInt64(const int64_t x[4]) { return {{float(x[0]), float(x[1]), float(x[2]), float(x[3])}}; }
  static Lanes4 fromInt64Below2p51(int64_t base, const int64_t offset[4]) {
    return {{float(base + offset[0]), float(base + offset[1]), float(base + offset[2]), float(base + offset[3])}};
  }
  void store(float* p) const {
    for (int l = 0; l < 4; ++l) p[l] = v[l];
  }
  void storeTruncated(int* p) const {
    for (int l = 0; l < 4; ++l) p[l] = int(v[l]);
  }
  template <int L>
  Lanes4 broadcast() const { return splat(v[L]); }

  template <class Op>
  static Lanes4 zip(Lanes4 a, Lanes4 b, Op op) {
    return {{op(a.v[0], b.v[0]), op(a.v[1], b.v[1]), op(a.v[2], b.v[2]), op(a.v[3], b.v[3])}};
  }
  friend Lanes4 operator+(Lanes4 a, Lanes4 b) { return zip(a, b, [](float x, float y) { return x + y; }); }
  friend Lanes4 operator-(Lanes4 a, Lanes4 b) { return zip(a, b, [](float x, float y) { return x - y; }); }
  friend Lanes4 operator*(Lanes4 a, Lanes4 b) { return zip(a, b, [](float x, float y) { return x * y; }); }
  friend Lanes4 operator/(Lanes4 a, Lanes4 b) { return zip(a, b, [](float x, float y) { return x / y; }); }
  friend Lanes4 operator-(Lanes4 a) { return {{-a.v[0], -a.v[1], -a.v[2], -a.v[3]}}; }
  friend Lanes4 sqrt(Lanes4 a) { return {{std::sqrt(a.v[0]), std::sqrt(a.v[1]), std::sqrt(a.v[2]), std::sqrt(a.v[3])}}; }
  friend Lanes4 abs(Lanes4 a) { return {{std::abs(a.v[0]), std::abs(a.v[1]), std::abs(a.v[2]), std::abs(a.v[3])}}; }
  float operator[](int lane) const { return v[lane]; }
};

inline void storeTransposed(const Lanes4 v[4], float out[4][4]) {
  for (int l = 0; l < 4; ++l)
    for (int j = 0; j < 4; ++j) out[l][j] = v[j].v[l];
}

inline void storeInterleaved(Lanes4 a, Lanes4 b, float out[8]) {
  for (int l = 0; l < 4; ++l) out[2 * l] = a.v[l], out[2 * l + 1] = b.v[l];
}

struct Mask4 {
  unsigned m;  // bit k: lane k
  friend Mask4 operator&(Mask4 a, Mask4 b) { return {a.m & b.m}; }
  friend Mask4 operator|(Mask4 a, Mask4 b) { return {a.m | b.m}; }
  friend Mask4 operator!(Mask4 a) { return {~a.m & 0xfu}; }
  unsigned bits() const { return m; }
};

template <class Cmp>
Mask4 compare(Lanes4 a, Lanes4 b, Cmp cmp) {
  unsigned m = 0;
  for (int l = 0; l < 4; ++l) m |= unsigned(cmp(a.v[l], b.v[l])) << l;
  return {m};
}
inline Mask4 operator<(Lanes4 a, Lanes4 b) { return compare(a, b, [](float x, float y) { return x < y; }); }
inline Mask4 operator>(Lanes4 a, Lanes4 b) { return compare(a, b, [](float x, float y) { return x > y; }); }
inline Mask4 operator<=(Lanes4 a, Lanes4 b) { return compare(a, b, [](float x, float y) { return x <= y; }); }
inline Mask4 operator>=(Lanes4 a, Lanes4 b) { return compare(a, b, [](float x, float y) { return x >= y; }); }
inline Mask4 operator==(Lanes4 a, Lanes4 b) { return compare(a, b, [](float x, float y) { return x == y; }); }
inline Mask4 operator!=(Lanes4 a, Lanes4 b) { return compare(a, b, [](float x, float y) { return x != y; }); }

inline Lanes4 select(Mask4 m, Lanes4 a, Lanes4 b) {
  Lanes4 r;
  for (int l = 0; l < 4; ++l) r.v[l] = (m.m >> l) & 1u ? a.v[l] : b.v[l];
  return r;
}

inline Lanes4 clamp01(Lanes4 x) {
  Lanes4 r;
  for (int l = 0; l < 4; ++l) r.v[l] = x.v[l] > 0.0f ? (x.v[l] < 1.0f ? x.v[l] : 1.0f) : 0.0f;
  return r;
}

#endif

// std::max(a, b) and std::min(a, b) lane by lane: (a < b) ? b : a and (b < a) ? b : a, NaN
// included (maxps/minps treat a NaN differently).
inline Lanes4 maxOf(Lanes4 a, Lanes4 b) { return select(a < b, b, a); }
inline Lanes4 minOf(Lanes4 a, Lanes4 b) { return select(b < a, b, a); }

}  // namespace texel::raster
