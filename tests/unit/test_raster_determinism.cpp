// Determinism: the same draws give bit-identical colour and depth buffers for any thread
// count (tiles are owned by one thread, triangles within a tile go in submission order), and
// for a Context reused across frames.
#include <cstring>

#include "test_pictures.hpp"
#include "test_raster_helpers.hpp"

namespace rt {
namespace {

// A fragment shader that uses everything order- or neighbour-sensitive: derivatives (from
// helper lanes), perspective-correct varyings, and the output blended with depth testing.
struct Busy {
  struct Uniforms {};
  struct Varyings {
    vec4 color;
    vec2 uv;
  };
  static Varyings vertex(const Uniforms&, const VertexIn& in, VertexOut& gl) {
    gl.position = in[0];
    gl.pointSize = in[3].x;
    return {in[1], vec2(in[2])};
  }
  static vec4 fragment(const Uniforms&, Fragment<Varyings>& f) {
    const vec2 uv = f.in().uv;
    const vec2 dx = f.dFdx(&Varyings::uv), dy = f.dFdy(&Varyings::uv);
    const float pattern = 0.5f + 0.5f * std::sin(uv.x * 40.0f) * std::cos(uv.y * 40.0f);
    return vec4(vec3(f.in().color) * pattern + vec3(std::abs(dx.x), std::abs(dy.y), 0.0f) * 10.0f, f.in().color.a);
  }
};

struct Scene {
  std::vector<vec4> pos, color, uv, size;
};

Scene randomScene(uint32_t seed, int triangles) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.3f, 1.3f), z(-1.2f, 1.2f), w(0.3f, 3.0f), c(0.0f, 1.0f), s(0.2f, 0.9f);
  Scene sc;
  for (int t = 0; t < triangles; ++t) {
    const vec2 centre(u(rng), u(rng));
    const float r = t % 10 == 0 ? 1.0f : t % 3 == 0 ? 0.02f : 0.15f;  // big, tiny and medium ones
    const vec4 col(c(rng), c(rng), c(rng), s(rng));
    for (int k = 0; k < 3; ++k) {
      const float ww = w(rng);
      sc.pos.push_back(vec4((centre + vec2(u(rng), u(rng)) * r) * ww, z(rng) * ww, ww));
      sc.color.push_back(col);
      sc.uv.push_back(vec4(c(rng), c(rng), 0, 1));
      sc.size.push_back(vec4(1.0f + 7.0f * c(rng), 0, 0, 1));
    }
  }
  return sc;
}

using Frame = texel::test::Picture;  // colour and depth, read back pixel by pixel

// The scene's attributes: position, colour, texture coordinate, point size.
VertexArray vertexArrayOf(const Scene& sc) {
  VertexArray va;
  va.setAttrib<vec4>(0, sc.pos, 4);
  va.setAttrib<vec4>(1, sc.color, 4);
  va.setAttrib<vec4>(2, sc.uv, 4);
  va.setAttrib<vec4>(3, sc.size, 4);
  return va;
}

Framebuffer clearedFramebuffer(int W, int H) {
  Framebuffer fb(W, H);
  fb.clearColor(vec4(0.1f, 0.2f, 0.3f, 1));
  fb.clearDepth(1.0f);
  return fb;
}

// Depth-tested (less or equal) and alpha-blended: the order of the triangles shows.
DrawState blendedState() {
  DrawState st;
  st.depth.test = true;
  st.depth.func = DepthFunc::LEqual;
  st.blend = BlendState::alpha();
  return st;
}

Frame render(Context& ctx, const Scene& sc, int W, int H) {
  Framebuffer fb = clearedFramebuffer(W, H);
  const VertexArray va = vertexArrayOf(sc);
  DrawState st = blendedState();
  draw<Busy>(ctx, fb, st, va, {}, DrawCall::arrays(0, sc.pos.size()));
  // Depth writes off, culling, a scissor and a viewport: the same again on top.
  st.depth.write = false;
  st.cull = CullFace::Back;
  st.scissor = {W / 7, H / 5, W / 2 + 3, H / 2 + 1};
  st.viewport = {W / 9, H / 11, W * 2 / 3, H * 3 / 4};
  draw<Busy>(ctx, fb, st, va, {}, DrawCall::arrays(0, sc.pos.size() / 2));
  // Points and lines.
  st = DrawState{};
  st.depth.test = true;
  st.primitive = Primitive::Points;
  draw<Busy>(ctx, fb, st, va, {}, DrawCall::arrays(0, 300));
  st.primitive = Primitive::Lines;
  st.lineWidth = 2.0f;
  draw<Busy>(ctx, fb, st, va, {}, DrawCall::arrays(300, 300));
  return texel::test::pictureOf(fb);
}

