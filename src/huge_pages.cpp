#include "texel/huge_pages.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace texel {

namespace {

constexpr size_t kHugePage = size_t(2) << 20;  // x86-64's transparent huge page
constexpr size_t kHugeFrom = kHugePage;        // a block that holds one huge page at least

#if defined(__linux__) && defined(MADV_HUGEPAGE)
// The large blocks alive, each mapped on its own (never in malloc's heap, where a freed block
// would leave its huge pages to whatever is allocated there next): a slot holds a block's
// address once its size is written, so that freeBuffer tells such a block from malloc's and
// knows its length. A block that finds no free slot comes from malloc.
constexpr int kSlots = 256;
std::atomic<void*> slotBlock[kSlots];
size_t slotBytes[kSlots];
void* const kClaimed = reinterpret_cast<void*>(uintptr_t(1));

void* mapHuge(size_t rounded) {
  // Map a huge page more than needed, then give back what lies before the first 2 MiB
  // boundary and after the block.
  const size_t span = rounded + kHugePage;
  void* raw = mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) return nullptr;
  const uintptr_t base = reinterpret_cast<uintptr_t>(raw);
  const uintptr_t start = (base + kHugePage - 1) & ~uintptr_t(kHugePage - 1);
  if (start > base) munmap(raw, start - base);
  if (const size_t tail = base + span - (start + rounded)) munmap(reinterpret_cast<void*>(start + rounded), tail);
  void* p = reinterpret_cast<void*>(start);
  madvise(p, rounded, MADV_HUGEPAGE);  // a hint: refused, it leaves 4 KiB pages
  return p;
}

void* allocateHuge(size_t bytes) {
  for (int i = 0; i < kSlots; ++i) {
    void* expected = nullptr;
    if (!slotBlock[i].compare_exchange_strong(expected, kClaimed, std::memory_order_acquire)) continue;
    const size_t rounded = (bytes + kHugePage - 1) & ~(kHugePage - 1);
    void* p = mapHuge(rounded);
    if (!p) {
      slotBlock[i].store(nullptr, std::memory_order_release);
      return nullptr;
    }
    slotBytes[i] = rounded;
    slotBlock[i].store(p, std::memory_order_release);
    return p;
  }
  return std::malloc(bytes);  // every slot taken
}

bool freeHuge(void* p) {
  if (reinterpret_cast<uintptr_t>(p) & (kHugePage - 1)) return false;  // every mapped block is on a boundary
  for (int i = 0; i < kSlots; ++i) {
    if (slotBlock[i].load(std::memory_order_acquire) != p) continue;
    const size_t bytes = slotBytes[i];
    // The slot is let go before the unmapping: once unmapped, the address may be mapped again
    // for another block, which must not find this slot still naming it.
    slotBlock[i].store(nullptr, std::memory_order_release);
    munmap(p, bytes);
    return true;
  }
  return false;
}
#endif

}  // namespace

void* allocateBuffer(size_t bytes, size_t alignment) {
  bytes = std::max<size_t>(bytes, 1);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= kHugeFrom && alignment <= kHugePage) return allocateHuge(bytes);
#endif
  if (alignment <= alignof(std::max_align_t)) return std::malloc(bytes);
  return std::aligned_alloc(alignment, (bytes + alignment - 1) & ~(alignment - 1));
}

void freeBuffer(void* p) {
  if (!p) return;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (freeHuge(p)) return;
#endif
  std::free(p);
}

}  // namespace texel
