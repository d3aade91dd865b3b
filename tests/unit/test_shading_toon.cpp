// Toon shading (shading/toon.hpp, the slides' "Toon Shading Fragment Shader"): the bands at
// known normal and light angles, exactly at a threshold, custom bands, the texture
// multiplying the tone, validation of the bands, and a rendered toon sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "texel/geometry/parametric.hpp"
#include "texel/scene/scene.hpp"
#include "texel/shading/toon.hpp"

using namespace texel;
using namespace texel::shaders;

namespace {

// The slides' tones.
const vec3 kTones[4] = {{0.8f, 0.8f, 0.8f}, {0.4f, 0.4f, 0.8f}, {0.2f, 0.2f, 0.4f}, {0.1f, 0.1f, 0.1f}};

// The toon fragment for normal n at the eye-space point P (all four quad lanes alike).
vec4 toonAt(const SceneUniforms& u, vec3 P, vec3 n, bool frontFacing = true) {
  std::array<ToonShader::Varyings, 4> quad;
  quad.fill({P, n, vec2(0.5f)});
  Fragment<ToonShader::Varyings> f;
  f.quad = &quad;
  f.frontFacing = frontFacing;
  return ToonShader::fragment(u, f);
}

// One directional light whose direction towards the light is at angle acos(c) from +z.
SceneUniforms lightAtCosine(const ShaderMaterial& m, float c) {
  SceneUniforms u;
  u.material = &m;
  u.lightCount = 1;
  u.lights[0].type = LightType::Directional;
  u.lights[0].direction = -vec3(std::sqrt(1.0f - c * c), 0.0f, c);
  return u;
}

void expectColour(vec4 got, vec3 want, float alpha = 1.0f) {
  EXPECT_NEAR(got.r, want.r, 1e-6f);
  EXPECT_NEAR(got.g, want.g, 1e-6f);
  EXPECT_NEAR(got.b, want.b, 1e-6f);
  EXPECT_NEAR(got.a, alpha, 1e-6f);
}

}  // namespace

