// Hidden-surface removal's depth pass on 8x2 stamps with AVX-512 (texel/pipeline/depth_pass.hpp).
// Lane k of the stamp at (x, y) is pixel (x + k % 8, y + k / 8): lanes 0-7 its quad row's
// bottom pixel row, 8-15 its top row, so that lanes 2j, 2j + 1, 2j + 8, 2j + 9 are the stamp's
// quad j. Compiled with -ffp-contract=off, so that no multiply-add is fused.
#include "texel/pipeline/depth_pass.hpp"

#include <algorithm>

#include "texel/pipeline/rasterizer.hpp"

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
[[gnu::always_inline]] TEXEL_AVX512 inline __mmask16 depthPasses16(DepthFunc func, __m512 z, __m512 stored) {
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

// A triangle's stamps over one tile: the quads' span (forEachCoveredQuad's), each edge's
// values at a stamp's lanes relative to its bottom-left pixel, its bias and steps, and the
// depth plane.
struct StampEdges {
  int qx0, qy0, qx1, qy1;
  __m512i laneBottom[3], laneTop[3], bias[3];
  int64_t stampStep[3], rowStep[3];
  __m512 invArea, z0, dz1, dz2;
};

// false where the triangle has no quad in the tile.
[[gnu::always_inline]] TEXEL_AVX512 inline bool stampEdgesOf(const DepthTriangle& t, const TileRect& r,
                                                             StampEdges& s) {
  // Quads are aligned to even pixel coordinates; the stamps start at the first quad.
  s.qx0 = std::max(t.minX, r.x0) & ~1, s.qy0 = std::max(t.minY, r.y0) & ~1;
  s.qx1 = std::min(t.maxX, r.x1 - 1), s.qy1 = std::min(t.maxY, r.y1 - 1);
  if (s.qx0 > s.qx1 || s.qy0 > s.qy1) return false;
  const __m512i column = _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 6, 7);
  for (int i = 0; i < 3; ++i) {
    const int64_t stepX = t.A[i] * setup::kOne, stepY = t.B[i] * setup::kOne;
    s.laneBottom[i] = _mm512_mullo_epi64(column, _mm512_set1_epi64(stepX));
    s.laneTop[i] = _mm512_add_epi64(s.laneBottom[i], _mm512_set1_epi64(stepY));
    s.bias[i] = _mm512_set1_epi64(t.bias[i]);
    s.stampStep[i] = 8 * stepX;
    s.rowStep[i] = 2 * stepY;
  }
  s.invArea = _mm512_set1_ps(t.invArea), s.z0 = _mm512_set1_ps(t.z0);
  s.dz1 = _mm512_set1_ps(t.dz1), s.dz2 = _mm512_set1_ps(t.dz2);
  return true;
}

// Which rows of the quad row at qy lie inside the tile: bit 0 the bottom one, bit 1 the top.
inline unsigned rowsInside(const TileRect& r, int qy) {
  return unsigned(qy >= r.y0 && qy < r.y1) | unsigned(qy + 1 >= r.y0 && qy + 1 < r.y1) << 1;
}

// Sixteen int64 edge values as floats, l = float(E) * invArea: lanes 0-7 from `bottom`,
// 8-15 from `top`.
[[gnu::always_inline]] TEXEL_AVX512 inline __m512 barycentric(__m512i bottom, __m512i top, __m512 invArea) {
  const __m512 e = _mm512_insertf32x8(_mm512_castps256_ps512(_mm512_cvtepi64_ps(bottom)), _mm512_cvtepi64_ps(top), 1);
  return _mm512_mul_ps(e, invArea);
}

// The stamp whose bottom-left pixel has the edge functions e: its lanes covered among
// `inside` (returned), and for them l1, l2 and z (QuadDepth's clamp01(z0 + l1 dz1 + l2 dz2),
// NaN -> 0: maxps gives its second operand).
struct Stamp {
  __m512 l1, l2, z;
};
[[gnu::always_inline]] TEXEL_AVX512 inline __mmask16 coverStamp(const StampEdges& s, const int64_t e[3],
                                                                __mmask16 inside, Stamp& out) {
  __m512i bottom[3], top[3];
  for (int i = 0; i < 3; ++i) {
    const __m512i ei = _mm512_set1_epi64(e[i]);
    bottom[i] = _mm512_add_epi64(ei, s.laneBottom[i]);
    top[i] = _mm512_add_epi64(ei, s.laneTop[i]);
    inside &= __mmask16(_mm512_cmpge_epi64_mask(bottom[i], s.bias[i]) |
                        unsigned(_mm512_cmpge_epi64_mask(top[i], s.bias[i])) << 8);
  }
  if (!inside) return 0;
  out.l1 = barycentric(bottom[1], top[1], s.invArea);
  out.l2 = barycentric(bottom[2], top[2], s.invArea);
  const __m512 sum = _mm512_add_ps(_mm512_add_ps(s.z0, _mm512_mul_ps(out.l1, s.dz1)), _mm512_mul_ps(out.l2, s.dz2));
  out.z = _mm512_min_ps(_mm512_max_ps(sum, _mm512_setzero_ps()), _mm512_set1_ps(1.0f));
  return inside;
}

