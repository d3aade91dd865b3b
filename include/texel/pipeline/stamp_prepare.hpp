// texel/pipeline/stamp_prepare.hpp — two horizontally adjacent quads, a 4x2 stamp, interpolated
// and depth-tested at once: prepareQuad's work for both on the eight lanes of an AVX2 register.
// Part of rasterizer.hpp, which includes it after prepareQuad.
//
// The walk (forEachCoveredQuad) hands over such a stamp where both quads lie wholly inside the
// triangle and the tile. Each lane's barycentrics, depth, depth test, 1/w and varyings are the
// IEEE operations prepareQuad performs, in its order (no multiply-add is fused: the target is
// AVX2 without FMA), so both quads come out bit for bit as two prepareQuad calls make them;
// without AVX2 (simd.hpp), for a shader that reads a lane's struct, or for an edge function
// beyond 2^51, the stamp is two such calls.
#pragma once

#include <cstdint>

#include "texel/pipeline/simd.hpp"  // rasterizer.hpp's own includes before it

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace texel::raster {

#if defined(__x86_64__)

#define TEXEL_STAMP_AVX2 __attribute__((target("avx2")))

// A Lanes4 of the triangle's planes in both halves.
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline __m256 stampSplat(const Lanes4& v) { return _mm256_broadcast_ps(&v.v); }

// Edge function e at lane 2 of quad 0 plus each lane's offset (quad 1: also quadStep), as
// floats times invArea: Lanes4::fromInt64Below2p51's conversion (exact as doubles, one rounding
// to float) on four int64 lanes at a time. Quad 0's lanes in the low half.
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline __m256 stampBarycentric(int64_t e, int64_t quadStep,
                                                                       const int64_t offset[4], __m256 invArea) {
  const __m256d magic = _mm256_set1_pd(6755399441055744.0);  // 1.5 * 2^52
  const __m256i m = _mm256_castpd_si256(magic);
  const __m256i lanes = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(offset));
  const __m256i quad0 = _mm256_add_epi64(_mm256_set1_epi64x(e), lanes);
  const __m256i quad1 = _mm256_add_epi64(_mm256_set1_epi64x(e + quadStep), lanes);
  const __m128 f0 = _mm256_cvtpd_ps(_mm256_sub_pd(_mm256_castsi256_pd(_mm256_add_epi64(quad0, m)), magic));
  const __m128 f1 = _mm256_cvtpd_ps(_mm256_sub_pd(_mm256_castsi256_pd(_mm256_add_epi64(quad1, m)), magic));
  return _mm256_mul_ps(_mm256_insertf128_ps(_mm256_castps128_ps256(f0), f1, 1), invArea);
}

// The sign bits of eight lanes (a lambda here would not take the AVX2 target).
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline unsigned stampBits(__m256 m) { return unsigned(_mm256_movemask_ps(m)); }

// depthPasses on eight lanes: bit k set where lane k passes.
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline unsigned stampDepthPasses(DepthFunc func, __m256 z, __m256 stored) {
  switch (func) {
    case DepthFunc::Never: return 0u;
    case DepthFunc::Less: return stampBits(_mm256_cmp_ps(z, stored, _CMP_LT_OQ));
    case DepthFunc::Equal: return stampBits(_mm256_cmp_ps(z, stored, _CMP_EQ_OQ));
    case DepthFunc::LEqual: return stampBits(_mm256_cmp_ps(z, stored, _CMP_LE_OQ));
    case DepthFunc::Greater: return stampBits(_mm256_cmp_ps(z, stored, _CMP_GT_OQ));
    case DepthFunc::NotEqual: return stampBits(_mm256_cmp_ps(z, stored, _CMP_NEQ_UQ));  // true for NaN, as !=
    case DepthFunc::GEqual: return stampBits(_mm256_cmp_ps(z, stored, _CMP_GE_OQ));
    case DepthFunc::Always: return 0xffu;
  }
  return 0u;
}

// Quad 0's four floats (low half of v) to a, quad 1's to b.
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline void storeHalves(__m256 v, float* a, float* b) {
  _mm_storeu_ps(a, _mm256_castps256_ps128(v));
  _mm_storeu_ps(b, _mm256_extractf128_ps(v, 1));
}

