// src/scene/particles.cpp — the particle systems of a scene (the slides' "Simple Particle
// System Vertex Shader"): which particles are alive at time t, their initial velocities in
// the emitter's cone, and the pass that draws them as blended point sprites.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "texel/error.hpp"
#include "texel/pipeline/draw.hpp"
#include "texel/scene/scene_passes.hpp"
#include "texel/shading/particles.hpp"

namespace texel {

namespace {

constexpr double kMaxParticles = 1e6;  // rate * lifetime beyond this is bad input

void checkEmitter(const ParticleEmitter& e) {
  if (!std::isfinite(e.rate) || e.rate < 0.0f)
    throw Error("particles: rate must be a finite number >= 0 (particles per second), got " + std::to_string(e.rate));
  if (!std::isfinite(e.lifetime) || e.lifetime < 0.0f)
    throw Error("particles: lifetime must be a finite number >= 0 (seconds), got " + std::to_string(e.lifetime));
  if (double(e.rate) * double(e.lifetime) > kMaxParticles)
    throw Error("particles: rate * lifetime = " + std::to_string(double(e.rate) * double(e.lifetime)) +
                " particles alive at once, at most 1e6 are supported");
}

// An orthonormal pair perpendicular to the unit vector d.
void basisAbout(vec3 d, vec3& e1, vec3& e2) {
  // Cross with the axis least aligned with d: never near-parallel.
  const vec3 a = std::abs(d.x) <= std::abs(d.y) && std::abs(d.x) <= std::abs(d.z) ? vec3(1, 0, 0)
                 : std::abs(d.y) <= std::abs(d.z)                                 ? vec3(0, 1, 0)
                                                                                  : vec3(0, 0, 1);
  e1 = normalize(cross(d, a));
  e2 = cross(d, e1);
}

}  // namespace

vec3 particleVelocity(const ParticleEmitter& e, int k) {
  const float speed = length(e.velocity);
  const float spread = std::clamp(e.spread, 0.0f, 180.0f);
  if (spread == 0.0f || !(speed > 0.0f) || !std::isfinite(speed)) return e.velocity;
  // Uniform over the cap: cos(alpha) uniform in [cos(spread), 1], azimuth phi in [0, 2 pi).
  const uint32_t seed = e.seed, kk = uint32_t(k);
  const float cosSpread = std::cos(glm::radians(spread));
  const float cosA = 1.0f - particleRandom(seed, kk, 1) * (1.0f - cosSpread);
  const float sinA = std::sqrt(std::max(0.0f, 1.0f - cosA * cosA));
  const float phi = 2.0f * 3.14159265358979f * particleRandom(seed, kk, 2);
  const vec3 d = e.velocity / speed;
  vec3 e1, e2;
  basisAbout(d, e1, e2);
  return speed * (cosA * d + sinA * (std::cos(phi) * e1 + std::sin(phi) * e2));
}

ParticleState particleAt(const ParticleEmitter& e, int k, float t) {
  checkEmitter(e);
  if (k < 0) throw Error("particles: particle index " + std::to_string(k) + " is negative");
  ParticleState s;
  s.velocity = particleVelocity(e, k);
  if (e.rate == 0.0f) {  // nothing is ever born
    s.birth = std::numeric_limits<float>::infinity();
    s.age = -s.birth;
    return s;
  }
  // In double, so that late particles' birth times k / rate keep their precision.
  const double birth = double(k) / double(e.rate);
  const double age = double(t) - birth;
  s.birth = float(birth);
  s.age = float(age);
  s.alive = age >= 0.0 && age < double(e.lifetime);
  s.position = freeFall(e.position, s.velocity, e.gravity, s.age);
  return s;
}

ParticleRange particleRange(const ParticleEmitter& e, float t) {
  checkEmitter(e);
  ParticleRange r;
  if (e.rate == 0.0f || e.lifetime == 0.0f || !(t >= 0.0f)) return r;  // none alive (NaN t too)
  const double rate = e.rate, newest = double(t) * rate;
  if (!(newest < double(std::numeric_limits<int>::max()) - 2.0))
    throw Error("particles: time " + std::to_string(t) + " s at rate " + std::to_string(e.rate) +
                " /s is past the last particle index");
  // Alive: t - lifetime < k / rate <= t. One index of margin each side for rounding; the
  // particles in the range are checked one by one.
  r.first = int(std::max(0.0, std::floor((double(t) - double(e.lifetime)) * rate) - 1.0));
  r.last = int(std::floor(newest)) + 1;
  return r;
}

void drawParticles(Context& ctx, Framebuffer& fb, const ParticleEmitter& emitter, float t, const mat4& view,
                   const mat4& projection) {
  if (!std::isfinite(emitter.size) || emitter.size <= 0.0f)
    throw Error("particles: size must be a finite number of pixels > 0, got " + std::to_string(emitter.size));
  const ParticleRange range = particleRange(emitter, t);
  std::vector<ParticleState> alive;
  alive.reserve(size_t(std::max(0, range.last - range.first + 1)));
  for (int k = range.first; k <= range.last; ++k) {
    const ParticleState s = particleAt(emitter, k, t);
    if (s.alive) alive.push_back(s);
  }
  if (alive.empty()) return;

  // Back to front (the most negative eye z first), so that "over" blending composites
  // nearer sprites over farther ones; ties keep the birth order.
  std::vector<float> eyeZ(alive.size());
  for (size_t i = 0; i < alive.size(); ++i) eyeZ[i] = (view * vec4(alive[i].position, 1.0f)).z;
  std::vector<size_t> order(alive.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return eyeZ[a] < eyeZ[b]; });

  std::vector<vec3> origin(alive.size(), emitter.position), velocity(alive.size());
  std::vector<float> age(alive.size());
  for (size_t i = 0; i < order.size(); ++i) {
    velocity[i] = alive[order[i]].velocity;
    age[i] = alive[order[i]].age;
  }
  using Sprite = shaders::ParticleSprite;
  VertexArray va;
  va.setAttrib<vec3>(Sprite::kAttribOrigin, std::span<const vec3>(origin), 3);
  va.setAttrib<vec3>(Sprite::kAttribVelocity, std::span<const vec3>(velocity), 3);
  va.setAttrib<float>(Sprite::kAttribAge, std::span<const float>(age), 1);

  Sprite::Uniforms u;
  u.viewProjection = projection * view;
  u.gravity = emitter.gravity;
  u.size = emitter.size;
  u.lifetime = emitter.lifetime;
  u.color = emitter.color;
  u.fade = emitter.fade;
  u.sprite = emitter.sprite.texture.get();
  u.sampler = emitter.sprite.sampler;

  DrawState st;
  st.primitive = Primitive::Points;
  st.depth = {true, DepthFunc::Less, false};  // hidden by nearer objects, hiding nothing
  st.blend = BlendState::alpha();
  draw<Sprite>(ctx, fb, st, va, u, DrawCall::arrays(0, alive.size()));
}

}  // namespace texel
