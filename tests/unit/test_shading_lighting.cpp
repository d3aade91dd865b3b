// The lighting model (shading/light_model.hpp: illuminate, combine, GL 2.1 §2.14.1 and table
// 3.22) on hand-computed inputs, and the per-fragment shaders of shading/lit.hpp rendered:
// a sphere under one directional light against the analytic diffuse term.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "texel/geometry/parametric.hpp"
#include "texel/scene/scene.hpp"
#include "texel/shading/light_model.hpp"

using namespace texel;
using namespace texel::shaders;

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kEps = 1e-5f;

float rad(float degrees) { return degrees * kPi / 180.0f; }

// Only diffuse, kd = 0.8, no ambient, no specular: t.diffuse is kd att spot N.L exactly.
ShaderMaterial diffuseOnly(float kd = 0.8f) {
  ShaderMaterial m;
  m.ambient = 0.0f;
  m.diffuse = kd;
  m.specular = 0.0f;
  return m;
}

SceneUniforms oneLight(const EyeLight& l) {
  SceneUniforms u;
  u.lights[0] = l;
  u.lightCount = 1;
  return u;
}

EyeLight directional(vec3 travels) {
  EyeLight l;
  l.type = LightType::Directional;
  l.direction = normalize(travels);
  return l;
}

EyeLight point(vec3 position, vec3 attenuation = vec3(1, 0, 0)) {
  EyeLight l;
  l.type = LightType::Point;
  l.position = position;
  l.attenuation = attenuation;
  return l;
}

void expectVec(vec3 got, vec3 want, float tol = kEps) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

}  // namespace

TEST(ShadingLighting, LightStraightAboveGivesKd) {
  const ShaderMaterial m = diffuseOnly(0.8f);
  const vec3 P(0), N(0, 1, 0), V(0, 0, 1);
  // Directional light travelling down onto an upward normal: N.L = 1.
  expectVec(illuminate(oneLight(directional({0, -1, 0})), m, P, N, V).diffuse, vec3(0.8f));
  // A point light straight above with no attenuation (kc = 1) the same.
  expectVec(illuminate(oneLight(point({0, 7, 0})), m, P, N, V).diffuse, vec3(0.8f));
}

TEST(ShadingLighting, LightAt60DegreesGivesHalfKd) {
  const ShaderMaterial m = diffuseOnly(0.8f);
  const vec3 P(0), N(0, 1, 0), V(0, 0, 1);
  const vec3 towards(std::sin(rad(60)), std::cos(rad(60)), 0.0f);  // 60 degrees off the normal
  expectVec(illuminate(oneLight(directional(-towards)), m, P, N, V).diffuse, vec3(0.4f));
  expectVec(illuminate(oneLight(point(2.5f * towards)), m, P, N, V).diffuse, vec3(0.4f));
  // Behind the surface: no diffuse, no specular (GL's f_i = 0).
  ShaderMaterial shiny = m;
  shiny.specular = 1.0f;
  const LitTerms back = illuminate(oneLight(directional({0, 1, 0})), shiny, P, N, V);
  expectVec(back.diffuse, vec3(0));
  expectVec(back.specular, vec3(0));
}

TEST(ShadingLighting, AttenuationIsOneOverQuadratic) {
  const ShaderMaterial m = diffuseOnly(1.0f);
  const vec3 P(1, 2, -3), N(0, 0, 1), V(0, 0, 1);
  const vec3 k(1.0f, 0.5f, 0.25f);
  for (float d : {0.5f, 1.0f, 3.0f, 10.0f}) {
    const float want = 1.0f / (k.x + k.y * d + k.z * d * d);
    expectVec(illuminate(oneLight(point(P + d * N, k)), m, P, N, V).diffuse, vec3(want), 1e-6f);
  }
  // Colour and intensity scale it; directional lights are not attenuated.
  EyeLight red = point(P + 3.0f * N, k);
  red.color = {2, 0, 0};
  expectVec(illuminate(oneLight(red), m, P, N, V).diffuse, vec3(2.0f / 4.75f, 0, 0), 1e-6f);
  EyeLight sun = directional(-N);
  sun.attenuation = k;
  expectVec(illuminate(oneLight(sun), m, P, N, V).diffuse, vec3(1.0f));
}

