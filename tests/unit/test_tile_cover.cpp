// A cleared tile that one of its triangles covers whole (pipeline/tile_cover.hpp): the
// corners' test against every pixel's, the conditions under which the clear is needless, the
// triangle that decides, and whole draws, with the clear left to the draw (where the fill can
// be left out) against the same draws into buffers cleared beforehand (where the draw has no
// clear to carry out), bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "simd_levels.hpp"
#include "test_pictures.hpp"
#include "texel/pipeline/draw.hpp"
#include "texel/pipeline/tile_cover.hpp"
#include "texel/shading/basic.hpp"

namespace texel {
namespace {

using raster::TileCover;
using test::differing;
using test::pictureOf;

// The triangle (x_k, y_k, z_k) in window coordinates set up as draw() sets it up for the
// raster area [0, 4096)^2; false where setup drops it (no area, or none of it in the area).
bool setUp(vec3 a, vec3 b, vec3 c, setup::Triangle<0>& t) {
  const float* none = nullptr;
  return setup::triangle<0>({a.x, a.y, a.z, 1, none}, {b.x, b.y, b.z, 1, none}, {c.x, c.y, c.z, 1, none}, none,
                            CullFace::None, FrontFace::CCW, 0, 0, 4096, 4096, t) == setup::Result::Kept;
}
setup::Triangle<0> windowTriangle(vec3 a, vec3 b, vec3 c) {
  setup::Triangle<0> t;
  EXPECT_TRUE(setUp(a, b, c, t));
  return t;
}

// Whether pixel (x, y)'s centre is inside t, as the rasterizer's coverage decides it.
bool inside(const setup::Triangle<0>& t, int x, int y) {
  int64_t e[3];
  raster::edgesAt(t, x, y, e);
  return e[0] >= t.bias[0] && e[1] >= t.bias[1] && e[2] >= t.bias[2];
}

// Random triangles over a 320 x 200 window against its tiles (the last row and column
// partial): where tileCover says Whole, every pixel of the tile is inside, where it says
// Outside none is. Each answer comes up often (seed 11: 11,006 Outside, 2,378 Whole and 4,936
// Part of the 18,324 pairs).
TEST(TileCover, TheCornersTellWhetherATriangleCoversATile) {
  std::mt19937 rng(11);
  auto uniform = [&](float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); };
  int counts[3] = {};
  for (int n = 0; n < 1000; ++n) {
    // Large triangles, some far past the window, with vertices on the half pixel too (ties).
    auto vertex = [&] {
      const float x = uniform(-300, 620), y = uniform(-300, 500);
      return vec3(n % 3 == 0 ? std::floor(x) + 0.5f : x, n % 3 == 0 ? std::floor(y) + 0.5f : y, 0.5f);
    };
    const vec3 a = vertex(), b = vertex(), c = vertex();
    setup::Triangle<0> t;
    if (!setUp(a, b, c, t)) continue;
    for (int y0 = 0; y0 < 200; y0 += kTileSize)
      for (int x0 = 0; x0 < 320; x0 += kTileSize) {
        const int x1 = std::min(320, x0 + kTileSize), y1 = std::min(200, y0 + kTileSize);
        int in = 0;
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) in += inside(t, x, y) ? 1 : 0;
        const TileCover cover = raster::tileCover(t, x0, y0, x1, y1);
        ++counts[int(cover)];
        if (cover == TileCover::Whole) {
          EXPECT_EQ(in, (x1 - x0) * (y1 - y0)) << "triangle " << n << ", tile " << x0 << ", " << y0;
        } else if (cover == TileCover::Outside) {
          EXPECT_EQ(in, 0) << "triangle " << n << ", tile " << x0 << ", " << y0;
        }
      }
  }
  EXPECT_GT(counts[int(TileCover::Outside)], 1000);
  EXPECT_GT(counts[int(TileCover::Whole)], 1000);
  EXPECT_GT(counts[int(TileCover::Part)], 1000);
}

// A shader that may discard: never a clearing triangle, whatever the state.
struct MayDiscard {
  struct Uniforms {};
  struct Varyings {
    float unused;
  };
  static Varyings vertex(const Uniforms&, const VertexIn& in, VertexOut& gl) {
    gl.position = in[0];
    return {0.0f};
  }
  static vec4 fragment(const Uniforms&, Fragment<Varyings>&) { return vec4(1); }
};

DrawState depthTested(DepthFunc func) {
  DrawState st;
  st.depth = {true, func, true};
  return st;
}

