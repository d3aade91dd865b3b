// lane_vec8.hpp (internal) — GLSL's vec3 over a quad pair's eight lanes on AVX2, for the
// shaders' eight-lane pair functions (blinn_bump_pair.cpp): lane_vec.hpp's
// operations in lane_vec.hpp's order on __m256 registers, so that each lane's result is the
// four-lane (and the one-lane) code's to the bit. Functions compiled for AVX2 by target
// attribute, inlined only into such functions; the files that include this are compiled with
// -ffp-contract=off, so that no multiply-add is fused.
#pragma once

#if defined(__x86_64__)

#include <immintrin.h>

#include "texel/math.hpp"

#define TEXEL_AVX2 __attribute__((target("avx2")))

namespace texel::shaders::lanes8 {

struct Vec3x8 {
  __m256 x, y, z;
};

[[gnu::always_inline]] TEXEL_AVX2 inline __m256 splat8(float v) { return _mm256_set1_ps(v); }
[[gnu::always_inline]] TEXEL_AVX2 inline Vec3x8 splat8(vec3 v) { return {splat8(v.x), splat8(v.y), splat8(v.z)}; }
[[gnu::always_inline]] TEXEL_AVX2 inline Vec3x8 add(const Vec3x8& a, const Vec3x8& b) {
  return {_mm256_add_ps(a.x, b.x), _mm256_add_ps(a.y, b.y), _mm256_add_ps(a.z, b.z)};
}
[[gnu::always_inline]] TEXEL_AVX2 inline Vec3x8 sub(const Vec3x8& a, const Vec3x8& b) {
  return {_mm256_sub_ps(a.x, b.x), _mm256_sub_ps(a.y, b.y), _mm256_sub_ps(a.z, b.z)};
}
[[gnu::always_inline]] TEXEL_AVX2 inline Vec3x8 scale(const Vec3x8& a, __m256 s) {
  return {_mm256_mul_ps(a.x, s), _mm256_mul_ps(a.y, s), _mm256_mul_ps(a.z, s)};
}
// (ax bx + ay by) + az bz
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 dot(const Vec3x8& a, const Vec3x8& b) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a.x, b.x), _mm256_mul_ps(a.y, b.y)), _mm256_mul_ps(a.z, b.z));
}
// (ay bz - by az, az bx - bz ax, ax by - bx ay)
[[gnu::always_inline]] TEXEL_AVX2 inline Vec3x8 cross(const Vec3x8& a, const Vec3x8& b) {
  return {_mm256_sub_ps(_mm256_mul_ps(a.y, b.z), _mm256_mul_ps(b.y, a.z)),
          _mm256_sub_ps(_mm256_mul_ps(a.z, b.x), _mm256_mul_ps(b.z, a.x)),
          _mm256_sub_ps(_mm256_mul_ps(a.x, b.y), _mm256_mul_ps(b.x, a.y))};
}
// v * (1 / sqrt(dot(v, v)))
[[gnu::always_inline]] TEXEL_AVX2 inline Vec3x8 normalize(const Vec3x8& v) {
  return scale(v, _mm256_div_ps(splat8(1.0f), _mm256_sqrt_ps(dot(v, v))));
}
// raster::maxOf and minOf: (a < b) ? b : a and (b < a) ? b : a
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 maxOf(__m256 a, __m256 b) {
  return _mm256_blendv_ps(a, b, _mm256_cmp_ps(a, b, _CMP_LT_OQ));
}
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 minOf(__m256 a, __m256 b) {
  return _mm256_blendv_ps(a, b, _mm256_cmp_ps(b, a, _CMP_LT_OQ));
}

// Float k of a pair's varyings on its eight lanes, quad 0's four then quad 1's, from each
// quad's varyings across its lanes (QuadFragment::varyingLanes: float k of lane l at 4 k + l).
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 varying8(const float* const varyings[2], int k) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(varyings[0] + 4 * k)),
                              _mm_loadu_ps(varyings[1] + 4 * k), 1);
}
[[gnu::always_inline]] TEXEL_AVX2 inline Vec3x8 vec3x8(const float* const varyings[2], int k) {
  return {varying8(varyings, k), varying8(varyings, k + 1), varying8(varyings, k + 2)};
}

}  // namespace texel::shaders::lanes8

#endif