TEST(ShadingLighting, SpotConeAndExponent) {
  ShaderMaterial m = diffuseOnly(1.0f);
  m.ambient = 0.1f;
  m.specular = 1.0f;
  EyeLight spot;
  spot.type = LightType::Spot;
  spot.position = {0, 2, 0};
  spot.direction = {0, -1, 0};
  spot.cosCutoff = std::cos(rad(30));
  spot.exponent = 4.0f;
  const vec3 N(0, 1, 0), V(0, 1, 0);
  const SceneUniforms u = oneLight(spot);
  // 20 degrees off the axis, inside the cone: cos(20)^4 times N.L = cos(20), distance not
  // attenuated (kc = 1).
  const vec3 inside(2.0f * std::tan(rad(20)), 0, 0);
  const float c20 = std::cos(rad(20));
  expectVec(illuminate(u, m, inside, N, V).diffuse, vec3(0.1f + std::pow(c20, 4.0f) * c20));
  // 40 degrees off the axis, outside the 30-degree cone: the ambient term only.
  const vec3 outside(2.0f * std::tan(rad(40)), 0, 0);
  const LitTerms out = illuminate(u, m, outside, N, V);
  expectVec(out.diffuse, vec3(0.1f));
  expectVec(out.specular, vec3(0.0f));
  // A cutoff of 180 degrees (cos = -1) is GL's "no spot": lit as a point light.
  EyeLight wide = spot;
  wide.cosCutoff = -1.0f;
  const vec3 far(2.0f * std::tan(rad(80)), 0, 0);
  expectVec(illuminate(oneLight(wide), diffuseOnly(1.0f), far, N, V).diffuse, vec3(std::cos(rad(80))));
}

TEST(ShadingLighting, PhongAndBlinnSpecularAtKnownGeometry) {
  // N = z, light 30 degrees off N in the xz plane, viewer along N:
  //   Phong:  R = reflect(-L, N) = (-sin 30, 0, cos 30), R.V = cos 30, (cos 30)^10 = (3/4)^5
  //   Blinn:  H = normalize(L + V) is 15 degrees off N, (cos 15)^10 = ((1 + cos 30) / 2)^5
  ShaderMaterial m;
  m.ambient = 0.0f;
  m.diffuse = 0.0f;
  m.specular = 0.5f;
  m.shininess = 10.0f;
  m.specularColor = {1, 0.5f, 0.25f};
  const vec3 P(0, 0, -4), N(0, 0, 1), V(0, 0, 1);
  const vec3 L(std::sin(rad(30)), 0, std::cos(rad(30)));
  const SceneUniforms u = oneLight(directional(-L));
  const float phong = 0.5f * 0.2373046875f;                                   // 0.5 (3/4)^5
  const float blinn = 0.5f * std::pow((1.0f + std::sqrt(3.0f) / 2.0f) / 2.0f, 5.0f);  // 0.5 * 0.70706
  expectVec(illuminate(u, m, P, N, V, Specular::Phong).specular, phong * m.specularColor, 1e-6f);
  expectVec(illuminate(u, m, P, N, V, Specular::Blinn).specular, blinn * m.specularColor, 1e-6f);
  EXPECT_NEAR(blinn, 0.353515f, 1e-5f);
  // The mirror geometry (V = R) is the peak of both: ks.
  const vec3 R(-L.x, 0, L.z);
  expectVec(illuminate(u, m, P, N, R, Specular::Phong).specular, 0.5f * m.specularColor, 1e-5f);
  expectVec(illuminate(u, m, P, N, R, Specular::Blinn).specular, 0.5f * m.specularColor, 1e-5f);
}

TEST(ShadingLighting, LightsSum) {
  const ShaderMaterial m = diffuseOnly(1.0f);
  SceneUniforms u = oneLight(directional({0, 0, -1}));
  u.lights[1] = point({0, 0, 2}, {0, 0, 1});  // 1 / d^2 at d = 2
  u.lights[1].color = {0, 1, 0};
  u.lightCount = 2;
  expectVec(illuminate(u, m, vec3(0), {0, 0, 1}, {0, 0, 1}).diffuse, vec3(1, 1.25f, 1));
}

