#include "texel/pipeline/framebuffer.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "texel/error.hpp"
#include "texel/pipeline/simd.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace texel {

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw Error("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1..16384");
  pitch_ = (size_t(width) + 15) & ~size_t(15);
  color_.resize(pitch_ * size_t(height));  // unwritten (BufferAllocator) until the clear below is carried out
  depth_.resize(pitch_ * size_t(height));
  deferred_ = {0xff000000u, 1.0f};
}

void Framebuffer::clearColor(vec4 color) { deferred_.color = packRGBA8(color); }

void Framebuffer::clearDepth(float depth) { deferred_.depth = std::clamp(depth, 0.0f, 1.0f); }

Framebuffer::DeferredClear Framebuffer::takeDeferredClear() { return std::exchange(deferred_, DeferredClear{}); }

void Framebuffer::carryOutColorClear() {
  std::fill(color_.begin(), color_.end(), *deferred_.color);
  deferred_.color.reset();
}

void Framebuffer::carryOutDepthClear() {
  std::fill(depth_.begin(), depth_.end(), *deferred_.depth);
  deferred_.depth.reset();
}

Image Framebuffer::toImage() const {
  Image image(width_, height_, 4);
  for (int y = 0; y < height_; ++y) {
    uint8_t* out = image.row(height_ - 1 - y);
    if (deferred_.color) {  // a deferred clear: every pixel its colour
      for (int x = 0; x < width_; ++x) std::memcpy(out + 4 * x, &*deferred_.color, 4);
    } else {
      std::memcpy(out, color_.data() + size_t(y) * pitch_, size_t(width_) * 4);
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
}  // namespace
#endif

void packRGBA8Pair(const vec4 c[8], uint32_t out[8]) {
#if defined(__x86_64__)
  if (simd::active() >= simd::Level::AVX2) return packRGBA8PairAvx2(c, out);
#endif
  packRGBA8(c, out);
  packRGBA8(c + 4, out + 4);
}

}  // namespace texel
