// texel/pipeline/tile_buffer.hpp — a tile's own copy of its pixels, for the draw that carries
// out the tile's deferred clears (Framebuffer::clearColor, clearDepth, deferredOn).
//
// The tile is cleared in the buffer, where it stays in cache while its triangles are
// rasterized, and then written to the framebuffer with non-temporal stores: the framebuffer's
// cache lines are written whole without being read first, so a cleared frame costs its
// buffers' bytes once, on the way out, instead of being read in, cleared and written back.
#pragma once

#include <cstdint>

#include "texel/pipeline/context.hpp"
#include "texel/pipeline/framebuffer.hpp"
#include "texel/pipeline/rasterizer.hpp"

namespace texel {

struct TileBuffer {
  alignas(64) uint32_t color[kTileSize * kTileSize];
  alignas(64) float depth[kTileSize * kTileSize];

  // The calling thread's tile buffer (32 KiB, one per thread whatever the shader).
  static TileBuffer& ofThisThread();

  // The pixels [x0, x1) x [y0, y1) of fb (a tile, inside the framebuffer): each buffer the
  // clear's value where `clear` clears it, else copied from the framebuffer.
  void load(Framebuffer& fb, const Framebuffer::DeferredClear& clear, int x0, int y0, int x1, int y1);
  // The buffer's pixels as the rasterizer's target: pixel (x0, y0) first, rows kTileSize apart.
  raster::PixelTarget target(const Framebuffer& fb, int x0, int y0) {
    return {color, depth, size_t(kTileSize), x0, y0, fb.height() - 1};
  }
  // Writes the pixels back to [x0, x1) x [y0, y1) of fb (streaming stores, which the thread
  // pool fences once the thread's part of the loop is done: thread_pool.hpp).
  void store(Framebuffer& fb, int x0, int y0, int x1, int y1) const;
};

}  // namespace texel
