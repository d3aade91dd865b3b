// texel/pipeline/framebuffer.hpp — an RGBA8 colour buffer and a depth buffer.
//
// Rows are stored in GL's order: row 0 is the bottom row (window y = 0). toImage() returns
// them in a file's order (row 0 = top), as glReadPixels followed by a vertical flip.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <new>
#include <optional>
#include <utility>
#include <vector>
#if defined(__x86_64__)
#include <emmintrin.h>
#endif

#include "texel/huge_pages.hpp"
#include "texel/image/image.hpp"
#include "texel/math.hpp"

namespace texel {

// A float colour becomes a byte as round(clamp(c, 0, 1) * 255) (§2.3.5, UNORM conversion),
// ties to even as llvmpipe rounds them.
inline uint8_t toUnorm8(float c) {
  c = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;  // also maps NaN to 0
#if defined(__x86_64__)
  return uint8_t(_mm_cvtss_si32(_mm_set_ss(c * 255.0f)));  // lrint's instruction, without the libm call
#else
  return uint8_t(std::lrint(c * 255.0f));
#endif
}
inline uint32_t packRGBA8(vec4 c) {
#if defined(__SSE2__)  // the four channels at once: the same clamp, product and rounding
  __m128 v = _mm_setr_ps(c.r, c.g, c.b, c.a);
  v = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.0f));  // maxps: NaN -> 0
  __m128i i = _mm_cvtps_epi32(_mm_mul_ps(v, _mm_set1_ps(255.0f)));
  i = _mm_packs_epi32(i, i);  // 0..255 fit in int16, then in uint8
  return uint32_t(_mm_cvtsi128_si32(_mm_packus_epi16(i, i)));
#else
  return uint32_t(toUnorm8(c.r)) | uint32_t(toUnorm8(c.g)) << 8 | uint32_t(toUnorm8(c.b)) << 16 |
         uint32_t(toUnorm8(c.a)) << 24;
#endif
}
// packRGBA8 of four colours at once (a quad's lanes): the same clamp, product and rounding.
inline void packRGBA8(const vec4 c[4], uint32_t out[4]) {
#if defined(__SSE2__)
  __m128i i[4];
  for (int l = 0; l < 4; ++l) {
    const __m128 v = _mm_min_ps(_mm_max_ps(_mm_loadu_ps(&c[l].r), _mm_setzero_ps()), _mm_set1_ps(1.0f));
    i[l] = _mm_cvtps_epi32(_mm_mul_ps(v, _mm_set1_ps(255.0f)));
  }
  const __m128i bytes = _mm_packus_epi16(_mm_packs_epi32(i[0], i[1]), _mm_packs_epi32(i[2], i[3]));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), bytes);
#else
  for (int l = 0; l < 4; ++l) out[l] = packRGBA8(c[l]);
#endif
}
// packRGBA8 of eight colours (a pair of quads' lanes): on AVX2 two colours to a register, the
// same clamp, product and rounding; else two packRGBA8 of four.
void packRGBA8Pair(const vec4 c[8], uint32_t out[8]);
// packRGBA8 of a run's sixteen colours (four quads side by side in one row, colour 4 j + l
// lane l of quad j), written as the run's two rows of eight pixels: top[2 j + i] is lane i of
// quad j (lanes 0, 1: the top row), bottom[2 j + i] its lane 2 + i. On AVX-512 at once, else
// by pairs; the same clamp, product and rounding.
void packRGBA8Run(const vec4 c[16], uint32_t top[8], uint32_t bottom[8]);
inline vec4 unpackRGBA8(uint32_t p) {
  return vec4(float(p & 0xff), float((p >> 8) & 0xff), float((p >> 16) & 0xff), float(p >> 24)) *
         (1.0f / 255.0f);
}


// The framebuffer is cut into tiles of kTileSize x kTileSize pixels, tile (tx, ty) covering
// [64 tx, 64 tx + 64) x [64 ty, 64 ty + 64) within it, tile index ty * tilesX() + tx. A draw
// rasterizes a tile at a time, one thread owning it, so the output is bit-identical for any
// thread count; a deferred clear is kept a tile at a time (Framebuffer::deferredOn).
inline constexpr int kTileSize = 64;

