#include "texel/pipeline/tile_buffer.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

#include "texel/pipeline/simd.hpp"
#if defined(__x86_64__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace texel {

namespace {

// dst[0, n) = src[0, n), 4-byte pixels, by non-temporal stores where dst is 16-byte aligned:
// the lines go to memory without being read for ownership. (Bytes, not uint32_t: the depth
// buffer's pixels are floats.)
void streamRow(void* dst, const void* src, int n) {
  auto* out = static_cast<unsigned char*>(dst);
  const auto* in = static_cast<const unsigned char*>(src);
  int i = 0;
#if defined(__SSE2__)
  if ((reinterpret_cast<uintptr_t>(out) & 15u) == 0)
    for (; i + 4 <= n; i += 4)
      _mm_stream_si128(reinterpret_cast<__m128i*>(out + 4 * i),
                       _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + 4 * i)));
#endif
  if (i < n) std::memcpy(out + 4 * i, in + 4 * i, size_t(n - i) * 4);
}

#if defined(__x86_64__)
// fillRows with 64-byte stores (the baseline target's std::fill_n stores 16 bytes at a time).
__attribute__((target("avx512f"))) void fillRowsAvx512(void* dst, uint32_t value, int rows, size_t n) {
  const __m512i v = _mm512_set1_epi32(int(value));
  for (int y = 0; y < rows; ++y) {
    auto* row = static_cast<uint32_t*>(dst) + size_t(y) * kTileSize;
    size_t i = 0;
    for (; i + 16 <= n; i += 16) _mm512_storeu_si512(row + i, v);
    if (i < n) _mm512_mask_storeu_epi32(row + i, __mmask16((1u << (n - i)) - 1u), v);
  }
}
#endif

// `rows` rows of the tile buffer's plane at dst (4-byte pixels, kTileSize apart), their first
// n pixels set to `value`.
void fillRows(void* dst, uint32_t value, int rows, size_t n) {
#if defined(__x86_64__)
  if (simd::active() == simd::Level::AVX512) return fillRowsAvx512(dst, value, rows, n);
#endif
  for (int y = 0; y < rows; ++y)
    std::fill_n(static_cast<uint32_t*>(dst) + size_t(y) * kTileSize, n, value);
}

}  // namespace

TileBuffer& TileBuffer::ofThisThread() {
  thread_local TileBuffer buffer;
  return buffer;
}

void TileBuffer::load(Framebuffer& fb, const Framebuffer::DeferredClear& clear, int x0, int y0, int x1, int y1) {
  const size_t n = size_t(x1 - x0);
  if (clear.color) fillRows(color, *clear.color, y1 - y0, n);
  if (clear.depth) fillRows(depth, std::bit_cast<uint32_t>(*clear.depth), y1 - y0, n);
  for (int y = y0; y < y1; ++y) {
    if (!clear.color) std::memcpy(color + size_t(y - y0) * kTileSize, fb.storedColorRow(y) + x0, n * sizeof(uint32_t));
    if (!clear.depth) std::memcpy(depth + size_t(y - y0) * kTileSize, fb.storedDepthRow(y) + x0, n * sizeof(float));
  }
}

void TileBuffer::store(Framebuffer& fb, int x0, int y0, int x1, int y1) const {
  for (int y = y0; y < y1; ++y) {
    streamRow(fb.storedColorRow(y) + x0, color + size_t(y - y0) * kTileSize, x1 - x0);
    streamRow(fb.storedDepthRow(y) + x0, depth + size_t(y - y0) * kTileSize, x1 - x0);
  }
}

}  // namespace texel
