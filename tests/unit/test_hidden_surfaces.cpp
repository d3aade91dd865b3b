// Hidden-surface removal (texel/pipeline/hidden_surface.hpp): a tile's depth pass first, then
// only the visible fragments shaded. The pictures (colour and depth, bit for bit) must be the
// forward pipeline's for every depth function, depth mask, colour mask, cull mode, primitive,
// scissor, thread count and shader form; the shading it saves is counted, and a shader that
// does not declare hiddenSurfaceRemoval, or a draw that blends, is always shaded forward.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "test_raster_helpers.hpp"
#include "texel/error.hpp"
#include "texel/geometry/parametric.hpp"
#include "test_pictures.hpp"
#include "texel/pipeline/draw.hpp"
#include "texel/scene/camera.hpp"
#include "texel/shading/basic.hpp"
#include "texel/texture/texture_unit.hpp"

namespace texel {
namespace {

using rt::Verts;

// A per-lane shader whose colour depends on its varyings, their derivatives (so the helper
// lanes matter) and gl_FragCoord. It counts its invocations when asked to, which breaks the
// promise of hiddenSurfaceRemoval on purpose: the count shows which path ran.
struct Gradient {
  struct Uniforms {
    std::atomic<int>* invocations = nullptr;
  };
  struct Varyings {
    vec4 a;
    vec4 b;
  };
  static Varyings vertex(const Uniforms&, const VertexIn& in, VertexOut& gl) {
    gl.position = in[0];
    gl.pointSize = 3.0f;
    return {in[1], in[2]};
  }
  static constexpr bool hiddenSurfaceRemoval = true;
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    if (u.invocations) u.invocations->fetch_add(1, std::memory_order_relaxed);
    const vec4 d = f.dFdx(&Varyings::a) * 37.0f - f.dFdy(&Varyings::a) * 23.0f;
    const vec3 c = glm::fract(vec3(f.in().a) * 5.0f + vec3(d) + vec3(f.in().b) + f.fragCoord.z * 3.0f);
    return vec4(c, 1.0f);
  }
};

// The same shader without the declaration: always shaded forward.
struct GradientForward {
  using Uniforms = Gradient::Uniforms;
  using Varyings = Gradient::Varyings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return Gradient::vertex(u, in, gl); }
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) { return Gradient::fragment(u, f); }
};
static_assert(HiddenSurfaceRemovable<Gradient>);
static_assert(!HiddenSurfaceRemovable<GradientForward>);
static_assert(HiddenSurfaceRemovable<shaders::Phong>);

constexpr int kW = 150, kH = 91;  // 3 x 2 tiles, the last ones partial; odd height

using test::differing;
using test::Picture;
using test::pictureOf;

// Random triangles stacked many deep over the framebuffer, each at its own depth with a
// depth slope, plus exact repeats of some of them with other attributes (equal depths: the
// ties of LESS and LEQUAL), in window coordinates.
Verts overlappingTriangles(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> x(-20.0f, kW + 20.0f), y(-20.0f, kH + 20.0f), z(-0.9f, 0.9f), v(0.0f, 1.0f);
  Verts out;
  for (int k = 0; k < count; ++k) {
    const vec2 c(x(rng), y(rng));
    const float size = 40.0f + 120.0f * v(rng);
    const float depth = z(rng), slope = 0.2f * (v(rng) - 0.5f);
    vec4 corners[3];
    for (int i = 0; i < 3; ++i) {
      const float px = c.x + size * (v(rng) - 0.5f), py = c.y + size * (v(rng) - 0.5f);
      corners[i] = rt::clipFromWindow(px, py, kW, kH, depth + slope * float(i));
    }
    const vec4 a(v(rng), v(rng), v(rng), 1.0f);
    for (const vec4& p : corners) out.add(p, a * p.x, vec4(0.1f * float(k)));
    if (k % 5 == 4)  // the same triangle again, other colours
      for (const vec4& p : corners) out.add(p, vec4(a.z, a.y, a.x, a.w), vec4(0.3f));
  }
  return out;
}