TEST(TileCover, TheClearMayBeNeedlessOnlyForAnOpaqueWriteWithItsDepth) {
  Framebuffer::DeferredClear clear{0xff336699u, 1.0f};
  auto may = [&](const DrawState& st) { return raster::clearMayBeNeedless<shaders::Unlit>(st, clear); };
  EXPECT_TRUE(may(depthTested(DepthFunc::Less)));
  EXPECT_TRUE(may(depthTested(DepthFunc::LEqual)));
  for (DepthFunc f : {DepthFunc::Never, DepthFunc::Equal, DepthFunc::Greater, DepthFunc::NotEqual, DepthFunc::GEqual,
                      DepthFunc::Always})
    EXPECT_FALSE(may(depthTested(f))) << int(f);
  DrawState st = depthTested(DepthFunc::Less);
  st.depth.write = false;  // the cleared depths stay
  EXPECT_FALSE(may(st));
  st = depthTested(DepthFunc::Less);
  st.depth.test = false;  // no depth written
  EXPECT_FALSE(may(st));
  st = depthTested(DepthFunc::Less);
  st.blend = BlendState::alpha();  // reads the cleared colour
  EXPECT_FALSE(may(st));
  st = depthTested(DepthFunc::Less);
  st.colorWrite = false;
  EXPECT_FALSE(may(st));
  EXPECT_FALSE(raster::clearMayBeNeedless<MayDiscard>(depthTested(DepthFunc::Less), clear));
  const DrawState less = depthTested(DepthFunc::Less);
  clear.depth = 0.0f;  // depths are clamped to [0, 1]: none is below it
  EXPECT_FALSE(may(less));
  clear.depth.reset();  // the depths are the framebuffer's, not known
  EXPECT_FALSE(may(less));
  clear.depth = 1.0f;
  clear.color.reset();
  EXPECT_FALSE(may(less));
}

TEST(TileCover, NearerThanTheClearedDepthWithRoomForTheRounding) {
  auto nearer = [&](float z0, float z1, float z2, float cleared) {
    return raster::nearerThanCleared(windowTriangle({-50, -50, z0}, {500, -50, z1}, {-50, 500, z2}), cleared);
  };
  EXPECT_TRUE(nearer(0.3f, 0.6f, 0.9f, 1.0f));
  EXPECT_TRUE(nearer(0.99f, 0.999f, 0.9999f, 1.0f));
  EXPECT_FALSE(nearer(0.5f, 0.5f, 1.0f, 1.0f));
  EXPECT_FALSE(nearer(0.5f, 0.5f, std::nextafter(1.0f, 0.0f), 1.0f));  // within the rounding's margin
  EXPECT_FALSE(nearer(0.5f, NAN, 0.5f, 1.0f));
  EXPECT_TRUE(nearer(0.1f, 0.2f, 0.45f, 0.5f));
  EXPECT_FALSE(nearer(0.1f, 0.2f, 0.55f, 0.5f));
}

// The triangle that decides is the first that reaches the tile [64, 128) x [0, 64).
TEST(TileCover, TheFirstTriangleThatReachesTheTileDecides) {
  const Framebuffer::DeferredClear clear{0xff000000u, 1.0f};
  const std::vector<setup::Triangle<0>> triangles = {
      windowTriangle({0, 0, 0.5f}, {40, 0, 0.5f}, {0, 40, 0.5f}),           // 0: left of the tile
      windowTriangle({-100, -100, 0.5f}, {400, -100, 0.5f}, {-100, 400, 0.5f}),  // 1: over it whole
      windowTriangle({70, 10, 0.2f}, {90, 10, 0.2f}, {70, 30, 0.2f}),       // 2: inside it
      windowTriangle({-100, -100, 0.5f}, {400, -100, 1.0f}, {-100, 400, 0.5f}),  // 3: whole, reaching the far plane
  };
  auto decides = [&](std::vector<uint32_t> bin) {
    return raster::clearingTriangle<0>(
        bin, [&](uint32_t k) -> const setup::Triangle<0>& { return triangles[k]; }, clear, 64, 0, 128, 64);
  };
  EXPECT_EQ(decides({1, 2}), 0u);
  EXPECT_EQ(decides({0, 1, 2}), 1u);   // the one before reaches none of the tile's pixels
  EXPECT_EQ(decides({0, 0, 1}), 2u);
  EXPECT_EQ(decides({2, 1}), 2u);      // the first to reach it covers a part: none
  EXPECT_EQ(decides({0, 3, 1}), 3u);   // the first to reach it is not surely nearer: none
  EXPECT_EQ(decides({0}), 1u);
  EXPECT_EQ(decides({}), 0u);
  // A tile that holds one of the clears alone: none (a tile's own depths are not the clear's).
  for (const Framebuffer::DeferredClear one : {Framebuffer::DeferredClear{0xff000000u, std::nullopt},
                                               Framebuffer::DeferredClear{std::nullopt, 1.0f}})
    EXPECT_EQ(raster::clearingTriangle<0>(
                  std::vector<uint32_t>{1, 2}, [&](uint32_t k) -> const setup::Triangle<0>& { return triangles[k]; },
                  one, 64, 0, 128, 64),
              2u);
}

