// texel/pipeline/stamp_prepare.hpp — quads interpolated and depth-tested several at once:
// prepareQuad's work for two on the eight lanes of an AVX2 register (prepareQuadPair), among
// them two horizontally adjacent quads of a triangle, a 4x2 stamp (prepareStamp), and for
// four side by side, a run of 8x2 pixels, on the sixteen lanes of an AVX-512 register
// (prepareRun). Part of rasterizer.hpp, which includes it after prepareQuad.
//
// The walk (forEachCoveredQuad) hands over a stamp where both quads lie wholly inside the
// triangle and the tile, and a run where four do (two such stamps side by side); the small
// triangles' quads are taken two at a time as they come (prepareQuadPair). Each lane's
// barycentrics, depth, depth test, 1/w and varyings are the IEEE operations prepareQuad
// performs, in its order (no multiply-add is fused: the AVX2 target has no FMA, and the
// AVX-512 code rounds each operation itself), so the quads come out bit for bit as
// prepareQuad calls make them; without AVX2 (simd.hpp), for a shader that reads a lane's
// struct, or for an edge function beyond 2^51, they are such calls.
#pragma once

#include <cstdint>
#include <cstring>

#include "texel/pipeline/simd.hpp"  // rasterizer.hpp's own includes before it

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace texel::raster {

// A covered quad as the walk hands it over: at (qx, qy), the edge functions e at its lane 2,
// its covered lanes.
struct CoveredQuad {
  int qx, qy;
  int64_t e[3];
  unsigned mask;
};

#if defined(__x86_64__)

#define TEXEL_STAMP_AVX2 __attribute__((target("avx2")))

// A Lanes4 of the triangle's planes in both halves.
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline __m256 bothQuads(const Lanes4& v) { return _mm256_broadcast_ps(&v.v); }

// Each quad's edge function (e0, e1) at its lane 2 plus each lane's offset, as floats times
// invArea: Lanes4::fromInt64Below2p51's conversion (exact as doubles, one rounding to float) on
// four int64 lanes at a time. Quad 0's lanes in the low half.
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline __m256 pairBarycentric(int64_t e0, int64_t e1, const int64_t offset[4],
                                                                      __m256 invArea) {
  const __m256d magic = _mm256_set1_pd(6755399441055744.0);  // 1.5 * 2^52
  const __m256i m = _mm256_castpd_si256(magic);
  const __m256i lanes = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(offset));
  const __m256i quad0 = _mm256_add_epi64(_mm256_set1_epi64x(e0), lanes);
  const __m256i quad1 = _mm256_add_epi64(_mm256_set1_epi64x(e1), lanes);
  const __m128 f0 = _mm256_cvtpd_ps(_mm256_sub_pd(_mm256_castsi256_pd(_mm256_add_epi64(quad0, m)), magic));
  const __m128 f1 = _mm256_cvtpd_ps(_mm256_sub_pd(_mm256_castsi256_pd(_mm256_add_epi64(quad1, m)), magic));
  return _mm256_mul_ps(_mm256_insertf128_ps(_mm256_castps128_ps256(f0), f1, 1), invArea);
}

// The sign bits of eight lanes (a lambda here would not take the AVX2 target).
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline unsigned laneBits8(__m256 m) { return unsigned(_mm256_movemask_ps(m)); }

// depthPasses on eight lanes: bit k set where lane k passes.
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline unsigned pairDepthPasses(DepthFunc func, __m256 z, __m256 stored) {
  switch (func) {
    case DepthFunc::Never: return 0u;
    case DepthFunc::Less: return laneBits8(_mm256_cmp_ps(z, stored, _CMP_LT_OQ));
    case DepthFunc::Equal: return laneBits8(_mm256_cmp_ps(z, stored, _CMP_EQ_OQ));
    case DepthFunc::LEqual: return laneBits8(_mm256_cmp_ps(z, stored, _CMP_LE_OQ));
    case DepthFunc::Greater: return laneBits8(_mm256_cmp_ps(z, stored, _CMP_GT_OQ));
    case DepthFunc::NotEqual: return laneBits8(_mm256_cmp_ps(z, stored, _CMP_NEQ_UQ));  // true for NaN, as !=
    case DepthFunc::GEqual: return laneBits8(_mm256_cmp_ps(z, stored, _CMP_GE_OQ));
    case DepthFunc::Always: return 0xffu;
  }
  return 0u;
}