template <class S>
Picture drawPicture(HiddenSurfaces mode, const DrawState& st, const Verts& v, const typename S::Uniforms& u,
                    int threads = 2, float clearDepth = 1.0f, bool twoDraws = true) {
  Context ctx(threads);
  ctx.setHiddenSurfaces(mode);
  Framebuffer fb(kW, kH);
  fb.clearColor(vec4(0.2f, 0.3f, 0.4f, 1.0f));
  fb.clearDepth(clearDepth);
  VertexArray va;
  va.setAttrib<vec4>(0, v.pos, 4);
  va.setAttrib<vec4>(1, v.a, 4);
  va.setAttrib<vec4>(2, v.b, 4);
  // Two draws by default: the second is tested against what the first left.
  const size_t half = twoDraws ? v.pos.size() / 2 / 3 * 3 : v.pos.size();
  draw<S>(ctx, fb, st, va, u, DrawCall::arrays(0, half));
  if (twoDraws) draw<S>(ctx, fb, st, va, u, DrawCall::arrays(half, v.pos.size() - half));
  return pictureOf(fb);
}

struct Case {
  std::string name;
  DrawState st;
  float clearDepth = 1.0f;
};

std::vector<Case> cases() {
  std::vector<Case> list;
  DrawState base;
  base.depth = {true, DepthFunc::Less, true};
  const struct {
    const char* name;
    DepthFunc func;
  } funcs[] = {{"less", DepthFunc::Less},         {"lequal", DepthFunc::LEqual}, {"greater", DepthFunc::Greater},
               {"gequal", DepthFunc::GEqual},     {"equal", DepthFunc::Equal},   {"notequal", DepthFunc::NotEqual},
               {"always", DepthFunc::Always},     {"never", DepthFunc::Never}};
  for (const auto& f : funcs) {
    Case c{f.name, base};
    c.st.depth.func = f.func;
    // GREATER and GEQUAL against a cleared 1.0 would pass nothing.
    if (f.func == DepthFunc::Greater || f.func == DepthFunc::GEqual) c.clearDepth = 0.0f;
    list.push_back(c);
  }
  Case c{"depth-mask-off", base};
  c.st.depth.write = false;
  list.push_back(c);
  c = {"depth-test-off", base};
  c.st.depth.test = false;
  list.push_back(c);
  c = {"color-mask-off", base};
  c.st.colorWrite = false;
  list.push_back(c);
  c = {"cull-back", base};
  c.st.cull = CullFace::Back;
  list.push_back(c);
  c = {"scissor-odd", base};
  c.st.scissor = {13, 7, 101, 77};
  list.push_back(c);
  c = {"viewport-odd", base};
  c.st.viewport = {5, 3, 131, 83};
  list.push_back(c);
  c = {"blend", base};
  c.st.blend = BlendState::alpha();
  list.push_back(c);
  c = {"points", base};
  c.st.primitive = Primitive::Points;
  list.push_back(c);
  c = {"lines", base};
  c.st.primitive = Primitive::Lines;
  c.st.lineWidth = 3.0f;
  list.push_back(c);
  return list;
}

TEST(HiddenSurfaces, PicturesAreTheForwardOnesForEveryState) {
  const Verts v = overlappingTriangles(11, 120);
  for (const Case& c : cases()) {
    const Picture forward = drawPicture<Gradient>(HiddenSurfaces::Off, c.st, v, {}, 2, c.clearDepth);
    const Picture reference = drawPicture<GradientForward>(HiddenSurfaces::Always, c.st, v, {}, 2, c.clearDepth);
    ASSERT_EQ(differing(forward, reference), 0u) << c.name << ": Off is the forward path";
    for (HiddenSurfaces mode : {HiddenSurfaces::Always, HiddenSurfaces::Auto})
      for (int threads : {1, 2})
        EXPECT_EQ(differing(drawPicture<Gradient>(mode, c.st, v, {}, threads, c.clearDepth), forward), 0u)
            << c.name << (mode == HiddenSurfaces::Always ? " always" : " auto") << ", " << threads << " threads";
  }
}