TEST(ShadingToon, DefaultsAreTheSlides) {
  const ShaderMaterial m;
  ASSERT_EQ(m.toonThresholds, (std::vector<float>{0.98f, 0.5f, 0.25f}));
  ASSERT_EQ(m.toonTones.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(m.toonTones[i], kTones[i]);
  EXPECT_NO_THROW(validateToon(m));
}

TEST(ShadingToon, BandsAtKnownLightAngles) {
  const ShaderMaterial m;
  const vec3 P(0, 0, -3), n(0, 0, 1);
  // cos of the light angle -> tone: > 0.98 -> 0, > 0.5 -> 1, > 0.25 -> 2, else 3.
  const std::pair<float, int> cases[] = {{1.0f, 0}, {0.99f, 0}, {0.97f, 1}, {0.7f, 1}, {0.51f, 1},
                                         {0.49f, 2}, {0.3f, 2}, {0.26f, 2}, {0.24f, 3}, {0.1f, 3}, {0.0f, 3}};
  for (auto [c, tone] : cases) {
    SCOPED_TRACE(c);
    expectColour(toonAt(lightAtCosine(m, c), P, n), kTones[tone]);
  }
  // A light behind the surface: intensity max(., 0) = 0, the darkest tone.
  SceneUniforms behind = lightAtCosine(m, 0.7f);
  behind.lights[0].direction = -behind.lights[0].direction;
  expectColour(toonAt(behind, P, n), kTones[3]);
  // The normal need not be unit (it is normalised per fragment).
  expectColour(toonAt(lightAtCosine(m, 0.7f), P, 5.0f * n), kTones[1]);
  // A back face is shaded with the normal turned to the viewer.
  expectColour(toonAt(lightAtCosine(m, 0.99f), P, -n, false), kTones[0]);
}

TEST(ShadingToon, ExactlyAtAThresholdIsTheDarkerTone) {
  const std::vector<float> t{0.98f, 0.5f, 0.25f};
  EXPECT_EQ(toonBand(t, 0.98f), 1u);
  EXPECT_EQ(toonBand(t, 0.5f), 2u);
  EXPECT_EQ(toonBand(t, 0.25f), 3u);
  EXPECT_EQ(toonBand(t, std::nextafter(0.5f, 1.0f)), 1u);
  EXPECT_EQ(toonBand(t, 0.0f), 3u);
  EXPECT_EQ(toonBand({}, 0.7f), 0u);  // one tone, no thresholds
  // Through the shader: a light at exactly 60 degrees on a normal whose cosine is exactly 0.5
  // in float: n = z, lightDir = (sqrt(3)/2, 0, 1/2) gives dot = 0.5 exactly.
  const ShaderMaterial m;
  expectColour(toonAt(lightAtCosine(m, 0.5f), vec3(0, 0, -2), vec3(0, 0, 1)), kTones[2]);
}

TEST(ShadingToon, PointLightDirectionIsTowardsTheLight) {
  const ShaderMaterial m;
  SceneUniforms u;
  u.material = &m;
  u.lightCount = 1;
  u.lights[0].type = LightType::Point;
  u.lights[0].attenuation = {0, 0, 100};  // the tones ignore attenuation
  const vec3 P(1, 0, -5), n(0, 0, 1);
  // Light at P + (sin a, 0, cos a) * 4 with cos a = 0.7 -> tone 1; 0.3 -> tone 2.
  for (auto [c, tone] : {std::pair{0.7f, 1}, std::pair{0.3f, 2}, std::pair{0.99f, 0}}) {
    u.lights[0].position = P + 4.0f * vec3(std::sqrt(1 - c * c), 0, c);
    expectColour(toonAt(u, P, n), kTones[tone]);
  }
  // Only the first light counts.
  u.lights[1] = u.lights[0];
  u.lights[1].position = P + vec3(0, 0, 1);
  u.lightCount = 2;
  expectColour(toonAt(u, P, n), kTones[0]);
}

TEST(ShadingToon, CustomBands) {
  ShaderMaterial m;
  m.toonThresholds = {0.6f, 0.2f};
  m.toonTones = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  ASSERT_NO_THROW(validateToon(m));
  const vec3 P(0, 0, -1), n(0, 0, 1);
  expectColour(toonAt(lightAtCosine(m, 0.9f), P, n), {1, 0, 0});
  expectColour(toonAt(lightAtCosine(m, 0.4f), P, n), {0, 1, 0});
  expectColour(toonAt(lightAtCosine(m, 0.1f), P, n), {0, 0, 1});
  // Two bands.
  m.toonThresholds = {0.0f};
  m.toonTones = {{1, 1, 1}, {0, 0, 0}};
  expectColour(toonAt(lightAtCosine(m, 0.05f), P, n), {1, 1, 1});
  expectColour(toonAt(lightAtCosine(m, 0.0f), P, n), {0, 0, 0});
}

TEST(ShadingToon, ToneMultipliesTheColourTexture) {
  ShaderMaterial m;
  m.baseColor = {0, 1, 0, 1};  // not used: the tone replaces the base colour
  const vec3 P(0, 0, -1), n(0, 0, 1);
  expectColour(toonAt(lightAtCosine(m, 0.7f), P, n), kTones[1]);
  // A 1x1 texture (0.5, 1, 0.25, 0.75): the tone times Ct, alpha At.
  const uint32_t texel = 0x80u | 0xffu << 8 | 0x40u << 16 | 0xbfu << 24;
  m.color.texture = std::make_shared<Texture2D>(1, 1, std::vector<uint32_t>{texel});
  m.color.sampler.minFilter = MinFilter::Nearest;
  m.color.sampler.magFilter = MagFilter::Nearest;
  const vec3 ct(128.0f / 255.0f, 1.0f, 64.0f / 255.0f);
  expectColour(toonAt(lightAtCosine(m, 0.7f), P, n), ct * kTones[1], 191.0f / 255.0f);
}

TEST(ShadingToon, ValidationNamesTheField) {
  auto message = [](const ShaderMaterial& m) {
    try {
      validateToon(m);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ShaderMaterial m;
  m.toonTones.pop_back();
  EXPECT_NE(message(m).find("toonTones"), std::string::npos) << message(m);
  m = ShaderMaterial{};
  m.toonThresholds = {0.5f, 0.98f, 0.25f};
  EXPECT_NE(message(m).find("toonThresholds"), std::string::npos) << message(m);
  EXPECT_NE(message(m).find("descending"), std::string::npos) << message(m);
  m.toonThresholds = {0.5f, 0.5f, 0.25f};  // equal: the second band could never be chosen
  EXPECT_NE(message(m).find("toonThresholds[1]"), std::string::npos) << message(m);
  m.toonThresholds = {0.9f, NAN, 0.1f};
  EXPECT_NE(message(m).find("toonThresholds[1]"), std::string::npos) << message(m);
  m = ShaderMaterial{};
  m.toonThresholds.clear();
  m.toonTones.clear();
  EXPECT_NE(message(m).find("toonTones"), std::string::npos) << message(m);
  // renderScene validates before drawing.
  Scene s;
  s.width = s.height = 16;
  SceneObject o;
  o.mesh = std::make_shared<Mesh>(makeUVSphere(1.0f, 8, 4));
  o.material.shader = ShaderKind::Toon;
  o.material.toonTones.resize(2);
  s.objects.push_back(o);
  Context ctx(1);
  Framebuffer fb(16, 16);
  EXPECT_THROW(renderScene(ctx, fb, s, 0.0f), Error);
}

// A toon sphere lit from 40 degrees right of the eye's direction: every pixel is
// one of the four tones, and the tone matches the analytic intensity N.L at the ray's hit on
// the true sphere, except within 0.01 of a threshold (the tessellation turns the normal by up
// to about 0.005 near the outline at 64 x 32, see test_shading_lighting's sphere).
TEST(ShadingToon, RenderedSphereBands) {
  Scene s;
  s.width = s.height = 160;
  s.background = vec3(1, 0, 1);
  s.camera.eye = {0, 0, 5};
  s.camera.fovY = 30.0f;
  Light l;
  l.type = LightType::Directional;
  const vec3 towards(std::sin(40.0f * 3.14159265f / 180.0f), 0.0f, std::cos(40.0f * 3.14159265f / 180.0f));
  l.direction = -towards;
  s.lights.push_back(l);
  SceneObject o;
  o.mesh = std::make_shared<Mesh>(makeUVSphere(1.0f, 64, 32));
  o.material.shader = ShaderKind::Toon;
  s.objects.push_back(o);
  Context ctx(2);
  Framebuffer fb(s.width, s.height);
  renderScene(ctx, fb, s, 0.0f);
  const float tanHalf = std::tan(15.0f * 3.14159265f / 180.0f);
  int counts[4] = {0, 0, 0, 0}, wrong = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const vec3 d = normalize(vec3((2.0f * (float(x) + 0.5f) / float(s.width) - 1.0f) * tanHalf,
                                    (2.0f * (float(y) + 0.5f) / float(s.height) - 1.0f) * tanHalf, -1.0f));
      const vec3 eye = s.camera.eye;
      const float b = dot(eye, d), disc = b * b - (dot(eye, eye) - 1.0f);
      if (disc <= 0.05f) continue;  // off the sphere or at its outline
      const float intensity = std::max(dot(eye + (-b - std::sqrt(disc)) * d, towards), 0.0f);  // N.L
      bool nearThreshold = false;
      for (float t : {0.98f, 0.5f, 0.25f}) nearThreshold |= std::abs(intensity - t) < 0.01f;
      if (nearThreshold) continue;
      const size_t want = toonBand(o.material.toonThresholds, intensity);
      const uint32_t got = fb.color(x, y);
      if (got != packRGBA8(vec4(kTones[want], 1.0f))) ++wrong;
      ++counts[want];
    }
  EXPECT_EQ(wrong, 0);
  for (int c : counts) EXPECT_GT(c, 50) << counts[0] << " " << counts[1] << " " << counts[2] << " " << counts[3];  // every band is on screen
}
