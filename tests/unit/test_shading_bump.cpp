// Blinn bump mapping and tangent-space normal mapping (shading/bump_mapping.hpp), drawn through
// renderScene on flat quads with a directional light, against the analytic normals:
//   bump over the ramp d = strength a u on a quad of width w:  n' = normalize(N - (strength a / w) T)
//   (equation (1) of bump_mapping.hpp: the normal of the displaced plane z = strength a u / w ...);
//   normal map of the constant n_t:                          n' = normalize(TBN n_t).
// With ambient 0, diffuse 1, specular 0 and a white light, a fragment is max(n'.L, 0).
// Tolerance: 1 of 255 per channel. The expected value is computed in double and rounded; the
// shader works in float (the quad's derivative solve for |p_u|, the normalisations), which can
// move a value across a rounding boundary but not by a whole step.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "texel/geometry/parametric.hpp"
#include "texel/geometry/tangents.hpp"
#include "texel/scene/scene.hpp"
#include "texel/shading/bump_mapping.hpp"

using namespace texel;

namespace {

constexpr int kSize = 96;

// A float texture filled by f(s, t) at the texel centres.
template <class F>
std::shared_ptr<Texture2D> floatTexture(int w, int h, F f) {
  std::vector<vec4> texels(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) texels[size_t(y) * size_t(w) + size_t(x)] = f((x + 0.5) / w, (y + 0.5) / h);
  auto t = std::make_shared<Texture2D>(InternalFormat::RGBA32F);
  t->setLevel(0, w, h, texels);
  return t;
}

const vec3 kLightTravel{-0.4f, -0.3f, -1.0f};

Scene quadScene(ShaderKind shader, float w, float h, mat4 model = mat4(1)) {
  Scene s;
  s.width = s.height = kSize;
  s.camera.eye = {0, 0, 3};
  Light l;
  l.type = LightType::Directional;
  l.direction = kLightTravel;
  s.lights.push_back(l);
  SceneObject o;
  o.name = "quad";
  o.mesh = std::make_shared<Mesh>(makePlanePatch(w, h, 2, 2));
  o.transform = model;
  o.material.shader = shader;
  o.material.ambient = 0.0f;
  o.material.diffuse = 1.0f;
  o.material.specular = 0.0f;
  s.objects.push_back(o);
  return s;
}

Framebuffer render(const Scene& s) {
  Context ctx(2);
  Framebuffer fb(s.width, s.height);
  renderScene(ctx, fb, s, 0.0f);
  return fb;
}

uint8_t expectedByte(glm::dvec3 n, glm::dvec3 L) {
  const double c = std::max(glm::dot(glm::normalize(n), glm::normalize(L)), 0.0);
  return uint8_t(std::lrint(std::min(c, 1.0) * 255.0));
}

// Every pixel of the window's central half (inside the quads drawn here, away from their
// edges and from the clamped first and last half texel of the ramps) is `expected`, +-1.
void expectCentre(const Framebuffer& fb, uint8_t expected) {
  int checked = 0, worst = 0;
  for (int y = kSize / 4; y < 3 * kSize / 4; ++y)
    for (int x = kSize / 4; x < 3 * kSize / 4; ++x) {
      ASSERT_LT(fb.depth(x, y), 1.0f) << "pixel (" << x << ", " << y << ") is not on the quad";
      const uint32_t c = fb.color(x, y);
      for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(int((c >> (8 * ch)) & 0xff) - int(expected)));
      ++checked;
    }
  EXPECT_LE(worst, 1) << "expected " << int(expected) << " over " << checked << " pixels";
}

void expectEqualImages(const Framebuffer& a, const Framebuffer& b) {
  int differing = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) differing += a.color(x, y) != b.color(x, y);
  EXPECT_EQ(differing, 0);
}

}  // namespace

// The ramp d = a u along u on a 2 x 1.5 quad: n' = N - (strength a / 2) T, T = +x.
TEST(ShadingBump, RampAlongUMatchesAnalyticNormal) {
  const float a = 0.8f, strength = 1.5f, w = 2.0f;
  Scene s = quadScene(ShaderKind::Bump, w, 1.5f);
  s.objects[0].material.height = {floatTexture(64, 64, [&](double u, double) { return vec4(float(a * u)); }),
                                  SamplerState::linear(Wrap::ClampToEdge)};
  s.objects[0].material.bumpStrength = strength;
  const double slope = double(strength) * a / w;
  expectCentre(render(s), expectedByte({-slope, 0, 1}, -glm::dvec3(kLightTravel)));
  // Without the bump the same pixels differ by much more than the tolerance.
  EXPECT_GT(std::abs(int(expectedByte({-slope, 0, 1}, -glm::dvec3(kLightTravel))) -
                     int(expectedByte({0, 0, 1}, -glm::dvec3(kLightTravel)))),
            20);
}

