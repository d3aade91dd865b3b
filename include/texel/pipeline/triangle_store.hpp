// texel/pipeline/triangle_store.hpp — the set-up triangles of one draw, chunk by chunk.
//
// The set-up stage runs in parallel chunks of primitives (draw.hpp), each writing its
// triangles in submission order; a triangle is then named by (chunk << 16) | its index in
// the chunk. A large mesh gives megabytes of them (65,024 triangles of 8 varyings are 14.6 MB),
// so they live in one block from allocateBuffer (huge_pages.hpp): a slice for each chunk,
// as large as the chunk's primitives can fill without clipping (one triangle a triangle,
// two a point or a line), first written by the thread that sets the chunk up. A chunk whose
// clipped triangles outgrow its slice goes on in a vector of its own.
//
// The records lie sizeof(Triangle) apart, and the raster passes read the same fields of many of
// them (a tile's triangles, per quad in the hidden-surface pass). Where that stride is a
// multiple of 128 bytes, those fields fall in a quarter of the L1 cache's sets or fewer:
// Triangle<11> (the bump scene's, 256 bytes) took 4% longer than with 16 bytes of padding. A
// record of such a size is padded by 16 bytes.
//
// A chunk's slice is written by the thread that sets the chunk up, the same thread from draw
// to draw for the same draw (Schedule::ByThread, thread_pool.hpp), and each record's lines are
// asked for a few records ahead of its write (Chunk::prefetchForWrite).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#include "texel/huge_pages.hpp"
#include "texel/pipeline/setup.hpp"
#include "texel/pipeline/simd.hpp"

namespace texel {

namespace detail {
template <class T, size_t Pad>
struct TriangleSlot {
  T triangle;
  std::byte pad[Pad];
};
template <class T>
struct TriangleSlot<T, 0> {
  T triangle;
};
}  // namespace detail

template <int N>
class TriangleStore {
 public:
  using Triangle = setup::Triangle<N>;
  static_assert(std::is_trivially_copyable_v<Triangle> && std::is_trivially_destructible_v<Triangle>);
  using Slot = detail::TriangleSlot<Triangle, sizeof(Triangle) % 128 == 0 ? 16 : 0>;

  // One chunk's triangles: a slice of the store's block, or its own vector once that is full.
  class Chunk {
   public:
    void push(const Triangle& t) {
      if (spilled_ || count_ == capacity_) {
        if (!spilled_) {
          spill_.assign(slice_, slice_ + count_);
          spilled_ = true;
        }
        spill_.push_back(Slot{t});
      } else {
        if (count_ + kPrefetchAhead < capacity_) prefetchForWrite(slice_ + count_ + kPrefetchAhead);
        ::new (static_cast<void*>(slice_ + count_)) Slot{t};
      }
      ++count_;
    }
    size_t size() const { return count_; }
    bool empty() const { return count_ == 0; }
    Triangle& operator[](size_t i) { return slots()[i].triangle; }
    const Triangle& operator[](size_t i) const { return slots()[i].triangle; }

   private:
    friend class TriangleStore;
    // The slot kPrefetchAhead records on, asked for ahead of its write. The raster passes of
    // the last draw read the block on every thread, so most of its lines are in the other
    // cores' caches; a store to such a line waits for the line to be fetched and the other
    // copies dropped. PREFETCHW asks for the line for ownership, so that the store need not
    // wait (simd::prefetchW); without it a read prefetch at least brings the line closer
    // (__builtin_prefetch's write hint is that read prefetch unless the target has PRFCHW,
    // and the library is built for the baseline x86-64).
    // With read prefetches three records ahead, the set-up of `cubes` (76,800 triangles,
    // 640x480) on two threads of the development VM took 1.2 ms a frame rather than 1.9 (2.7
    // on one thread either way), at a time when the VM's two cores did not share a cache;
    // with PREFETCHW, `bump` (1920x1080, two threads) took 17.5 ms rather than 18.0
    // (docs/performance.md, rounds 15 and 18).
    static constexpr size_t kPrefetchAhead = 3;
    static void prefetchForWrite(const Slot* slot) {
      const char* bytes = reinterpret_cast<const char*>(slot);
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
      if (simd::prefetchW()) {
        for (size_t b = 0; b < sizeof(Slot); b += 64) asm volatile("prefetchw %0" ::"m"(bytes[b]));
        asm volatile("prefetchw %0" ::"m"(bytes[sizeof(Slot) - 1]));  // the last line, where the slot starts mid-line
        return;
      }
#endif
      for (size_t b = 0; b < sizeof(Slot); b += 64) __builtin_prefetch(bytes + b, 1);
      __builtin_prefetch(bytes + sizeof(Slot) - 1, 1);
    }

    Slot* slots() { return spilled_ ? spill_.data() : slice_; }
    const Slot* slots() const { return spilled_ ? spill_.data() : slice_; }

    Slot* slice_ = nullptr;
    size_t capacity_ = 0, count_ = 0;
    bool spilled_ = false;
    std::vector<Slot> spill_;  // kept from draw to draw, as the block is
  };

  // Empties the store and gives it `chunks` chunks, chunk c with room for capacity(c)
  // triangles in the block. The block is kept when it is large enough.
  template <class Capacity>
  void reset(size_t chunks, Capacity capacity) {
    size_t total = 0;
    for (size_t c = 0; c < chunks; ++c) total += capacity(c);
    if (total > blockTriangles_) {
      block_.reset(static_cast<Slot*>(allocateBuffer(total * sizeof(Slot), 64)));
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
  const Triangle& operator()(uint32_t name) const { return chunks_[name >> 16][name & 0xffffu]; }

 private:
  struct Free {
    void operator()(Slot* p) const { freeBuffer(p); }
  };
  std::unique_ptr<Slot, Free> block_;  // raw storage: Triangle is trivially copyable and destructible
  size_t blockTriangles_ = 0;
  std::vector<Chunk> chunks_;
  size_t used_ = 0;
};

}  // namespace texel
