#include "texel/pipeline/framebuffer.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "texel/error.hpp"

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

}  // namespace texel
