// The skybox pass (scene/scene_passes.hpp, src/scene/skybox.cpp): the environment behind
// everything along each pixel's view ray, eyeToWorld * inverse(projection) * (x, y, 1, 1).
// Checked with the procedural "faces" environment (one byte-exact colour per cube face,
// +X red, -X cyan, +Y green, -Y magenta, +Z blue, -Z yellow): a pixel whose lookup
// footprint stays inside one face's region is that colour exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "texel/geometry/primitives.hpp"
#include "texel/scene/scene.hpp"
#include "texel/scene/scene_passes.hpp"
#include "texel/shading/environment_map.hpp"

namespace texel {
namespace {

constexpr uint32_t kRed = 0xff0000ffu, kCyan = 0xffffff00u, kGreen = 0xff00ff00u, kMagenta = 0xffff00ffu,
                   kBlue = 0xffff0000u, kYellow = 0xff00ffffu;

// A 65x65 skybox seen from the origin looking along `dir` (fovY 60).
Framebuffer sky(EnvironmentKind kind, vec3 dir, vec3 up = {0, 1, 0}, float fovY = 60.0f) {
  Camera c;
  c.eye = vec3(0);
  c.target = dir;
  c.up = up;
  c.fovY = fovY;
  const EnvironmentMap env = proceduralEnvironment("faces", kind, 64);
  Framebuffer fb(65, 65);
  fb.clearColor(vec4(0, 0, 0, 1));
  fb.clearDepth(1.0f);
  Context ctx(1);
  drawSkybox(ctx, fb, env, c.view(), c.projection(1.0f));
  return fb;
}

TEST(Skybox, CubeMapAxisViews) {
  EXPECT_EQ(sky(EnvironmentKind::Cube, {0, 0, -1}).color(32, 32), kYellow);
  EXPECT_EQ(sky(EnvironmentKind::Cube, {0, 0, 1}).color(32, 32), kBlue);
  EXPECT_EQ(sky(EnvironmentKind::Cube, {1, 0, 0}).color(32, 32), kRed);
  EXPECT_EQ(sky(EnvironmentKind::Cube, {-1, 0, 0}).color(32, 32), kCyan);
  EXPECT_EQ(sky(EnvironmentKind::Cube, {0, 1, 0}, {0, 0, -1}).color(32, 32), kGreen);
  EXPECT_EQ(sky(EnvironmentKind::Cube, {0, -1, 0}, {0, 0, -1}).color(32, 32), kMagenta);
}

TEST(Skybox, LatLongAxisViews) {
  // Including +Z, where the panorama's s wraps (the seam), and the poles.
  EXPECT_EQ(sky(EnvironmentKind::LatLong, {0, 0, -1}).color(32, 32), kYellow);
  EXPECT_EQ(sky(EnvironmentKind::LatLong, {0, 0, 1}).color(32, 32), kBlue);
  EXPECT_EQ(sky(EnvironmentKind::LatLong, {1, 0, 0}).color(32, 32), kRed);
  EXPECT_EQ(sky(EnvironmentKind::LatLong, {-1, 0, 0}).color(32, 32), kCyan);
  EXPECT_EQ(sky(EnvironmentKind::LatLong, {0, 1, 0}, {0, 0, -1}).color(32, 32), kGreen);
  EXPECT_EQ(sky(EnvironmentKind::LatLong, {0, -1, 0}, {0, 0, -1}).color(32, 32), kMagenta);
}

TEST(Skybox, SphereMapIsInEyeSpace) {
  // GL_SPHERE_MAP: the view ray in eye space, whichever way the camera turns. Looking
  // down -Z the centre ray is the rim (-Z); with fovY 150 (the view's edges tan(75) to
  // the side), pixel 52 (x_ndc = 0.615) looks 66.5 degrees right of -Z, along
  // (0.917, 0, -0.399), whose sphere-map s = 0.5 + 0.917 / (2 sqrt(0.84 + 0.36)) = 0.918 is
  // in the middle of the +X region (0.854 .. 0.962 at t = 1/2); pixel 12 mirrors it (-X).
  for (const vec3 dir : {vec3(0, 0, -1), vec3(1, 0, 0), vec3(0, 0, 1)}) {
    const Framebuffer fb = sky(EnvironmentKind::Sphere, dir, {0, 1, 0}, 150.0f);
    EXPECT_EQ(fb.color(52, 32), kRed) << dir.x << "," << dir.z;
    EXPECT_EQ(fb.color(12, 32), kCyan) << dir.x << "," << dir.z;
  }
}

TEST(Skybox, InverseProjectionGivesEachPixelItsRay) {
  // fovY 120, looking down -Z: the pixel 45 degrees right of the centre still looks at
  // -Z's face (yellow); one at x_ndc = 0.8 looks along (0.8 tan 60, 0, -1) = (1.39, 0, -1),
  // whose major axis is +X (red); up at y_ndc = 0.8, +Y (green).
  const Framebuffer fb = sky(EnvironmentKind::Cube, {0, 0, -1}, {0, 1, 0}, 120.0f);
  const int px45 = int(32.5f + 32.5f * 1.0f / std::tan(glm::radians(60.0f)));  // tan 45 / tan 60
  EXPECT_EQ(fb.color(px45 - 1, 32), kYellow);
  EXPECT_EQ(fb.color(int(32.5f + 0.8f * 32.5f), 32), kRed);
  EXPECT_EQ(fb.color(int(32.5f - 0.8f * 32.5f), 32), kCyan);
  EXPECT_EQ(fb.color(32, int(32.5f + 0.8f * 32.5f)), kGreen);  // window y up
  EXPECT_EQ(fb.color(32, int(32.5f - 0.8f * 32.5f)), kMagenta);
}

TEST(Skybox, OnlyTheRotationOfTheViewMatters) {
  Camera c;
  c.eye = vec3(40, -7, 12);
  c.target = c.eye + vec3(1, 0, 0);
  const EnvironmentMap env = proceduralEnvironment("faces", EnvironmentKind::Cube, 64);
  Framebuffer fb(65, 65);
  fb.clearDepth(1.0f);
  Context ctx(1);
  drawSkybox(ctx, fb, env, c.view(), c.projection(1.0f));
  EXPECT_EQ(fb.color(32, 32), kRed);
}

TEST(Skybox, BehindTheObjectsAndNoDepthWrite) {
  Scene s;
  s.width = s.height = 65;
  s.camera.eye = {0, 0, 5};
  s.camera.fovY = 40.0f;
  s.environment = proceduralEnvironment("faces", EnvironmentKind::Cube, 64);
  s.skybox = true;
  SceneObject o;
  o.mesh = std::make_shared<Mesh>(makeQuad(1.0f, 1.0f));
  o.material.shader = ShaderKind::Unlit;
  o.material.baseColor = vec4(1, 1, 1, 1);
  s.objects.push_back(o);
  Context ctx(1);
  Framebuffer fb(65, 65);
  renderScene(ctx, fb, s, 0.0f);
  EXPECT_EQ(fb.color(32, 32), 0xffffffffu);  // the quad covers the sky
  EXPECT_EQ(fb.color(2, 32), kYellow);       // the sky around it, looking down -Z
  EXPECT_EQ(fb.depth(2, 32), 1.0f);          // the skybox wrote no depth
  EXPECT_LT(fb.depth(32, 32), 1.0f);
  // No skybox: the background colour.
  s.skybox = false;
  renderScene(ctx, fb, s, 0.0f);
  EXPECT_EQ(fb.color(2, 32), packRGBA8(vec4(s.background, 1.0f)));
}

TEST(Skybox, NoEnvironmentDrawsNothing) {
  Framebuffer fb(8, 8);
  fb.clearColor(vec4(0.5f, 0.5f, 0.5f, 1));
  fb.clearDepth(1.0f);
  Context ctx(1);
  drawSkybox(ctx, fb, EnvironmentMap{}, mat4(1), perspective(60.0f, 1.0f, 0.1f, 10.0f));
  EXPECT_EQ(fb.color(4, 4), packRGBA8(vec4(0.5f, 0.5f, 0.5f, 1)));
}

}  // namespace
}  // namespace texel