// The scene is not trivial: most pixels are drawn, by many fragments each.
TEST(HiddenSurfaces, TheTestSceneOverlapsManyTimes) {
  const Verts v = overlappingTriangles(11, 120);
  DrawState st;
  st.depth = {false, DepthFunc::Less, true};
  std::atomic<int> n{0};
  const Picture p = drawPicture<GradientForward>(HiddenSurfaces::Off, st, v, {&n});
  const Picture clear = drawPicture<GradientForward>(HiddenSurfaces::Off, st, Verts{}, {});
  EXPECT_GT(differing(p, clear), size_t(kW * kH) * 9 / 10);
  EXPECT_GT(n.load(), 4 * kW * kH);
}

// With hidden surfaces removed, each pixel that ends up drawn was shaded once, as a running
// lane: the invocations are exactly the drawn pixels (every fragment passes LESS against the
// cleared 1.0, so every covered pixel is drawn; one draw, so no pixel is drawn twice over).
// Forward shades every passing fragment.
TEST(HiddenSurfaces, ShadesEachVisiblePixelOnce) {
  const Verts v = overlappingTriangles(5, 120);
  DrawState st;
  st.depth = {true, DepthFunc::Less, true};
  std::atomic<int> forward{0}, removed{0};
  const Picture a = drawPicture<Gradient>(HiddenSurfaces::Off, st, v, {&forward}, 2, 1.0f, false);
  const Picture b = drawPicture<Gradient>(HiddenSurfaces::Always, st, v, {&removed}, 2, 1.0f, false);
  ASSERT_EQ(differing(a, b), 0u);
  size_t drawn = 0;
  for (float d : b.depth) drawn += d < 1.0f;
  EXPECT_EQ(size_t(removed.load()), drawn);
  EXPECT_GT(2 * forward.load(), 3 * removed.load()) << "random depth order: forward shades over 1.5 times as many";
}

TEST(HiddenSurfaces, BlendingAndUndeclaredShadersAreShadedForward) {
  const Verts v = overlappingTriangles(5, 60);
  DrawState st;
  st.depth = {true, DepthFunc::Less, true};
  std::atomic<int> off{0}, undeclared{0};
  drawPicture<Gradient>(HiddenSurfaces::Off, st, v, {&off});
  drawPicture<GradientForward>(HiddenSurfaces::Always, st, v, {&undeclared});
  EXPECT_EQ(undeclared.load(), off.load());
  st.blend = BlendState::alpha();
  std::atomic<int> blendOff{0}, blendAlways{0};
  drawPicture<Gradient>(HiddenSurfaces::Off, st, v, {&blendOff});
  drawPicture<Gradient>(HiddenSurfaces::Always, st, v, {&blendAlways});
  EXPECT_EQ(blendAlways.load(), blendOff.load());
}

// Auto removes hidden surfaces where the triangles overlap and nowhere else: one layer of two
// screen-filling triangles is shaded forward, six layers drawn back to front are not.
TEST(HiddenSurfaces, AutoChoosesByOverlap) {
  auto layers = [](int count) {
    Verts v;
    for (int k = 0; k < count; ++k) {
      const double z = 0.8 - 0.25 * k;
      const vec4 a(0.1f * float(k), 0.5f, 0.2f, 1.0f);
      const double corners[6][2] = {{-5, -5}, {kW + 5, -5}, {kW + 5, kH + 5}, {-5, -5}, {kW + 5, kH + 5}, {-5, kH + 5}};
      for (const auto& c : corners) v.add(rt::clipFromWindow(c[0], c[1], kW, kH, z), a);
    }
    return v;
  };
  DrawState st;
  st.depth = {true, DepthFunc::Less, true};
  auto invocations = [&](HiddenSurfaces mode, const Verts& v) {
    std::atomic<int> n{0};
    Context ctx(2);
    ctx.setHiddenSurfaces(mode);
    Framebuffer fb(kW, kH);
    fb.clearDepth(1.0f);
    VertexArray va;
    va.setAttrib<vec4>(0, v.pos, 4);
    va.setAttrib<vec4>(1, v.a, 4);
    va.setAttrib<vec4>(2, v.b, 4);
    draw<Gradient>(ctx, fb, st, va, {&n}, DrawCall::arrays(0, v.pos.size()));
    return n.load();
  };
  const Verts one = layers(1), six = layers(6);
  EXPECT_EQ(invocations(HiddenSurfaces::Auto, one), kW * kH);
  EXPECT_EQ(invocations(HiddenSurfaces::Off, six), 6 * kW * kH);
  EXPECT_EQ(invocations(HiddenSurfaces::Auto, six), kW * kH);
}

