#include "texel/pipeline/framebuffer.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "texel/error.hpp"

namespace texel {

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw Error("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside 1..16384");
  color_.assign(size_t(width) * size_t(height), 0xff000000u);
  depth_.assign(size_t(width) * size_t(height), 1.0f);
}

void Framebuffer::clearColor(vec4 color) { clearColorRows(color, 0, height_); }

void Framebuffer::clearDepth(float depth) { clearDepthRows(depth, 0, height_); }

void Framebuffer::clearColorRows(vec4 color, int y0, int y1) {
  y0 = std::clamp(y0, 0, height_);
  y1 = std::clamp(y1, y0, height_);
  std::fill(color_.begin() + ptrdiff_t(y0) * width_, color_.begin() + ptrdiff_t(y1) * width_, packRGBA8(color));
}

void Framebuffer::clearDepthRows(float depth, int y0, int y1) {
  y0 = std::clamp(y0, 0, height_);
  y1 = std::clamp(y1, y0, height_);
  std::fill(depth_.begin() + ptrdiff_t(y0) * width_, depth_.begin() + ptrdiff_t(y1) * width_,
            std::clamp(depth, 0.0f, 1.0f));
}

Image Framebuffer::toImage() const {
  Image image(width_, height_, 4);
  for (int y = 0; y < height_; ++y)
    std::memcpy(image.row(height_ - 1 - y), color_.data() + size_t(y) * size_t(width_), size_t(width_) * 4);
  return image;
}

}  // namespace texel