// A quad's stored depths as depthTest reads them: lanes 0, 1 from the top row, 2, 3 from the
// bottom one; the lanes outside `mask` 0 and not read (a masked load: a partial quad's pixels
// may lie past the buffer's end).
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline __m128 storedDepths(const QuadPixels& px, unsigned mask) {
  if (mask == 0xfu) {  // each row's two pixels as one 8-byte value (4-byte aligned: by memcpy)
    double top, bottom;
    std::memcpy(&top, px.depth[0], sizeof top);
    std::memcpy(&bottom, px.depth[1], sizeof bottom);
    return _mm_castpd_ps(_mm_setr_pd(top, bottom));
  }
  auto laneMask = [](unsigned two) {  // a row's two lanes
    return _mm_setr_epi32(two & 1u ? -1 : 0, two & 2u ? -1 : 0, 0, 0);
  };
  return _mm_movelh_ps(_mm_maskload_ps(px.depth[0], laneMask(mask & 3u)),
                       _mm_maskload_ps(px.depth[1], laneMask(mask >> 2)));
}
// A stamp's stored depths (quad 1 right of quad 0): each row's four pixels in one load.
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline __m256 stampDepths(const QuadPixels& px) {
  const __m128 top = _mm_loadu_ps(px.depth[0]), bottom = _mm_loadu_ps(px.depth[1]);
  return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_movelh_ps(top, bottom)), _mm_movehl_ps(bottom, top), 1);
}

// Quad 0's four floats (low half of v) to a, quad 1's to b.
[[gnu::always_inline]] TEXEL_STAMP_AVX2 inline void storeHalves(__m256 v, float* a, float* b) {
  _mm_storeu_ps(a, _mm256_castps256_ps128(v));
  _mm_storeu_ps(b, _mm256_extractf128_ps(v, 1));
}

