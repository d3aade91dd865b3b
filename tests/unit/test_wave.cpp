// The slides' "Simple Wave Motion Vertex Shader" (shading/deform.hpp): the displacement
//   y' = y + h sin(speed t + xs x) + h sin(speed t + zs z)
// at known x, z, t, and the normal that follows the wave against the analytic normal of the
// moved surface, both called directly and through the scene shaders' vertex stage.
#include <gtest/gtest.h>

#include <cmath>

#include "texel/geometry/parametric.hpp"
#include "texel/shading/deform.hpp"
#include "texel/shading/scene_uniforms.hpp"

using namespace texel;

namespace {

// f(x, z) and its gradient, in double.
double waveF(const Wave& w, double t, double x, double z) {
  return w.height * (std::sin(w.speed * t + w.xs * x) + std::sin(w.speed * t + w.zs * z));
}
glm::dvec3 waveGrad(const Wave& w, double t, double x, double z) {
  return {w.height * w.xs * std::cos(w.speed * t + w.xs * x), 0.0, w.height * w.zs * std::cos(w.speed * t + w.zs * z)};
}

void expectNear(vec3 got, glm::dvec3 want, double tol, const char* what) {
  EXPECT_NEAR(got.x, want.x, tol) << what;
  EXPECT_NEAR(got.y, want.y, tol) << what;
  EXPECT_NEAR(got.z, want.z, tol) << what;
}

const Wave kWaves[] = {{0.1f, 4.0f, 4.0f, 1.0f}, {0.25f, 1.5f, 3.0f, 2.0f}, {0.05f, 10.0f, 0.5f, -0.7f}};
const float kPoints[][3] = {{0, 0, 0}, {0.3f, 0.0f, -0.8f}, {-1.7f, 0.5f, 2.2f}, {3.0f, -1.0f, 0.25f}};
const float kTimes[] = {0.0f, 0.5f, 1.75f, 10.0f};

}  // namespace

// Every (wave, point, t): y' = y + f(x, z); x and z unchanged. Tolerance: float evaluation of
// sin at arguments below ~40 rad against double, a few ulps of |y'| <= 3.
TEST(WaveMotion, DisplacementIsTheSlidesFormula) {
  for (const Wave& w : kWaves)
    for (const auto& q : kPoints)
      for (float t : kTimes) {
        vec3 p(q[0], q[1], q[2]), n(0, 1, 0);
        applyWave(w, t, p, n);
        EXPECT_EQ(p.x, q[0]);
        EXPECT_EQ(p.z, q[2]);
        EXPECT_NEAR(p.y, q[1] + waveF(w, t, q[0], q[2]), 2e-6);
      }
}

// A hand-computed value: h = 0.5, xs = zs = 1, t = 0, (x, z) = (pi/2, pi/6):
// y' = 0.5 sin(pi/2) + 0.5 sin(pi/6) = 0.5 + 0.25 = 0.75.
TEST(WaveMotion, KnownValue) {
  const Wave w{0.5f, 1.0f, 1.0f, 1.0f};
  vec3 p(1.5707963f, 0.0f, 0.5235988f), n(0, 1, 0);
  applyWave(w, 0.0f, p, n);
  EXPECT_NEAR(p.y, 0.75f, 1e-6f);
  // The normal: f_x = 0.5 cos(pi/2) = 0, f_z = 0.5 cos(pi/6) = 0.4330127; n ~ (0, 1, -0.4330127).
  expectNear(n, glm::normalize(glm::dvec3(0, 1, -0.4330127)), 1e-6, "known normal");
}

// On the plane y = y0 (n = e_y) the moved surface is y = y0 + f(x, z), whose normal is
// normalize(-f_x, 1, -f_z). Tolerance 1e-6: unit vectors in float.
TEST(WaveMotion, NormalIsTheHeightFieldNormal) {
  for (const Wave& w : kWaves)
    for (const auto& q : kPoints)
      for (float t : kTimes) {
        vec3 p(q[0], q[1], q[2]), n(0, 1, 0);
        applyWave(w, t, p, n);
        const glm::dvec3 g = waveGrad(w, t, q[0], q[2]);
        expectNear(n, glm::normalize(glm::dvec3(-g.x, 1.0, -g.z)), 1e-6, "plane normal");
        EXPECT_NEAR(length(n), 1.0f, 1e-6f);
      }
}

// A tilted plane y = a x + b z (n ~ (-a, 1, -b)) moved by the wave is y = a x + b z + f, with
// normal normalize(-a - f_x, 1, -b - f_z).
TEST(WaveMotion, NormalOnATiltedPlane) {
  const double a = 0.6, b = -0.3;
  for (const Wave& w : kWaves)
    for (const auto& q : kPoints) {
      const float t = 0.8f;
      vec3 p(q[0], float(a * q[0] + b * q[2]), q[2]);
      vec3 n = normalize(vec3(float(-a), 1.0f, float(-b)));
      applyWave(w, t, p, n);
      const glm::dvec3 g = waveGrad(w, t, q[0], q[2]);
      expectNear(n, glm::normalize(glm::dvec3(-a - g.x, 1.0, -b - g.z)), 2e-6, "tilted normal");
    }
}

