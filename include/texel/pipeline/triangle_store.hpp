// texel/pipeline/triangle_store.hpp — the set-up triangles of one draw, chunk by chunk.
//
// The set-up stage runs in parallel chunks of primitives (draw.hpp), each writing its
// triangles in submission order; a triangle is then named by (chunk << 16) | its index in
// the chunk. A large mesh gives megabytes of them (65,024 triangles of 8 varyings are 18 MB),
// so they live in one block from allocateBuffer (huge_pages.hpp): a slice for each chunk,
// as large as the chunk's primitives can fill without clipping (one triangle a triangle,
// two a point or a line), first written by the thread that sets the chunk up. A chunk whose
// clipped triangles outgrow its slice goes on in a vector of its own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#include "texel/huge_pages.hpp"
#include "texel/pipeline/setup.hpp"

namespace texel {

template <int N>
class TriangleStore {
 public:
  using Triangle = setup::Triangle<N>;
  static_assert(std::is_trivially_copyable_v<Triangle> && std::is_trivially_destructible_v<Triangle>);

  // One chunk's triangles: a slice of the store's block, or its own vector once that is full.
  class Chunk {
   public:
    void push(const Triangle& t) {
      if (spilled_ || count_ == capacity_) {
        if (!spilled_) {
          spill_.assign(slice_, slice_ + count_);
          spilled_ = true;
        }
        spill_.push_back(t);
      } else {
        ::new (static_cast<void*>(slice_ + count_)) Triangle(t);
      }
      ++count_;
    }
    size_t size() const { return count_; }
    bool empty() const { return count_ == 0; }
    Triangle& operator[](size_t i) { return data()[i]; }
    const Triangle& operator[](size_t i) const { return data()[i]; }
    Triangle* data() { return spilled_ ? spill_.data() : slice_; }
    const Triangle* data() const { return spilled_ ? spill_.data() : slice_; }

   private:
    friend class TriangleStore;
    Triangle* slice_ = nullptr;
    size_t capacity_ = 0, count_ = 0;
    bool spilled_ = false;
    std::vector<Triangle> spill_;  // kept from draw to draw, as the block is
  };

  // Empties the store and gives it `chunks` chunks, chunk c with room for capacity(c)
  // triangles in the block. The block is kept when it is large enough.
  template <class Capacity>
  void reset(size_t chunks, Capacity capacity) {
    size_t total = 0;
    for (size_t c = 0; c < chunks; ++c) total += capacity(c);
    if (total > blockTriangles_) {
      block_.reset(static_cast<Triangle*>(allocateBuffer(total * sizeof(Triangle), 64)));
      if (!block_) throw std::bad_alloc();
      blockTriangles_ = total;
    }
    if (chunks_.size() < chunks) chunks_.resize(chunks);  // chunks past `chunks` stay unused
    size_t offset = 0;
    for (size_t c = 0; c < chunks; ++c) {
      Chunk& k = chunks_[c];
      k.slice_ = block_.get() + offset;
      k.capacity_ = capacity(c);
      k.count_ = 0;
      k.spilled_ = false;
      k.spill_.clear();
      offset += k.capacity_;
    }
    used_ = chunks;
  }

  size_t chunks() const { return used_; }
  Chunk& chunk(size_t c) { return chunks_[c]; }
  const Chunk& chunk(size_t c) const { return chunks_[c]; }
  bool empty() const {
    for (size_t c = 0; c < used_; ++c)
      if (!chunks_[c].empty()) return false;
    return true;
  }
  // The triangle named (chunk << 16) | index.
  const Triangle& operator()(uint32_t name) const { return chunks_[name >> 16].data()[name & 0xffffu]; }

 private:
  struct Free {
    void operator()(Triangle* p) const { freeBuffer(p); }
  };
  std::unique_ptr<Triangle, Free> block_;  // raw storage: Triangle is trivially copyable and destructible
  size_t blockTriangles_ = 0;
  std::vector<Chunk> chunks_;
  size_t used_ = 0;
};

}  // namespace texel