// prepareQuad of two quads of the triangle with `planes` and `steps` (below2p51) on AVX2, into
// p[q]; kStamp: a stamp, quad 1 right of quad 0, both wholly covered (quad[1] is not read). Bit
// q of the result: prepareQuad would have returned true for quad q (a lane passed the depth
// test, Forward), and only those quads are ready to shade.
template <class Shader, int N, QuadPass kPass, bool kStamp>
TEXEL_STAMP_AVX2 unsigned prepareQuadPairAvx2(const LanePlanes<N>& planes, const EdgeSteps& steps, const DrawState& st,
                                              const PixelTarget& target, const CoveredQuad quad[2],
                                              PreparedQuad<Shader, N>* p) {
  static constexpr Qualifiers<typename Shader::Varyings> kQualifiers = shaderQualifiers<Shader>();
  const bool perspective = st.perspective == PerspectiveHint::Nicest;
  const int64_t* e0 = quad[0].e;
  const int64_t stampNext[3] = {e0[0] + 2 * steps.stepX[0], e0[1] + 2 * steps.stepX[1], e0[2] + 2 * steps.stepX[2]};
  const int64_t* e1 = kStamp ? stampNext : quad[1].e;
  const int qx[2] = {quad[0].qx, kStamp ? quad[0].qx + 2 : quad[1].qx}, qy[2] = {quad[0].qy, quad[kStamp ? 0 : 1].qy};
  const unsigned mask[2] = {kStamp ? 0xfu : quad[0].mask, kStamp ? 0xfu : quad[1].mask};
  // QuadDepth::of on both quads.
  const __m256 invArea = bothQuads(planes.invArea);
  const __m256 l1 = pairBarycentric(e0[1], e1[1], steps.lanes1, invArea);
  const __m256 l2 = pairBarycentric(e0[2], e1[2], steps.lanes2, invArea);
  const __m256 zSum = _mm256_add_ps(_mm256_add_ps(bothQuads(planes.z0), _mm256_mul_ps(l1, bothQuads(planes.dz1))),
                                    _mm256_mul_ps(l2, bothQuads(planes.dz2)));
  const __m256 z = _mm256_min_ps(_mm256_max_ps(zSum, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));  // clamp01
  const __m256 l0 = _mm256_sub_ps(_mm256_sub_ps(_mm256_set1_ps(1.0f), l1), l2);
  for (int q = 0; q < 2; ++q) {
    p[q].px = QuadPixels(target, qx[q], qy[q]);
    p[q].qx = qx[q];
    p[q].qy = qy[q];
    p[q].live = mask[q];
  }
  if constexpr (kPass == QuadPass::Forward) {
    if (st.depth.test && st.depth.func != DepthFunc::Always) {  // depthTest on both
      const __m256 stored =
          kStamp ? stampDepths(p[0].px)
                 : _mm256_insertf128_ps(_mm256_castps128_ps256(storedDepths(p[0].px, mask[0])),
                                        storedDepths(p[1].px, mask[1]), 1);
      const unsigned passes = pairDepthPasses(st.depth.func, z, stored);
      p[0].live &= passes & 0xfu;
      p[1].live &= passes >> 4;
    }
  }
  const __m256 p0 = _mm256_mul_ps(l0, bothQuads(planes.invW0));
  const __m256 p1 = _mm256_mul_ps(l1, bothQuads(planes.invW1));
  const __m256 p2 = _mm256_mul_ps(l2, bothQuads(planes.invW2));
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
    __m256 v = bothQuads(planes.a0[k]);
    if (qualifier != Qualifier::Flat) {
      const bool smooth = qualifier == Qualifier::Smooth && perspective;
      v = _mm256_add_ps(_mm256_add_ps(v, _mm256_mul_ps(smooth ? b1 : l1, bothQuads(planes.d1[k]))),
                        _mm256_mul_ps(smooth ? b2 : l2, bothQuads(planes.d2[k])));
    }
    storeHalves(v, reinterpret_cast<float*>(&p[0].varyingLanes[k]), reinterpret_cast<float*>(&p[1].varyingLanes[k]));
  }
  return unsigned(p[0].live != 0) | unsigned(p[1].live != 0) << 1;
}

#undef TEXEL_STAMP_AVX2

#define TEXEL_RUN_AVX512 __attribute__((target("avx2,avx512f,avx512dq")))

// Sixteen lanes' IEEE operations, each rounded once: embedded round-to-nearest (the default
// rounding) makes them builtins, which GCC never fuses into a multiply-add as it may the
// plain intrinsics' vector operators where the target has FMA (AVX-512 has). The masked
// forms, all lanes set: GCC 12's unmasked ones pass an undefined register it then warns of.
constexpr int kNearest = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
[[gnu::always_inline]] TEXEL_RUN_AVX512 inline __m512 add16(__m512 a, __m512 b) {
  return _mm512_mask_add_round_ps(a, 0xffff, a, b, kNearest);
}
[[gnu::always_inline]] TEXEL_RUN_AVX512 inline __m512 sub16(__m512 a, __m512 b) {
  return _mm512_mask_sub_round_ps(a, 0xffff, a, b, kNearest);
}
[[gnu::always_inline]] TEXEL_RUN_AVX512 inline __m512 mul16(__m512 a, __m512 b) {
  return _mm512_mask_mul_round_ps(a, 0xffff, a, b, kNearest);
}
[[gnu::always_inline]] TEXEL_RUN_AVX512 inline __m512 div16(__m512 a, __m512 b) {
  return _mm512_mask_div_round_ps(a, 0xffff, a, b, kNearest);
}
// One of the triangle's planes (a Lanes4 splat, LanePlanes) in all sixteen lanes.
[[gnu::always_inline]] TEXEL_RUN_AVX512 inline __m512 allQuads(const Lanes4& v) {
  return _mm512_set1_ps(_mm_cvtss_f32(v.v));
}