::testing::AssertionResult identical(const Frame& a, const Frame& b) {
  if (a.color != b.color) {
    size_t n = 0;
    for (size_t i = 0; i < a.color.size(); ++i) n += a.color[i] != b.color[i];
    return ::testing::AssertionFailure() << n << " colour pixels differ";
  }
  if (std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) != 0)
    return ::testing::AssertionFailure() << "depth buffers differ";
  return ::testing::AssertionSuccess();
}

TEST(Determinism, AnyThreadCountGivesBitIdenticalBuffers) {
  const int W = 301, H = 203;  // partial tiles on both axes
  const Scene sc = randomScene(77, 3000);
  Context one(1);
  const Frame ref = render(one, sc, W, H);
  // The scene actually draws a lot (not a vacuous comparison).
  size_t changed = 0;
  const uint32_t clear = packRGBA8(vec4(0.1f, 0.2f, 0.3f, 1));
  for (uint32_t c : ref.color) changed += c != clear;
  EXPECT_GT(changed, size_t(W * H) * 3 / 4);
  for (int threads : {2, 3, 4, 8}) {
    Context ctx(threads);
    ASSERT_EQ(ctx.threads(), threads);
    EXPECT_TRUE(identical(render(ctx, sc, W, H), ref)) << threads << " threads";
  }
}

TEST(Determinism, ReusedContextAndRepeatedFramesAreIdentical) {
  // A draw keeps its working buffers in the context (shaded vertices, set-up triangles, each
  // chunk's bins): a's 5000 triangles are three chunks of primitives, b's 1200 one, and the
  // framebuffers have different tile counts.
  const Scene a = randomScene(5, 5000), b = randomScene(6, 1200);
  Context ctx(4);
  const Frame fa = render(ctx, a, 200, 150);
  const Frame fb = render(ctx, b, 333, 77);  // different bin layout in between
  EXPECT_TRUE(identical(render(ctx, a, 200, 150), fa));
  EXPECT_TRUE(identical(render(ctx, b, 333, 77), fb));
  Context fresh(2);
  EXPECT_TRUE(identical(render(fresh, b, 333, 77), fb));
  Context freshA(3);
  EXPECT_TRUE(identical(render(freshA, a, 200, 150), fa));
  ctx.releaseBuffers();  // and drawing goes on as before once they are freed
  EXPECT_TRUE(identical(render(ctx, a, 200, 150), fa));
}

// Submission order across the chunks of primitives that a draw assembles and bins in
// parallel: one draw of 7000 blended triangles (four chunks of 2048 primitives) gives the
// buffers of the same triangles drawn by seven draws of 1000 in turn, which are in order by
// definition.
TEST(Determinism, OneDrawOfManyChunksEqualsItsPiecesDrawnInTurn) {
  const int W = 190, H = 130;
  const Scene sc = randomScene(9, 7000);
  const VertexArray va = vertexArrayOf(sc);
  const DrawState st = blendedState();
  auto drawnInPieces = [&](Context& ctx, size_t trianglesPerDraw) {
    Framebuffer fb = clearedFramebuffer(W, H);
    for (size_t first = 0; first < sc.pos.size(); first += 3 * trianglesPerDraw)
      draw<Busy>(ctx, fb, st, va, {}, DrawCall::arrays(first, std::min(3 * trianglesPerDraw, sc.pos.size() - first)));
    return texel::test::pictureOf(fb);
  };
  Context serial(1), parallel(2);
  const Frame pieces = drawnInPieces(serial, 1000);
  EXPECT_TRUE(identical(drawnInPieces(serial, 7000), pieces));
  EXPECT_TRUE(identical(drawnInPieces(parallel, 7000), pieces));
}

}  // namespace
}  // namespace rt