// Any surface: the moved normal is perpendicular to the moved surface's tangents, taken by
// central differences of the moved positions over a sphere's parameters. The difference
// step 1e-3 leaves an O(step^2) error; the tolerance on the cosine is 2e-3.
TEST(WaveMotion, NormalIsPerpendicularToTheMovedSurface) {
  const Wave w{0.15f, 3.0f, 2.0f, 1.0f};
  const float t = 0.4f, r = 1.2f;
  auto sphere = [&](double th, double ph) {
    return vec3(float(r * std::sin(th) * std::sin(ph)), float(r * std::cos(th)), float(r * std::sin(th) * std::cos(ph)));
  };
  auto moved = [&](double th, double ph) {
    vec3 p = sphere(th, ph), n = normalize(p);
    applyWave(w, t, p, n);
    return p;
  };
  const double h = 1e-3;
  for (double th = 0.3; th < 3.0; th += 0.37)
    for (double ph = 0.1; ph < 6.2; ph += 0.53) {
      vec3 p = sphere(th, ph), n = normalize(p);
      applyWave(w, t, p, n);
      const vec3 du = normalize(moved(th + h, ph) - moved(th - h, ph));
      const vec3 dv = normalize(moved(th, ph + h) - moved(th, ph - h));
      EXPECT_NEAR(dot(n, du), 0.0f, 2e-3f) << th << " " << ph;
      EXPECT_NEAR(dot(n, dv), 0.0f, 2e-3f) << th << " " << ph;
      EXPECT_GT(dot(n, normalize(p)), 0.0f);  // still outward
    }
}

// The scene shaders' vertex stage with u.wave set: the eye position is modelView times the
// moved position, gl_Position the projection of it, the eye normal normalMatrix times the
// moved normal.
TEST(WaveMotion, ThroughTheSharedVertexStage) {
  shaders::SceneUniforms u;
  u.wave = true;
  u.waveParams = {0.2f, 2.0f, 3.0f, 1.5f};
  u.time = 1.1f;
  u.modelView = glm::translate(mat4(1), vec3(0.5f, -1.0f, -4.0f));
  u.normalMatrix = mat3(1);
  u.projection = perspective(45.0f, 1.0f, 0.1f, 100.0f);
  const float x = 0.7f, z = -0.4f;
  VertexIn in{};
  in.attrib[shaders::kAttribPosition] = vec4(x, 0.25f, z, 1);
  in.attrib[shaders::kAttribNormal] = vec4(0, 1, 0, 0);
  in.attrib[shaders::kAttribTexCoord] = vec4(0.3f, 0.6f, 0, 1);
  in.attrib[shaders::kAttribTangent] = vec4(1, 0, 0, 1);
  VertexOut gl;
  const shaders::SurfaceVertex s = shaders::surfaceVertex(u, in, gl);
  const double y = 0.25 + waveF(u.waveParams, u.time, x, z);
  expectNear(s.eyePos, glm::dvec3(x + 0.5, y - 1.0, z - 4.0), 2e-6, "eye position");
  const glm::dvec3 g = waveGrad(u.waveParams, u.time, x, z);
  expectNear(normalize(s.eyeNormal), glm::normalize(glm::dvec3(-g.x, 1, -g.z)), 1e-6, "eye normal");
  const vec4 clip = u.projection * vec4(s.eyePos, 1.0f);
  EXPECT_EQ(gl.position, clip);
  EXPECT_EQ(s.uv, vec2(0.3f, 0.6f));

  // Without u.wave the vertex is not moved.
  u.wave = false;
  const shaders::SurfaceVertex still = shaders::surfaceVertex(u, in, gl);
  expectNear(still.eyePos, glm::dvec3(x + 0.5, 0.25 - 1.0, z - 4.0), 1e-6, "still");
}

// At t and t + 2 pi / speed the wave is the same (the slides' time enters only through sin).
TEST(WaveMotion, PeriodicInTime) {
  const Wave w{0.3f, 2.0f, 5.0f, 2.0f};
  const float period = 2.0f * 3.14159265f / w.speed;
  vec3 p0(0.4f, 0, 0.9f), n0(0, 1, 0), p1 = p0, n1 = n0;
  applyWave(w, 0.3f, p0, n0);
  applyWave(w, 0.3f + period, p1, n1);
  EXPECT_NEAR(p0.y, p1.y, 1e-5f);
  EXPECT_NEAR(dot(n0, n1), 1.0f, 1e-6f);
}