// prepareQuad of the stamp's two quads, both wholly covered, on AVX2; p[0] at (qx, qy) with
// the edge functions e at its lane 2, p[1] at (qx + 2, qy). Bit q of the result: quad q has a
// lane that passed the depth test (Forward), and only those quads are ready to shade.
template <class Shader, int N, QuadPass kPass>
TEXEL_STAMP_AVX2 unsigned prepareStampAvx2(const LanePlanes<N>& planes, const DrawState& st,
                                           const PixelTarget& target, int qx, int qy, const int64_t e[3],
                                           const EdgeSteps& steps, PreparedQuad<Shader, N>* p) {
  static constexpr Qualifiers<typename Shader::Varyings> kQualifiers = shaderQualifiers<Shader>();
  const bool perspective = st.perspective == PerspectiveHint::Nicest;
  // QuadDepth::of on both quads.
  const __m256 invArea = stampSplat(planes.invArea);
  const __m256 l1 = stampBarycentric(e[1], 2 * steps.stepX[1], steps.lanes1, invArea);
  const __m256 l2 = stampBarycentric(e[2], 2 * steps.stepX[2], steps.lanes2, invArea);
  const __m256 zSum = _mm256_add_ps(_mm256_add_ps(stampSplat(planes.z0), _mm256_mul_ps(l1, stampSplat(planes.dz1))),
                                    _mm256_mul_ps(l2, stampSplat(planes.dz2)));
  const __m256 z = _mm256_min_ps(_mm256_max_ps(zSum, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));  // clamp01
  const __m256 l0 = _mm256_sub_ps(_mm256_sub_ps(_mm256_set1_ps(1.0f), l1), l2);
  for (int q = 0; q < 2; ++q) {
    p[q].px = QuadPixels(target, qx + 2 * q, qy);
    p[q].qx = qx + 2 * q;
    p[q].qy = qy;
    p[q].live = 0xfu;
  }
  unsigned live = 0xffu;
  if constexpr (kPass == QuadPass::Forward) {
    if (st.depth.test) {  // depthTest: the stored depths of the two rows, four pixels each
      const __m128 top = _mm_loadu_ps(p[0].px.depth[0]), bottom = _mm_loadu_ps(p[0].px.depth[1]);
      const __m256 stored = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_movelh_ps(top, bottom)),
                                                 _mm_movehl_ps(bottom, top), 1);
      live = stampDepthPasses(st.depth.func, z, stored);
      p[0].live = live & 0xfu;
      p[1].live = live >> 4;
    }
  }
  const __m256 p0 = _mm256_mul_ps(l0, stampSplat(planes.invW0)), p1 = _mm256_mul_ps(l1, stampSplat(planes.invW1));
  const __m256 p2 = _mm256_mul_ps(l2, stampSplat(planes.invW2));
  const __m256 sum = _mm256_add_ps(_mm256_add_ps(p0, p1), p2);
  // Eq. 14.9's perspective-correct barycentrics where 1/w is finite, as prepareQuad.
  const __m256 finite = _mm256_and_ps(_mm256_cmp_ps(sum, _mm256_setzero_ps(), _CMP_GT_OQ),
                                      _mm256_cmp_ps(sum, _mm256_set1_ps(3.0e38f), _CMP_LT_OQ));
  const __m256 b1 = _mm256_blendv_ps(l1, _mm256_div_ps(p1, sum), finite);
  const __m256 b2 = _mm256_blendv_ps(l2, _mm256_div_ps(p2, sum), finite);
  storeHalves(z, p[0].z, p[1].z);
  storeHalves(sum, p[0].oneOverW, p[1].oneOverW);
  for (int k = 0; k < N; ++k) {
    const Qualifier qualifier = kQualifiers[size_t(k)];
    __m256 v = stampSplat(planes.a0[k]);
    if (qualifier != Qualifier::Flat) {
      const bool smooth = qualifier == Qualifier::Smooth && perspective;
      v = _mm256_add_ps(_mm256_add_ps(v, _mm256_mul_ps(smooth ? b1 : l1, stampSplat(planes.d1[k]))),
                        _mm256_mul_ps(smooth ? b2 : l2, stampSplat(planes.d2[k])));
    }
    storeHalves(v, reinterpret_cast<float*>(&p[0].varyingLanes[k]), reinterpret_cast<float*>(&p[1].varyingLanes[k]));
  }
  return unsigned((live & 0xfu) != 0) | unsigned((live >> 4) != 0) << 1;
}

#undef TEXEL_STAMP_AVX2

#endif

// prepareQuad of a stamp's two quads, both wholly covered: p[0] at (qx, qy), whose lane 2 has
// the edge functions e, and p[1] at (qx + 2, qy). Bit q of the result: quad q is ready to shade
// (prepareQuad returned true for it).
template <class Shader, int N, QuadPass kPass = QuadPass::Forward>
unsigned prepareStamp(const LanePlanes<N>& planes, const DrawState& st, const PixelTarget& target, int qx, int qy,
                      const int64_t e[3], const EdgeSteps& steps, PreparedQuad<Shader, N>* p) {
#if defined(__x86_64__)
  if constexpr (ReadsVaryingsAcrossLanes<Shader>) {
    if (steps.below2p51 && simd::active() >= simd::Level::AVX2)
      return prepareStampAvx2<Shader, N, kPass>(planes, st, target, qx, qy, e, steps, p);
  }
#endif
  const int64_t next[3] = {e[0] + 2 * steps.stepX[0], e[1] + 2 * steps.stepX[1], e[2] + 2 * steps.stepX[2]};
  const bool first = prepareQuad<Shader, N, kPass>(planes, st, target, qx, qy, e, steps, 0xfu, p[0]);
  const bool second = prepareQuad<Shader, N, kPass>(planes, st, target, qx + 2, qy, next, steps, 0xfu, p[1]);
  return unsigned(first) | unsigned(second) << 1;
}

}  // namespace texel::raster
