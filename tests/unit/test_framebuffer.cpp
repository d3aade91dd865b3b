// Framebuffer: storage in GL's row order (row 0 = bottom), toImage() flipping to a file's
// order (PNG row 0 = GL row H-1), clears, the UNORM packing, and the size limits.
#include "test_raster_helpers.hpp"
#include "texel/pipeline/clear.hpp"

namespace rt {
namespace {

TEST(Framebuffer, StartsOpaqueBlackWithDepthOne) {
  Framebuffer fb(3, 2);
  EXPECT_EQ(fb.width(), 3);
  EXPECT_EQ(fb.height(), 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      EXPECT_EQ(fb.color(x, y), 0xff000000u);
      EXPECT_EQ(fb.depth(x, y), 1.0f);
    }
}

TEST(Framebuffer, SizeLimits) {
  EXPECT_THROW(Framebuffer(0, 5), Error);
  EXPECT_THROW(Framebuffer(5, 0), Error);
  EXPECT_THROW(Framebuffer(-1, 5), Error);
  EXPECT_THROW(Framebuffer(16385, 1), Error);
  EXPECT_THROW(Framebuffer(1, 16385), Error);
  EXPECT_NO_THROW(Framebuffer(16384, 1));
  EXPECT_NO_THROW(Framebuffer(1, 16384));
}

TEST(Framebuffer, ClearsAndPacking) {
  Framebuffer fb(4, 4);
  fb.clearColor(vec4(1.0f, 0.5f, 0.0f, 0.2f));  // bytes 255, 128, 0, 51 -> R in the low byte
  EXPECT_EQ(fb.color(2, 3), 255u | 128u << 8 | 0u << 16 | 51u << 24);
  fb.clearDepth(0.25f);
  EXPECT_EQ(fb.depth(1, 1), 0.25f);
  fb.clearDepth(7.0f);
  EXPECT_EQ(fb.depth(1, 1), 1.0f) << "clamped to [0, 1]";
  fb.clearDepth(-3.0f);
  EXPECT_EQ(fb.depth(1, 1), 0.0f);
  for (uint32_t k = 0; k < 256; ++k) {
    const uint32_t p = k | (255 - k) << 8 | (k * 7 % 256) << 16 | (k / 2) << 24;
    ASSERT_EQ(packRGBA8(unpackRGBA8(p)), p) << "unpack/pack round trip";
  }
  EXPECT_EQ(toUnorm8(NAN), 0);
  EXPECT_EQ(toUnorm8(-0.1f), 0);
  EXPECT_EQ(toUnorm8(1.7f), 255);
  EXPECT_EQ(toUnorm8(0.5f), 128) << "127.5 -> 128 (half up and half even agree)";
  EXPECT_EQ(toUnorm8(0.49f / 255.0f), 0);
  EXPECT_EQ(toUnorm8(0.51f / 255.0f), 1);
}

TEST(Framebuffer, ToImageRowZeroIsTheTopRow) {
  // Draw into GL row H-1 (top) in red and GL row 0 (bottom) in green, and one marked pixel.
  const int W = 5, H = 7;
  Framebuffer fb(W, H);
  fb.clearColor(vec4(0, 0, 0, 1));
  Context ctx(1);
  auto fillRow = [&](int y, vec4 color) {
    Verts v;
    for (vec2 p : {vec2(0, y), vec2(W, y), vec2(W, y + 1), vec2(0, y), vec2(W, y + 1), vec2(0, y + 1)})
      v.addWin(p.x, p.y, W, H);
    ProbeUniforms u;
    u.color = color;
    drawVerts(ctx, fb, DrawState{}, v, u);
  };
  fillRow(H - 1, vec4(1, 0, 0, 1));
  fillRow(0, vec4(0, 1, 0, 1));
  fb.colorRow(2)[3] = 0x80402010u;  // GL (3, 2): R 0x10, G 0x20, B 0x40, A 0x80
  const Image img = fb.toImage();
  ASSERT_EQ(img.width(), W);
  ASSERT_EQ(img.height(), H);
  ASSERT_EQ(img.channels(), 4);
  ASSERT_EQ(img.type(), ComponentType::UInt8);
  for (int x = 0; x < W; ++x) {
    const uint8_t* top = img.pixel8(x, 0);
    const uint8_t* bottom = img.pixel8(x, H - 1);
    EXPECT_EQ((std::array<int, 4>{top[0], top[1], top[2], top[3]}), (std::array<int, 4>{255, 0, 0, 255})) << x;
    EXPECT_EQ((std::array<int, 4>{bottom[0], bottom[1], bottom[2], bottom[3]}), (std::array<int, 4>{0, 255, 0, 255})) << x;
  }
  const uint8_t* m = img.pixel8(3, H - 1 - 2);
  EXPECT_EQ((std::array<int, 4>{m[0], m[1], m[2], m[3]}), (std::array<int, 4>{0x10, 0x20, 0x40, 0x80}));
  // Every pixel: image (x, r) is GL (x, H-1-r).
  for (int r = 0; r < H; ++r)
    for (int x = 0; x < W; ++x) {
      const uint32_t p = fb.color(x, H - 1 - r);
      const uint8_t* q = img.pixel8(x, r);
      ASSERT_EQ(uint32_t(q[0]) | uint32_t(q[1]) << 8 | uint32_t(q[2]) << 16 | uint32_t(q[3]) << 24, p);
    }
}

TEST(Framebuffer, RowAccessorsAreGlRows) {
  Framebuffer fb(4, 3);
  fb.colorRow(0)[1] = 0x11223344u;
  fb.depthRow(2)[3] = 0.125f;
  EXPECT_EQ(fb.color(1, 0), 0x11223344u);
  EXPECT_EQ(fb.depth(3, 2), 0.125f);
  // A triangle in the lower-left corner of window space writes row 0.
  Context ctx(1);
  Verts v;
  v.addWin(0, 0, 4, 3);
  v.addWin(1.2, 0, 4, 3);
  v.addWin(0, 1.2, 4, 3);
  ProbeUniforms u;
  u.color = vec4(1, 1, 1, 1);
  drawVerts(ctx, fb, DrawState{}, v, u);
  EXPECT_EQ(fb.color(0, 0), 0xffffffffu);
  EXPECT_EQ(fb.color(0, 2), 0xff000000u);
}

// The parallel clear (pipeline/clear.hpp) writes exactly what the serial clears write, every
// pixel, for heights that are and are not a multiple of its bands, on 1 and 2 threads.
TEST(Framebuffer, ParallelClearEqualsTheSerialClears) {
  const vec4 color(0.2f, 0.4f, 0.6f, 1.0f);
  for (int threads : {1, 2}) {
    Context ctx(threads);
    for (const auto& [w, h] : {std::pair{1, 1}, std::pair{37, 131}, std::pair{64, 128}, std::pair{5, 65}}) {
      Framebuffer serial(w, h), parallel(w, h);
      serial.clearColor(color);
      serial.clearDepth(0.25f);
      parallel.clearColor(vec4(1, 0, 0, 1));  // something else first: every pixel must be rewritten
      parallel.clearDepth(0.75f);
      clear(ctx, parallel, color, 0.25f);
      size_t differ = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          differ += serial.color(x, y) != parallel.color(x, y) || serial.depth(x, y) != parallel.depth(x, y);
      EXPECT_EQ(differ, 0u) << w << "x" << h << " on " << threads << " threads";
      EXPECT_EQ(parallel.color(w - 1, h - 1), packRGBA8(color));
      EXPECT_EQ(parallel.depth(0, 0), 0.25f);
    }
  }
}

TEST(Framebuffer, RowClearsTouchOnlyTheirRows) {
  Framebuffer fb(4, 6);
  fb.clearColorRows(vec4(1, 1, 1, 1), 2, 4);
  fb.clearDepthRows(2.0f, 2, 4);  // clamped to [0, 1] as clearDepth clamps
  for (int y = 0; y < 6; ++y) {
    const bool inside = y >= 2 && y < 4;
    EXPECT_EQ(fb.color(3, y), inside ? 0xffffffffu : 0xff000000u) << "row " << y;
    EXPECT_EQ(fb.depth(3, y), 1.0f) << "row " << y;
  }
  fb.clearDepthRows(0.5f, -3, 100);  // out-of-range rows are cut to the buffer
  EXPECT_EQ(fb.depth(0, 0), 0.5f);
  EXPECT_EQ(fb.depth(0, 5), 0.5f);
}

}  // namespace
}  // namespace rt
