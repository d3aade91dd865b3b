// Blinn bump's lighting on eight lanes (blinn_bump_pair.hpp): BlinnBump::litTerms's,
// specularPow's and litColor's arithmetic on __m256 registers (lane_vec8.hpp), compiled for
// AVX2 by target attribute (the file itself for the baseline x86-64) and with
// -ffp-contract=off, like the texture kernels.
#include "texel/shading/blinn_bump_pair.hpp"

#include <cmath>

#include "texel/pipeline/simd.hpp"
#include "texel/shading/specular_pow.hpp"

#include "lane_vec8.hpp"

namespace texel::shaders {

#if defined(__x86_64__)

namespace {

using namespace lanes8;

// Eight lanes' heights.
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 heights8(const float* h) { return _mm256_loadu_ps(h); }

// specularPow's binary exponentiation on eight lanes (specular_pow.hpp's powWhole): the
// squares x, x^2, x^4, ... multiplied together for e's set bits, lowest first.
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 powWhole8(__m256 x, unsigned e) {
  __m256 square = x, result = x;
  bool started = false;
  for (;;) {
    if (e & 1u) {
      result = started ? _mm256_mul_ps(result, square) : square;
      started = true;
    }
    e >>= 1;
    if (e == 0) return result;
    square = _mm256_mul_ps(square, square);
  }
}

// One channel of litColor: min(base light + s, 1).
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 litChannel(float base, __m256 light, __m256 s) {
  return minOf(_mm256_add_ps(_mm256_mul_ps(splat8(base), light), s), splat8(1.0f));
}

// A vector of the eight lanes as three rows (x, y, z) of a frame's array, and back.
[[gnu::always_inline]] TEXEL_AVX2 inline void store3(const Vec3x8& v, float* rows) {
  _mm256_store_ps(rows, v.x);
  _mm256_store_ps(rows + 8, v.y);
  _mm256_store_ps(rows + 16, v.z);
}
[[gnu::always_inline]] TEXEL_AVX2 inline Vec3x8 load3(const float* rows) {
  return {_mm256_load_ps(rows), _mm256_load_ps(rows + 8), _mm256_load_ps(rows + 16)};
}

// litTerms' operations that need no height, in its order.
TEXEL_AVX2 void frameAvx2(const BlinnBumpPairInputs& in, BlinnBumpPairFrame& frame) {
  const Vec3x8 N = normalize(vec3x8(in.varyings, in.normalW)), t = vec3x8(in.varyings, in.tangentW);
  const Vec3x8 T = normalize(sub(t, scale(N, dot(N, t))));  // Gram-Schmidt
  const Vec3x8 P = vec3x8(in.varyings, in.posW);
  const Vec3x8 L = normalize(sub(splat8(in.light), P)), V = normalize(sub(splat8(in.eye), P));
  store3(T, frame.T);
  store3(cross(T, N), frame.B);
  store3(N, frame.N);
  store3(L, frame.L);
  store3(normalize(add(L, V)), frame.H);
}

TEXEL_AVX2 void litAvx2(const BlinnBumpPairInputs& in, const BlinnBumpPairFrame& frame, unsigned lanes,
                        vec4 color[8]) {
  // litTerms: the perturbed normal N' and the terms.
  const __m256 r0 = heights8(in.heights), du = _mm256_sub_ps(heights8(in.heights + 8), r0),
               dv = _mm256_sub_ps(heights8(in.heights + 16), r0), zero = _mm256_setzero_ps(), one = splat8(1.0f);
  const Vec3x8 Np = normalize(sub(load3(frame.N), scale(add(scale(load3(frame.T), du), scale(load3(frame.B), dv)),
                                                        splat8(in.strength))));
  const __m256 diff = maxOf(dot(Np, load3(frame.L)), zero), nh = maxOf(dot(Np, load3(frame.H)), zero);
  // specularPow: whole exponents on the eight lanes, any other by std::pow lane by lane.
  __m256 spec;
  if (isWholePowExponent(in.shininess)) {
    spec = powWhole8(nh, unsigned(in.shininess));
  } else {
    alignas(32) float x[8];
    _mm256_store_ps(x, nh);
    for (int l = 0; l < 8; ++l) x[l] = lanes & (1u << l) ? std::pow(x[l], in.shininess) : 0.0f;
    spec = _mm256_load_ps(x);
  }
  // litColor: min(baseColor (ambient + diffuse diff) + specular spec, 1).
  const __m256 s = _mm256_mul_ps(spec, splat8(in.specular));
  const __m256 light = _mm256_add_ps(splat8(in.ambient), _mm256_mul_ps(splat8(in.diffuse), diff));
  const __m256 r = litChannel(in.baseColor.x, light, s), g = litChannel(in.baseColor.y, light, s),
               b = litChannel(in.baseColor.z, light, s);
  // Each lane's (r, g, b, 1): a 4x4 transpose in each 128-bit half (lanes l and 4 + l).
  const __m256 rg0 = _mm256_unpacklo_ps(r, g), rg1 = _mm256_unpackhi_ps(r, g);    // r0 g0 r1 g1 | r2 g2 r3 g3
  const __m256 ba0 = _mm256_unpacklo_ps(b, one), ba1 = _mm256_unpackhi_ps(b, one);  // b0 1 b1 1 | b2 1 b3 1
  const __m256 c0 = _mm256_shuffle_ps(rg0, ba0, _MM_SHUFFLE(1, 0, 1, 0)), c1 = _mm256_shuffle_ps(rg0, ba0, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 c2 = _mm256_shuffle_ps(rg1, ba1, _MM_SHUFFLE(1, 0, 1, 0)), c3 = _mm256_shuffle_ps(rg1, ba1, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 rows[4] = {c0, c1, c2, c3};  // rows[k]: lane k in the low half, lane 4 + k in the high
  for (int k = 0; k < 4; ++k) {
    if (lanes & (1u << k)) _mm_storeu_ps(&color[k].x, _mm256_castps256_ps128(rows[k]));
    if (lanes & (1u << (4 + k))) _mm_storeu_ps(&color[4 + k].x, _mm256_extractf128_ps(rows[k], 1));
  }
}

}  // namespace

bool blinnBumpFramePair(const BlinnBumpPairInputs& in, BlinnBumpPairFrame& frame) {
  if (simd::active() < simd::Level::AVX2) return false;
  frameAvx2(in, frame);
  return true;
}

void blinnBumpLitPair(const BlinnBumpPairInputs& in, const BlinnBumpPairFrame& frame, unsigned lanes, vec4 color[8]) {
  litAvx2(in, frame, lanes, color);
}

#else

bool blinnBumpFramePair(const BlinnBumpPairInputs&, BlinnBumpPairFrame&) { return false; }

// Only called after blinnBumpFramePair returned true, which it never does here.
void blinnBumpLitPair(const BlinnBumpPairInputs&, const BlinnBumpPairFrame&, unsigned, vec4[8]) {}

#endif

}  // namespace texel::shaders