// --- whole draws ---------------------------------------------------------------------------

constexpr int kW = 200, kH = 150;  // tiles of 64 and partial ones at the right and the top

// Quads in normalized device coordinates, each with a depth at its four corners (x0 y0, x1 y0,
// x1 y1, x0 y1) and texture coordinates from 0 to `repeat`, drawn by shaders::Unlit (a
// trilinear texture) in one draw call, in order.
struct Quad {
  float x0, y0, x1, y1;
  float z[4];
  float repeat;
};

Texture2D noiseTexture() {
  std::vector<uint32_t> texels(64 * 64);
  std::mt19937 rng(5);
  for (uint32_t& t : texels) t = uint32_t(rng()) | 0xff000000u;
  Texture2D tex(64, 64, std::move(texels));
  tex.generateMipmaps();
  return tex;
}

// The quads drawn into fb in one draw call.
void drawQuadsInto(Context& ctx, Framebuffer& fb, const std::vector<Quad>& quads, const DrawState& st) {
  static const Texture2D tex = noiseTexture();
  std::vector<vec4> pos;
  std::vector<vec2> uv;
  std::vector<uint32_t> indices;
  for (const Quad& q : quads) {
    const uint32_t first = uint32_t(pos.size());
    const float x[4] = {q.x0, q.x1, q.x1, q.x0}, y[4] = {q.y0, q.y0, q.y1, q.y1};
    const vec2 corner[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int k = 0; k < 4; ++k) {
      pos.push_back(vec4(x[k], y[k], 2.0f * q.z[k] - 1.0f, 1.0f));  // window depth z[k]
      uv.push_back(corner[k] * q.repeat);
    }
    for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(first + k);
  }
  VertexArray va;
  va.setAttrib<vec4>(shaders::kPosition, std::span<const vec4>(pos), 4);
  va.setAttrib<vec2>(shaders::kTexCoord, std::span<const vec2>(uv), 2);
  shaders::MaterialUniforms u;
  u.texture = &tex;
  u.sampler.minFilter = MinFilter::LinearMipmapLinear;
  draw<shaders::Unlit>(ctx, fb, st, va, u, DrawCall::elements(indices));
}

// The picture of the quads drawn after the clears, with the clears carried out by the draw
// (deferred: the tile buffers, where covered tiles are not filled) or before it; hidden
// surfaces removed as `mode` says (a resolved tile is filled).
test::Picture drawQuads(const std::vector<Quad>& quads, const DrawState& st, float clearDepth, bool deferred,
                        int threads, HiddenSurfaces mode = HiddenSurfaces::Auto) {
  Context ctx(threads);
  ctx.setHiddenSurfaces(mode);
  Framebuffer fb(kW, kH);
  fb.clearColor(vec4(0.2f, 0.4f, 0.6f, 1.0f));
  fb.clearDepth(clearDepth);
  if (!deferred) {  // carried out now
    fb.colorRow(0);
    fb.depthRow(0);
  }
  drawQuadsInto(ctx, fb, quads, st);
  return pictureOf(fb);
}

struct DrawCase {
  const char* name;
  std::vector<Quad> quads;
  DrawState st;
  float clearDepth;
};