// Ramps along both u and v, on a quad turned 35 degrees about y and scaled by 1.5: the slopes
// are per object unit (a uniform scale leaves them as they are), n' turns with the quad.
TEST(ShadingBump, RampAlongUVOnATransformedQuad) {
  const float au = 0.5f, av = -0.6f, strength = 1.0f, w = 1.6f, h = 1.2f;
  const mat4 model = glm::rotate(mat4(1), glm::radians(35.0f), vec3(0, 1, 0)) * glm::scale(mat4(1), vec3(1.5f));
  Scene s = quadScene(ShaderKind::Bump, w, h, model);
  s.objects[0].material.height = {
      floatTexture(128, 64, [&](double u, double v) { return vec4(float(0.6 + au * u + av * v)); }),
      SamplerState::linear(Wrap::ClampToEdge)};
  s.objects[0].material.bumpStrength = strength;
  const glm::dvec3 nObject(-strength * au / w, -strength * av / h, 1.0);
  const glm::dvec3 nWorld = glm::dmat3(glm::rotate(glm::dmat4(1), glm::radians(35.0), glm::dvec3(0, 1, 0))) * nObject;
  expectCentre(render(s), expectedByte(nWorld, -glm::dvec3(kLightTravel)));
}

// A left-handed mapping (v runs down the quad: tangent w = -1, B = -cross(N, T) = -y): the
// ramp d = a v rises towards -y, so n' = N + (strength a / h) y, leaning the other way.
TEST(ShadingBump, RampOnALeftHandedMapping) {
  const float a = 0.8f, strength = 1.0f, h = 1.5f;
  Scene s = quadScene(ShaderKind::Bump, 2.0f, h);
  auto mesh = std::make_shared<Mesh>(makePlanePatch(2.0f, h, 2, 2));
  for (vec2& uv : mesh->texcoords) uv.y = 1.0f - uv.y;
  computeTangents(*mesh);
  ASSERT_EQ(mesh->tangents[0].w, -1.0f);
  s.objects[0].mesh = mesh;
  s.objects[0].material.height = {floatTexture(8, 64, [&](double, double v) { return vec4(float(a * v)); }),
                                  SamplerState::linear(Wrap::ClampToEdge)};
  s.objects[0].material.bumpStrength = strength;
  expectCentre(render(s), expectedByte({0, double(strength) * a / h, 1}, -glm::dvec3(kLightTravel)));
}

// A mipmapped ramp read minified (about 3 texels a pixel: levels 1 and 2, trilinear) still
// gives the ramp's slope: the differences one level-0 texel apart, times the texture size,
// read the slope of each level's reconstruction, and the box-filtered levels of a ramp are
// the same ramp.
TEST(ShadingBump, RampThroughMipmapsKeepsItsSlope) {
  const float a = 1.0f, w = 2.0f, strength = 0.5f;
  Scene s = quadScene(ShaderKind::Bump, w, 1.5f);
  auto tex = floatTexture(256, 4, [&](double u, double) { return vec4(float(a * u)); });
  tex->generateMipmaps();
  SamplerState mip;  // linear-mipmap-linear
  mip.wrapS = mip.wrapT = Wrap::ClampToEdge;
  s.objects[0].material.height = {tex, mip};
  s.objects[0].material.bumpStrength = strength;
  const double slope = double(strength) * a / w;
  expectCentre(render(s), expectedByte({-slope, 0, 1}, -glm::dvec3(kLightTravel)));
}

// A bump (a raised Gaussian) lit from +x: its +x flank faces the light and is brighter
// than its -x flank. Larger d looks raised.
TEST(ShadingBump, RaisedBumpIsLitOnTheSideFacingTheLight) {
  Scene s = quadScene(ShaderKind::Bump, 2.0f, 2.0f);
  s.lights[0].direction = vec3(-1, 0, -0.5f);  // travels towards -x: comes from +x
  s.objects[0].material.height = {floatTexture(128, 128,
                                               [](double u, double v) {
                                                 const double r2 = (u - 0.5) * (u - 0.5) + (v - 0.5) * (v - 0.5);
                                                 return vec4(float(std::exp(-r2 / 0.01)));
                                               }),
                                  SamplerState::linear(Wrap::ClampToEdge)};
  s.objects[0].material.bumpStrength = 0.2f;
  const Framebuffer fb = render(s);
  const int c = kSize / 2, off = kSize / 14;  // the flanks: u = 0.5 -+ ~0.1
  const int right = int(fb.color(c + off, c) & 0xff), left = int(fb.color(c - off, c) & 0xff);
  const int flat = int(fb.color(4 * kSize / 5, kSize / 5) & 0xff);
  EXPECT_GT(right, flat + 20);
  EXPECT_LT(left, flat - 20);
}

