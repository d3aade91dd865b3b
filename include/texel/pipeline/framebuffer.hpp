// texel/pipeline/framebuffer.hpp — an RGBA8 colour buffer and a depth buffer.
//
// Rows are stored in GL's order: row 0 is the bottom row (window y = 0). toImage() returns
// them in a file's order (row 0 = top), as glReadPixels followed by a vertical flip.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>
#if defined(__x86_64__)
#include <emmintrin.h>
#endif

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
inline vec4 unpackRGBA8(uint32_t p) {
  return vec4(float(p & 0xff), float((p >> 8) & 0xff), float((p >> 16) & 0xff), float(p >> 24)) *
         (1.0f / 255.0f);
}

class Framebuffer {
 public:
  Framebuffer() = default;
  // Throws texel::Error unless 1 <= width, height <= 16384.
  Framebuffer(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  // glClearColor + glClear(GL_COLOR_BUFFER_BIT), glClearDepth + glClear(GL_DEPTH_BUFFER_BIT).
  void clearColor(vec4 color);
  void clearDepth(float depth = 1.0f);
  // The same for the rows [y0, y1) only (pipeline/clear.hpp shares a clear out by rows).
  void clearColorRows(vec4 color, int y0, int y1);
  void clearDepthRows(float depth, int y0, int y1);

  uint32_t* colorRow(int y) { return color_.data() + size_t(y) * size_t(width_); }
  float* depthRow(int y) { return depth_.data() + size_t(y) * size_t(width_); }
  uint32_t color(int x, int y) const { return color_[size_t(y) * size_t(width_) + size_t(x)]; }
  float depth(int x, int y) const { return depth_[size_t(y) * size_t(width_) + size_t(x)]; }

  // RGBA8, row 0 = top.
  Image toImage() const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<uint32_t> color_;
  std::vector<float> depth_;
};

}  // namespace texel
