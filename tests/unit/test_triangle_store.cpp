// TriangleStore (pipeline/triangle_store.hpp): each chunk's triangles come back by name,
// (chunk << 16) | index, in the order pushed — in its slice of the block, and after the slice
// is full in the chunk's own vector (a chunk whose clipped triangles outgrow it); a reset
// empties every chunk and keeps the block when it is large enough; no record stride is a
// multiple of 128 bytes.
#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "texel/pipeline/triangle_store.hpp"

using namespace texel;

namespace {

// A triangle told apart by its bounding box's minX.
setup::Triangle<2> tagged(int tag) {
  setup::Triangle<2> t;
  t.minX = tag;
  t.a0 = {float(tag), -float(tag)};
  return t;
}

uint32_t nameOf(size_t chunk, size_t index) { return uint32_t(chunk << 16 | index); }

// How far apart two records are, in records of the store.
template <int N>
ptrdiff_t recordsApart(const setup::Triangle<N>* a, const setup::Triangle<N>* b) {
  const ptrdiff_t bytes = reinterpret_cast<const char*>(b) - reinterpret_cast<const char*>(a);
  return bytes / ptrdiff_t(sizeof(typename TriangleStore<N>::Slot));
}

template <int N>
void expectStrideOffMultiplesOf128() {
  EXPECT_NE(sizeof(typename TriangleStore<N>::Slot) % 128, 0u)
      << "Triangle<" << N << ">: " << sizeof(setup::Triangle<N>) << " bytes";
}
template <int... N>
void expectStridesOffMultiplesOf128(std::integer_sequence<int, N...>) {
  (expectStrideOffMultiplesOf128<N>(), ...);
}

}  // namespace

TEST(TriangleStore, ChunksKeepTheirOrderInAndPastTheirSlices) {
  TriangleStore<2> store;
  const std::vector<size_t> capacity = {3, 0, 2, 1};
  store.reset(capacity.size(), [&](size_t c) { return capacity[c]; });
  ASSERT_EQ(store.chunks(), 4u);
  EXPECT_TRUE(store.empty());

  // Chunk 0 fills its slice and goes 4 past it; chunk 1 has no slice; chunk 2 stays inside;
  // chunk 3 stays empty. Pushed in an interleaved order, as two threads might.
  const std::vector<size_t> pushes = {4, 2, 3, 0};
  for (size_t round = 0; round < 8; ++round)
    for (size_t c = 0; c < 4; ++c)
      if (round < pushes[c]) store.chunk(c).push(tagged(int(c * 100 + round)));
  const std::vector<size_t> expected = {4, 2, 3, 0};
  for (size_t c = 0; c < 4; ++c) {
    ASSERT_EQ(store.chunk(c).size(), expected[c]) << "chunk " << c;
    for (size_t i = 0; i < expected[c]; ++i) {
      const setup::Triangle<2>& t = store(nameOf(c, i));
      EXPECT_EQ(t.minX, int(c * 100 + i)) << "chunk " << c << ", triangle " << i;
      EXPECT_EQ(t.a0[1], -float(c * 100 + i));
      EXPECT_EQ(&t, &store.chunk(c)[i]);
    }
  }
  EXPECT_FALSE(store.empty());
}

TEST(TriangleStore, ASlicePastItsCapacityMovesWholeToTheChunksVector) {
  TriangleStore<2> store;
  store.reset(2, [](size_t) { return size_t(2); });
  TriangleStore<2>::Chunk& first = store.chunk(0);
  first.push(tagged(1));
  first.push(tagged(2));
  const setup::Triangle<2>* inSlice = &first[0];
  EXPECT_EQ(recordsApart(inSlice, &store.chunk(1)[0]), 2);  // the slices lie one after the other in the block
  first.push(tagged(3));  // past the slice: all three now in the chunk's own vector
  ASSERT_EQ(first.size(), 3u);
  EXPECT_NE(&first[0], inSlice);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(first[size_t(i)].minX, i + 1);
  // The second chunk's slice is untouched by the first chunk's spill.
  store.chunk(1).push(tagged(7));
  EXPECT_EQ(store(nameOf(1, 0)).minX, 7);
  EXPECT_EQ(store(nameOf(0, 2)).minX, 3);
}

TEST(TriangleStore, AResetEmptiesTheChunksAndKeepsALargeEnoughBlock) {
  TriangleStore<2> store;
  store.reset(3, [](size_t) { return size_t(4); });
  store.chunk(0).push(tagged(0));
  const setup::Triangle<2>* block = &store.chunk(0)[0];  // the block's first triangle
  for (size_t c = 0; c < 3; ++c)
    for (int i = 0; i < 6; ++i) store.chunk(c).push(tagged(i));  // every chunk spills

  store.reset(2, [](size_t) { return size_t(5); });  // 10 triangles: the 12-triangle block is kept
  EXPECT_EQ(store.chunks(), 2u);
  EXPECT_TRUE(store.empty());
  store.chunk(0).push(tagged(40));
  store.chunk(1).push(tagged(41));
  EXPECT_EQ(&store.chunk(0)[0], block);
  EXPECT_EQ(recordsApart(block, &store.chunk(1)[0]), 5);
  EXPECT_EQ(store(nameOf(0, 0)).minX, 40);
  EXPECT_EQ(store(nameOf(1, 0)).minX, 41);

  store.reset(1, [](size_t) { return size_t(1000); });  // larger than the block: a new one
  EXPECT_TRUE(store.empty());
  for (int i = 0; i < 1000; ++i) store.chunk(0).push(tagged(i));
  for (int i = 0; i < 1000; i += 111) EXPECT_EQ(store(nameOf(0, size_t(i))).minX, i);
}

TEST(TriangleStore, NoRecordStrideIsAMultipleOf128Bytes) {
  // Triangle<11> is 256 bytes: its records are padded.
  EXPECT_EQ(sizeof(setup::Triangle<11>) % 128, 0u) << "the layout changed: pick another case";
  EXPECT_EQ(sizeof(TriangleStore<11>::Slot), sizeof(setup::Triangle<11>) + 16);
  expectStridesOffMultiplesOf128(std::make_integer_sequence<int, 33>{});
}
