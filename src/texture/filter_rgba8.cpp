// The bilinear RGBA8 kernel in its three versions (see filter_rgba8.hpp). This file is
// compiled with -ffp-contract=off, so that no multiply-add is fused in the AVX versions
// where the scalar one cannot fuse it.
#include "filter_rgba8.hpp"

#if defined(__x86_64__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"  // GCC 12's AVX-512 headers (_mm512_undefined_*)
#include <immintrin.h>
#pragma GCC diagnostic pop
#endif

namespace texel::filter {

vec4 bilinearRgba8Scalar(const uint32_t t[4], float a, float b) {
  const float w[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
  vec4 sum = w[0] * decodeRgba8(t[0]);
  for (int k = 1; k < 4; ++k) sum = sum + w[k] * decodeRgba8(t[k]);
  return sum;
}

void bilinearQuadRgba8Scalar(const uint32_t texels[16], const float a[4], const float b[4], unsigned lanes,
                             vec4 out[4]) {
  for (int k = 0; k < 4; ++k)
    if (lanes & (1u << k)) out[k] = bilinearRgba8Scalar(texels + 4 * k, a[k], b[k]);
}

#if defined(__x86_64__)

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

__attribute__((target("avx2"))) vec4 bilinearRgba8Avx2(const uint32_t t[4], float a, float b) {
  const float w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
  const __m128i px = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t));
  const __m256 k = _mm256_set1_ps(1.0f / 255.0f);
  // Two texels per register, each channel a float: (t00, t10) and (t01, t11).
  const __m256 top = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(px)), k);
  const __m256 bottom = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(_mm_srli_si128(px, 8))), k);
  const __m256 wt = _mm256_setr_ps(w00, w00, w00, w00, w10, w10, w10, w10);
  const __m256 wb = _mm256_setr_ps(w01, w01, w01, w01, w11, w11, w11, w11);
  const __m256 pt = _mm256_mul_ps(top, wt), pb = _mm256_mul_ps(bottom, wb);
  __m128 sum = _mm_add_ps(_mm256_castps256_ps128(pt), _mm256_extractf128_ps(pt, 1));
  sum = _mm_add_ps(sum, _mm256_castps256_ps128(pb));
  sum = _mm_add_ps(sum, _mm256_extractf128_ps(pb, 1));
  vec4 out;
  _mm_storeu_ps(&out.x, sum);
  return out;
}

__attribute__((target("avx512f,avx512bw,avx512vl"))) vec4 bilinearRgba8Avx512(const uint32_t t[4], float a,
                                                                               float b) {
  const float w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
  const __m128i px = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t));
  // All four texels, sixteen channels, in one register.
  const __m512 texels = _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_cvtepu8_epi32(px)), _mm512_set1_ps(1.0f / 255.0f));
  const __m512 w = _mm512_setr_ps(w00, w00, w00, w00, w10, w10, w10, w10, w01, w01, w01, w01, w11, w11, w11, w11);
  const __m512 p = _mm512_mul_ps(texels, w);
  __m128 sum = _mm_add_ps(_mm512_castps512_ps128(p), _mm512_extractf32x4_ps(p, 1));
  sum = _mm_add_ps(sum, _mm512_extractf32x4_ps(p, 2));
  sum = _mm_add_ps(sum, _mm512_extractf32x4_ps(p, 3));
  vec4 out;
  _mm_storeu_ps(&out.x, sum);
  return out;
}

#else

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