// Auto's tile-by-tile choice: overlapping tiles only; the first few resolved and measured,
// then resolved only while the forward path would shade kGain times as many quads, with a
// measured probe every kProbeEvery candidates.
TEST(HiddenSurfaces, AutoFollowsWhatTheProbesMeasure) {
  using raster::ResolveChoice;
  const float area = 4096.0f;
  EXPECT_TRUE(ResolveChoice(HiddenSurfaces::Always).resolve(0.0f, area));
  EXPECT_FALSE(ResolveChoice(HiddenSurfaces::Off).resolve(10 * area, area));

  ResolveChoice frontToBack(HiddenSurfaces::Auto);
  EXPECT_FALSE(frontToBack.resolve(area, area)) << "one layer is not a candidate";
  for (int n = 0; n < ResolveChoice::kFirstProbes; ++n) {
    EXPECT_TRUE(frontToBack.resolve(3 * area, area)) << "probe " << n;
    frontToBack.record({1000, 1000});  // the forward path would have shaded no more
  }
  int resolved = 0;
  for (int n = ResolveChoice::kFirstProbes; n < 4 * ResolveChoice::kProbeEvery; ++n)
    resolved += frontToBack.resolve(3 * area, area);
  EXPECT_EQ(resolved, 3) << "only the probes at candidates 16, 32 and 48";

  ResolveChoice backToFront(HiddenSurfaces::Auto);
  for (int n = 0; n < ResolveChoice::kFirstProbes; ++n) {
    EXPECT_TRUE(backToFront.resolve(3 * area, area));
    backToFront.record({3000, 1000});
  }
  for (int n = 0; n < 20; ++n) EXPECT_TRUE(backToFront.resolve(3 * area, area)) << n;
}

// texel's own shaders with a quad form, textured and lit, on a sphere whose back faces are
// drawn too (culling off): the same pictures in every mode.
TEST(HiddenSurfaces, QuadFormShadersGiveTheForwardPictures) {
  const Mesh mesh = makeUVSphere(1.0f, 32, 16);
  VertexArray va;
  va.setAttrib<vec3>(shaders::kPosition, std::span<const vec3>(mesh.positions), 3);
  va.setAttrib<vec3>(shaders::kNormal, std::span<const vec3>(mesh.normals), 3);
  va.setAttrib<vec2>(shaders::kTexCoord, std::span<const vec2>(mesh.texcoords), 2);
  std::vector<uint32_t> texels(64 * 64);
  std::mt19937 rng(3);
  for (uint32_t& t : texels) t = uint32_t(rng()) | 0xff000000u;
  Texture2D tex(64, 64, std::move(texels));
  tex.generateMipmaps();
  Camera cam;
  cam.eye = vec3(0.4f, 0.7f, 2.4f);
  cam.target = vec3(0.0f);
  cam.zNear = 0.1f;
  cam.zFar = 10.0f;
  shaders::MaterialUniforms u;
  u.modelView = cam.view();
  u.projection = cam.projection(float(kW) / float(kH));
  u.normalMatrix = mat3(cam.view());
  u.texture = &tex;
  SamplerState s;
  s.minFilter = MinFilter::LinearMipmapLinear;
  u.sampler = s;
  DrawState st;
  st.depth = {true, DepthFunc::Less, true};
  auto picture = [&]<class S>(HiddenSurfaces mode) {
    Context ctx(2);
    ctx.setHiddenSurfaces(mode);
    Framebuffer fb(kW, kH);
    fb.clearColor(vec4(0, 0, 0, 1));
    fb.clearDepth(1.0f);
    draw<S>(ctx, fb, st, va, u, DrawCall::elements(mesh.indices));
    return pictureOf(fb);
  };
  const Picture unlit = picture.template operator()<shaders::Unlit>(HiddenSurfaces::Off);
  EXPECT_EQ(differing(picture.template operator()<shaders::Unlit>(HiddenSurfaces::Always), unlit), 0u);
  const Picture phong = picture.template operator()<shaders::Phong>(HiddenSurfaces::Off);
  EXPECT_EQ(differing(picture.template operator()<shaders::Phong>(HiddenSurfaces::Always), phong), 0u);
  EXPECT_GT(differing(unlit, phong), size_t(kW * kH) / 10) << "the two shaders draw different pictures";
}

