// texel/pipeline/tile_order.hpp — the order in which a draw's tiles are rasterized.
//
// The raster stage hands its threads the tiles by task number, each thread a band of tasks
// first (Schedule::ByThread) and then what is left of the others'. Tasks go to the tile rows
// in the order 0, T, 2T, ..., then 1, T + 1, ..., for T threads, so that each thread's band
// holds every T-th row of the framebuffer rather than a block of rows: where a picture's work
// lies in one part of it (plane's floor, below its sky), the bands cost about the same, and
// the threads take fewer tiles from each other's bands (whose counter the two cores then
// share). Every tile is still rasterized once and alone, so the pictures do not depend on it.
#pragma once

#include <cstddef>

namespace texel::raster {

// The tile (row-major, tilesX to a row) of task `task` among tilesX * tilesY, for `threads`.
inline size_t tileOfTask(size_t task, int tilesX, int tilesY, int threads) {
  const int row = int(task / size_t(tilesX)), column = int(task % size_t(tilesX));
  int k = 0, first = 0;  // row's residue class k and the task row where that class starts
  for (; k + 1 < threads; ++k) {
    const int rows = (tilesY - k + threads - 1) / threads;  // the rows k, k + T, ... below tilesY
    if (row < first + rows) break;
    first += rows;
  }
  return size_t(k + (row - first) * threads) * size_t(tilesX) + size_t(column);
}

}  // namespace texel::raster
