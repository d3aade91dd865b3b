// The slides' "Simple Particle System Vertex Shader" (shading/particles.hpp, the particle
// pass in scene/particles.cpp): free fall p = p0 + v t + g t^2 / 2, births at k / rate,
// lifetimes, the cone of initial velocities, determinism, and the point sprites drawn where
// the camera projects the particles.
#include <gtest/gtest.h>

#include <cmath>

#include "texel/error.hpp"
#include "texel/scene/scene_passes.hpp"
#include "texel/shading/particles.hpp"

using namespace texel;

namespace {

ParticleEmitter fallingEmitter() {
  ParticleEmitter e;
  e.position = {1, 2, 3};
  e.velocity = {0.5f, 4, -1};
  e.spread = 0;
  e.gravity = {0, -9.8f, 0};
  e.rate = 4;  // births at 0, 0.25, 0.5, ... (exact in binary)
  e.lifetime = 1.5f;
  return e;
}

}  // namespace

// Particle 2 is born at 2 / 4 = 0.5 s; at t = 1.25 s its age is 0.75 and
//   p = (1, 2, 3) + 0.75 (0.5, 4, -1) + 0.75^2 / 2 (0, -9.8, 0)
//     = (1.375, 2 + 3 - 2.75625, 2.25) = (1.375, 2.24375, 2.25).
// Tolerance 1e-5: float arithmetic on values of order 1.
TEST(ParticleSystem, FreeFallPositionAtKnownTime) {
  const ParticleState s = particleAt(fallingEmitter(), 2, 1.25f);
  ASSERT_TRUE(s.alive);
  EXPECT_FLOAT_EQ(s.birth, 0.5f);
  EXPECT_FLOAT_EQ(s.age, 0.75f);
  EXPECT_NEAR(s.position.x, 1.375f, 1e-5f);
  EXPECT_NEAR(s.position.y, 2.24375f, 1e-5f);
  EXPECT_NEAR(s.position.z, 2.25f, 1e-5f);
  // The slides' vertex-shader form gives the same point.
  const vec3 f = freeFall(vec3(1, 2, 3), vec3(0.5f, 4, -1), vec3(0, -9.8f, 0), 0.75f);
  EXPECT_EQ(f, s.position);
}

// Alive while 0 <= t - birth < lifetime. Particle 3: birth 0.75, death 0.75 + 1.5 = 2.25
// (both exact in float and double).
TEST(ParticleSystem, AliveExactlyOverItsLifetime) {
  const ParticleEmitter e = fallingEmitter();
  EXPECT_FALSE(particleAt(e, 3, std::nextafter(0.75f, 0.0f)).alive);  // not yet born
  EXPECT_TRUE(particleAt(e, 3, 0.75f).alive);                          // born: age 0
  EXPECT_EQ(particleAt(e, 3, 0.75f).position, e.position);             // at the emitter
  EXPECT_TRUE(particleAt(e, 3, std::nextafter(2.25f, 0.0f)).alive);    // the last moment
  EXPECT_FALSE(particleAt(e, 3, 2.25f).alive);                         // age == lifetime: dead
  EXPECT_FALSE(particleAt(e, 3, 100.0f).alive);
}

// How many are alive: rate 100, lifetime 1.5, t = 10: births k / 100 in (8.5, 10], k = 851..1000,
// 150 particles; and the candidate range holds them all within rate * lifetime + 3 indices.
TEST(ParticleSystem, AliveCountAndRange) {
  ParticleEmitter e = fallingEmitter();
  e.rate = 100;
  e.lifetime = 1.5f;
  const ParticleRange r = particleRange(e, 10.0f);
  EXPECT_LE(r.last - r.first + 1, int(e.rate * e.lifetime) + 3);
  int alive = 0, lo = 1 << 30, hi = -1;
  for (int k = 0; k <= 2000; ++k)
    if (particleAt(e, k, 10.0f).alive) {
      ++alive;
      lo = std::min(lo, k);
      hi = std::max(hi, k);
      EXPECT_GE(k, r.first);
      EXPECT_LE(k, r.last);
    }
  EXPECT_EQ(alive, 150);
  EXPECT_EQ(lo, 851);
  EXPECT_EQ(hi, 1000);
  // Before the first birth (t < 0) there are none.
  const ParticleRange none = particleRange(e, -1.0f);
  EXPECT_GT(none.first, none.last);
}

