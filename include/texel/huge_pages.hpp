// texel/huge_pages.hpp — memory for large buffers, in transparent huge pages where Linux
// offers them.
//
// A buffer's first write to each 4 KiB page is a page fault; on a virtual machine a fault
// costs microseconds, and a thumbnail job (a 6 MiB OBJ, a 1024x1024 texture and its mip
// chain, 65 k set-up triangles, a 1920x1080 frame and its picture) takes some 16,700 of
// them, a quarter to a third of its time on the development VM. A block of 4 MiB or more is
// therefore mapped on its own, on a 2 MiB boundary, and marked MADV_HUGEPAGE, so that it
// faults 2 MiB at a time where the kernel's transparent_hugepage setting is `madvise` (as
// on the development VM) or `always`; where it is `never`, or no huge page is free, the hint
// changes nothing.
#pragma once

#include <cstddef>

namespace texel {

// `bytes` on an `alignment` boundary (a power of two), or nullptr where the memory is not
// there; a block of 4 MiB or more on a 2 MiB boundary in huge pages (above). Released by
// freeBuffer.
void* allocateBuffer(size_t bytes, size_t alignment);
void freeBuffer(void* p);

}  // namespace texel
