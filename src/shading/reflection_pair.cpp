// ReflectionMap's reflection vector on eight lanes (reflection_pair.hpp): lane_vec.hpp's
// arithmetic on __m256 registers (lane_vec8.hpp), compiled for AVX2 by target attribute (the
// file itself for the baseline x86-64) and with -ffp-contract=off, like the texture kernels.
#include "texel/shading/reflection_pair.hpp"

#include "texel/pipeline/simd.hpp"

#include "lane_vec8.hpp"

namespace texel::shaders {

#if defined(__x86_64__)

namespace {

using namespace lanes8;

// reflect(I, N) = I - N * dot(N, I) * 2 (lane_vec.hpp's order: N's components by the dot,
// then by 2).
[[gnu::always_inline]] TEXEL_AVX2 inline Vec3x8 reflect8(const Vec3x8& i, const Vec3x8& n) {
  return sub(i, scale(scale(n, dot(n, i)), splat8(2.0f)));
}

// m * v: (m[0][c] vx + m[1][c] vy) + m[2][c] vz for each component c.
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 row8(const mat3& m, int c, const Vec3x8& v) {
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(splat8(m[0][c]), v.x), _mm256_mul_ps(splat8(m[1][c]), v.y)),
                       _mm256_mul_ps(splat8(m[2][c]), v.z));
}

// Quad q's four lanes (the 128-bit half q of v).
[[gnu::always_inline]] TEXEL_AVX2 inline void storeQuads(__m256 v, Lanes4& quad0, Lanes4& quad1) {
  quad0.v = _mm256_castps256_ps128(v);
  quad1.v = _mm256_extractf128_ps(v, 1);
}

TEXEL_AVX2 void reflectedPairAvx2(const float* const varyings[2], int posEye, int normalEye,
                                  const mat3& invViewRotation, Vec3x4 r[2]) {
  const Vec3x8 I = normalize(vec3x8(varyings, posEye)), N = normalize(vec3x8(varyings, normalEye));
  const Vec3x8 R = reflect8(I, N);
  storeQuads(row8(invViewRotation, 0, R), r[0].x, r[1].x);
  storeQuads(row8(invViewRotation, 1, R), r[0].y, r[1].y);
  storeQuads(row8(invViewRotation, 2, R), r[0].z, r[1].z);
}

}  // namespace

bool reflectedPair(const float* const varyings[2], int posEye, int normalEye, const mat3& invViewRotation,
                   Vec3x4 r[2]) {
  if (simd::active() < simd::Level::AVX2) return false;
  reflectedPairAvx2(varyings, posEye, normalEye, invViewRotation, r);
  return true;
}

#else

bool reflectedPair(const float* const[2], int, int, const mat3&, Vec3x4[2]) { return false; }

#endif

}  // namespace texel::shaders