// The same (emitter, k, t) always gives the same state, whatever was asked before; other
// particles and other seeds differ.
TEST(ParticleSystem, DeterministicPerSeedAndIndex) {
  ParticleEmitter e = fallingEmitter();
  e.spread = 25;
  const ParticleState a = particleAt(e, 17, 5.0f);
  for (int k = 0; k < 100; ++k) (void)particleAt(e, k, 4.9f);
  const ParticleState b = particleAt(e, 17, 5.0f);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_NE(particleVelocity(e, 17), particleVelocity(e, 18));
  ParticleEmitter other = e;
  other.seed = 2;
  EXPECT_NE(particleVelocity(e, 17), particleVelocity(other, 17));
}

// spread 0: every particle leaves with the emitter's velocity, bit for bit.
TEST(ParticleSystem, NoSpreadIsTheEmitterVelocity) {
  const ParticleEmitter e = fallingEmitter();
  for (int k = 0; k < 50; ++k) EXPECT_EQ(particleVelocity(e, k), e.velocity) << k;
}

// spread 30 degrees: every velocity has the emitter's speed (1e-5 relative) and lies within
// 30 degrees of its direction (1e-3 degrees for the float acos); the cap is covered (the
// uniform cap puts 70% of the directions within 25 degrees, so some of 1000 lie beyond, and
// the mean direction is the axis).
TEST(ParticleSystem, SpreadConeIsRespected) {
  ParticleEmitter e = fallingEmitter();
  e.velocity = {1, 3, 2};
  e.spread = 30;
  const float speed = length(e.velocity);
  const vec3 axis = e.velocity / speed;
  float widest = 0;
  vec3 mean(0);
  for (int k = 0; k < 1000; ++k) {
    const vec3 v = particleVelocity(e, k);
    EXPECT_NEAR(length(v), speed, 1e-5f * speed);
    const float angle = glm::degrees(std::acos(std::clamp(dot(v / length(v), axis), -1.0f, 1.0f)));
    EXPECT_LE(angle, 30.0f + 1e-3f) << k;
    widest = std::max(widest, angle);
    mean += v / speed;
  }
  EXPECT_GT(widest, 25.0f);
  EXPECT_GT(dot(normalize(mean), axis), 0.999f);
}

TEST(ParticleSystem, BadInputThrows) {
  ParticleEmitter e = fallingEmitter();
  e.rate = 1e5f;
  e.lifetime = 20;  // 2e6 particles at once
  EXPECT_THROW(particleRange(e, 1.0f), Error);
  Context ctx(1);
  Framebuffer fb(8, 8);
  EXPECT_THROW(drawParticles(ctx, fb, e, 1.0f, mat4(1), mat4(1)), Error);
  e = fallingEmitter();
  e.rate = -1;
  EXPECT_THROW(particleAt(e, 0, 0.0f), Error);
  e = fallingEmitter();
  EXPECT_THROW(particleAt(e, -1, 0.0f), Error);
  e.size = 0;
  EXPECT_THROW(drawParticles(ctx, fb, e, 1.0f, mat4(1), mat4(1)), Error);
}

namespace {

struct OneParticle {
  ParticleEmitter e;
  mat4 view, projection;
  vec2 window;  // where the particle's analytic position projects
  static constexpr int W = 64, H = 48;
};

// A single particle (rate 1, lifetime 0.9: only k = 0 is alive at t = 0.5), spread 0, g = 0:
// at t = 0.5 it is at p0 + 0.5 v = (0.3, -0.2, 0) + 0.5 (0.4, 0.2, -1) = (0.5, -0.1, -0.5).
OneParticle oneParticle() {
  OneParticle o;
  o.e.position = {0.3f, -0.2f, 0};
  o.e.velocity = {0.4f, 0.2f, -1};
  o.e.spread = 0;
  o.e.gravity = vec3(0);
  o.e.rate = 1;
  o.e.lifetime = 0.9f;
  o.e.size = 5;
  o.e.color = {1, 0, 0, 1};
  o.e.fade = false;
  o.view = lookAt(vec3(0, 0, 5), vec3(0), vec3(0, 1, 0));
  o.projection = perspective(45.0f, float(OneParticle::W) / float(OneParticle::H), 0.1f, 50.0f);
  const vec4 clip = o.projection * o.view * vec4(0.5f, -0.1f, -0.5f, 1.0f);
  o.window = vec2((clip.x / clip.w + 1.0f) * 0.5f * OneParticle::W, (clip.y / clip.w + 1.0f) * 0.5f * OneParticle::H);
  return o;
}

}  // namespace