// pairBarycentric of a run's four quads, quad j's edge function at its lane 2 e + j quadStep:
// int64 to float in one rounding (exact as doubles below 2^51, so the pair's two steps give
// the same float), times invArea. Quad j's lanes 4 j .. 4 j + 3.
[[gnu::always_inline]] TEXEL_RUN_AVX512 inline __m512 runBarycentric(int64_t e, int64_t quadStep,
                                                                     const int64_t offset[4], __m512 invArea) {
  const __m512i lanes = _mm512_mask_broadcast_i64x4(_mm512_setzero_si512(), 0xff,
                                                    _mm256_loadu_si256(reinterpret_cast<const __m256i*>(offset)));
  const __m512i step = _mm512_set1_epi64(quadStep);
  const __m512i quads01 = _mm512_add_epi64(_mm512_set1_epi64(e), _mm512_mask_mov_epi64(_mm512_setzero_si512(), 0xf0, step));
  const __m512i quads23 = _mm512_add_epi64(quads01, _mm512_add_epi64(step, step));
  const __m256 f01 = _mm512_cvtepi64_ps(_mm512_add_epi64(quads01, lanes));
  const __m256 f23 = _mm512_cvtepi64_ps(_mm512_add_epi64(quads23, lanes));
  return mul16(_mm512_insertf32x8(_mm512_castps256_ps512(f01), f23, 1), invArea);
}

// Quad j's four lanes of v (lanes 4 j .. 4 j + 3) to q_j.
[[gnu::always_inline]] TEXEL_RUN_AVX512 inline void storeQuarters(__m512 v, float* q0, float* q1, float* q2,
                                                                  float* q3) {
  const __m128 none = _mm_setzero_ps();
  _mm_storeu_ps(q0, _mm512_mask_extractf32x4_ps(none, 0xf, v, 0));
  _mm_storeu_ps(q1, _mm512_mask_extractf32x4_ps(none, 0xf, v, 1));
  _mm_storeu_ps(q2, _mm512_mask_extractf32x4_ps(none, 0xf, v, 2));
  _mm_storeu_ps(q3, _mm512_mask_extractf32x4_ps(none, 0xf, v, 3));
}

// depthPasses on sixteen lanes: bit k set where lane k passes.
[[gnu::always_inline]] TEXEL_RUN_AVX512 inline unsigned runDepthPasses(DepthFunc func, __m512 z, __m512 stored) {
  switch (func) {
    case DepthFunc::Never: return 0u;
    case DepthFunc::Less: return _mm512_cmp_ps_mask(z, stored, _CMP_LT_OQ);
    case DepthFunc::Equal: return _mm512_cmp_ps_mask(z, stored, _CMP_EQ_OQ);
    case DepthFunc::LEqual: return _mm512_cmp_ps_mask(z, stored, _CMP_LE_OQ);
    case DepthFunc::Greater: return _mm512_cmp_ps_mask(z, stored, _CMP_GT_OQ);
    case DepthFunc::NotEqual: return _mm512_cmp_ps_mask(z, stored, _CMP_NEQ_UQ);  // true for NaN, as !=
    case DepthFunc::GEqual: return _mm512_cmp_ps_mask(z, stored, _CMP_GE_OQ);
    case DepthFunc::Always: return 0xffffu;
  }
  return 0u;
}

