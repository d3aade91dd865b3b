// The order of a draw's tiles (pipeline/tile_order.hpp): every tile once, the rows of each
// residue class in turn, and the pictures the same at any thread count.
#include <gtest/gtest.h>

#include <vector>

#include "texel/pipeline/tile_order.hpp"

namespace texel {
namespace {

TEST(TileOrder, EveryTileOnceAndEveryTthRowInTurn) {
  for (int threads = 1; threads <= 9; ++threads)
    for (int tilesY : {1, 2, 3, 7, 17, 34})
      for (int tilesX : {1, 5, 30}) {
        const size_t tiles = size_t(tilesX) * size_t(tilesY);
        std::vector<int> seen(tiles, 0);
        std::vector<int> rows;  // the tile row of each task row
        for (size_t task = 0; task < tiles; ++task) {
          const size_t tile = raster::tileOfTask(task, tilesX, tilesY, threads);
          ASSERT_LT(tile, tiles) << threads << " threads, " << tilesX << "x" << tilesY;
          ++seen[tile];
          EXPECT_EQ(tile % size_t(tilesX), task % size_t(tilesX)) << "a row keeps its order";
          if (task % size_t(tilesX) == 0) rows.push_back(int(tile / size_t(tilesX)));
        }
        for (size_t t = 0; t < tiles; ++t) EXPECT_EQ(seen[t], 1) << threads << " threads, tile " << t;
        std::vector<int> want;  // rows 0, T, 2T, ..., then 1, T + 1, ...
        for (int k = 0; k < threads; ++k)
          for (int row = k; row < tilesY; row += threads) want.push_back(row);
        EXPECT_EQ(rows, want) << threads << " threads, " << tilesX << "x" << tilesY;
      }
}

}  // namespace
}  // namespace texel
