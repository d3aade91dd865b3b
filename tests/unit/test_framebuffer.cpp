// Framebuffer: storage in GL's row order (row 0 = bottom), toImage() flipping to a file's
// order (PNG row 0 = GL row H-1), the deferred clears, the UNORM packing (a pair of quads' colours
// at once too), and the size limits.
#include <cmath>
#include <cstring>
#include <iterator>
#include <random>

#include "test_raster_helpers.hpp"
#include "texel/pipeline/simd.hpp"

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

// A new framebuffer's pixels are not written when it is made (its storage is left as the
// allocator gives it: malloc's leftovers for a small one, zero pages for a large one), but its
// black-at-depth-1 start is a deferred clear on every tile. The first draw carries it out on
// the tiles it rasterizes, exactly those holding a pixel it draws here (no rectangle edge lies
// on a tile edge); the others keep it, and every access still reads black at depth 1 there.
TEST(Framebuffer, ANewFramebufferIsClearedByItsFirstDraw) {
  const uint32_t black = 0xff000000u, white = 0xffffffffu;
  for (const ivec2 size : {ivec2(150, 70), ivec2(1100, 1000)})  // 1100x1000: 4.4 MB a buffer, huge_pages.hpp's path
    for (int threads : {1, 2}) {
      Context ctx(threads);
      const int W = size.x, H = size.y;
      Framebuffer fb(W, H);
      EXPECT_EQ(fb.color(W - 1, H - 1), black);
      EXPECT_EQ(fb.depth(0, 0), 1.0f);
      // A rectangle [W/4, W/2) x [H/4, H/2) at depth 0.5, the depth test on.
      Verts v;
      const float x0 = float(W / 4), x1 = float(W / 2), y0 = float(H / 4), y1 = float(H / 2);
      for (vec2 p : {vec2(x0, y0), vec2(x1, y0), vec2(x1, y1), vec2(x0, y0), vec2(x1, y1), vec2(x0, y1)})
        v.addWin(p.x, p.y, W, H);
      DrawState st;
      st.depth = {true, DepthFunc::Less, true};
      ProbeUniforms u;
      u.color = vec4(1);
      drawVerts(ctx, fb, st, v, u);
      auto inside = [&](int x, int y) { return x >= W / 4 && x < W / 2 && y >= H / 4 && y < H / 2; };
      size_t wrongTiles = 0, carriedOut = 0;
      for (int ty = 0; ty < fb.tilesY(); ++ty)
        for (int tx = 0; tx < fb.tilesX(); ++tx) {
          bool drawnIn = false;
          for (int y = ty * kTileSize; y < std::min(H, (ty + 1) * kTileSize); ++y)
            for (int x = tx * kTileSize; x < std::min(W, (tx + 1) * kTileSize); ++x) drawnIn |= inside(x, y);
          const Framebuffer::DeferredClear held = fb.deferredOn(size_t(ty) * size_t(fb.tilesX()) + size_t(tx));
          carriedOut += !held.any();
          wrongTiles += drawnIn ? held.any() : !(held.color == black && held.depth == 1.0f);
        }
      EXPECT_EQ(wrongTiles, 0u) << W << "x" << H << ", " << threads << " threads";
      EXPECT_GT(carriedOut, 0u);
      EXPECT_LT(carriedOut, size_t(fb.tilesX() * fb.tilesY()));
      const Image img = fb.toImage();
      size_t wrong = 0, drawn = 0;
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          drawn += inside(x, y);
          const uint32_t expected = inside(x, y) ? white : black;
          wrong += fb.color(x, y) != expected;
          wrong += fb.depth(x, y) != (inside(x, y) ? 0.5f : 1.0f);
          wrong += std::memcmp(img.pixel8(x, H - 1 - y), &expected, 4) != 0;
          // The stored pixels, not color(): where the draw carried the clear out, it wrote them.
          if (!fb.deferredOn(size_t(y / kTileSize) * size_t(fb.tilesX()) + size_t(x / kTileSize)).any()) {
            wrong += fb.storedColorRow(y)[x] != expected;
            wrong += fb.storedDepthRow(y)[x] != (inside(x, y) ? 0.5f : 1.0f);
          }
        }
      EXPECT_GT(drawn, 0u);
      EXPECT_EQ(wrong, 0u) << W << "x" << H << ", " << threads << " threads";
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

// packRGBA8Pair (a pair of quads' eight colours; AVX2 where the CPU has it) gives each colour
// packRGBA8's bytes, in order, on every SIMD level: ties of c * 255 to even, clamps, NaN to 0.
TEST(Framebuffer, PackingAPairOfQuadsIsPackingEachColour) {
  const simd::Level saved = simd::active();
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.25f, 1.25f);
  const float special[] = {0.5f / 255.0f, 1.5f / 255.0f, 2.5f / 255.0f, 254.5f / 255.0f, -0.0f, 1.0f,
                           std::nanf(""), -1.0e30f, 1.0e30f};
  for (simd::Level level : {simd::Level::Scalar, simd::Level::AVX2, simd::Level::AVX512}) {
    if (int(level) > int(simd::supported())) continue;
    simd::setLevel(level);
    for (int n = 0; n < 2000; ++n) {
      vec4 c[8];
      for (vec4& v : c)
        for (int k = 0; k < 4; ++k) v[k] = n % 4 == 0 ? special[rng() % std::size(special)] : u(rng);
      uint32_t packed[8];
      packRGBA8Pair(c, packed);
      for (int l = 0; l < 8; ++l)
        ASSERT_EQ(packed[l], packRGBA8(c[l])) << "colour " << l << " on " << simd::name(level);
    }
  }
  simd::setLevel(saved);
}