// d = 0 everywhere: no perturbation, the picture is PhongLit's bit for bit (specular,
// a point light, a colour texture and a sphere included).
TEST(ShadingBump, ZeroHeightIsPhong) {
  for (bool sphere : {false, true}) {
    Scene s = quadScene(ShaderKind::Bump, 2.0f, 1.5f);
    if (sphere) s.objects[0].mesh = std::make_shared<Mesh>(makeUVSphere(1.0f, 24, 12));
    s.lights[0] = Light{};
    ShaderMaterial& m = s.objects[0].material;
    m.ambient = 0.1f;
    m.specular = 0.5f;
    m.color = {floatTexture(8, 8, [](double u, double v) { return vec4(float(u), float(v), 0.5f, 1.0f); }),
               SamplerState::linear()};
    m.height = {floatTexture(16, 16, [](double, double) { return vec4(0.0f); }), SamplerState::linear()};
    const Framebuffer bump = render(s);
    s.objects[0].material.shader = ShaderKind::Phong;
    expectEqualImages(bump, render(s));
  }
}

// Without a height texture the Bump shader is PhongLit too.
TEST(ShadingBump, NoHeightTextureIsPhong) {
  Scene s = quadScene(ShaderKind::Bump, 2.0f, 1.5f);
  const Framebuffer bump = render(s);
  s.objects[0].material.shader = ShaderKind::Phong;
  expectEqualImages(bump, render(s));
}

// The normal map (0.5, 0.5, 1) is n_t = +z: PhongLit's picture bit for bit.
TEST(ShadingNormalMap, FlatNormalMapIsPhong) {
  for (bool sphere : {false, true}) {
    Scene s = quadScene(ShaderKind::NormalMap, 2.0f, 1.5f);
    if (sphere) s.objects[0].mesh = std::make_shared<Mesh>(makeUVSphere(1.0f, 24, 12));
    s.lights[0] = Light{};
    s.objects[0].material.specular = 0.5f;
    s.objects[0].material.normalMap = {floatTexture(4, 4, [](double, double) { return vec4(0.5f, 0.5f, 1.0f, 1.0f); }),
                                       SamplerState::nearest()};
    const Framebuffer nm = render(s);
    s.objects[0].material.shader = ShaderKind::Phong;
    expectEqualImages(nm, render(s));
  }
}

// A constant tilted normal n_t = (sin 40, 0, cos 40), then with its xy doubled by
// bumpStrength 2, and one tilted along B on a quad turned about x.
TEST(ShadingNormalMap, TiltedNormalMapGivesAnalyticLighting) {
  const double th = glm::radians(40.0);
  for (float strength : {1.0f, 2.0f}) {
    Scene s = quadScene(ShaderKind::NormalMap, 2.0f, 1.5f);
    s.objects[0].material.normalMap = {
        floatTexture(4, 4, [&](double, double) { return vec4(float((std::sin(th) + 1) / 2), 0.5f, float((std::cos(th) + 1) / 2), 1.0f); }),
        SamplerState::nearest()};
    s.objects[0].material.bumpStrength = strength;
    expectCentre(render(s), expectedByte({strength * std::sin(th), 0, std::cos(th)}, -glm::dvec3(kLightTravel)));
  }
  const mat4 model = glm::rotate(mat4(1), glm::radians(-30.0f), vec3(1, 0, 0));
  Scene s = quadScene(ShaderKind::NormalMap, 2.0f, 2.0f, model);
  s.objects[0].material.normalMap = {
      floatTexture(4, 4, [&](double, double) { return vec4(0.5f, float((-std::sin(th) + 1) / 2), float((std::cos(th) + 1) / 2), 1.0f); }),
      SamplerState::nearest()};
  const glm::dvec3 nWorld =
      glm::dmat3(glm::rotate(glm::dmat4(1), glm::radians(-30.0), glm::dvec3(1, 0, 0))) * glm::dvec3(0, -std::sin(th), std::cos(th));
  expectCentre(render(s), expectedByte(nWorld, -glm::dvec3(kLightTravel)));
}

// The frame: B = w cross(N, T) (a left-handed frame flips B), T orthogonalised against N.
TEST(ShadingBump, TangentFrameFollowsTheHandedness) {
  using shaders::tangentFrame;
  const auto right = tangentFrame(vec3(0, 0, 1), vec4(1, 0, 0.5f, 1));
  EXPECT_NEAR(right.T.x, 1.0f, 1e-6f);
  EXPECT_NEAR(right.T.z, 0.0f, 1e-6f);
  EXPECT_NEAR(right.B.y, 1.0f, 1e-6f);
  const auto left = tangentFrame(vec3(0, 0, 1), vec4(1, 0, 0, -1));
  EXPECT_NEAR(left.B.y, -1.0f, 1e-6f);
  // Equation (1) does not depend on the handedness: B carries it, so a height growing along
  // dP/dv always tilts n' away from dP/dv.
  const vec3 n = shaders::bumpNormal(left, {0.0f, 2.0f}, {1.0f, 4.0f});
  EXPECT_NEAR(n.y, 0.5f, 1e-6f);  // -(dv / |p_v|) B = -(2 / 4) (0, -1, 0)
}
