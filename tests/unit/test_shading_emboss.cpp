// Embossing (shading/emboss.hpp): relief = 0.5 + k (d(u, v) - d(u - D l_u, v - D l_v)) on a
// flat quad facing the camera (T = +x, B = +y in eye space), with known height maps and
// light directions. Tolerance: exact where the relief is exactly 0.5 (flat heights: the two
// reads are equal), else 1 of 255 (the float shift D l and the bilinear reads' rounding).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "texel/geometry/parametric.hpp"
#include "texel/scene/scene.hpp"

using namespace texel;

namespace {

constexpr int kSize = 64;

template <class F>
std::shared_ptr<Texture2D> floatTexture(int w, int h, F f) {
  std::vector<vec4> texels(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) texels[size_t(y) * size_t(w) + size_t(x)] = f((x + 0.5) / w, (y + 0.5) / h);
  auto t = std::make_shared<Texture2D>(InternalFormat::RGBA32F);
  t->setLevel(0, w, h, texels);
  return t;
}

Framebuffer renderEmboss(vec3 lightTravel, std::shared_ptr<const Texture2D> height, float k,
                         std::shared_ptr<const Texture2D> color = nullptr) {
  Scene s;
  s.width = s.height = kSize;
  s.camera.eye = {0, 0, 3};
  Light l;
  l.type = LightType::Directional;
  l.direction = lightTravel;
  s.lights.push_back(l);
  SceneObject o;
  o.name = "quad";
  o.mesh = std::make_shared<Mesh>(makePlanePatch(2.0f, 2.0f, 1, 1));
  o.material.shader = ShaderKind::Emboss;
  o.material.height = {height, SamplerState::linear(Wrap::ClampToEdge)};
  o.material.bumpStrength = k;
  if (color) o.material.color = {color, SamplerState::nearest()};
  s.objects.push_back(o);
  Context ctx(2);
  Framebuffer fb(kSize, kSize);
  renderScene(ctx, fb, s, 0.0f);
  return fb;
}

// The worst difference from `expected` (every channel) over the window's central half.
int worstInCentre(const Framebuffer& fb, uint8_t expected, int channels = 3) {
  int worst = 0;
  for (int y = kSize / 4; y < 3 * kSize / 4; ++y)
    for (int x = kSize / 4; x < 3 * kSize / 4; ++x) {
      EXPECT_LT(fb.depth(x, y), 1.0f);
      for (int ch = 0; ch < channels; ++ch)
        worst = std::max(worst, std::abs(int((fb.color(x, y) >> (8 * ch)) & 0xff) - int(expected)));
    }
  return worst;
}

uint8_t byteOf(double c) { return uint8_t(std::lrint(std::clamp(c, 0.0, 1.0) * 255.0)); }

}  // namespace

// A flat height map: no relief, 0.5 grey wherever the quad is, whatever the light. 0.5 * 255
// = 127.5 is a rounding tie: with d = 0 both reads are exactly 0 and the byte is 128 (ties to
// even); with d = 0.3 the two bilinear reads at different places may differ by an ulp (their
// weights need not sum to exactly 1), which tips the tie to 127 or 128.
TEST(ShadingEmboss, FlatHeightIsMidGrey) {
  for (float level : {0.0f, 0.3f})
  for (vec3 light : {vec3(1, 0, -1), vec3(-0.3f, 0.8f, -0.2f), vec3(0, 0, -1)}) {
    const auto flat = floatTexture(16, 16, [&](double, double) { return vec4(level); });
    const Framebuffer fb = renderEmboss(light, flat, 8.0f);
    int covered = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        if (fb.depth(x, y) < 1.0f) {
          ++covered;
          const uint32_t c = fb.color(x, y) & 0xffffff;
          if (level == 0.0f) EXPECT_EQ(c, 0x808080u) << x << ", " << y;
          else EXPECT_TRUE(c == 0x808080u || c == 0x7f7f7fu) << x << ", " << y << ": " << std::hex << c;
        }
    EXPECT_GT(covered, kSize * kSize / 2);
  }
}

// The ramp d = a u: one texel's step along the light is a / W, so the relief is
// 0.5 + k a / W with the light travelling along +u (a slope facing it... the ramp rises the
// way the light goes: lit), 0.5 - k a / W against it, 0.5 across it.
TEST(ShadingEmboss, RampReliefFollowsTheLightDirection) {
  const int W = 32;
  const float a = 1.0f, k = 6.0f;
  const auto ramp = floatTexture(W, 8, [&](double u, double) { return vec4(float(a * u)); });
  const double step = double(k) * a / W;
  EXPECT_LE(worstInCentre(renderEmboss(vec3(1, 0, -1), ramp, k), byteOf(0.5 + step)), 1);
  EXPECT_LE(worstInCentre(renderEmboss(vec3(-1, 0, -0.2f), ramp, k), byteOf(0.5 - step)), 1);
  EXPECT_EQ(worstInCentre(renderEmboss(vec3(0, 1, -1), ramp, k), 128), 0);
  // Light along the normal: the fixed direction (1, -1)/sqrt(2), l_u = 0.707.
  EXPECT_LE(worstInCentre(renderEmboss(vec3(0, 0, -1), ramp, k), byteOf(0.5 + step * std::sqrt(0.5))), 1);
}

// With a colour texture, flat parts show it as it is (Ct * 2 * 0.5).
TEST(ShadingEmboss, ColourTextureIsModulatedByTwiceTheRelief) {
  const auto flat = floatTexture(8, 8, [](double, double) { return vec4(0.0f); });
  const auto color = floatTexture(4, 4, [](double, double) { return vec4(0.2f, 0.6f, 0.8f, 1.0f); });
  const Framebuffer fb = renderEmboss(vec3(1, 0, -1), flat, 4.0f, color);
  const uint32_t c = fb.color(kSize / 2, kSize / 2);
  EXPECT_EQ(c & 0xff, byteOf(0.2));
  EXPECT_EQ((c >> 8) & 0xff, byteOf(0.6));
  EXPECT_EQ((c >> 16) & 0xff, byteOf(0.8));
}