// packRGBA8Run (a run's sixteen colours, AVX-512 where the CPU has it) writes packRGBA8's bytes
// of each quad's top lanes (0, 1) to the top row and its bottom lanes (2, 3) to the bottom row,
// quad j at pixels 2 j and 2 j + 1, on every SIMD level; the pixels around the rows untouched.
TEST(Framebuffer, PackingARunWritesItsTwoRows) {
  const simd::Level saved = simd::active();
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.25f, 1.25f);
  const float special[] = {0.5f / 255.0f, 1.5f / 255.0f, 254.5f / 255.0f, -0.0f, 1.0f, std::nanf(""), 1.0e30f};
  for (simd::Level level : {simd::Level::Scalar, simd::Level::AVX2, simd::Level::AVX512}) {
    if (int(level) > int(simd::supported())) continue;
    simd::setLevel(level);
    for (int n = 0; n < 2000; ++n) {
      vec4 c[16];
      for (vec4& v : c)
        for (int k = 0; k < 4; ++k) v[k] = n % 4 == 0 ? special[rng() % std::size(special)] : u(rng);
      constexpr uint32_t kSentinel = 0xdeadbeefu;
      uint32_t rows[2][10];  // one sentinel pixel either side of each row
      for (auto& row : rows) std::fill(std::begin(row), std::end(row), kSentinel);
      packRGBA8Run(c, rows[0] + 1, rows[1] + 1);
      for (int r = 0; r < 2; ++r) {
        ASSERT_EQ(rows[r][0], kSentinel) << simd::name(level);
        ASSERT_EQ(rows[r][9], kSentinel) << simd::name(level);
        for (int j = 0; j < 4; ++j)
          for (int i = 0; i < 2; ++i)
            ASSERT_EQ(rows[r][1 + 2 * j + i], packRGBA8(c[4 * j + 2 * r + i]))
                << "quad " << j << " lane " << 2 * r + i << " on " << simd::name(level);
      }
    }
  }
  simd::setLevel(saved);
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

