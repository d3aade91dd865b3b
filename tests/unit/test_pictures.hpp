// Shared helper of the unit tests that compare two renderings bit for bit: a framebuffer's
// colour and depth, and the count of pixels where either differs.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "texel/pipeline/framebuffer.hpp"

namespace texel::test {

struct Picture {
  std::vector<uint32_t> color;
  std::vector<float> depth;
};

inline Picture pictureOf(const Framebuffer& fb) {
  Picture p;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x) {
      p.color.push_back(fb.color(x, y));
      p.depth.push_back(fb.depth(x, y));
    }
  return p;
}

// Counts the pixels whose colour or depth bits differ.
inline size_t differing(const Picture& a, const Picture& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.color.size(); ++i)
    n += a.color[i] != b.color[i] || std::memcmp(&a.depth[i], &b.depth[i], sizeof(float)) != 0;
  return n;
}

}  // namespace texel::test
