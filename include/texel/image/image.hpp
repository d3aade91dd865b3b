// texel/image/image.hpp — a 2D array of pixels as image files hold them.
//
// Row 0 is the first row in memory. Files decoded by image/io.hpp keep the file's order
// (row 0 = top of the picture); texture/ decides how rows map onto t (glTexImage2D takes
// row 0 as t = 0).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace texel {

enum class ComponentType { UInt8, Float32 };

// 8-bit pixel rows wherever they are stored, to read: row y (0 = the first, the top of a
// picture) starts at first + y * stride bytes. The stride may be negative (rows stored
// bottom-up, as a framebuffer's) and larger than a row (rows padded).
struct PixelRows {
  int width = 0, height = 0, channels = 0;  // channels 1..4
  const uint8_t* first = nullptr;
  ptrdiff_t stride = 0;

  const uint8_t* row(int y) const { return first + ptrdiff_t(y) * stride; }
  size_t rowBytes() const { return size_t(width) * size_t(channels); }
  bool empty() const { return width == 0 || height == 0; }
};

class Image {
 public:
  Image() = default;
  // channels: 1 (R), 2 (RG), 3 (RGB) or 4 (RGBA). Pixels start zeroed.
  Image(int width, int height, int channels, ComponentType type = ComponentType::UInt8);

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  ComponentType type() const { return type_; }
  bool empty() const { return width_ == 0 || height_ == 0; }
  size_t bytesPerPixel() const { return size_t(channels_) * (type_ == ComponentType::UInt8 ? 1 : 4); }
  size_t rowBytes() const { return bytesPerPixel() * size_t(width_); }

  uint8_t* data() { return bytes_.data(); }
  const uint8_t* data() const { return bytes_.data(); }
  uint8_t* row(int y) { return bytes_.data() + size_t(y) * rowBytes(); }
  const uint8_t* row(int y) const { return bytes_.data() + size_t(y) * rowBytes(); }

  // UInt8 images only.
  uint8_t* pixel8(int x, int y) { return row(y) + size_t(x) * size_t(channels_); }
  const uint8_t* pixel8(int x, int y) const { return row(y) + size_t(x) * size_t(channels_); }
  // Float32 images only.
  float* pixelF(int x, int y) { return reinterpret_cast<float*>(row(y)) + size_t(x) * size_t(channels_); }
  const float* pixelF(int x, int y) const {
    return reinterpret_cast<const float*>(row(y)) + size_t(x) * size_t(channels_);
  }

  // The pixels as PixelRows (UInt8 images only).
  PixelRows rows() const { return {width_, height_, channels_, data(), ptrdiff_t(rowBytes())}; }

  // The rows in reverse order (GL's bottom-up rows <-> a file's top-down rows).
  Image flippedVertically() const;

 private:
  int width_ = 0, height_ = 0, channels_ = 0;
  ComponentType type_ = ComponentType::UInt8;
  std::vector<uint8_t> bytes_;
};

}  // namespace texel
