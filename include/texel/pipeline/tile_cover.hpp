// texel/pipeline/tile_cover.hpp — a cleared tile that one of its triangles covers whole.
//
// The draw that carries out a deferred clear fills each tile's buffer with the clear values
// before its triangles are rasterized (TileBuffer::load). Where the first of the tile's
// triangles, in submission order, that reaches any of its pixels covers all of them, passes
// the depth test against the cleared depth at each and writes both its colour and its depth
// there, none of those values is ever read or kept: the fill can be left out, the triangles
// before it (which reach none of the tile's pixels) too, and it can be drawn with the depth
// test's result it is known to have (GL_ALWAYS). The pixels come out bit for bit as they
// would with the fill.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

#include "texel/pipeline/framebuffer.hpp"
#include "texel/pipeline/hidden_surface.hpp"
#include "texel/pipeline/rasterizer.hpp"
#include "texel/pipeline/setup.hpp"
#include "texel/pipeline/state.hpp"

namespace texel::raster {

// How triangle t lies over the pixels [x0, x1) x [y0, y1): no pixel centre inside it, every
// one, or some. A centre is inside where all three E_i >= bias_i (setup.hpp); each E_i is
// linear in x and y, so its least and greatest values over the rectangle's centres are at
// the four corner pixels'.
enum class TileCover { Outside, Whole, Part };
template <int N>
TileCover tileCover(const setup::Triangle<N>& t, int x0, int y0, int x1, int y1) {
  int64_t corner[4][3];
  edgesAt(t, x0, y0, corner[0]);
  edgesAt(t, x1 - 1, y0, corner[1]);
  edgesAt(t, x0, y1 - 1, corner[2]);
  edgesAt(t, x1 - 1, y1 - 1, corner[3]);
  bool whole = true;
  for (int i = 0; i < 3; ++i) {
    int inside = 0;
    for (const int64_t* e : corner) inside += e[i] >= t.bias[size_t(i)] ? 1 : 0;
    if (inside == 0) return TileCover::Outside;
    whole = whole && inside == 4;
  }
  return whole ? TileCover::Whole : TileCover::Part;
}

// Whether the draw's state lets a triangle that covers a tile whole make the tile's deferred
// `clear` needless, as above: both buffers cleared, the shader never discards
// (HiddenSurfaceRemovable), blending off, colour and depth writes on, the test GL_LESS or
// GL_LEQUAL against a positive cleared depth.
template <class Shader>
bool clearMayBeNeedless(const DrawState& st, const Framebuffer::DeferredClear& clear) {
  if constexpr (!HiddenSurfaceRemovable<Shader>) {
    return false;
  } else {
    if (!clear.color || !clear.depth || !(*clear.depth > 0.0f)) return false;
    if (st.blend.enabled || !st.colorWrite || !st.depth.test || !st.depth.write) return false;
    return st.depth.func == DepthFunc::Less || st.depth.func == DepthFunc::LEqual;
  }
}

// Whether every pixel of triangle t is nearer than the cleared depth (GL_LESS and GL_LEQUAL
// pass). Inside the triangle a pixel's depth, clamp01(z0 + l1 dz1 + l2 dz2) (prepareQuad), is
// a convex combination of the vertices' depths but for the rounding of its few float
// operations, which `slack` bounds with a wide margin; clamped to [0, 1], it stays below a
// positive cleared depth that the largest vertex depth plus that margin is below. (False for
// NaN, and for a point's square.)
template <int N>
bool nearerThanCleared(const setup::Triangle<N>& t, float clearedDepth) {
  if (t.isPoint) return false;
  const float zMax = std::max({t.z0, t.z0 + t.dz1, t.z0 + t.dz2});
  const float slack = 1e-6f * (1.0f + std::abs(t.z0) + std::abs(t.dz1) + std::abs(t.dz2));
  return zMax + slack < clearedDepth;
}

// The position in `bin` of the triangle that makes the deferred `clear` of the tile
// [x0, x1) x [y0, y1) needless — the first that reaches any of its pixels, where it covers them
// all and is nearer than the cleared depth — or bin.size() where there is none, or where the
// tile does not hold both clears (Framebuffer::deferredOn: its depths are then its own). The
// caller has found clearMayBeNeedless for the draw.
template <int N, class TriangleOf>
size_t clearingTriangle(std::span<const uint32_t> bin, TriangleOf&& triangleOf, const Framebuffer::DeferredClear& clear,
                        int x0, int y0, int x1, int y1) {
  if (!clear.color || !clear.depth) return bin.size();
  for (size_t k = 0; k < bin.size(); ++k) {
    const setup::Triangle<N>& t = triangleOf(bin[k]);
    const TileCover cover = tileCover(t, x0, y0, x1, y1);
    if (cover == TileCover::Outside) continue;
    return cover == TileCover::Whole && nearerThanCleared(t, *clear.depth) ? k : bin.size();
  }
  return bin.size();
}

}  // namespace texel::raster
