// The slides' morphing vertex application (shading/deform.hpp applyMorph, renderScene's
// Morph with its periodic weight) and the morph partners of geometry/morph_targets.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "texel/error.hpp"
#include "texel/geometry/morph_targets.hpp"
#include "texel/geometry/parametric.hpp"
#include "texel/scene/scene.hpp"
#include "texel/shading/scene_uniforms.hpp"

using namespace texel;

TEST(Morph, WeightsZeroHalfOne) {
  const vec3 p0(1, 2, 3), p1(-3, 0, 5), n0(0, 1, 0), n1(1, 0, 0);
  vec3 p = p0, n = n0;
  applyMorph(0.0f, p1, n1, p, n);
  EXPECT_EQ(p, p0);
  EXPECT_EQ(n, n0);
  p = p0, n = n0;
  applyMorph(1.0f, p1, n1, p, n);
  EXPECT_EQ(p, p1);
  EXPECT_EQ(n, n1);
  p = p0, n = n0;
  applyMorph(0.5f, p1, n1, p, n);
  EXPECT_EQ(p, vec3(-1, 1, 4));  // the midpoint, exact in float
  EXPECT_NEAR(n.x, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(n.y, std::sqrt(0.5f), 1e-6f);
  EXPECT_EQ(n.z, 0.0f);
}

// Through the vertex stage: attributes 4 and 5 are the target's position and normal.
TEST(Morph, ThroughTheSharedVertexStage) {
  shaders::SceneUniforms u;
  u.morph = true;
  u.morphWeight = 0.25f;
  VertexIn in{};
  in.attrib[shaders::kAttribPosition] = vec4(0, 0, 0, 1);
  in.attrib[shaders::kAttribNormal] = vec4(0, 0, 1, 0);
  in.attrib[shaders::kAttribMorphPosition] = vec4(4, -8, 2, 1);
  in.attrib[shaders::kAttribMorphNormal] = vec4(0, 0, 1, 0);
  VertexOut gl;
  const shaders::SurfaceVertex s = shaders::surfaceVertex(u, in, gl);
  EXPECT_EQ(s.eyePos, vec3(1, -2, 0.5f));
  EXPECT_EQ(s.eyeNormal, vec3(0, 0, 1));
}

namespace {

// A small unlit square at x = -0.5 morphing to one at x = +0.5 (the same plane patch,
// translated: the same topology), seen by a camera at z = 4.
struct MorphScene {
  Scene scene;
  static constexpr int W = 192, H = 128;
  MorphScene(float weight, float period) {
    scene.width = W;
    scene.height = H;
    scene.background = vec3(0);
    scene.camera.eye = {0, 0, 4};
    scene.camera.fovY = 30;
    Mesh base = makePlanePatch(0.2f, 0.2f, 1, 1), target = base;
    for (vec3& p : base.positions) p.x -= 0.5f;
    for (vec3& p : target.positions) p.x += 0.5f;
    SceneObject o;
    o.name = "square";
    o.mesh = std::make_shared<Mesh>(base);
    o.material.shader = ShaderKind::Unlit;
    o.material.baseColor = vec4(1, 1, 1, 1);
    o.morph = Morph{std::make_shared<Mesh>(target), weight, period};
    scene.objects.push_back(o);
  }
  // The world x (at y = z = 0) that the centre of the white pixels sees, from their centroid.
  float renderedX(float t) const {
    Context ctx(2);
    Framebuffer fb(W, H);
    renderScene(ctx, fb, scene, t);
    double sx = 0, n = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (unpackRGBA8(fb.color(x, y)).r > 0.5f) sx += x + 0.5, ++n;
    if (n == 0) return NAN;
    // Window x back to world x on the plane z = 0: x_ndc = x_eye / (tan(fov/2) aspect 4).
    const double ndc = sx / n / W * 2.0 - 1.0;
    return float(ndc * std::tan(glm::radians(15.0)) * (double(W) / H) * 4.0);
  }
};

}  // namespace

// A still weight w puts the square at mix(-0.5, 0.5, w). The centroid of the covered pixels
// finds the centre to within half a pixel (a pixel is 2 tan(15 deg) 4 / 128 = 0.0167 world
// units at this distance); tolerance 0.012, about 0.7 pixel.
TEST(Morph, RenderedStillWeight) {
  EXPECT_NEAR(MorphScene(0.0f, 0).renderedX(0), -0.5f, 0.012f);
  EXPECT_NEAR(MorphScene(0.25f, 0).renderedX(3), -0.25f, 0.012f);
  EXPECT_NEAR(MorphScene(1.0f, 0).renderedX(0), 0.5f, 0.012f);
}

// The periodic weight w = (1 - cos(2 pi t / period)) / 2 with period 4: t = 0 -> w = 0,
// t = 4/3 -> w = 3/4, t = 2 -> w = 1, t = 3 -> w = 1/2, t = 4 -> w = 0.
TEST(Morph, RenderedPeriodicWeight) {
  const MorphScene m(0.0f, 4.0f);
  EXPECT_NEAR(m.renderedX(0.0f), -0.5f, 0.012f);
  EXPECT_NEAR(m.renderedX(4.0f / 3.0f), 0.25f, 0.012f);
  EXPECT_NEAR(m.renderedX(2.0f), 0.5f, 0.012f);
  EXPECT_NEAR(m.renderedX(3.0f), 0.0f, 0.012f);
  EXPECT_NEAR(m.renderedX(4.0f), -0.5f, 0.012f);
}

TEST(Morph, MismatchedTargetIsAClearError) {
  MorphScene m(0.5f, 0);
  m.scene.objects[0].morph->target = std::make_shared<Mesh>(makePlanePatch(1, 1, 2, 2));  // 9 vertices, not 4
  Context ctx(1);
  Framebuffer fb(m.W, m.H);
  try {
    renderScene(ctx, fb, m.scene, 0);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("square"), std::string::npos) << what;
    EXPECT_NE(what.find("morph target"), std::string::npos) << what;
    EXPECT_NE(what.find("(9)"), std::string::npos) << what;
    EXPECT_NE(what.find("(4)"), std::string::npos) << what;
  }
}