// A clear is deferred (Framebuffer::clearColor): until a draw or an access carries it out,
// the stored pixels keep their old values, and every way of reading them sees the clear.
TEST(Framebuffer, DeferredClearIsSeenByEveryAccess) {
  const int W = 5, H = 3;
  Framebuffer fb(W, H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      fb.colorRow(y)[x] = 0x11223344u;
      fb.depthRow(y)[x] = 0.5f;
    }
  const uint32_t blue = packRGBA8(vec4(0, 0, 1, 1)), green = packRGBA8(vec4(0, 1, 0, 1));
  fb.clearColor(vec4(0, 0, 1, 1));
  fb.clearDepth(0.25f);
  EXPECT_EQ(fb.storedColorRow(1)[2], 0x11223344u) << "deferred: the stored pixels are untouched";
  EXPECT_EQ(fb.storedDepthRow(1)[2], 0.5f);
  EXPECT_EQ(fb.color(4, 2), blue);
  EXPECT_EQ(fb.depth(0, 0), 0.25f);
  const Image img = fb.toImage();
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t* p = img.pixel8(x, y);
      ASSERT_EQ((std::array<int, 4>{p[0], p[1], p[2], p[3]}), (std::array<int, 4>{0, 0, 255, 255})) << x << "," << y;
    }
  fb.clearColor(vec4(0, 1, 0, 1));  // a later clear replaces the deferred one
  fb.clearDepth(-2.0f);             // clamped to [0, 1]
  EXPECT_EQ(fb.color(0, 1), green);
  EXPECT_EQ(fb.depth(3, 1), 0.0f);
  // A row access carries out that buffer's clear, on every pixel, and only that buffer's.
  fb.colorRow(0)[0] = 0x01020304u;
  EXPECT_EQ(fb.color(0, 0), 0x01020304u);
  EXPECT_EQ(fb.storedColorRow(2)[4], green);
  EXPECT_EQ(fb.storedDepthRow(2)[4], 0.5f) << "the depth clear is still deferred";
  EXPECT_EQ(fb.depth(4, 2), 0.0f);
  EXPECT_EQ(fb.depthRow(2)[4], 0.0f);
  EXPECT_EQ(fb.storedDepthRow(0)[0], 0.0f);
  EXPECT_FALSE(fb.anyDeferred()) << "both carried out";
}

// The rectangle [a0, a1) x [b0, b1) of a W x H window as two counter-clockwise triangles.
Verts windowRectangle(int a0, int b0, int a1, int b1, int W, int H) {
  Verts v;
  for (vec2 p : {vec2(a0, b0), vec2(a1, b0), vec2(a1, b1), vec2(a0, b0), vec2(a1, b1), vec2(a0, b1)})
    v.addWin(p.x, p.y, W, H);
  return v;
}