// The coverage estimate behind Auto: the part of a triangle inside a rectangle.
TEST(HiddenSurfaces, CoveredAreaIsTheClippedTrianglesArea) {
  // Window-space triangle (0,0) (100,0) (0,100), set up as draw() would.
  auto triangleOf = [](float x0, float y0, float x1, float y1, float x2, float y2) {
    setup::Triangle<0> t;
    const float* none = nullptr;
    const auto r = setup::triangle<0>({x0, y0, 0, 1, none}, {x1, y1, 0, 1, none}, {x2, y2, 0, 1, none}, none,
                                      CullFace::None, FrontFace::CCW, 0, 0, 1000, 1000, t);
    EXPECT_EQ(r, setup::Result::Kept);
    return t;
  };
  const setup::Triangle<0> t = triangleOf(0, 0, 100, 0, 0, 100);
  EXPECT_NEAR(raster::coveredArea(t, 0, 0, 100, 100), 5000.0, 1e-6);
  EXPECT_NEAR(raster::coveredArea(t, 0, 0, 50, 50), 2500.0, 1e-6);       // wholly inside
  EXPECT_NEAR(raster::coveredArea(t, 50, 50, 100, 100), 0.0, 1e-6);      // touches a corner only
  EXPECT_NEAR(raster::coveredArea(t, 0, 50, 64, 114), 1250.0, 1e-6);     // the top corner: a 50-50 right triangle
  EXPECT_NEAR(raster::coveredArea(t, 200, 200, 264, 264), 0.0, 1e-6);    // outside
  const setup::Triangle<0> cw = triangleOf(0, 0, 0, 100, 100, 0);        // the other winding
  EXPECT_NEAR(raster::coveredArea(cw, 0, 0, 100, 100), 5000.0, 1e-6);
}

class Environment : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* v = std::getenv("TEXEL_HIDDEN_SURFACES")) saved_ = v;
  }
  void TearDown() override {
    if (saved_)
      setenv("TEXEL_HIDDEN_SURFACES", saved_->c_str(), 1);
    else
      unsetenv("TEXEL_HIDDEN_SURFACES");
  }
  std::optional<std::string> saved_;
};

TEST_F(Environment, TexelHiddenSurfacesNamesTheMode) {
  unsetenv("TEXEL_HIDDEN_SURFACES");
  EXPECT_EQ(hiddenSurfacesFromEnvironment(), HiddenSurfaces::Auto);
  setenv("TEXEL_HIDDEN_SURFACES", "off", 1);
  EXPECT_EQ(hiddenSurfacesFromEnvironment(), HiddenSurfaces::Off);
  EXPECT_EQ(Context(1).hiddenSurfaces(), HiddenSurfaces::Off);
  setenv("TEXEL_HIDDEN_SURFACES", "always", 1);
  EXPECT_EQ(hiddenSurfacesFromEnvironment(), HiddenSurfaces::Always);
  setenv("TEXEL_HIDDEN_SURFACES", "auto", 1);
  EXPECT_EQ(hiddenSurfacesFromEnvironment(), HiddenSurfaces::Auto);
  setenv("TEXEL_HIDDEN_SURFACES", "sometimes", 1);
  try {
    hiddenSurfacesFromEnvironment();
    ADD_FAILURE() << "no error for 'sometimes'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("TEXEL_HIDDEN_SURFACES"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sometimes"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace texel