TEST(ShadingLighting, CombineModesOnKnownColours) {
  const LitTerms t{vec3(0.6f), vec3(0.1f)};
  const vec4 base(0.5f, 0.5f, 1.0f, 0.8f);  // Cf = base * 0.6 = (0.3, 0.3, 0.6), Af = 0.8
  const vec4 ct(1.0f, 0.5f, 0.25f, 0.5f);
  auto expect4 = [](vec4 got, vec4 want) {
    EXPECT_NEAR(got.r, want.r, kEps);
    EXPECT_NEAR(got.g, want.g, kEps);
    EXPECT_NEAR(got.b, want.b, kEps);
    EXPECT_NEAR(got.a, want.a, kEps);
  };
  // No texture: Cf + Cs.
  expect4(combine(CombineMode::Modulate, t, base, nullptr), {0.4f, 0.4f, 0.7f, 0.8f});
  // Modulate: Ct Cf + Cs, At Af.
  expect4(combine(CombineMode::Modulate, t, base, &ct), {0.4f, 0.25f, 0.25f, 0.4f});
  // Decal: Cf (1 - At) + Ct At + Cs, Af: the texture itself is not lit.
  expect4(combine(CombineMode::Decal, t, base, &ct), {0.75f, 0.5f, 0.525f, 0.8f});
  const vec4 opaque(1.0f, 0.5f, 0.25f, 1.0f);
  expect4(combine(CombineMode::Decal, t, base, &opaque), {1.1f, 0.6f, 0.35f, 0.8f});
  // Replace: Ct, At.
  expect4(combine(CombineMode::Replace, t, base, &ct), ct);
}

// A unit sphere (64 x 32) at the origin seen from z = 5, Phong-shaded, kd = 0.9, no ambient
// or specular, one directional light. Each pixel against the analytic diffuse at the ray's
// intersection with the true sphere: 0.9 max(N.L, 0). The tolerance, per pixel, is
// 0.5/255 for the 8-bit rounding plus the tessellation's share: the interpolated normal is
// the radial direction through the ray's hit on a flat triangle (the normals are the
// vertices' radial directions and are interpolated with the same barycentrics), which lies
// inside the sphere by at most the cell's sagitta ~ R d^2 / 4 (d = pi / 32 the angular step,
// half a cell diagonal squared over 2); seen at angle theta off the normal, that turns the
// normal by up to (d^2 / 4) tan theta, so N.L by as much, times kd. Pixels within acos(0.2)
// of grazing are left out (the outline's partial coverage).
TEST(ShadingLighting, RenderedSphereMatchesAnalyticDiffuse) {
  for (ShaderKind kind : {ShaderKind::Phong, ShaderKind::BlinnPhong}) {
    Scene s;
    s.width = s.height = 200;
    s.background = vec3(0);
    s.camera.eye = {0, 0, 5};
    s.camera.fovY = 30.0f;
    const vec3 towards = normalize(vec3(0.5f, 0.6f, 1.0f));
    Light l;
    l.type = LightType::Directional;
    l.direction = -towards;
    s.lights.push_back(l);
    SceneObject o;
    o.mesh = std::make_shared<Mesh>(makeUVSphere(1.0f, 64, 32));
    o.material.shader = kind;
    o.material.ambient = 0.0f;
    o.material.diffuse = 0.9f;
    o.material.specular = 0.0f;
    s.objects.push_back(o);
    Context ctx(2);
    Framebuffer fb(s.width, s.height);
    renderScene(ctx, fb, s, 0.0f);

    const float tanHalf = std::tan(rad(15.0f));
    const vec3 eye = s.camera.eye;
    float maxErr = 0.0f;
    int checked = 0, maxValue = -1, outside = 0;
    double sx = 0, sy = 0, count = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const int got = int(fb.color(x, y) & 0xff);
        // The ray through the pixel centre, world space (the view is a translation).
        const vec3 d = normalize(vec3((2.0f * (float(x) + 0.5f) / float(s.width) - 1.0f) * tanHalf,
                                      (2.0f * (float(y) + 0.5f) / float(s.height) - 1.0f) * tanHalf, -1.0f));
        const float b = dot(eye, d), c = dot(eye, eye) - 1.0f, disc = b * b - c;
        if (disc <= 0.0f) continue;
        const vec3 N = eye + (-b - std::sqrt(disc)) * d;  // the hit on the unit sphere is its normal
        const float cosView = dot(N, -d);
        if (cosView < 0.2f) continue;
        const float want = 0.9f * std::max(dot(N, towards), 0.0f);
        const float step = 3.14159265f / 32.0f;
        const float tol = 0.5f / 255.0f + 0.9f * (step * step / 4.0f) * std::sqrt(1.0f - cosView * cosView) / cosView + 1e-4f;
        const float err = std::abs(float(got) / 255.0f - want);
        maxErr = std::max(maxErr, err);
        if (err > tol) ++outside;
        ++checked;
        if (got > maxValue) {
          maxValue = got;
          sx = sy = count = 0;
        }
        if (got == maxValue) {
          sx += x + 0.5;
          sy += y + 0.5;
          ++count;
        }
      }
    EXPECT_GT(checked, 8000);
    EXPECT_EQ(outside, 0) << "shader " << int(kind) << ", largest error " << maxErr * 255.0f << "/255";
    EXPECT_LE(maxErr, 2.5f / 255.0f);  // at the most oblique pixels kept
    // The brightest pixels are around the projection of the point whose normal is L (at
    // distance 5 - L.z along the view): x = (w/2)(1 + L.x / ((5 - L.z) tan 15)). Their
    // centroid within 2 pixels: the plateau of equal bytes is a small disk about it.
    EXPECT_GE(maxValue, 229);  // 0.9 * 255 = 229.5 at N.L = 1
    EXPECT_LE(maxValue, 230);
    const float px = 100.0f * (1.0f + towards.x / ((5.0f - towards.z) * tanHalf));
    const float py = 100.0f * (1.0f + towards.y / ((5.0f - towards.z) * tanHalf));
    EXPECT_NEAR(sx / count, px, 2.0);
    EXPECT_NEAR(sy / count, py, 2.0);
  }
}