// A draw carries out the deferred clears on the tiles it rasterizes, those with triangles
// inside the scissor (in the tile buffer, before the depth test reads them); a tile without
// triangles or outside the scissor keeps them, and reads as cleared. The colour clear alone,
// the depth clear alone and both; on one and on two threads, on sizes that are not a whole
// number of 64x64 tiles or of 16-pixel rows. A second draw works on the framebuffer's own rows
// where the first carried the clears out and carries them out on the tiles that still hold
// them; a row access carries out the rest.
TEST(Framebuffer, DrawCarriesOutTheDeferredClearOnTheTilesItRasterizes) {
  const uint32_t stale = 0x11223344u, clearColor = packRGBA8(vec4(0.2f, 0.4f, 0.6f, 1.0f)), white = 0xffffffffu,
                 red = packRGBA8(vec4(1, 0, 0, 1));
  struct Case {
    int w, h;
    bool color, depth;
  };
  for (const Case c : {Case{200, 150, true, true}, Case{61, 67, true, true}, Case{200, 150, true, false},
                       Case{131, 70, false, true}})
    for (int threads : {1, 2}) {
      Context ctx(threads);
      const int W = c.w, H = c.h;
      Framebuffer fb(W, H);
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          fb.colorRow(y)[x] = stale;  // what an earlier frame left
          fb.depthRow(y)[x] = c.depth ? 0.0f : 0.75f;  // 0: in front of everything, if not cleared
        }
      ASSERT_FALSE(fb.anyDeferred());
      if (c.color) fb.clearColor(vec4(0.2f, 0.4f, 0.6f, 1.0f));
      if (c.depth) fb.clearDepth(1.0f);
      // A rectangle [0.35 W, 0.65 W) x [0.2 H, 0.6 H) in window space at depth 0.5, GL_LESS,
      // with the scissor cutting the raster area to x < W / 2.
      const int rx0 = int(0.35 * W), rx1 = int(0.65 * W), ry0 = int(0.2 * H), ry1 = int(0.6 * H), sx1 = W / 2;
      auto rectangle = [&](int a0, int b0, int a1, int b1) { return windowRectangle(a0, b0, a1, b1, W, H); };
      DrawState st;
      st.depth = {true, DepthFunc::Less, true};
      st.scissor = {0, 0, sx1, H};
      ProbeUniforms u;
      u.color = vec4(1);
      drawVerts(ctx, fb, st, rectangle(rx0, ry0, rx1, ry1), u);
      const uint32_t background = c.color ? clearColor : stale;
      const float far = c.depth ? 1.0f : 0.75f;
      auto tileOf = [&](int x, int y) { return size_t(y / kTileSize) * size_t(fb.tilesX()) + size_t(x / kTileSize); };
      // Each tile: carried out where it holds a drawn pixel; still holding the clears made
      // where it lies wholly outside the rectangle's box (a pixel wider) or the scissor.
      size_t wrong = 0, held = 0;
      for (int ty = 0; ty < fb.tilesY(); ++ty)
        for (int tx = 0; tx < fb.tilesX(); ++tx) {
          const int x0 = tx * kTileSize, y0 = ty * kTileSize, x1 = std::min(W, x0 + kTileSize),
                    y1 = std::min(H, y0 + kTileSize);
          const bool drawnIn = x0 < std::min(rx1, sx1) && x1 > rx0 && y0 < ry1 && y1 > ry0;
          const bool apart = x0 >= std::min(rx1 + 1, sx1) || x1 <= rx0 - 1 || y0 >= ry1 + 1 || y1 <= ry0 - 1;
          const Framebuffer::DeferredClear d = fb.deferredOn(size_t(ty) * size_t(fb.tilesX()) + size_t(tx));
          held += d.any();
          if (drawnIn) wrong += d.any();
          if (apart) wrong += d.color.has_value() != c.color || d.depth.has_value() != c.depth;
        }
      EXPECT_GT(held, 0u);
      const Image img = fb.toImage();
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          const bool drawn = x >= rx0 && x < std::min(rx1, sx1) && y >= ry0 && y < ry1;
          const uint32_t color = drawn ? white : background;
          const float depth = drawn ? 0.5f : far;
          wrong += fb.color(x, y) != color;
          wrong += fb.depth(x, y) != depth;
          wrong += std::memcmp(img.pixel8(x, H - 1 - y), &color, 4) != 0;
          // The stored pixels, not color(): where the draw carried the clears out, it wrote them.
          const Framebuffer::DeferredClear d = fb.deferredOn(tileOf(x, y));
          if (!d.color) wrong += fb.storedColorRow(y)[x] != color;
          if (!d.depth) wrong += fb.storedDepthRow(y)[x] != depth;
        }
      EXPECT_EQ(wrong, 0u) << W << "x" << H << " color " << c.color << " depth " << c.depth << ", " << threads
                           << " threads";
      // A red rectangle over the left half, at the same depth 0.5: GL_LESS keeps the white
      // pixels, in place where the first draw carried the clears out; the tiles that still
      // hold them (left of the first rectangle) are cleared first.
      st.scissor = {};
      u.color = vec4(1, 0, 0, 1);
      drawVerts(ctx, fb, st, rectangle(0, 0, W / 2, H), u);
      // Then a row access carries out the colour clear on the tiles that still hold it, and
      // the stored rows are the whole picture.
      fb.colorRow(0);
      fb.depthRow(0);
      EXPECT_FALSE(fb.anyDeferred());
      wrong = 0;
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          const bool white0 = x >= rx0 && x < std::min(rx1, sx1) && y >= ry0 && y < ry1;
          const uint32_t color = white0 ? white : x < W / 2 ? red : background;
          wrong += fb.storedColorRow(y)[x] != color;
          wrong += fb.storedDepthRow(y)[x] != (x < W / 2 ? 0.5f : far);
        }
      EXPECT_EQ(wrong, 0u) << "second draw, " << W << "x" << H << ", " << threads << " threads";
    }
}

