// The texel program's memory: its global operator new and delete ([new.delete], replaceable)
// and malloc's thresholds, so that a one-shot job (a thumbnail: a 6 MiB OBJ, a texture, 65 k
// triangles, a 1920x1080 frame) first-touches as few pages as it can; on a virtual machine
// each page fault costs microseconds (docs/performance.md, the thumbnail job).
//  - Every block of 2 MiB or more (the OBJ's text, a texture's levels, the set-up triangles;
//    the framebuffer's storage comes from allocateBuffer directly) is allocated by
//    allocateBuffer, in transparent huge pages where the kernel offers them
//    (texel/huge_pages.hpp).
//  - The smaller ones come from malloc's heaps, never from mappings of their own (glibc maps
//    a block of 128 KiB or more on its own at first, and unmaps it when freed, so a growing
//    vector's every step faults in new pages), and freed memory stays in the heap up to
//    64 MiB rather than going back to the system to be faulted in again.
// Together: 2,700 page faults instead of 16,700, and 0.07 s instead of 0.16 s (with the PNG
// writer on ISA-L).
// Not in the sanitizer build, whose own operator new checks every new against its delete.
#if !defined(__SANITIZE_ADDRESS__)
#include <malloc.h>

#include <cstddef>
#include <new>

#include "texel/huge_pages.hpp"

namespace {
const bool kMallocThresholds = [] {
  mallopt(M_MMAP_THRESHOLD, 2 << 20);  // where allocateBuffer's own mappings begin
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  return true;
}();
}  // namespace

void* operator new(std::size_t bytes) {
  for (;;) {
    if (void* p = texel::allocateBuffer(bytes, alignof(std::max_align_t))) return p;
    const std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

void operator delete(void* p) noexcept { texel::freeBuffer(p); }
void operator delete(void* p, std::size_t) noexcept { texel::freeBuffer(p); }
#endif