class Framebuffer {
 public:
  Framebuffer() = default;
  // Opaque black at depth 1, as a deferred clear (the pixels are first written when a draw or
  // an access carries it out). Throws texel::Error unless 1 <= width, height <= 16384.
  Framebuffer(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  int tilesX() const { return tilesX_; }
  int tilesY() const { return tilesY_; }

  // glClearColor + glClear(GL_COLOR_BUFFER_BIT), glClearDepth + glClear(GL_DEPTH_BUFFER_BIT)
  // (the depth clamped to [0, 1]). A clear is deferred on every tile, as llvmpipe bins one
  // into its scene: a draw carries it out on each tile that it rasterizes, just before the
  // tile's triangles, while the tile is in cache (draw.hpp); a tile that no draw reaches keeps
  // it until it is read, as a GPU's fast clear does. Every access to the pixels (color(),
  // depth(), the rows, toImage()) sees the cleared values; toImage() writes a deferred tile's
  // colour straight into the image.
  void clearColor(vec4 color);
  void clearDepth(float depth = 1.0f);

  // Clears not carried out yet: the value of each buffer's clear.
  struct DeferredClear {
    std::optional<uint32_t> color;  // packRGBA8 of the clear colour
    std::optional<float> depth;

    bool any() const { return color || depth; }
  };
  // The clears that tile `tile` still holds: what a draw carries out on it before anything
  // else reads or writes its pixels (tile_buffer.hpp).
  DeferredClear deferredOn(size_t tile) const {
    const uint8_t p = pending_[tile];
    return {p & kColorPending ? deferred_.color : std::nullopt, p & kDepthPending ? deferred_.depth : std::nullopt};
  }
  // The draw has carried out tile's deferred clears (written every pixel of the tile). Tiles
  // are distinct bytes: the draw's threads mark theirs at once.
  void carriedOut(size_t tile) { pending_[tile] = 0; }
  // The clears that some tile may still hold (their values): what every tile of a draw is
  // asked about.
  const DeferredClear& deferred() const { return deferred_; }
  // Whether any tile still holds a deferred clear.
  bool anyDeferred() const;

  // Row y of each buffer (that buffer's deferred clear is carried out first, on every tile).
  uint32_t* colorRow(int y) {
    if (deferred_.color) carryOutColorClear();
    return storedColorRow(y);
  }
  float* depthRow(int y) {
    if (deferred_.depth) carryOutDepthClear();
    return storedDepthRow(y);
  }
  uint32_t color(int x, int y) const {
    return pending_[tileOf(x, y)] & kColorPending ? *deferred_.color : color_[size_t(y) * pitch_ + size_t(x)];
  }
  float depth(int x, int y) const {
    return pending_[tileOf(x, y)] & kDepthPending ? *deferred_.depth : depth_[size_t(y) * pitch_ + size_t(x)];
  }
  // The rows as they are stored, deferred clears or not: for the rasterizer, on the tiles
  // whose clears it has carried out. Row y + 1 starts pitch() pixels after row y.
  uint32_t* storedColorRow(int y) { return color_.data() + size_t(y) * pitch_; }
  float* storedDepthRow(int y) { return depth_.data() + size_t(y) * pitch_; }
  size_t pitch() const { return pitch_; }

  // RGBA8, row 0 = top.
  Image toImage() const;
  // The same pixels where they are stored, without a copy (a deferred colour clear is
  // carried out first); valid until the framebuffer is drawn into, cleared or destroyed.
  PixelRows colorRows() {
    if (height_ == 0) return {};
    return {width_, height_, 4, reinterpret_cast<const uint8_t*>(colorRow(height_ - 1)),
            -ptrdiff_t(pitch_ * sizeof(uint32_t))};
  }

 private:
  static constexpr uint8_t kColorPending = 1, kDepthPending = 2;  // pending_'s bits
  size_t tileOf(int x, int y) const { return size_t(y / kTileSize) * size_t(tilesX_) + size_t(x / kTileSize); }
  // Each buffer's deferred clear written on every tile that holds it; then no tile does.
  void carryOutColorClear();
  void carryOutDepthClear();

  int width_ = 0, height_ = 0, tilesX_ = 0, tilesY_ = 0;
  // Pixels from one row to the next: the width rounded up to 16, so that every row starts on
  // a cache line. The buffers start on one too, so the tiles' columns (multiples of 64
  // pixels) are line boundaries and no two threads' tiles share a line: no false sharing
  // where they meet.
  size_t pitch_ = 0;
  std::vector<uint32_t, BufferAllocator<uint32_t>> color_;
  std::vector<float, BufferAllocator<float>> depth_;
  DeferredClear deferred_;        // the latest clear's values, while some tile may hold them
  std::vector<uint8_t> pending_;  // per tile: kColorPending, kDepthPending where it holds them
};

}  // namespace texel
