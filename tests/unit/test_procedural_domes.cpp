// The "domes" normal map: (n + 1) / 2 of a hemisphere of radius 0.42 cells over each cell.
#include <gtest/gtest.h>

#include <cmath>

#include "texel/image/procedural.hpp"

namespace texel {
namespace {

vec3 decoded(const Image& im, int x, int y) {
  const uint8_t* p = im.pixel8(x, y);
  return vec3(p[0], p[1], p[2]) / 255.0f * 2.0f - 1.0f;
}

TEST(ProceduralDomes, NormalsOfAHemisphere) {
  ProceduralParams p;
  p.width = p.height = 200;
  p.squares = 2;  // cells of 100 texels, centres at 50 and 150
  const Image im = makeProcedural("domes", p);
  const float q = 1.0f / 127.5f;  // one 8-bit step of the encoding
  // A cell's corner is outside the dome: the flat normal (0, 0, 1).
  EXPECT_NEAR(decoded(im, 0, 0).x, 0.0f, q);
  EXPECT_NEAR(decoded(im, 0, 0).z, 1.0f, q);
  // Texel (74, 49) sits at d = (24.5, -0.5) texels from the centre (50, 50) of its cell:
  // r/R = 0.245 / 0.42, n = (d / R, sqrt(1 - (r/R)^2)), pointing to +x (and a little -y).
  const float R = 42.0f;
  const vec2 d(24.5f, -0.5f);
  const vec3 n(d / R, std::sqrt(1.0f - dot(d, d) / (R * R)));
  const vec3 got = decoded(im, 74, 49);
  EXPECT_NEAR(got.x, n.x, q);
  EXPECT_NEAR(got.y, n.y, q);
  EXPECT_NEAR(got.z, n.z, q);
  // Rows grow with t: above the centre the normal leans to +y.
  EXPECT_GT(decoded(im, 50, 80).y, 0.5f);
  EXPECT_LT(decoded(im, 50, 20).y, -0.5f);
  // Every cell is the same.
  for (int y = 0; y < 100; y += 7)
    for (int x = 0; x < 100; x += 7)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(im.pixel8(x, y)[c], im.pixel8(x + 100, y + 100)[c]);
}

}  // namespace
}  // namespace texel
