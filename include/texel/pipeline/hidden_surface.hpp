// texel/pipeline/hidden_surface.hpp — hidden-surface removal before shading, per tile: the
// tile's triangles are first rasterized for depth alone, recording for each pixel which
// triangle's fragment was the last to pass the depth test; then each quad is shaded once for
// each triangle that owns one of its pixels, for those pixels only. (Tile-based GPUs call
// this deferred shading; a visibility buffer holds the owners.)
//
// The picture is the forward one bit for bit when the draw meets three conditions, which
// draw.hpp checks:
//   - blending is off, so a pixel's colour is the colour of the last fragment written to it,
//     whatever came before: the owner's;
//   - the shader never discards, so whether a fragment is written depends only on the depth
//     test, which the depth pass runs in submission order exactly as the forward path would
//     (the depth buffer passes through the same values, GL_LESS ties go to the first, LEQUAL
//     ties to the last fragment);
//   - the shader has no side effects, so leaving the hidden fragments unshaded changes
//     nothing else.
// A lane's colour does not depend on which other lanes of its quad run (fragment.hpp's quad
// contract): the helpers still give the derivatives, from the owner's own interpolation.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "texel/huge_pages.hpp"
#include "texel/pipeline/context.hpp"
#include "texel/pipeline/depth_pass.hpp"
#include "texel/pipeline/rasterizer.hpp"

namespace texel {

// A shader declares that texel may shade only the fragments that stay visible with
//   static constexpr bool hiddenSurfaceRemoval = true;
// which promises that it never discards and has no side effects.
template <class Shader>
concept HiddenSurfaceRemovable = requires {
  requires bool(Shader::hiddenSurfaceRemoval);
};

namespace raster {

// The area, in pixels, of the part of triangle t inside the window rectangle
// [x0, x1) x [y0, y1): the rectangle clipped by the three edges (E_i >= 0, setup.hpp; pixel
// x's left side is X = x * kOne), then the shoelace formula.
template <int N>
double coveredArea(const setup::Triangle<N>& t, int x0, int y0, int x1, int y1) {
  constexpr int kMax = 4 + 3;  // each edge adds at most one corner
  double px[kMax], py[kMax];
  const double one = double(setup::kOne);
  int n = 4;
  px[0] = x0 * one, py[0] = y0 * one;
  px[1] = x1 * one, py[1] = y0 * one;
  px[2] = x1 * one, py[2] = y1 * one;
  px[3] = x0 * one, py[3] = y1 * one;
  for (int i = 0; i < 3 && n > 0; ++i) {
    const double A = double(t.A[size_t(i)]), B = double(t.B[size_t(i)]), C = double(t.C[size_t(i)]);
    double qx[kMax], qy[kMax];
    int m = 0;
    for (int k = 0; k < n; ++k) {
      const int j = (k + 1) % n;
      const double dk = A * px[k] + B * py[k] + C, dj = A * px[j] + B * py[j] + C;
      if (dk >= 0 && m < kMax) qx[m] = px[k], qy[m++] = py[k];
      if ((dk >= 0) != (dj >= 0) && m < kMax) {
        const double s = dk / (dk - dj);
        qx[m] = px[k] + s * (px[j] - px[k]), qy[m++] = py[k] + s * (py[j] - py[k]);
      }
    }
    n = m;
    std::copy_n(qx, m, px);
    std::copy_n(qy, m, py);
  }
  double twice = 0;
  for (int k = 0; k < n; ++k) twice += px[k] * py[(k + 1) % n] - px[(k + 1) % n] * py[k];
  return std::abs(twice) / (2 * one * one);
}

// Adds to coverage[tile] the pixel area that triangle t covers in each tile its box touches,
// inside the raster area [rx0, rx1) x [ry0, ry1): exactly for a triangle larger than a
// tile, and for a smaller one its area spread evenly over the tiles (one, mostly).
template <int N>
void addCoverage(const setup::Triangle<N>& t, int tilesX, int rx0, int ry0, int rx1, int ry1,
                 std::vector<float>& coverage) {
  const int tx0 = t.minX / kTileSize, tx1 = t.maxX / kTileSize, ty0 = t.minY / kTileSize, ty1 = t.maxY / kTileSize;
  const int tiles = (tx1 - tx0 + 1) * (ty1 - ty0 + 1);
  // 1 / invArea is twice the area in fixed-point units (setup.hpp).
  const double area = 1.0 / (double(t.invArea) * double(2 * setup::kOne * setup::kOne));
  const bool exact = area > double(kTileSize * kTileSize) && tiles > 1;
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx) {
      float& c = coverage[size_t(ty) * size_t(tilesX) + size_t(tx)];
      if (!exact) {
        c += float(area / tiles);
        continue;
      }
      c += float(coveredArea(t, std::max(rx0, tx * kTileSize), std::max(ry0, ty * kTileSize),
                             std::min(rx1, (tx + 1) * kTileSize), std::min(ry1, (ty + 1) * kTileSize)));
    }
}

// A quad's four owners (TileOwners), and which lanes a given triangle owns: bit l where
// id[l] == k (SSE2: the four compared at once).
struct QuadOwners {
#if defined(__SSE2__)
  __m128i ids;
  explicit QuadOwners(const uint32_t id[4]) : ids(_mm_loadu_si128(reinterpret_cast<const __m128i*>(id))) {}
  unsigned lanesOf(uint32_t k) const {
    return unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(ids, _mm_set1_epi32(int(k))))));
  }
