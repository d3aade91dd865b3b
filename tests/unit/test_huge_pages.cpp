// allocateBuffer / freeBuffer (texel/huge_pages.hpp): every block on its alignment and
// writable to its last byte; a block of 2 MiB or more on a 2 MiB boundary, in a mapping of
// its own marked MADV_HUGEPAGE (the "hg" flag of /proc/self/smaps) and gone once freed; more
// large blocks alive than the allocator has slots for; two threads allocating and freeing at
// once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "texel/huge_pages.hpp"

using namespace texel;

namespace {

constexpr size_t kMiB = size_t(1) << 20;

// The VmFlags of the mapping that starts at p in /proc/self/smaps, or "" where none starts there.
std::string mappingFlags(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inMapping = false;
  while (std::getline(smaps, line)) {
    const size_t dash = line.find('-');
    if (dash != std::string::npos && dash > 0 && line.find(' ') > dash &&
        line.find_first_not_of("0123456789abcdef") == dash) {  // a mapping's first line: "start-end ..."
      inMapping = std::stoull(line.substr(0, dash), nullptr, 16) == reinterpret_cast<uintptr_t>(p);
      continue;
    }
    if (inMapping && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return "";
}

// Whether this kernel has transparent huge pages at all (without them MADV_HUGEPAGE is refused
// and the blocks keep 4 KiB pages, as allocateBuffer allows).
bool kernelHasHugePages() {
  return std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled").good();
}

bool markedHuge(const std::string& flags) { return (flags + " ").find(" hg ") != std::string::npos; }

void fillAndCheck(unsigned char* p, size_t bytes, unsigned char seed) {
  std::memset(p, seed, bytes);
  EXPECT_EQ(p[0], seed);
  EXPECT_EQ(p[bytes / 2], seed);
  EXPECT_EQ(p[bytes - 1], seed);
}

TEST(HugePages, SmallBlocksOnTheirAlignment) {
  for (size_t alignment : {size_t(8), size_t(16), size_t(64), size_t(4096)})
    for (size_t bytes : {size_t(0), size_t(1), size_t(100), size_t(4095), kMiB, 2 * kMiB - 1}) {
      void* p = allocateBuffer(bytes, alignment);
      ASSERT_NE(p, nullptr) << bytes << " bytes";
      EXPECT_EQ(reinterpret_cast<uintptr_t>(p) % alignment, 0u) << bytes << " bytes on " << alignment;
      if (bytes > 0) fillAndCheck(static_cast<unsigned char*>(p), bytes, 7);
      freeBuffer(p);
    }
  freeBuffer(nullptr);  // as free(nullptr): nothing
}

#if defined(__linux__)
TEST(HugePages, LargeBlocksAreMappedOnTheirOwnInHugePages) {
  for (size_t bytes : {2 * kMiB, 3 * kMiB, 4 * kMiB + 1, size_t(1920 * 1080 * 4), 33 * kMiB}) {
    void* p = allocateBuffer(bytes, 64);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(p) % (2 * kMiB), 0u) << bytes;
    fillAndCheck(static_cast<unsigned char*>(p), bytes, 11);
    const std::string flags = mappingFlags(p);
    ASSERT_NE(flags, "") << "no mapping starts at the block of " << bytes << " bytes";
    if (kernelHasHugePages()) {
      EXPECT_TRUE(markedHuge(flags)) << flags;
    }
    freeBuffer(p);
    EXPECT_EQ(mappingFlags(p), "") << "the block of " << bytes << " bytes is still mapped after freeBuffer";
  }
}

TEST(HugePages, MoreLargeBlocksThanSlots) {
  // 300 blocks of 4 MiB alive at once (1.2 GB of address space): the allocator keeps 256 in
  // its slots and takes the rest from malloc. The blocks must not overlap; the ones from
  // malloc are written (the slots' blocks are left untouched, which would cost 2 MiB each);
  // all are freed, and the slots are free again afterwards.
  constexpr size_t kBlock = 4 * kMiB;
  std::vector<unsigned char*> blocks;
  for (int i = 0; i < 300; ++i) {
    auto* p = static_cast<unsigned char*>(allocateBuffer(kBlock, 64));
    ASSERT_NE(p, nullptr) << i;
    blocks.push_back(p);
  }
  size_t mapped = 0;
  for (size_t i = 0; i < blocks.size(); ++i) {
    if (mappingFlags(blocks[i]) != "") {  // a mapping of its own
      ++mapped;
    } else {
      blocks[i][0] = static_cast<unsigned char>(i);
      blocks[i][kBlock - 1] = static_cast<unsigned char>(i * 3);
      EXPECT_EQ(blocks[i][0], static_cast<unsigned char>(i));
    }
  }
  EXPECT_EQ(mapped, 256u) << "the slots' blocks";
  std::vector<unsigned char*> sorted = blocks;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 1; i < sorted.size(); ++i) ASSERT_LE(sorted[i - 1] + kBlock, sorted[i]) << "blocks overlap";
  for (unsigned char* p : blocks) freeBuffer(p);
  void* p = allocateBuffer(kBlock, 64);
  EXPECT_NE(mappingFlags(p), "") << "a slot is free again";
  freeBuffer(p);
}
#endif

TEST(HugePages, TwoThreadsAllocateAndFreeAtOnce) {
  auto work = [](unsigned char seed, int* failures) {
    std::vector<std::pair<unsigned char*, size_t>> live;
    for (int i = 0; i < 400; ++i) {
      const size_t bytes = (i % 3 == 0) ? 4 * kMiB + size_t(i) * 4096 : size_t(100 + i * 37);
      auto* p = static_cast<unsigned char*>(allocateBuffer(bytes, 64));
      if (!p) {
        ++*failures;
        continue;
      }
      p[0] = seed;
      p[bytes - 1] = seed;
      live.emplace_back(p, bytes);
      if (live.size() > 6) {  // free the oldest, checking nobody else wrote it
        auto [q, n] = live.front();
        *failures += q[0] != seed || q[n - 1] != seed;
        freeBuffer(q);
        live.erase(live.begin());
      }
    }
    for (auto [q, n] : live) {
      *failures += q[0] != seed || q[n - 1] != seed;
      freeBuffer(q);
    }
  };
  int failures[2] = {0, 0};
  std::thread a(work, static_cast<unsigned char>(0x5a), &failures[0]);
  std::thread b(work, static_cast<unsigned char>(0xa5), &failures[1]);
  a.join();
  b.join();
  EXPECT_EQ(failures[0] + failures[1], 0);
}

}  // namespace
