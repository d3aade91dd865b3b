// The depth pass on 8x2 stamps with AVX-512 (texel/pipeline/depth_pass.hpp). Lane k of a
// stamp at (x, y) is pixel (x + k % 8, y + k / 8): lanes 0-7 the quad row's bottom pixel row,
// 8-15 its top row, so that lanes 2j, 2j + 1, 2j + 8, 2j + 9 are the stamp's quad j. Each
// pixel gets what the portable pass computes for it: its edge functions exactly (int64), the
// same coverage test E_i >= bias_i, the same floats l_i = float(E_i) * invArea (cvtqq2ps
// rounds as cvtsi2ss does), z = clamp01((z0 + l1 dz1) + l2 dz2) and the same comparison.
// Compiled with -ffp-contract=off, so that no multiply-add is fused.
#include "texel/pipeline/depth_pass.hpp"

#include <algorithm>

#if defined(__x86_64__)
// GCC 12's AVX-512 headers start many intrinsics from _mm512_undefined_*, which its
// uninitialized-use warnings flag wherever they are inlined: off for this file.
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#endif

namespace texel::raster {

#if defined(__x86_64__)

#define TEXEL_AVX512 __attribute__((target("avx512f,avx512bw,avx512vl,avx512dq")))

namespace {

// §17.3.4's comparison of z against the stored depth on every lane; the predicates are
// those of the SSE comparisons depthPasses uses (true for NaN only in GL_NOTEQUAL).
TEXEL_AVX512 inline __mmask16 depthPasses16(DepthFunc func, __m512 z, __m512 stored) {
  switch (func) {
    case DepthFunc::Never: return 0;
    case DepthFunc::Less: return _mm512_cmp_ps_mask(z, stored, _CMP_LT_OS);
    case DepthFunc::Equal: return _mm512_cmp_ps_mask(z, stored, _CMP_EQ_OQ);
    case DepthFunc::LEqual: return _mm512_cmp_ps_mask(z, stored, _CMP_LE_OS);
    case DepthFunc::Greater: return _mm512_cmp_ps_mask(z, stored, _CMP_GT_OS);
    case DepthFunc::NotEqual: return _mm512_cmp_ps_mask(z, stored, _CMP_NEQ_UQ);
    case DepthFunc::GEqual: return _mm512_cmp_ps_mask(z, stored, _CMP_GE_OS);
    case DepthFunc::Always: return 0xffff;
  }
  return 0;
}

// The bits k of 0..7 where x + k lies in [x0, x1).
inline unsigned columnsInside(int x, int x0, int x1) {
  const int from = std::clamp(x0 - x, 0, 8), to = std::clamp(x1 - x, 0, 8);
  return to > from ? ((1u << to) - 1u) & ~((1u << from) - 1u) : 0u;
}

// Sixteen int64 edge values as floats, l = float(E) * invArea: lanes 0-7 from `bottom`,
// 8-15 from `top`.
TEXEL_AVX512 inline __m512 barycentric(__m512i bottom, __m512i top, __m512 invArea) {
  const __m512 e = _mm512_insertf32x8(_mm512_castps256_ps512(_mm512_cvtepi64_ps(bottom)), _mm512_cvtepi64_ps(top), 1);
  return _mm512_mul_ps(e, invArea);
}

}  // namespace

TEXEL_AVX512 bool depthPassAvx512(const DepthTriangle& t, const TileRect& r, const DepthState& depth,
                                  const PixelTarget& target, TileOwners& owners, uint32_t id, uint64_t& quads) {
  quads = 0;
  // Quads are aligned to even pixel coordinates; the stamps start at the first quad.
  const int qx0 = std::max(t.minX, r.x0) & ~1, qy0 = std::max(t.minY, r.y0) & ~1;
  const int qx1 = std::min(t.maxX, r.x1 - 1), qy1 = std::min(t.maxY, r.y1 - 1);
  if (qx0 > qx1 || qy0 > qy1) return true;

  // Each edge's values at the stamp's lanes relative to its bottom-left pixel, and its bias.
  const __m512i column = _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7);
  __m512i laneBottom[3], laneTop[3], bias[3];
  int64_t rowStart[3], stampStep[3], rowStep[3];
  const int64_t px = int64_t(qx0) * setup::kOne + setup::kHalf, py = int64_t(qy0) * setup::kOne + setup::kHalf;
  for (int i = 0; i < 3; ++i) {
    const int64_t stepX = t.A[i] * setup::kOne, stepY = t.B[i] * setup::kOne;
    laneBottom[i] = _mm512_mullo_epi64(column, _mm512_set1_epi64(stepX));
    laneTop[i] = _mm512_add_epi64(laneBottom[i], _mm512_set1_epi64(stepY));
    bias[i] = _mm512_set1_epi64(t.bias[i]);
    rowStart[i] = t.A[i] * px + t.B[i] * py + t.C[i];  // edgesAt(qx0, qy0)
    stampStep[i] = 8 * stepX;
    rowStep[i] = 2 * stepY;
  }
  const __m512 invArea = _mm512_set1_ps(t.invArea), z0 = _mm512_set1_ps(t.z0);
  const __m512 dz1 = _mm512_set1_ps(t.dz1), dz2 = _mm512_set1_ps(t.dz2);
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f);
  const __m256i ids = _mm256_set1_epi32(int(id));
  const bool writeDepth = depth.test && depth.write;

  for (int qy = qy0; qy <= qy1; qy += 2) {
    const unsigned rowsInside = unsigned(qy >= r.y0 && qy < r.y1) | unsigned(qy + 1 >= r.y0 && qy + 1 < r.y1) << 1;
    int64_t e[3] = {rowStart[0], rowStart[1], rowStart[2]};
    for (int i = 0; i < 3; ++i) rowStart[i] += rowStep[i];
    if (!rowsInside) continue;
    // The quad's rows in the target, as QuadPixels has them (above the framebuffer's last
    // row the top lanes are never inside, and the row stays inside the buffer).
    const size_t bottomRow = size_t(qy - target.y0) * target.pitch;
    const size_t topRow = qy < target.lastRow ? bottomRow + target.pitch : bottomRow;
    for (int x = qx0; x <= qx1; x += 8, e[0] += stampStep[0], e[1] += stampStep[1], e[2] += stampStep[2]) {
      const unsigned columns = columnsInside(x, r.x0, r.x1);
      __mmask16 inside = __mmask16((rowsInside & 1u ? columns : 0u) | (rowsInside & 2u ? columns << 8 : 0u));
      __m512i bottom[3], top[3];
      for (int i = 0; i < 3; ++i) {
        const __m512i ei = _mm512_set1_epi64(e[i]);
        bottom[i] = _mm512_add_epi64(ei, laneBottom[i]);
        top[i] = _mm512_add_epi64(ei, laneTop[i]);
        inside &= __mmask16(_mm512_cmpge_epi64_mask(bottom[i], bias[i]) |
                            unsigned(_mm512_cmpge_epi64_mask(top[i], bias[i])) << 8);
      }
      if (!inside) continue;
      // QuadDepth's z: clamp01(z0 + l1 dz1 + l2 dz2), NaN -> 0 (maxps gives its second operand).
      const __m512 l1 = barycentric(bottom[1], top[1], invArea), l2 = barycentric(bottom[2], top[2], invArea);
      const __m512 sum = _mm512_add_ps(_mm512_add_ps(z0, _mm512_mul_ps(l1, dz1)), _mm512_mul_ps(l2, dz2));
      const __m512 z = _mm512_min_ps(_mm512_max_ps(sum, zero), one);
      float* const depthBottom = target.depth + bottomRow + size_t(x - target.x0);
      float* const depthTop = target.depth + topRow + size_t(x - target.x0);
      __mmask16 live = inside;
      if (depth.test) {
        const __m256 storedBottom = _mm256_maskz_loadu_ps(__mmask8(inside), depthBottom);
        const __m256 storedTop = _mm256_maskz_loadu_ps(__mmask8(inside >> 8), depthTop);
        const __m512 stored = _mm512_insertf32x8(_mm512_castps256_ps512(storedBottom), storedTop, 1);
        live &= depthPasses16(depth.func, z, stored);
        if (!live) continue;
      }
      // The stamp's quads with a pixel that passed: quad j holds bits 2j, 2j + 1 of either row.
      const unsigned either = (unsigned(live) | unsigned(live) >> 8) & 0xffu;
      quads += unsigned(__builtin_popcount((either | either >> 1) & 0x55u));
      if (writeDepth) {
        _mm256_mask_storeu_ps(depthBottom, __mmask8(live), _mm512_castps512_ps256(z));
        _mm256_mask_storeu_ps(depthTop, __mmask8(live >> 8), _mm512_extractf32x8_ps(z, 1));
      }
      _mm256_mask_storeu_epi32(&owners.at(x, qy), __mmask8(live), ids);
      _mm256_mask_storeu_epi32(&owners.at(x, qy + 1), __mmask8(live >> 8), ids);
    }
  }
  return true;
}

#undef TEXEL_AVX512

#else

bool depthPassAvx512(const DepthTriangle&, const TileRect&, const DepthState&, const PixelTarget&, TileOwners&,
                     uint32_t, uint64_t&) {
  return false;
}

#endif

}  // namespace texel::raster