// prepareQuad of a run, four quads side by side wholly inside the triangle and the tile: quad
// j at (qx + 2 j, qy), whose lane 2 has the edge functions e + j (2 stepX), into p[j], each
// lane's operations prepareQuadPairAvx2's (prepareQuad's) on sixteen AVX-512 lanes. Bit j of
// the result: quad j is ready to shade.
template <class Shader, int N, QuadPass kPass>
TEXEL_RUN_AVX512 unsigned prepareRunAvx512(const LanePlanes<N>& planes, const EdgeSteps& steps, const DrawState& st,
                                           const PixelTarget& target, int qx, int qy, const int64_t e[3],
                                           PreparedQuad<Shader, N>* p) {
  static constexpr Qualifiers<typename Shader::Varyings> kQualifiers = shaderQualifiers<Shader>();
  const bool perspective = st.perspective == PerspectiveHint::Nicest;
  const __m512 invArea = allQuads(planes.invArea);
  const __m512 l1 = runBarycentric(e[1], 2 * steps.stepX[1], steps.lanes1, invArea);
  const __m512 l2 = runBarycentric(e[2], 2 * steps.stepX[2], steps.lanes2, invArea);
  const __m512 zSum = add16(add16(allQuads(planes.z0), mul16(l1, allQuads(planes.dz1))), mul16(l2, allQuads(planes.dz2)));
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f);
  const __m512 z = _mm512_mask_min_ps(one, 0xffff, _mm512_mask_max_ps(zero, 0xffff, zSum, zero), one);  // clamp01
  const __m512 l0 = sub16(sub16(one, l1), l2);
  for (int j = 0; j < 4; ++j) {
    p[j].px = QuadPixels(target, qx + 2 * j, qy);
    p[j].qx = qx + 2 * j;
    p[j].qy = qy;
    p[j].live = 0xfu;
  }
  if constexpr (kPass == QuadPass::Forward) {
    // depthTest on all four: each row's eight pixels in one load
    if (st.depth.test && st.depth.func != DepthFunc::Always) {
      const __m512 top = _mm512_castps256_ps512(_mm256_loadu_ps(p[0].px.depth[0]));
      const __m512 bottom = _mm512_castps256_ps512(_mm256_loadu_ps(p[0].px.depth[1]));
      // quad j's lanes: top 2 j, 2 j + 1, bottom 2 j, 2 j + 1 (bottom's indices from 16 on)
      const __m512i order = _mm512_setr_epi32(0, 1, 16, 17, 2, 3, 18, 19, 4, 5, 20, 21, 6, 7, 22, 23);
      const unsigned passes = runDepthPasses(st.depth.func, z, _mm512_permutex2var_ps(top, order, bottom));
      for (int j = 0; j < 4; ++j) p[j].live = (passes >> (4 * j)) & 0xfu;
    }
  }
  const __m512 p0 = mul16(l0, allQuads(planes.invW0));
  const __m512 p1 = mul16(l1, allQuads(planes.invW1));
  const __m512 p2 = mul16(l2, allQuads(planes.invW2));
  const __m512 sum = add16(add16(p0, p1), p2);
  // Eq. 14.9's perspective-correct barycentrics where 1/w is finite, as prepareQuad.
  const __mmask16 finite = _mm512_cmp_ps_mask(sum, _mm512_setzero_ps(), _CMP_GT_OQ) &
                           _mm512_cmp_ps_mask(sum, _mm512_set1_ps(3.0e38f), _CMP_LT_OQ);
  const __m512 b1 = _mm512_mask_blend_ps(finite, l1, div16(p1, sum));
  const __m512 b2 = _mm512_mask_blend_ps(finite, l2, div16(p2, sum));
  storeQuarters(z, p[0].z, p[1].z, p[2].z, p[3].z);
  storeQuarters(sum, p[0].oneOverW, p[1].oneOverW, p[2].oneOverW, p[3].oneOverW);
  for (int k = 0; k < N; ++k) {
    const Qualifier qualifier = kQualifiers[size_t(k)];
    __m512 v = allQuads(planes.a0[k]);
    if (qualifier != Qualifier::Flat) {
      const bool smooth = qualifier == Qualifier::Smooth && perspective;
      v = add16(add16(v, mul16(smooth ? b1 : l1, allQuads(planes.d1[k]))), mul16(smooth ? b2 : l2, allQuads(planes.d2[k])));
    }
    auto lanes = [k, p](int j) { return reinterpret_cast<float*>(&p[j].varyingLanes[k]); };
    storeQuarters(v, lanes(0), lanes(1), lanes(2), lanes(3));
  }
  unsigned ready = 0;
  for (int j = 0; j < 4; ++j) ready |= unsigned(p[j].live != 0) << j;
  return ready;
}

