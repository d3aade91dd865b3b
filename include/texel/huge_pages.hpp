// texel/huge_pages.hpp — memory for large buffers, in transparent huge pages where Linux
// offers them.
//
// A buffer's first write to each 4 KiB page is a page fault; on a virtual machine a fault
// costs microseconds, and a thumbnail job (a 6 MiB OBJ, a 1024x1024 texture and its mip
// chain, 65 k set-up triangles, a 1920x1080 frame and its picture) took some 16,700 of
// them in 4 KiB pages, a quarter to a third of its time on the development VM (2,700 with
// the blocks below and the texel program's malloc settings, apps/texel/allocation.cpp). A block of 2 MiB or more is
// therefore mapped on its own, on a 2 MiB boundary, rounded up to whole 2 MiB pages and
// marked MADV_HUGEPAGE, so that it faults 2 MiB at a time where the kernel's
// transparent_hugepage setting is `madvise` (as on the development VM) or `always`; where it
// is `never`, or no huge page is free, the hint changes nothing. The rounding can cost up to
// half a block of 2 to 4 MiB (less for larger ones) once its last page is written; mapping
// the exact length instead leaves the last partial extent in 4 KiB pages, and a 1920x1080
// framebuffer's (7.9 MiB) then still takes 480 faults — the thumbnail job 8,150 faults
// against 4,200.
#pragma once

#include <cstddef>
#include <new>
#include <utility>

namespace texel {

// `bytes` on an `alignment` boundary (a power of two), or nullptr where the memory is not
// there; a block of 2 MiB or more on a 2 MiB boundary in huge pages (above). Released by
// freeBuffer.
void* allocateBuffer(size_t bytes, size_t alignment);
void freeBuffer(void* p);

// A std::allocator for working buffers: their storage from allocateBuffer, on 64-byte
// boundaries (a cache line's), and left unwritten where a vector grows (elements
// default-initialised, not zeroed), so that each element is first written — and each page
// first faulted — by the code that fills it, on its own thread: a new framebuffer's pixels by
// the clear it starts with, a draw's shaded vertices by the vertex stage's workers.
template <class T>
struct BufferAllocator {
  using value_type = T;
  BufferAllocator() = default;
  template <class U>
  BufferAllocator(const BufferAllocator<U>&) {}
  T* allocate(size_t n) {
    if (n > size_t(-1) / sizeof(T)) throw std::bad_alloc();
    void* p = allocateBuffer(n * sizeof(T), 64);
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t) { freeBuffer(p); }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (sizeof...(Args) == 0)
      ::new (static_cast<void*>(p)) U;  // default-initialised: a float or a pixel is left as it is
    else
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  friend bool operator==(const BufferAllocator&, const BufferAllocator&) { return true; }
};

}  // namespace texel
