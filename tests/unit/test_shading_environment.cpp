// Environment mapping (shading/environment_map.hpp, shading/reflection.hpp): the reflection
// and refraction directions on known inputs, Schlick's Fresnel term, the sphere-map and
// lat-long (s, t) of the axis directions, and rendered mirrors that must show the
// environment texel behind the camera.
//
// Rendered checks use the procedural "faces" environment: every face of its cube map (and
// every mip level) is one colour with bytes 0 or 255, so any filtered lookup whose
// footprint stays inside one face returns that colour exactly and the pixel is checked
// for equality. The baked lat-long / sphere-map images are exact away from the faces'
// boundaries (2x2 supersampling only blends texels a boundary crosses).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "texel/error.hpp"
#include "texel/geometry/primitives.hpp"
#include "texel/image/io.hpp"
#include "texel/scene/scene.hpp"
#include "texel/shading/environment_map.hpp"
#include "texel/shading/reflection.hpp"
#include "texel/texture/environment.hpp"
#include "texel/texture/procedural_environment.hpp"

namespace texel {
namespace {

constexpr float kPi = 3.14159265358979f;
using Surface = shaders::EnvironmentSurface;

Surface::Varyings at(vec3 eyePos, vec3 normal) { return {eyePos, normal, vec2(0)}; }

void expectNear(vec3 a, vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// --- directions ------------------------------------------------------------------------------

TEST(ShadingEnvironment, MirrorFacingTheViewerReflectsMinusI) {
  // A quad facing +z straight in front of the eye: I = (0, 0, -1), R = -I = (0, 0, 1).
  expectNear(Surface::reflected(at({0, 0, -5}, {0, 0, 1}), true), vec3(0, 0, 1), 1e-6f);
  // An unnormalised normal is normalised first.
  expectNear(Surface::reflected(at({0, 0, -5}, {0, 0, 7}), true), vec3(0, 0, 1), 1e-6f);
}

TEST(ShadingEnvironment, MirrorAt45DegreesReflectsAnalytically) {
  // The eye sees the mirror (normal +z) at 45 degrees: I = (1, 0, -1) / sqrt 2, and
  // R = I - 2 (N.I) N = (1, 0, 1) / sqrt 2.
  const float h = std::sqrt(0.5f);
  expectNear(Surface::reflected(at({3, 0, -3}, {0, 0, 1}), true), vec3(h, 0, h), 1e-6f);
  // Seen from above at 45 degrees about x: I = (0, -1, -1) / sqrt 2 -> R = (0, -1, 1) / sqrt 2.
  expectNear(Surface::reflected(at({0, -2, -2}, {0, 0, 1}), true), vec3(0, -h, h), 1e-6f);
}

TEST(ShadingEnvironment, BackFacingFragmentsReflectOffTheFlippedNormal) {
  // The same mirror seen from behind (normal pointing away): two-sided, so R = -I again.
  expectNear(Surface::reflected(at({0, 0, -5}, {0, 0, -1}), false), vec3(0, 0, 1), 1e-6f);
}

TEST(ShadingEnvironment, RefractionObeysSnellsLaw) {
  // Water, ior 1.33, incidence 30 degrees off the normal +z: sin(theta2) = sin(30) / 1.33.
  const float th1 = 30.0f * kPi / 180.0f;
  const vec3 I(std::sin(th1), 0, -std::cos(th1));
  const vec3 T = Surface::refracted(at(5.0f * I, {0, 0, 1}), true, 1.33f);
  const float sin2 = std::sin(th1) / 1.33f;
  EXPECT_NEAR(length(T), 1.0f, 1e-5f);
  EXPECT_NEAR(T.x, sin2, 1e-5f);
  EXPECT_NEAR(T.y, 0.0f, 1e-6f);
  EXPECT_NEAR(T.z, -std::sqrt(1.0f - sin2 * sin2), 1e-5f);
  // Glass, ior 1.5, at 60 degrees.
  const float th = 60.0f * kPi / 180.0f;
  const vec3 I2(0, std::sin(th), -std::cos(th));
  const vec3 T2 = Surface::refracted(at(I2, {0, 0, 1}), true, 1.5f);
  EXPECT_NEAR(T2.y, std::sin(th) / 1.5f, 1e-5f);
  // Normal incidence goes straight through.
  expectNear(Surface::refracted(at({0, 0, -4}, {0, 0, 1}), true, 1.5f), vec3(0, 0, -1), 1e-6f);
}

TEST(ShadingEnvironment, TotalInternalReflectionFallsBackToTheReflection) {
  // ior 0.75 (from water into air, eta = 1/0.75): at 60 degrees sin(theta2) = 0.866 / 0.75 > 1.
  const float th = 60.0f * kPi / 180.0f;
  const vec3 I(std::sin(th), 0, -std::cos(th));
  const Surface::Varyings v = at(I, {0, 0, 1});
  expectNear(Surface::refracted(v, true, 0.75f), Surface::reflected(v, true), 1e-6f);
  expectNear(Surface::refracted(v, true, 0.75f), vec3(std::sin(th), 0, std::cos(th)), 1e-6f);
}

TEST(ShadingEnvironment, SchlickFresnelAtNormalAndGrazingIncidence) {
  EXPECT_NEAR(shaders::fresnelF0(1.5f), 0.04f, 1e-7f);                        // ((1.5-1)/(1.5+1))^2
  EXPECT_NEAR(shaders::fresnelF0(1.33f), (0.33f / 2.33f) * (0.33f / 2.33f), 1e-7f);
  EXPECT_NEAR(shaders::schlickFresnel(1.0f, 1.5f), 0.04f, 1e-7f);             // normal: F = F0
  EXPECT_NEAR(shaders::schlickFresnel(0.0f, 1.5f), 1.0f, 1e-7f);              // grazing: F = 1
  EXPECT_NEAR(shaders::schlickFresnel(1e-3f, 1.33f), 1.0f, 1e-2f);            // -> 1
  // At 60 degrees: F0 + (1 - F0) 0.5^5.
  EXPECT_NEAR(shaders::schlickFresnel(0.5f, 1.5f), 0.04f + 0.96f / 32.0f, 1e-6f);
}

// --- the maps' (s, t) ------------------------------------------------------------------------

TEST(ShadingEnvironment, SphereMapCoordinatesOfTheAxes) {
  // m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2): for +-X and +-Y m = 2 sqrt 2, so the offset from
  // the centre is 1 / (2 sqrt 2) = 0.35355; for +Z m = 4 and (s, t) = (1/2, 1/2).
  const float o = 1.0f / (2.0f * std::sqrt(2.0f));
  auto expectSt = [](vec3 r, float s, float t) {
    const vec2 st = sphereMapCoord(r);
    EXPECT_NEAR(st.x, s, 1e-6f) << r.x << "," << r.y << "," << r.z;
    EXPECT_NEAR(st.y, t, 1e-6f) << r.x << "," << r.y << "," << r.z;
  };
  expectSt({1, 0, 0}, 0.5f + o, 0.5f);
  expectSt({-1, 0, 0}, 0.5f - o, 0.5f);
  expectSt({0, 1, 0}, 0.5f, 0.5f + o);
  expectSt({0, -1, 0}, 0.5f, 0.5f - o);
  expectSt({0, 0, 1}, 0.5f, 0.5f);
  expectSt({0, 0, 3}, 0.5f, 0.5f);  // not unit: normalised first
  // -Z is the whole rim (m = 0): some point at distance 1/2 from the centre.
  EXPECT_NEAR(length(sphereMapCoord({0, 0, -1}) - vec2(0.5f)), 0.5f, 1e-6f);
  // Just off -Z towards +X: on the rim's right side.
  const vec2 nearRim = sphereMapCoord(normalize(vec3(1e-3f, 0, -1)));
  EXPECT_NEAR(nearRim.x, 1.0f, 1e-3f);
  EXPECT_NEAR(nearRim.y, 0.5f, 1e-6f);
}

TEST(ShadingEnvironment, LatLongCoordinatesOfTheAxes) {
  auto expectSt = [](vec3 d, float s, float t) {
    const vec2 st = latLongCoord(d);
    EXPECT_NEAR(st.x, s, 1e-6f) << d.x << "," << d.y << "," << d.z;
    EXPECT_NEAR(st.y, t, 1e-6f) << d.x << "," << d.y << "," << d.z;
  };
  expectSt({0, 0, -1}, 0.5f, 0.5f);   // the centre column
  expectSt({1, 0, 0}, 0.75f, 0.5f);   // atan2(1, 0) = pi/2
  expectSt({-1, 0, 0}, 0.25f, 0.5f);
  // +Z: atan2(0, -1) = pi -> s = 1, the seam, wrapped into [0, 1).
  EXPECT_GE(latLongCoord({0, 0, 1}).x, 0.0f);
  EXPECT_LT(latLongCoord({0, 0, 1}).x, 1.0f);
  EXPECT_NEAR(std::abs(latLongCoord({0, 0, 1}).x - 0.5f), 0.5f, 1e-6f);
  EXPECT_NEAR(latLongCoord({0, 0, 1}).y, 0.5f, 1e-6f);
  EXPECT_NEAR(latLongCoord({0, 1, 0}).y, 1.0f, 1e-6f);   // the top row (t = 1)
  EXPECT_NEAR(latLongCoord({0, -1, 0}).y, 0.0f, 1e-6f);  // the bottom row
  expectSt({0, 0, -2}, 0.5f, 0.5f);   // normalised first
  // 45 degrees up from -Z: t = 1/2 + (pi/4)/pi = 3/4.
  expectSt(normalize(vec3(0, 1, -1)), 0.5f, 0.75f);
}

TEST(ShadingEnvironment, LatLongAgreesWithCubeFromEquirect) {
  // texture/environment.hpp: u = 1/2 + atan2(x, -z) / 2pi, v = acos(y) / pi with v = 0 the
  // file's first row, which a Texture2D made with ImageOrigin::BottomLeft puts at t = 1.
  for (const vec3 d : {vec3(0.3f, 0.5f, -0.8f), vec3(-0.7f, -0.2f, 0.4f), vec3(0.1f, 0.9f, 0.2f)}) {
    const vec3 n = normalize(d);
    const vec2 st = latLongCoord(n);
    EXPECT_NEAR(st.x, 0.5f + std::atan2(n.x, -n.z) / (2 * kPi), 1e-6f);
    EXPECT_NEAR(st.y, 1.0f - std::acos(n.y) / kPi, 1e-6f);
  }
}

TEST(ShadingEnvironment, InverseMappingsRoundTrip) {
  for (const vec3 d : {vec3(0.3f, 0.5f, -0.8f), vec3(-0.7f, -0.2f, 0.4f), vec3(0.1f, 0.9f, 0.2f), vec3(0, 0, 1),
                       vec3(1, 0, 0), vec3(0, -1, 0)}) {
    const vec3 n = normalize(d);
    expectNear(latLongDirection(latLongCoord(n)), n, 1e-5f);
    expectNear(sphereMapDirection(sphereMapCoord(n)), n, 1e-5f);
  }
}

// --- lookups ---------------------------------------------------------------------------------

TEST(ShadingEnvironment, FacesEnvironmentIsExactInEveryLayout) {
  const vec4 red(1, 0, 0, 1), blue(0, 0, 1, 1), yellow(1, 1, 0, 1), green(0, 1, 0, 1);
  const mat3 I(1);
  for (EnvironmentKind k : {EnvironmentKind::Cube, EnvironmentKind::Sphere, EnvironmentKind::LatLong}) {
    const EnvironmentMap env = proceduralEnvironment("faces", k, 64);
    ASSERT_EQ(env.kind, k);
    EXPECT_EQ(environmentLod0(env, I, {1, 0.1f, 0.2f}), red) << int(k);
    EXPECT_EQ(environmentLod0(env, I, {0.2f, 0.1f, 1}), blue) << int(k);
    EXPECT_EQ(environmentLod0(env, I, {0.1f, 0.9f, 0.2f}), green) << int(k);
    if (k != EnvironmentKind::Sphere) {
      EXPECT_EQ(environmentLod0(env, I, {0.1f, -0.2f, -1}), yellow) << int(k);
    }
  }
}

TEST(ShadingEnvironment, CubeAndLatLongLookupsGoToWorldSpace) {
  // eyeToWorld turning eye -Z into world +X: the eye-space direction (0, 0, -1) is red.
  const mat3 eyeToWorld = mat3(glm::rotate(mat4(1), -kPi / 2, vec3(0, 1, 0)));
  ASSERT_NEAR((eyeToWorld * vec3(0, 0, -1)).x, 1.0f, 1e-6f);
  for (EnvironmentKind k : {EnvironmentKind::Cube, EnvironmentKind::LatLong})
    EXPECT_EQ(environmentLod0(proceduralEnvironment("faces", k, 64), eyeToWorld, {0, 0, -1}), vec4(1, 0, 0, 1));
  // A sphere map stays in eye space (GL_SPHERE_MAP): eye +Z is the centre, blue, whatever
  // eyeToWorld says.
  EXPECT_EQ(environmentLod0(proceduralEnvironment("faces", EnvironmentKind::Sphere, 64), eyeToWorld, {0, 0, 1}),
            vec4(0, 0, 1, 1));
}

TEST(ShadingEnvironment, LatLongSeamDoesNotPickAHugeLod) {
  // At +Z the panorama's s wraps from 1 to 0. The derivatives are tiny (1e-3 per pixel), so
  // the LOD is small and the sample is the +Z face's blue; without the wrapped difference
  // ds would be ~1, the LOD the last level, and the colour the average of all faces.
  const EnvironmentMap env = proceduralEnvironment("faces", EnvironmentKind::LatLong, 64);
  for (const vec3 dx : {vec3(1e-3f, 0, 0), vec3(-1e-3f, 0, 0)})
    EXPECT_EQ(environmentGrad(env, mat3(1), {0, 0, 1}, dx, vec3(0, 1e-3f, 0)), vec4(0, 0, 1, 1));
}

TEST(ShadingEnvironment, NoEnvironmentGivesBlack) {
  EXPECT_EQ(environmentLod0(EnvironmentMap{}, mat3(1), {0, 0, 1}), vec4(0, 0, 0, 1));
}

// --- making one ------------------------------------------------------------------------------

TEST(ShadingEnvironment, ProceduralNamesAndErrors) {
  for (const std::string& n : proceduralEnvironmentNames()) EXPECT_NO_THROW(proceduralEnvironmentFunction(n)) << n;
  EXPECT_EQ(proceduralEnvironmentFunction("checker-room"), proceduralEnvironmentFunction("room"));
  EXPECT_THROW(proceduralEnvironmentFunction("beach"), Error);
  EXPECT_THROW(proceduralEnvironment("beach"), Error);
  EXPECT_THROW(proceduralEnvironment("sky", EnvironmentKind::None), Error);
  EXPECT_THROW(proceduralEnvironment("sky", EnvironmentKind::Cube, 0), Error);
  EXPECT_THROW(proceduralEnvironment("sky", EnvironmentKind::Cube, kMaxProceduralEnvironmentSize + 1), Error);
  // The faces cube: each face one colour, all levels (mipmapped).
  const EnvironmentMap env = proceduralEnvironment("faces", EnvironmentKind::Cube, 16);
  ASSERT_TRUE(env.cube);
  EXPECT_EQ(env.cube->levelCount(), 5);
  const uint32_t expected[6] = {0xff0000ffu, 0xffffff00u, 0xff00ff00u, 0xffff00ffu, 0xffff0000u, 0xff00ffffu};
  for (int f = 0; f < 6; ++f) EXPECT_EQ(env.cube->level(2).texel(1, 2, f), expected[f]) << f;
}

TEST(ShadingEnvironment, LoadsEachKindFromAFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("texel_env_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string pano = (dir / "pano.png").string(), ball = (dir / "ball.png").string();
  writePng(pano, proceduralLatLong("faces", 256, 128));
  writePng(ball, proceduralSphereMap("faces", 128));
  const EnvironmentMap ll = loadEnvironmentMap(EnvironmentKind::LatLong, pano);
  const EnvironmentMap sp = loadEnvironmentMap(EnvironmentKind::Sphere, ball);
  const EnvironmentMap cu = loadEnvironmentMap(EnvironmentKind::Cube, pano);  // a panorama onto a cube
  EXPECT_EQ(ll.kind, EnvironmentKind::LatLong);
  EXPECT_EQ(sp.kind, EnvironmentKind::Sphere);
  EXPECT_EQ(cu.kind, EnvironmentKind::Cube);
  EXPECT_GT(cu.cube->levelCount(), 1);  // mipmapped
  // The file's top row is up (+Y, green); the centre column -Z (yellow); +X red.
  for (const EnvironmentMap* e : {&ll, &cu}) {
    EXPECT_EQ(environmentLod0(*e, mat3(1), {0.1f, 1, 0.1f}), vec4(0, 1, 0, 1));
    EXPECT_EQ(environmentLod0(*e, mat3(1), {0.1f, 0.1f, -1}), vec4(1, 1, 0, 1));
    EXPECT_EQ(environmentLod0(*e, mat3(1), {1, 0.1f, 0.1f}), vec4(1, 0, 0, 1));
  }
  EXPECT_EQ(environmentLod0(sp, mat3(1), {0.1f, 1, 0.1f}), vec4(0, 1, 0, 1));
  EXPECT_EQ(environmentLod0(sp, mat3(1), {1, 0.1f, 0.1f}), vec4(1, 0, 0, 1));
  // Errors name the file.
  const std::string missing = (dir / "missing.png").string();
  try {
    loadLatLongEnvironment(missing);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadEnvironmentMap(EnvironmentKind::None, pano), Error);
  std::filesystem::remove_all(dir);
}

// --- rendered ----------------------------------------------------------------------------------

// A 65x65 picture (the centre pixel's centre is the window's centre) of a 2x2 quad facing
// +z at the origin, seen from `eye`, drawn with `shader` in the "faces" environment of
// `kind`. Returns the centre pixel.
uint32_t centrePixel(ShaderKind shader, EnvironmentKind kind, vec3 eye, float ior = 1.5f, bool withEnvironment = true) {
  Scene s;
  s.width = s.height = 65;
  s.camera.eye = eye;
  s.camera.target = vec3(0);
  s.camera.fovY = 20.0f;
  if (withEnvironment) s.environment = proceduralEnvironment("faces", kind, 64);
  SceneObject o;
  o.mesh = std::make_shared<Mesh>(makeQuad(2.0f, 2.0f));
  o.material.shader = shader;
  o.material.ior = ior;
  o.material.baseColor = vec4(0.8f, 0.4f, 0.2f, 1.0f);
  s.objects.push_back(o);
  Context ctx(1);
  Framebuffer fb(s.width, s.height);
  renderScene(ctx, fb, s, 0.0f);
  return fb.color(32, 32);
}

TEST(ShadingEnvironment, RenderedMirrorShowsTheTexelBehindTheCamera) {
  // Straight on, the mirror reflects +Z, behind the camera: blue, exactly (pure mirror,
  // reflectivity 1, and every texel and level of the +Z face is (0, 0, 255)).
  for (EnvironmentKind k : {EnvironmentKind::Cube, EnvironmentKind::Sphere, EnvironmentKind::LatLong})
    EXPECT_EQ(centrePixel(ShaderKind::Reflect, k, {0, 0, 5}), 0xffff0000u) << int(k);
  // From (5, 0, 2), the reflected ray (-5, 0, 2)/|.| is mostly world -X: cyan. This needs
  // R brought from eye to world space: in eye space it is (-0.69, 0, -0.72), whose major
  // axis (-Z) would give yellow.
  for (EnvironmentKind k : {EnvironmentKind::Cube, EnvironmentKind::LatLong})
    EXPECT_EQ(centrePixel(ShaderKind::Reflect, k, {5, 0, 2}), 0xffffff00u) << int(k);
}

TEST(ShadingEnvironment, RenderedRefractionLooksThroughTheSurface) {
  // At normal incidence the refracted ray goes on along -Z: yellow (255, 255, 0).
  for (EnvironmentKind k : {EnvironmentKind::Cube, EnvironmentKind::LatLong})
    EXPECT_EQ(centrePixel(ShaderKind::Refract, k, {0, 0, 5}), 0xff00ffffu) << int(k);
}

TEST(ShadingEnvironment, RenderedFresnelAtNormalIncidenceIsF0) {
  // mix(refracted = yellow, reflected = blue, F0 = 0.04) = (0.96, 0.96, 0.04) -> bytes
  // (245, 245, 10). Tolerance 1 byte: cos(theta) at the centre pixel is 1 up to float
  // rounding of the interpolated eye position, which moves F by far less than 1/255 but
  // could tip a rounding.
  const uint32_t p = centrePixel(ShaderKind::Fresnel, EnvironmentKind::Cube, {0, 0, 5});
  EXPECT_NEAR(int(p & 0xff), 245, 1);
  EXPECT_NEAR(int((p >> 8) & 0xff), 245, 1);
  EXPECT_NEAR(int((p >> 16) & 0xff), 10, 1);
}

TEST(ShadingEnvironment, WithoutAnEnvironmentTheMirrorIsPhongLit) {
  const uint32_t phong = centrePixel(ShaderKind::Phong, EnvironmentKind::Cube, {0, 0, 5}, 1.5f, false);
  for (ShaderKind k : {ShaderKind::Reflect, ShaderKind::Refract, ShaderKind::Fresnel})
    EXPECT_EQ(centrePixel(k, EnvironmentKind::Cube, {0, 0, 5}, 1.5f, false), phong) << int(k);
  EXPECT_NE(phong, 0xff000000u);  // lit, not black
}

}  // namespace
}  // namespace texel