#undef TEXEL_RUN_AVX512

#endif

// Whether prepareRun takes a run: AVX-512, a shader that reads its varyings across the lanes,
// edge functions below 2^51.
template <class Shader>
bool preparesRuns(const EdgeSteps& steps) {
#if defined(__x86_64__)
  if constexpr (ReadsVaryingsAcrossLanes<Shader>) return steps.below2p51 && simd::active() == simd::Level::AVX512;
#endif
  return false;
}

// prepareQuad of a run of four quads wholly inside the triangle and the tile, p[j] at
// (qx + 2 j, qy), whose lane 2 has the edge functions e + j (2 stepX), where preparesRuns holds.
// Bit j of the result: quad j is ready to shade.
template <class Shader, int N, QuadPass kPass = QuadPass::Forward>
unsigned prepareRun(const LanePlanes<N>& planes, const DrawState& st, const PixelTarget& target, int qx, int qy,
                    const int64_t e[3], const EdgeSteps& steps, PreparedQuad<Shader, N>* p) {
#if defined(__x86_64__)
  return prepareRunAvx512<Shader, N, kPass>(planes, steps, st, target, qx, qy, e, p);
#else
  (void)planes, (void)st, (void)target, (void)qx, (void)qy, (void)e, (void)steps, (void)p;
  return 0u;
#endif
}

// prepareQuad of two covered quads of the triangle with `planes` and `steps`, into p[0] and
// p[1]: on AVX2 at once, else one by one. Bit q of the result: quad q is ready to shade
// (prepareQuad returned true for it).
template <class Shader, int N, QuadPass kPass = QuadPass::Forward>
unsigned prepareQuadPair(const LanePlanes<N>& planes, const EdgeSteps& steps, const DrawState& st,
                         const PixelTarget& target, const CoveredQuad quad[2], PreparedQuad<Shader, N>* p) {
#if defined(__x86_64__)
  if constexpr (ReadsVaryingsAcrossLanes<Shader>) {
    if (steps.below2p51 && simd::active() >= simd::Level::AVX2)
      return prepareQuadPairAvx2<Shader, N, kPass, false>(planes, steps, st, target, quad, p);
  }
#endif
  unsigned ready = 0;
  for (int q = 0; q < 2; ++q)
    if (prepareQuad<Shader, N, kPass>(planes, st, target, quad[q].qx, quad[q].qy, quad[q].e, steps, quad[q].mask,
                                      p[q]))
      ready |= 1u << q;
  return ready;
}

// prepareQuadPair of a stamp's two quads, both wholly covered: p[0] at (qx, qy), whose lane 2
// has the edge functions e, and p[1] at (qx + 2, qy).
template <class Shader, int N, QuadPass kPass = QuadPass::Forward>
unsigned prepareStamp(const LanePlanes<N>& planes, const DrawState& st, const PixelTarget& target, int qx, int qy,
                      const int64_t e[3], const EdgeSteps& steps, PreparedQuad<Shader, N>* p) {
#if defined(__x86_64__)
  if constexpr (ReadsVaryingsAcrossLanes<Shader>) {
    if (steps.below2p51 && simd::active() >= simd::Level::AVX2) {
      const CoveredQuad first[2] = {{qx, qy, {e[0], e[1], e[2]}, 0xfu}, {}};
      return prepareQuadPairAvx2<Shader, N, kPass, true>(planes, steps, st, target, first, p);
    }
  }
#endif
  const CoveredQuad quad[2] = {{qx, qy, {e[0], e[1], e[2]}, 0xfu},
                               {qx + 2,
                                qy,
                                {e[0] + 2 * steps.stepX[0], e[1] + 2 * steps.stepX[1], e[2] + 2 * steps.stepX[2]},
                                0xfu}};
  return prepareQuadPair<Shader, N, kPass>(planes, steps, st, target, quad, p);
}

}  // namespace texel::raster
