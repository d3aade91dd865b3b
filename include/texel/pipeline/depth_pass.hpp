// texel/pipeline/depth_pass.hpp — the depth pass of hidden-surface removal (hidden_surface.hpp):
// one triangle of a tile's bin rasterized for depth alone, each covered pixel depth-tested
// (§17.3.4) and written as the forward path would, and the pixels that pass given the
// triangle as their owner.
//
// Two versions give the same bits. The portable one walks the triangle's quads as the
// forward path does (forEachCoveredQuad, QuadDepth, depthTest). With AVX-512 the pass runs on
// 8x2 stamps instead (depth_pass.cpp): four quads of a quad row on sixteen lanes, each pixel's
// edge functions exactly in 64-bit lanes, the coverage test E_i >= bias_i,
// l_i = float(E_i) * invArea (cvtqq2ps rounds as cvtsi2ss does),
// z = clamp01((z0 + l1 dz1) + l2 dz2) and the comparison as masks, the loads and stores of
// depth and owners masked: some 55 instructions an empty stamp and 120 a covered one (four
// quads), where the quad walk took about 250 a quad (`cubes`, whose depth pass was 40 % of
// its frame: 55 -> 42 ms at one thread). A pixel's
// depth and owner depend only on that pixel, so the grouping changes nothing. (The forward
// path's walk on the same stamps, each quad's values handed on to its interpolation, measured
// no faster: for large triangles the walk's spans already skip the edge tests.)
#pragma once

#include <cstdint>

#include "texel/pipeline/context.hpp"  // kTileSize
#include "texel/pipeline/quad_lanes.hpp"
#include "texel/pipeline/rasterizer.hpp"
#include "texel/pipeline/setup.hpp"
#include "texel/pipeline/simd.hpp"
#include "texel/pipeline/state.hpp"

namespace texel::raster {

// Which triangle of a tile's bin owns each pixel of the tile. The origin is the tile's
// lower-left corner rounded down to even coordinates (quads are aligned to those), so a
// tile's quads fit in (kTileSize + 2)^2 pixels even when the scissor cuts it at odd ones.
struct TileOwners {
  static constexpr uint32_t kNone = ~0u;
  static constexpr int kSide = kTileSize + 2;
  int x0, y0;
  uint32_t owner[kSide * kSide];

  explicit TileOwners(const TileRect& r) : x0(r.x0 & ~1), y0(r.y0 & ~1) {
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) at(x, y) = kNone;
  }
  uint32_t& at(int x, int y) { return owner[(y - y0) * kSide + (x - x0)]; }
};

// What the depth pass reads of a set-up triangle (setup.hpp), whatever its varyings.
struct DepthTriangle {
  int64_t A[3], B[3], C[3];  // E_i(X, Y) = A X + B Y + C
  int64_t bias[3];           // inside where E_i >= bias_i
  int minX, minY, maxX, maxY;
  float invArea, z0, dz1, dz2;

  template <int N>
  static DepthTriangle of(const setup::Triangle<N>& t) {
    DepthTriangle d;
    for (size_t i = 0; i < 3; ++i) {
      d.A[i] = t.A[i];
      d.B[i] = t.B[i];
      d.C[i] = t.C[i];
      d.bias[i] = t.bias[i];
    }
    d.minX = t.minX, d.minY = t.minY, d.maxX = t.maxX, d.maxY = t.maxY;
    d.invArea = t.invArea, d.z0 = t.z0, d.dz1 = t.dz1, d.dz2 = t.dz2;
    return d;
  }
};

// The AVX-512 version (depth_pass.cpp): the pass of triangle t, named `id`, over the tile r;
// returns the quads with a pixel that passed, as depthPass counts them. false (nothing done)
// where the CPU has no AVX-512.
bool depthPassAvx512(const DepthTriangle& t, const TileRect& r, const DepthState& depth,
                     const PixelTarget& target, TileOwners& owners, uint32_t id, uint64_t& quads);

// The depth pass of triangle t, named `id` in the tile's bin, over the tile r: each covered
// pixel's depth test and write, in the state `depth`, and the pixels that pass owned by t.
// Returns the number of quads with a pixel that passed (the quads the forward path would
// shade).
template <int N>
uint64_t depthPass(const setup::Triangle<N>& t, const TileRect& r, const DepthState& depth,
                   const PixelTarget& target, TileOwners& owners, uint32_t id) {
  uint64_t quads = 0;
#if defined(__x86_64__)
  if (simd::active() == simd::Level::AVX512 &&
      depthPassAvx512(DepthTriangle::of(t), r, depth, target, owners, id, quads))
    return quads;
#endif
  const DepthPlanes planes = DepthPlanes::of(t);
  const EdgeSteps steps = EdgeSteps::of(t);
  const bool writeDepth = depth.test && depth.write;
  forEachCoveredQuad(t, steps, r, [&](int qx, int qy, const int64_t e[3], unsigned mask) {
    const QuadDepth d = QuadDepth::of(planes, e, steps);
    const QuadPixels px(target, qx, qy);
    const unsigned live = depthTest(depth, px, d.z, mask);
    if (!live) return;
    ++quads;
    if (writeDepth) {
      float z[4];
      d.z.store(z);
      writeLanes(px.depth, z, live);
    }
    uint32_t* rows[2] = {&owners.at(qx, qy + 1), &owners.at(qx, qy)};
    const uint32_t ids[4] = {id, id, id, id};
    writeLanes(rows, ids, live);
  });
  return quads;
}

}  // namespace texel::raster