// A clear after a draw is deferred again on every tile, those the draw carried out too; a
// draw over part of the framebuffer then leaves the new clear on the rest, and a third clear
// replaces it there.
TEST(Framebuffer, EachClearIsDeferredOnEveryTileAgain) {
  Context ctx(2);
  const int W = 300, H = 200;
  Framebuffer fb(W, H);
  const uint32_t white = 0xffffffffu, blue = packRGBA8(vec4(0, 0, 1, 1)), green = packRGBA8(vec4(0, 1, 0, 1));
  auto quad = [&](int a0, int b0, int a1, int b1) { return windowRectangle(a0, b0, a1, b1, W, H); };
  DrawState st;
  st.depth = {true, DepthFunc::Less, true};
  ProbeUniforms u;
  u.color = vec4(1);
  drawVerts(ctx, fb, st, quad(0, 0, W, H), u);  // every tile carried out, white at 0.5
  EXPECT_FALSE(fb.anyDeferred());
  fb.clearColor(vec4(0, 0, 1, 1));
  fb.clearDepth(1.0f);
  for (size_t tile = 0; tile < size_t(fb.tilesX() * fb.tilesY()); ++tile)
    EXPECT_TRUE(fb.deferredOn(tile).color == blue && fb.deferredOn(tile).depth == 1.0f) << tile;
  drawVerts(ctx, fb, st, quad(10, 10, 50, 50), u);  // tile (0, 0) alone
  EXPECT_FALSE(fb.deferredOn(0).any());
  EXPECT_TRUE(fb.deferredOn(1).any());
  EXPECT_EQ(fb.color(20, 20), white);
  EXPECT_EQ(fb.color(5, 5), blue) << "tile (0, 0) was cleared before its triangles";
  EXPECT_EQ(fb.color(200, 150), blue);
  EXPECT_EQ(fb.depth(200, 150), 1.0f);
  fb.clearColor(vec4(0, 1, 0, 1));
  EXPECT_EQ(fb.color(20, 20), green);
  EXPECT_EQ(fb.color(200, 150), green);
  EXPECT_EQ(fb.depth(20, 20), 0.5f) << "the depth clear is not repeated";
  EXPECT_EQ(fb.depth(200, 150), 1.0f) << "the depth clear is still held";
  const Image img = fb.toImage();
  size_t wrong = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) wrong += std::memcmp(img.pixel8(x, H - 1 - y), &green, 4) != 0;
  EXPECT_EQ(wrong, 0u);
}

// A draw that rasterizes nothing (here every triangle is culled) leaves the clear deferred,
// and it is still what every access sees.
TEST(Framebuffer, DrawOfNothingLeavesTheClearDeferred) {
  Context ctx(2);
  Framebuffer fb(70, 70);
  fb.colorRow(0)[0] = 0x11223344u;
  fb.clearColor(vec4(1, 0, 0, 1));
  fb.clearDepth(0.5f);
  Verts v;
  v.addWin(10, 10, 70, 70);
  v.addWin(10, 40, 70, 70);  // clockwise in window space: a back face
  v.addWin(40, 10, 70, 70);
  DrawState st;
  st.cull = CullFace::Back;
  drawVerts(ctx, fb, st, v, ProbeUniforms{});
  EXPECT_EQ(fb.storedColorRow(0)[0], 0x11223344u);
  EXPECT_EQ(fb.color(0, 0), packRGBA8(vec4(1, 0, 0, 1)));
  EXPECT_EQ(fb.depth(69, 69), 0.5f);
}

}  // namespace
}  // namespace rt
