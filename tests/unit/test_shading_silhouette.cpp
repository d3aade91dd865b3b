// The per-fragment silhouette (shading/silhouette.hpp, the slides' "points where |v.n| is
// small"): the shader on known inputs, and the ring it draws on a sphere seen head-on
// against the radius the threshold predicts.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "texel/geometry/parametric.hpp"
#include "texel/scene/scene.hpp"
#include "texel/shading/silhouette.hpp"

using namespace texel;
using namespace texel::shaders;

namespace {

vec4 silhouetteAt(const SceneUniforms& u, vec3 P, vec3 n) {
  std::array<SilhouetteShader::Varyings, 4> quad;
  quad.fill({P, n, vec2(0)});
  Fragment<SilhouetteShader::Varyings> f;
  f.quad = &quad;
  return SilhouetteShader::fragment(u, f);
}

}  // namespace

TEST(ShadingSilhouette, ThresholdOnVDotN) {
  ShaderMaterial m;
  m.silhouetteThreshold = 0.3f;
  m.silhouetteColor = {1, 0, 0};
  m.ambient = 0.25f;
  m.diffuse = 0.0f;
  m.specular = 0.0f;
  SceneUniforms u;
  u.material = &m;
  const vec3 P(0, 0, -4);  // V = +z
  auto at = [&](float c) { return silhouetteAt(u, P, vec3(std::sqrt(1 - c * c), 0, c)); };
  EXPECT_EQ(at(0.29f), vec4(1, 0, 0, 1));   // |V.N| < 0.3: the silhouette colour
  EXPECT_EQ(at(0.0f), vec4(1, 0, 0, 1));
  EXPECT_EQ(at(-0.2f), vec4(1, 0, 0, 1));   // |.|: a back-facing normal too
  const vec4 lit = at(0.31f);               // else lit: ambient 0.25 times the white base colour
  EXPECT_NEAR(lit.r, 0.25f, 1e-6f);
  EXPECT_NEAR(lit.g, 0.25f, 1e-6f);
  EXPECT_NEAR(at(0.9f).b, 0.25f, 1e-6f);
}

// A unit sphere (128 x 64) at distance D = 5, head-on, fovY 30 degrees, 240 x 240. The eye
// ray at angle a off the axis meets the sphere where the normal is at angle beta from the
// reversed ray with sin beta = D sin a / R, so |V.N| = cos beta < s exactly where
// sin a > (R / D) sqrt(1 - s^2): the ring from radius f tan(asin((R/D) sqrt(1 - s^2))) to the
// outline f tan(asin(R/D)), f = (height/2) / tan(15 degrees) pixels. Every pixel centre
// more than 1.5 pixels inside the ring is silhouette-coloured and every silhouette pixel is
// within 1.5 pixels of it. Why 1.5: a pixel is classified at its centre, so the ring's
// edges are where they should be to half a pixel; the tessellation moves them by less than a
// pixel: near |V.N| = 0.3, d(sin beta)/d(cos beta) = -cot beta ~ 0.31, so the interpolated
// normal's error (~0.001 at 128 x 64) moves the inner edge by ~0.0003 R ~ 0.03 pixel, and the
// polygon outline lies inside the sphere's by the sagitta R (1 - cos(pi/128)) ~ 0.0003 R,
// also a small fraction of a pixel; the rest is margin for the chords at the outline.
TEST(ShadingSilhouette, RingRadiusOnAHeadOnSphere) {
  for (float s : {0.3f, 0.5f}) {
    SCOPED_TRACE(s);
    Scene scene;
    scene.width = scene.height = 240;
    scene.background = vec3(0, 0, 1);
    scene.camera.eye = {0, 0, 5};
    scene.camera.fovY = 30.0f;
    Light l;
    l.type = LightType::Directional;
    l.direction = {0, 0, -1};
    scene.lights.push_back(l);
    SceneObject o;
    o.mesh = std::make_shared<Mesh>(makeUVSphere(1.0f, 128, 64));
    o.material.shader = ShaderKind::Silhouette;
    o.material.silhouetteThreshold = s;
    o.material.silhouetteColor = {1, 0, 0};
    o.material.baseColor = {0, 1, 0, 1};  // lit pixels are green, never red
    scene.objects.push_back(o);
    Context ctx(2);
    Framebuffer fb(scene.width, scene.height);
    renderScene(ctx, fb, scene, 0.0f);

    const float D = 5.0f, f = 120.0f / std::tan(15.0f * 3.14159265f / 180.0f);
    const float inner = f * std::tan(std::asin(std::sqrt(1.0f - s * s) / D));
    const float outer = f * std::tan(std::asin(1.0f / D));
    const uint32_t red = packRGBA8({1, 0, 0, 1});
    int silhouette = 0, misplaced = 0, missing = 0;
    for (int y = 0; y < scene.height; ++y)
      for (int x = 0; x < scene.width; ++x) {
        const float r = std::hypot(float(x) + 0.5f - 120.0f, float(y) + 0.5f - 120.0f);
        const bool isRed = fb.color(x, y) == red;
        silhouette += isRed;
        if (isRed && (r < inner - 1.5f || r > outer + 1.5f)) ++misplaced;
        if (!isRed && r > inner + 1.5f && r < outer - 1.5f) ++missing;
      }
    EXPECT_GT(silhouette, 100);
    EXPECT_EQ(misplaced, 0) << "inner radius " << inner << ", outline " << outer;
    EXPECT_EQ(missing, 0) << "inner radius " << inner << ", outline " << outer;
  }
}