// spherify: every vertex at `radius` from the bounds centre, the normal radial; the topology
// (indices, texcoords) unchanged. A cube-ish mesh (the unit plane patch bent into a box would
// do; a UV sphere off-centre and scaled is simpler): a stretched sphere about (1, 2, 3).
TEST(MorphTargets, SpherifyPutsVerticesOnTheSphere) {
  Mesh m = makeUVSphere(1.0f, 16, 8);
  for (vec3& p : m.positions) p = vec3(1, 2, 3) + p * vec3(2.0f, 0.5f, 1.0f);
  const Mesh s = spherify(m, 1.5f);
  ASSERT_EQ(s.positions.size(), m.positions.size());
  EXPECT_EQ(s.indices, m.indices);
  EXPECT_EQ(s.texcoords, m.texcoords);
  const vec3 c = bounds(m).center();
  for (size_t i = 0; i < s.positions.size(); ++i) {
    EXPECT_NEAR(length(s.positions[i] - c), 1.5f, 1e-5f);
    const vec3 radial = normalize(s.positions[i] - c);
    EXPECT_NEAR(dot(s.normals[i], radial), 1.0f, 1e-5f);
  }
  EXPECT_THROW(spherify(m, 0.0f), Error);
}

// cubify: every vertex on the cube max(|q|) = halfSize about c; normals unit, and on a face's
// interior the face's axis.
TEST(MorphTargets, CubifyPutsVerticesOnTheCube) {
  const Mesh sphere = makeUVSphere(1.0f, 24, 12);
  const Mesh cube = cubify(sphere, 0.8f);
  ASSERT_EQ(cube.positions.size(), sphere.positions.size());
  EXPECT_EQ(cube.indices, sphere.indices);
  int interior = 0;
  for (size_t i = 0; i < cube.positions.size(); ++i) {
    const vec3 a = glm::abs(cube.positions[i]);
    const float big = std::max(a.x, std::max(a.y, a.z));
    EXPECT_NEAR(big, 0.8f, 1e-6f) << i;
    EXPECT_NEAR(length(cube.normals[i]), 1.0f, 1e-6f);
    // Where one component clearly dominates, the normal is that axis.
    const float second = a.x + a.y + a.z - big - std::min(a.x, std::min(a.y, a.z));
    if (second < 0.79f) {
      ++interior;
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(std::abs(cube.normals[i][k]), a[k] == big ? 1.0f : 0.0f) << i;
      EXPECT_GT(dot(cube.normals[i], cube.positions[i]), 0.0f);
    }
  }
  EXPECT_GT(interior, int(cube.positions.size()) / 2);
  EXPECT_THROW(cubify(sphere, -1.0f), Error);
}

// twist of the x-y plane patch (normal +z) about +y by theta = k y: the surface
// P(x, y) = (x cos theta, y, -x sin theta) has dP/dx = (cos, 0, -sin),
// dP/dy = (-x k sin, 1, -x k cos), normal ~ dP/dx x dP/dy = (sin theta, x k, cos theta).
TEST(MorphTargets, TwistCarriesTheNormal) {
  const Mesh plane = makePlanePatch(2.0f, 2.0f, 8, 8);
  const float deg = 60.0f, k = glm::radians(deg);
  const Mesh t = twist(plane, deg);
  ASSERT_EQ(t.positions.size(), plane.positions.size());
  for (size_t i = 0; i < t.positions.size(); ++i) {
    const vec3 p = plane.positions[i];
    const float th = k * p.y;
    EXPECT_NEAR(t.positions[i].x, p.x * std::cos(th), 1e-5f);
    EXPECT_NEAR(t.positions[i].y, p.y, 1e-6f);
    EXPECT_NEAR(t.positions[i].z, -p.x * std::sin(th), 1e-5f);
    const vec3 want = normalize(vec3(std::sin(th), p.x * k, std::cos(th)));
    EXPECT_NEAR(dot(t.normals[i], want), 1.0f, 1e-5f) << i;
  }
}

// A UV sphere morphs into a cube of the same topology; the scene accepts it as a target.
TEST(MorphTargets, SphereToCubeRenders) {
  Scene s;
  s.width = 32;
  s.height = 32;
  auto sphere = std::make_shared<Mesh>(makeUVSphere(1.0f, 16, 8));
  SceneObject o;
  o.name = "ball";
  o.mesh = sphere;
  o.morph = Morph{std::make_shared<Mesh>(cubify(*sphere, 0.8f)), 0.5f, 0.0f};
  s.objects.push_back(o);
  s.camera.eye = {0, 0, 5};
  Context ctx(1);
  Framebuffer fb(32, 32);
  EXPECT_NO_THROW(renderScene(ctx, fb, s, 0));
  EXPECT_NE(fb.color(16, 16), packRGBA8(vec4(s.background, 1)));
}