// A plane lit by a directional light at 60 degrees: flat, Gouraud, Phong and Blinn-Phong all
// give ka + kd cos 60 = 0.1 + 0.6 / 2 = 0.4 (102 of 255) at every pixel, whichever side of
// the plane faces the camera (two-sided lighting: the back face is lit with -N, and the light
// is on the camera's side).
TEST(ShadingLighting, PlaneIsLitAlikeByEveryShadingOnBothSides) {
  const vec3 towards(std::sin(rad(60)), 0.0f, std::cos(rad(60)));  // 60 degrees off +z
  for (ShaderKind kind : {ShaderKind::Flat, ShaderKind::Gouraud, ShaderKind::Phong, ShaderKind::BlinnPhong})
    for (bool flipped : {false, true}) {
      SCOPED_TRACE(int(kind) * 10 + int(flipped));
      Scene s;
      s.width = s.height = 64;
      s.background = vec3(0);
      s.camera.eye = {0, 0, 3};
      Light l;
      l.type = LightType::Directional;
      l.direction = -towards;
      s.lights.push_back(l);
      SceneObject o;
      o.mesh = std::make_shared<Mesh>(makePlanePatch(4.0f, 4.0f, 3, 3));  // z = 0, facing +z
      if (flipped) o.transform = glm::rotate(mat4(1), rad(180), vec3(0, 1, 0));  // its back to the camera
      o.material.shader = kind;
      o.material.ambient = 0.1f;
      o.material.diffuse = 0.6f;
      o.material.specular = 0.0f;
      s.objects.push_back(o);
      Context ctx(1);
      Framebuffer fb(s.width, s.height);
      renderScene(ctx, fb, s, 0.0f);
      for (int y = 0; y < s.height; y += 7)
        for (int x = 0; x < s.width; x += 7) ASSERT_EQ(int(fb.color(x, y) & 0xff), 102) << x << "," << y;
    }
}