// The sprite lands where the camera projects the analytic position: the pixel holding the
// projected point is the full colour (its centre is within 0.71 px of the point, inside the
// disc's opaque part r < 1 - 2/size), the covered pixels' centroid is within 0.5 px of the
// projected point, nothing beyond the point's half-size (+1 px) is touched, and depth is not
// written.
TEST(ParticleSystem, RenderedParticleLandsOnItsProjection) {
  const OneParticle o = oneParticle();
  Context ctx(2);
  Framebuffer fb(o.W, o.H);
  fb.clearColor(vec4(0, 0, 0, 1));
  fb.clearDepth(1.0f);
  drawParticles(ctx, fb, o.e, 0.5f, o.view, o.projection);
  const int px = int(std::floor(o.window.x)), py = int(std::floor(o.window.y));
  EXPECT_EQ(fb.color(px, py), packRGBA8(vec4(1, 0, 0, 1)));
  double sx = 0, sy = 0, sw = 0;
  for (int y = 0; y < o.H; ++y)
    for (int x = 0; x < o.W; ++x) {
      EXPECT_EQ(fb.depth(x, y), 1.0f);
      const float red = unpackRGBA8(fb.color(x, y)).r;
      if (red == 0.0f) continue;
      EXPECT_LE(std::abs(x + 0.5f - o.window.x), 3.5f) << x << "," << y;
      EXPECT_LE(std::abs(y + 0.5f - o.window.y), 3.5f) << x << "," << y;
      sx += red * (x + 0.5);
      sy += red * (y + 0.5);
      sw += red;
    }
  ASSERT_GT(sw, 0.0);
  EXPECT_NEAR(sx / sw, o.window.x, 0.5);
  EXPECT_NEAR(sy / sw, o.window.y, 0.5);
}

// Fade: at half its lifetime the alpha is 1/2, so over black the colour is half the
// emitter's (+-1/255 for the 8-bit rounding).
TEST(ParticleSystem, FadeHalvesAlphaAtHalfLife) {
  OneParticle o = oneParticle();
  o.e.fade = true;
  o.e.lifetime = 1.0f;  // t = 0.5: age 0.5 = half the lifetime
  Context ctx(1);
  Framebuffer fb(o.W, o.H);
  fb.clearColor(vec4(0, 0, 0, 1));
  fb.clearDepth(1.0f);
  drawParticles(ctx, fb, o.e, 0.5f, o.view, o.projection);
  const vec4 c = unpackRGBA8(fb.color(int(o.window.x), int(o.window.y)));
  EXPECT_NEAR(c.r, 0.5f, 1.0f / 255.0f);
}

// A sprite texture modulates the colour: a white particle with a one-texel green sprite is
// green; a particle behind an opaque surface (a nearer depth) is hidden by the depth test.
TEST(ParticleSystem, SpriteTextureAndDepthTest) {
  OneParticle o = oneParticle();
  o.e.color = vec4(1);
  o.e.sprite.texture = std::make_shared<Texture2D>(1, 1, std::vector<uint32_t>{0xff00ff00u});
  o.e.sprite.sampler = SamplerState::nearest();
  Context ctx(1);
  Framebuffer fb(o.W, o.H);
  fb.clearColor(vec4(0, 0, 0, 1));
  fb.clearDepth(1.0f);
  drawParticles(ctx, fb, o.e, 0.5f, o.view, o.projection);
  const int px = int(o.window.x), py = int(o.window.y);
  EXPECT_EQ(fb.color(px, py), packRGBA8(vec4(0, 1, 0, 1)));
  fb.clearColor(vec4(0, 0, 0, 1));
  fb.clearDepth(0.0f);  // everything is nearer than the particle
  drawParticles(ctx, fb, o.e, 0.5f, o.view, o.projection);
  EXPECT_EQ(fb.color(px, py), packRGBA8(vec4(0, 0, 0, 1)));
}

// The sprite is upright: gl_PointCoord's t grows downward (§14.4, origin upper left), the
// texture's t upward, so the texture's top row (t = 1, green) shows at the top of the point
// (window y above the centre) and its bottom row (t = 0, red) at the bottom.
TEST(ParticleSystem, SpriteIsUpright) {
  OneParticle o = oneParticle();
  o.e.color = vec4(1);
  o.e.size = 10;
  o.e.sprite.texture = std::make_shared<Texture2D>(1, 2, std::vector<uint32_t>{0xff0000ffu, 0xff00ff00u});
  o.e.sprite.sampler = SamplerState::nearest(Wrap::ClampToEdge);
  Context ctx(1);
  Framebuffer fb(o.W, o.H);
  fb.clearColor(vec4(0, 0, 0, 1));
  fb.clearDepth(1.0f);
  drawParticles(ctx, fb, o.e, 0.5f, o.view, o.projection);
  const int px = int(o.window.x), py = int(o.window.y);
  EXPECT_EQ(fb.color(px, py + 3), packRGBA8(vec4(0, 1, 0, 1)));
  EXPECT_EQ(fb.color(px, py - 3), packRGBA8(vec4(1, 0, 0, 1)));
}