#else
  uint32_t ids[4];
  explicit QuadOwners(const uint32_t id[4]) { std::memcpy(ids, id, sizeof ids); }
  unsigned lanesOf(uint32_t k) const {
    unsigned lanes = 0;
    for (int l = 0; l < 4; ++l) lanes |= unsigned(ids[l] == k) << l;
    return lanes;
  }
#endif
};

// What a tile's hidden-surface removal saved: the quads the forward path would have shaded
// (a triangle's quad with a lane past the depth test at its turn) and the quads shaded.
struct ResolveCounts {
  uint64_t forwardQuads = 0, shadedQuads = 0;
};

// Rasterizes the triangles of one tile's bin (bin[k] is named by triangleOf) with
// hidden-surface removal; the same picture as rasterizeTriangle over the bin in order.
template <class Shader, int N, class TriangleOf>
ResolveCounts rasterizeTileResolved(std::span<const uint32_t> bin, TriangleOf&& triangleOf, const TileRect& r,
                           const DrawState& st, const typename Shader::Uniforms& u, const PixelTarget& target) {
  TileOwners owners(r);
  ResolveCounts counts;
  // Pass 1, depth: each covered pixel's depth test and write (depth_pass.hpp), in submission
  // order; the pixels that pass take the triangle as their owner.
  for (size_t k = 0; k < bin.size(); ++k)
    counts.forwardQuads += depthPass(triangleOf(bin[k]), r, st.depth, target, owners, uint32_t(k));

  if (!st.colorWrite) return counts;  // nothing to shade: the shader has no other effect

  // Pass 2, shading: each quad once per owner, with the owner's lanes running. A triangle's
  // interpolation planes are made the first time it owns a quad and kept for the tile (in
  // this thread's cache, stamped with the tile it was made for). The stamps are zeroed as
  // the cache grows; the planes (some 700 bytes a triangle) are left unwritten until a
  // triangle owns a quad (BufferAllocator), so a tile of many hidden triangles does not
  // write, and fault in, an entry for each of them.
  struct Owner {
    LanePlanes<N> planes;
    EdgeSteps steps;
  };
  thread_local std::vector<Owner, BufferAllocator<Owner>> cache;
  thread_local std::vector<uint64_t> stamps;
  thread_local uint64_t stamp = 0;
  if (cache.size() < bin.size()) {
    cache.resize(bin.size());
    stamps.resize(bin.size(), 0);
  }
  ++stamp;
  // With a pair form, quads are shaded in batches, two at a time, whoever owns them: in this
  // pass no two shadings share a pixel and none writes depth, so their order does not matter.
  QuadBatch<Shader, N, QuadPass::Resolved> batch;
  PreparedQuad<Shader, N> quad;  // without a pair form, each quad in turn
  QuadScratch scratch;
  for (int qy = owners.y0; qy < r.y1; qy += 2)
    for (int qx = owners.x0; qx < r.x1; qx += 2) {
      const unsigned inside = lanesInside(r, qx, qy);
      uint32_t id[4];
      if (inside == 0xfu) {  // lanes 0, 1: the top row; 2, 3: the bottom row
        std::memcpy(id, &owners.at(qx, qy + 1), 2 * sizeof(uint32_t));
        std::memcpy(id + 2, &owners.at(qx, qy), 2 * sizeof(uint32_t));
      } else {
        for (int l = 0; l < 4; ++l)
          id[l] = inside & (1u << l) ? owners.at(qx + kLaneDX[l], qy + kLaneDY[l]) : TileOwners::kNone;
      }
      const QuadOwners quadOwners(id);
      unsigned pending = ~quadOwners.lanesOf(TileOwners::kNone) & 0xfu;
      while (pending) {
        const uint32_t k = id[__builtin_ctz(pending)];
        const unsigned lanes = quadOwners.lanesOf(k);
        pending &= ~lanes;
        const setup::Triangle<N>& t = triangleOf(bin[k]);
        Owner& o = cache[k];
        if (stamps[k] != stamp) {
          o.planes = LanePlanes<N>::template of<Shader>(t);
          o.steps = EdgeSteps::of(t);
          stamps[k] = stamp;
        }
        int64_t e[3];
        edgesAt(t, qx, qy, e);
        ++counts.shadedQuads;
        if constexpr (HasQuadPairForm<Shader>) {
          prepareQuad<Shader, N, QuadPass::Resolved>(o.planes, st, target, qx, qy, e, o.steps, lanes, batch.next());
          batch.add(t);
          if (batch.count == batch.kMax) batch.shade(st, u);
        } else {
          shadeQuad<Shader, N, QuadPass::Resolved>(t, o.planes, st, u, target, qx, qy, e, o.steps, lanes, quad,
                                                   scratch);
        }
      }
    }
  if constexpr (HasQuadPairForm<Shader>) {
    if (batch.count) batch.shade(st, u);
  }
  return counts;
}