TEST(TileCover, CoveredTilesComeOutAsFilledOnes) {
  const Quad floor{-1.2f, -1.2f, 1.2f, 1.2f, {0.5f, 0.5f, 0.5f, 0.5f}, 6.0f};  // over every tile
  const Quad nearer{-0.3f, -0.4f, 0.5f, 0.3f, {0.2f, 0.3f, 0.4f, 0.3f}, 2.0f};
  const Quad farther{0.1f, -0.9f, 0.9f, 0.2f, {0.8f, 0.8f, 0.8f, 0.8f}, 3.0f};
  const Quad tilted{-1.1f, -1.1f, 1.1f, 1.1f, {0.1f, 0.1f, 0.95f, 0.95f}, 9.0f};  // nearer at the bottom
  const Quad atTheFarPlane{-1.1f, -1.1f, 1.1f, 1.1f, {0.5f, 0.5f, 1.0f, 1.0f}, 4.0f};
  const Quad justBelow{-1.1f, -1.1f, 1.1f, 1.1f, {0.9999999f, 0.9999999f, 0.9999999f, 0.9999999f}, 4.0f};
  DrawState blended = depthTested(DepthFunc::Less);
  blended.blend = BlendState::alpha();
  DrawState noDepthWrite = depthTested(DepthFunc::Less);
  noDepthWrite.depth.write = false;
  DrawState scissored = depthTested(DepthFunc::Less);
  scissored.scissor = {30, 20, 100, 90};
  const std::vector<DrawCase> cases = {
      {"floor, then nearer and farther quads", {floor, nearer, farther}, depthTested(DepthFunc::Less), 1.0f},
      {"the same with GL_LEQUAL", {floor, farther, nearer}, depthTested(DepthFunc::LEqual), 1.0f},
      {"a tilted floor behind the cleared depth at the top", {tilted, nearer}, depthTested(DepthFunc::Less), 0.7f},
      {"a floor reaching the far plane", {atTheFarPlane, nearer}, depthTested(DepthFunc::Less), 1.0f},
      {"a floor just nearer than the cleared depth", {justBelow, nearer}, depthTested(DepthFunc::LEqual), 1.0f},
      {"a floor behind the cleared depth", {floor, nearer}, depthTested(DepthFunc::Less), 0.4f},
      {"GL_GREATER", {floor, nearer, farther}, depthTested(DepthFunc::Greater), 0.0f},
      {"blending", {floor, nearer}, blended, 1.0f},
      {"no depth writes", {floor, nearer}, noDepthWrite, 1.0f},
      {"a scissor", {floor, nearer}, scissored, 1.0f},
  };
  test::LevelGuard guard;
  for (simd::Level level : test::simdLevels()) {
    simd::setLevel(level);
    for (const DrawCase& c : cases)
      for (int threads : {1, 2})
        for (HiddenSurfaces mode : {HiddenSurfaces::Off, HiddenSurfaces::Always}) {
          const test::Picture want = drawQuads(c.quads, c.st, c.clearDepth, false, threads, mode);
          const test::Picture got = drawQuads(c.quads, c.st, c.clearDepth, true, threads, mode);
          EXPECT_EQ(differing(got, want), 0u) << c.name << ", " << simd::name(level) << ", " << threads
                                              << " threads, hidden surfaces " << int(mode);
        }
  }
  // The floor is drawn at all: its texels, not the clear colour, over most of the window.
  const test::Picture floorOnly = drawQuads({floor}, depthTested(DepthFunc::Less), 1.0f, true, 1);
  size_t clearColour = 0;
  for (uint32_t c : floorOnly.color) clearColour += c == packRGBA8(vec4(0.2f, 0.4f, 0.6f, 1.0f));
  EXPECT_LT(clearColour, size_t(kW * kH) / 100);
}

// A tile that holds the colour clear alone (a first draw carried out both clears on it, then
// only the colour was cleared again) keeps its own depths: a quad over the whole tile is not
// taken as the tile's first fill, though the framebuffer's other tiles still hold the depth
// clear. Against the same draws with every clear carried out at once.
TEST(TileCover, ATileHoldingTheColourClearAloneKeepsItsDepths) {
  const Quad corner{-1.0f, -1.0f, -0.6f, -0.6f, {0.2f, 0.2f, 0.2f, 0.2f}, 1.0f};  // in tile (0, 0) alone
  const Quad floor{-1.2f, -1.2f, 1.2f, 1.2f, {0.5f, 0.5f, 0.5f, 0.5f}, 6.0f};     // over every tile, behind it
  const vec4 second(0.9f, 0.8f, 0.1f, 1.0f);
  auto picture = [&](bool deferred) {
    Context ctx(1);
    Framebuffer fb(kW, kH);
    fb.clearColor(vec4(0.2f, 0.4f, 0.6f, 1.0f));
    fb.clearDepth(1.0f);
    if (!deferred) fb.depthRow(0);
    drawQuadsInto(ctx, fb, {corner}, depthTested(DepthFunc::Less));
    if (deferred) {
      EXPECT_FALSE(fb.deferredOn(0).any());
    }
    fb.clearColor(second);
    if (deferred) {
      EXPECT_TRUE(fb.deferredOn(0).color && !fb.deferredOn(0).depth);
      EXPECT_TRUE(fb.deferredOn(1).color && fb.deferredOn(1).depth);
    } else {
      fb.colorRow(0);
    }
    drawQuadsInto(ctx, fb, {floor}, depthTested(DepthFunc::Less));
    return pictureOf(fb);
  };
  const test::Picture got = picture(true), want = picture(false);
  EXPECT_EQ(differing(got, want), 0u);
  // The corner quad's pixels show the second clear's colour, in front of the floor.
  size_t cleared = 0;
  for (uint32_t c : got.color) cleared += c == packRGBA8(second);
  EXPECT_GT(cleared, 100u);
}

}  // namespace
}  // namespace texel
