// The depth pass of hidden-surface removal (texel/pipeline/depth_pass.hpp): its AVX-512
// version on 8x2 stamps must leave the depth buffer and the tile's owners bit for bit as the
// portable quad walk leaves them, and count the same quads, for every depth function, depth
// mask and tile shape. The pictures of the whole pass against the forward path are
// test_hidden_surfaces.cpp's.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "simd_levels.hpp"
#include "texel/pipeline/depth_pass.hpp"

namespace texel::raster {
namespace {

using test::LevelGuard;


constexpr int kW = 200, kH = 151;  // the depth buffer (an odd height: its last row has no quad row above)

// Triangle t set up over the whole buffer as draw() would (no culling), false if it has no area.
bool setUp(const setup::WindowVertex v[3], setup::Triangle<0>& t) {
  return setup::triangle<0>(v[0], v[1], v[2], nullptr, CullFace::None, FrontFace::CCW, 0, 0, kW, kH, t) ==
         setup::Result::Kept;
}

// Random triangles over and around the tile, of every size from a pixel to far past the
// tile (and some of guard-band size), at depths in and out of [0, 1] (clamped), with a
// depth slope; every third one repeated exactly, so that GL_EQUAL, GL_LEQUAL and GL_GEQUAL
// meet ties.
std::vector<setup::Triangle<0>> triangles(unsigned seed, const TileRect& r, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<setup::Triangle<0>> out;
  while (int(out.size()) < count) {
    const float sizes[] = {3.0f, 12.0f, 40.0f, 150.0f, 1.0e6f};
    const float size = sizes[rng() % 5];
    const float cx = float(r.x0) + float(r.x1 - r.x0) * u(rng), cy = float(r.y0) + float(r.y1 - r.y0) * u(rng);
    const float z = -0.2f + 1.4f * u(rng), slope = 0.3f * (u(rng) - 0.5f);
    setup::WindowVertex v[3];
    for (int i = 0; i < 3; ++i)
      v[i] = {cx + size * (u(rng) - 0.5f), cy + size * (u(rng) - 0.5f), z + slope * float(i), 1.0f, nullptr};
    setup::Triangle<0> t;
    if (!setUp(v, t)) continue;
    out.push_back(t);
    if (out.size() % 3 == 0) out.push_back(t);
  }
  return out;
}

struct PassResult {
  std::vector<float> depth;
  std::vector<uint32_t> owners;  // the tile's, inside r
  uint64_t quads = 0;
};

// The bin's triangles through depthPass at the given SIMD level, on a depth buffer that starts
// as `initial`.
PassResult run(simd::Level level, const std::vector<setup::Triangle<0>>& bin, const TileRect& r,
               const DepthState& depth, const std::vector<float>& initial) {
  simd::setLevel(level);
  PassResult out;
  out.depth = initial;
  const PixelTarget target{nullptr, out.depth.data(), size_t(kW), 0, 0, kH - 1};
  auto owners = std::make_unique<TileOwners>(r);
  for (size_t k = 0; k < bin.size(); ++k) out.quads += depthPass(bin[k], r, depth, target, *owners, uint32_t(k));
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) out.owners.push_back(owners->at(x, y));
  return out;
}

TEST(DepthPass, StampsGiveTheQuadWalksDepthsOwnersAndCounts) {
  if (simd::supported() != simd::Level::AVX512) GTEST_SKIP() << "no AVX-512 on this CPU";
  LevelGuard guard;
  const TileRect tiles[] = {
      {64, 64, 128, 128},  // a whole tile
      {128, 128, 192, 151},  // cut by the buffer's top, in the middle of a quad
      {13, 7, 64, 64},     // cut by an odd scissor on its left and bottom
      {64, 0, 101, 63},    // and on its right and top
  };
  const DepthFunc funcs[] = {DepthFunc::Never, DepthFunc::Less,     DepthFunc::Equal,  DepthFunc::LEqual,
                             DepthFunc::Greater, DepthFunc::NotEqual, DepthFunc::GEqual, DepthFunc::Always};
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  int checked = 0;
  for (const TileRect& r : tiles)
    for (unsigned seed = 1; seed <= 6; ++seed) {
      const std::vector<setup::Triangle<0>> bin = triangles(seed, r, 40);
      // A buffer partly cleared (1.0, 0.0) and partly left from other drawing.
      std::vector<float> initial(size_t(kW * kH));
      for (float& d : initial) d = seed % 3 == 0 ? u(rng) : seed % 3 == 1 ? 1.0f : 0.0f;
      for (DepthFunc func : funcs)
        for (int mode = 0; mode < 3; ++mode) {
          const DepthState depth{mode != 2, func, mode != 1};  // test + write, test alone, neither
          const PassResult quadWalk = run(simd::Level::AVX2, bin, r, depth, initial);
          const PassResult stamps = run(simd::Level::AVX512, bin, r, depth, initial);
          const std::string what = "tile " + std::to_string(r.x0) + "," + std::to_string(r.y0) + " seed " +
                                   std::to_string(seed) + " func " + std::to_string(int(func)) + " mode " +
                                   std::to_string(mode);
          ASSERT_EQ(stamps.quads, quadWalk.quads) << what;
          ASSERT_EQ(std::memcmp(stamps.depth.data(), quadWalk.depth.data(), stamps.depth.size() * sizeof(float)), 0)
              << what;
          ASSERT_EQ(stamps.owners, quadWalk.owners) << what;
          ++checked;
        }
    }
  EXPECT_EQ(checked, 4 * 6 * 8 * 3);
}

TEST(DepthPass, CountsAndOwnsWhatPassed) {
  // One square of two triangles over a whole 64x64 tile, nearer than the cleared buffer
  // (GL_LESS): every quad passes, for the first triangle of each pixel; then the same square
  // again passes nowhere, and with GL_LEQUAL everywhere, taking every pixel.
  LevelGuard guard;
  for (simd::Level level : {simd::Level::Scalar, simd::Level::AVX2, simd::Level::AVX512}) {
    if (int(level) > int(simd::supported())) continue;
    simd::setLevel(level);
    std::vector<float> depthBuffer(size_t(kW * kH), 1.0f);
    const PixelTarget target{nullptr, depthBuffer.data(), size_t(kW), 0, 0, kH - 1};
    const TileRect r{64, 64, 128, 128};
    const setup::WindowVertex a{60, 60, 0.5f, 1, nullptr}, b{132, 60, 0.5f, 1, nullptr},
        c{132, 132, 0.5f, 1, nullptr}, d{60, 132, 0.5f, 1, nullptr};
    const setup::WindowVertex lower[3] = {a, b, c}, upper[3] = {a, c, d};
    setup::Triangle<0> t0, t1;
    ASSERT_TRUE(setUp(lower, t0));
    ASSERT_TRUE(setUp(upper, t1));
    auto owners = std::make_unique<TileOwners>(r);
    const DepthState less{true, DepthFunc::Less, true}, lequal{true, DepthFunc::LEqual, true};
    const uint64_t first = depthPass(t0, r, less, target, *owners, 0) + depthPass(t1, r, less, target, *owners, 1);
    // Each triangle owns the pixels on its side of the diagonal: the quads along it count for both.
    EXPECT_EQ(first, 32u * 32u + 32u) << simd::name(level);
    EXPECT_EQ(depthPass(t0, r, less, target, *owners, 2), 0u) << simd::name(level);
    EXPECT_EQ(depthPass(t0, r, lequal, target, *owners, 3) + depthPass(t1, r, lequal, target, *owners, 4),
              32u * 32u + 32u)
        << simd::name(level);
    int owned[5] = {};
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        ASSERT_LT(owners->at(x, y), 5u);
        ++owned[owners->at(x, y)];
        EXPECT_EQ(depthBuffer[size_t(y * kW + x)], 0.5f);
      }
    EXPECT_EQ(owned[0] + owned[1] + owned[2], 0) << simd::name(level);
    EXPECT_EQ(owned[3] + owned[4], 64 * 64) << simd::name(level);
    EXPECT_EQ(depthBuffer[size_t(10 * kW + 10)], 1.0f);  // outside the tile, untouched
  }
}

}  // namespace
}  // namespace texel::raster