// Auto's choice, tile by tile, within one draw. A tile is a candidate when its triangles
// cover it more than kOverlap times over (addCoverage's estimate); but overlap alone does
// not say how much the forward path would shade in vain: that depends on the order of the
// triangles (drawn front to back, hidden fragments fail the depth test before any shading).
// So the draw's first candidate tiles, and then one in every kProbeEvery, are resolved and
// measured (ResolveCounts), and the others follow what the measurements say: resolved while
// the forward path would shade kGain times as many quads. The picture is the same whichever
// a tile takes, so the choice may follow the order the threads happen to take tiles in.
class ResolveChoice {
 public:
  static constexpr float kOverlap = 1.25f;
  static constexpr int kFirstProbes = 4, kProbeEvery = 16;
  static constexpr double kGain = 1.2;

  explicit ResolveChoice(HiddenSurfaces mode) : mode_(mode) {}

  // Whether the tile whose raster area is `area` pixels and whose triangles are estimated
  // to cover `covered` pixels is resolved.
  bool resolve(float covered, float area) {
    if (mode_ != HiddenSurfaces::Auto) return mode_ == HiddenSurfaces::Always;
    if (!(covered > kOverlap * area)) return false;
    const int n = candidates_.fetch_add(1, std::memory_order_relaxed);
    if (n < kFirstProbes || n % kProbeEvery == 0) return true;
    return double(forward_.load(std::memory_order_relaxed)) > kGain * double(shaded_.load(std::memory_order_relaxed));
  }
  void record(const ResolveCounts& c) {
    forward_.fetch_add(c.forwardQuads, std::memory_order_relaxed);
    shaded_.fetch_add(c.shadedQuads, std::memory_order_relaxed);
  }

 private:
  HiddenSurfaces mode_;
  std::atomic<int> candidates_{0};
  std::atomic<uint64_t> forward_{0}, shaded_{0};
};

}  // namespace raster
}  // namespace texel