// The lanes of `lanes` whose z passes the depth test against the rows at `bottom` and `top`
// (each read only where a lane of its row is in `lanes`).
[[gnu::always_inline]] TEXEL_AVX512 inline __mmask16 depthTest16(const DepthState& depth, __m512 z,
                                                                 const float* bottom, const float* top,
                                                                 __mmask16 lanes) {
  if (!depth.test) return lanes;
  const __m256 storedBottom = _mm256_maskz_loadu_ps(__mmask8(lanes), bottom);
  const __m256 storedTop = _mm256_maskz_loadu_ps(__mmask8(lanes >> 8), top);
  const __m512 stored = _mm512_insertf32x8(_mm512_castps256_ps512(storedBottom), storedTop, 1);
  return lanes & depthPasses16(depth.func, z, stored);
}

// The stamp's quads with a lane in `lanes`: bit 2j for quad j (lanes 2j, 2j + 1 of either row).
inline unsigned quadsOf(unsigned lanes) {
  const unsigned either = (lanes | lanes >> 8) & 0xffu;
  return (either | either >> 1) & 0x55u;
}

// The quad's rows in the target, as QuadPixels has them (above the framebuffer's last row the
// top lanes are never inside, and the row stays inside the buffer): offsets of x = target.x0.
inline void targetRows(const PixelTarget& target, int qy, size_t& bottom, size_t& top) {
  bottom = size_t(qy - target.y0) * target.pitch;
  top = qy < target.lastRow ? bottom + target.pitch : bottom;
}

}  // namespace

TEXEL_AVX512 bool depthPassAvx512(const DepthTriangle& t, const TileRect& r, const DepthState& depth,
                                  const PixelTarget& target, TileOwners& owners, uint32_t id, uint64_t& quads) {
  quads = 0;
  StampEdges s;
  if (!stampEdgesOf(t, r, s)) return true;
  const __m256i ids = _mm256_set1_epi32(int(id));
  const bool writeDepth = depth.test && depth.write;
  int64_t rowStart[3];
  edgesAt(t, s.qx0, s.qy0, rowStart);
  for (int qy = s.qy0; qy <= s.qy1; qy += 2) {
    const unsigned rows = rowsInside(r, qy);
    int64_t e[3] = {rowStart[0], rowStart[1], rowStart[2]};
    for (int i = 0; i < 3; ++i) rowStart[i] += s.rowStep[i];
    if (!rows) continue;
    size_t bottomRow, topRow;
    targetRows(target, qy, bottomRow, topRow);
    for (int x = s.qx0; x <= s.qx1; x += 8, e[0] += s.stampStep[0], e[1] += s.stampStep[1], e[2] += s.stampStep[2]) {
      const unsigned columns = columnsInside(x, r.x0, r.x1);
      const __mmask16 inside = __mmask16((rows & 1u ? columns : 0u) | (rows & 2u ? columns << 8 : 0u));
      Stamp stamp;
      const __mmask16 covered = coverStamp(s, e, inside, stamp);
      if (!covered) continue;
      float* const depthBottom = target.depth + bottomRow + size_t(x - target.x0);
      float* const depthTop = target.depth + topRow + size_t(x - target.x0);
      const __mmask16 live = depthTest16(depth, stamp.z, depthBottom, depthTop, covered);
      if (!live) continue;
      quads += unsigned(__builtin_popcount(quadsOf(live)));
      if (writeDepth) {
        _mm256_mask_storeu_ps(depthBottom, __mmask8(live), _mm512_castps512_ps256(stamp.z));
        _mm256_mask_storeu_ps(depthTop, __mmask8(live >> 8), _mm512_extractf32x8_ps(stamp.z, 1));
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
