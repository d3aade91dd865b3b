#include "texel/pipeline/framebuffer.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "texel/error.hpp"
#include "texel/pipeline/simd.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#pragma GCC diagnostic ignored "-Wuninitialized"  // GCC 12's AVX-512 headers (_mm512_undefined_*)
#endif

namespace texel {

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw Error("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1..16384");
  tilesX_ = (width + kTileSize - 1) / kTileSize;
  tilesY_ = (height + kTileSize - 1) / kTileSize;
  pitch_ = (size_t(width) + 15) & ~size_t(15);
  color_.resize(pitch_ * size_t(height));  // unwritten (BufferAllocator) until a tile's clear is carried out
  depth_.resize(pitch_ * size_t(height));
  deferred_ = {0xff000000u, 1.0f};
  pending_.assign(size_t(tilesX_) * size_t(tilesY_), kColorPending | kDepthPending);
}

void Framebuffer::clearColor(vec4 color) {
  deferred_.color = packRGBA8(color);
  for (uint8_t& p : pending_) p |= kColorPending;
}

void Framebuffer::clearDepth(float depth) {
  deferred_.depth = std::clamp(depth, 0.0f, 1.0f);
  for (uint8_t& p : pending_) p |= kDepthPending;
}

bool Framebuffer::anyDeferred() const {
  return std::any_of(pending_.begin(), pending_.end(), [](uint8_t p) { return p != 0; });
}

namespace {
// Sets the pixels of every tile whose `pending` holds `bit` to `value` in buffer `rows`
// (pitch pixels a row), and takes the bit off.
template <class T>
void fillPendingTiles(T* rows, size_t pitch, int width, int height, int tilesX, std::vector<uint8_t>& pending,
                      uint8_t bit, T value) {
  for (size_t tile = 0; tile < pending.size(); ++tile) {
    if (!(pending[tile] & bit)) continue;
    pending[tile] &= uint8_t(~bit);
    const int x0 = int(tile % size_t(tilesX)) * kTileSize, y0 = int(tile / size_t(tilesX)) * kTileSize;
    const int x1 = std::min(width, x0 + kTileSize), y1 = std::min(height, y0 + kTileSize);
    for (int y = y0; y < y1; ++y) std::fill_n(rows + size_t(y) * pitch + size_t(x0), x1 - x0, value);
  }
}
}  // namespace

void Framebuffer::carryOutColorClear() {
  fillPendingTiles(color_.data(), pitch_, width_, height_, tilesX_, pending_, kColorPending, *deferred_.color);
  deferred_.color.reset();
}

void Framebuffer::carryOutDepthClear() {
  fillPendingTiles(depth_.data(), pitch_, width_, height_, tilesX_, pending_, kDepthPending, *deferred_.depth);
  deferred_.depth.reset();
}

Image Framebuffer::toImage() const {
  Image image(width_, height_, 4);
  for (int y = 0; y < height_; ++y) {
    uint8_t* out = image.row(height_ - 1 - y);
    const uint32_t* row = color_.data() + size_t(y) * pitch_;
    for (int tx = 0; tx < tilesX_; ++tx) {  // a tile that holds a deferred colour clear: its colour
      const int x0 = tx * kTileSize, x1 = std::min(width_, x0 + kTileSize);
      if (pending_[size_t(y / kTileSize) * size_t(tilesX_) + size_t(tx)] & kColorPending) {
        for (int x = x0; x < x1; ++x) std::memcpy(out + 4 * x, &*deferred_.color, 4);
      } else {
        std::memcpy(out + 4 * x0, row + x0, size_t(x1 - x0) * 4);
      }
    }
  }
  return image;
}

#if defined(__x86_64__)
namespace {
__attribute__((target("avx2"))) void packRGBA8PairAvx2(const vec4 c[8], uint32_t out[8]) {
  __m256i i[4];  // colours 2 k and 2 k + 1
  for (int k = 0; k < 4; ++k) {
    const __m256 v =
        _mm256_min_ps(_mm256_max_ps(_mm256_loadu_ps(&c[2 * k].r), _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
    i[k] = _mm256_cvtps_epi32(_mm256_mul_ps(v, _mm256_set1_ps(255.0f)));
  }
  // Packed within each 128-bit half: the low half holds colours 0 2 4 6, the high 1 3 5 7.
  const __m256i bytes =
      _mm256_packus_epi16(_mm256_packs_epi32(i[0], i[1]), _mm256_packs_epi32(i[2], i[3]));
  const __m256i ordered = _mm256_permutevar8x32_epi32(bytes, _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), ordered);
}

__attribute__((target("avx2,avx512f,avx512bw"))) void packRGBA8RunAvx512(const vec4 c[16], uint32_t top[8],
                                                                         uint32_t bottom[8]) {
  __m512i i[4];  // quad k's colours, colour 4 k + m in 128-bit lane m
  for (int k = 0; k < 4; ++k) {
    const __m512 v =
        _mm512_min_ps(_mm512_max_ps(_mm512_loadu_ps(&c[4 * k].r), _mm512_setzero_ps()), _mm512_set1_ps(1.0f));
    i[k] = _mm512_cvtps_epi32(_mm512_mul_ps(v, _mm512_set1_ps(255.0f)));
  }
  // Packed within each 128-bit lane m: dword d of lane m holds colour 4 d + m.
  const __m512i bytes = _mm512_packus_epi16(_mm512_packs_epi32(i[0], i[1]), _mm512_packs_epi32(i[2], i[3]));
  // The top row's colours 0 1 4 5 8 9 12 13, then the bottom row's 2 3 6 7 10 11 14 15.
  const __m512i rows =
      _mm512_permutexvar_epi32(_mm512_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7, 8, 12, 9, 13, 10, 14, 11, 15), bytes);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(top), _mm512_castsi512_si256(rows));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(bottom), _mm512_extracti64x4_epi64(rows, 1));
}
}  // namespace
#endif

void packRGBA8Pair(const vec4 c[8], uint32_t out[8]) {
#if defined(__x86_64__)
  if (simd::active() >= simd::Level::AVX2) return packRGBA8PairAvx2(c, out);
#endif
  packRGBA8(c, out);
  packRGBA8(c + 4, out + 4);
}

void packRGBA8Run(const vec4 c[16], uint32_t top[8], uint32_t bottom[8]) {
#if defined(__x86_64__)
  if (simd::active() == simd::Level::AVX512) return packRGBA8RunAvx512(c, top, bottom);
#endif
  uint32_t packed[16];
  packRGBA8Pair(c, packed);
  packRGBA8Pair(c + 8, packed + 8);
  for (int j = 0; j < 4; ++j) {
    std::memcpy(top + 2 * j, packed + 4 * j, 2 * sizeof(uint32_t));
    std::memcpy(bottom + 2 * j, packed + 4 * j + 2, 2 * sizeof(uint32_t));
  }
}

}  // namespace texel
