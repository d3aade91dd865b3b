// texel/shading/particles.hpp — the slides' "Simple Particle System Vertex Shader": each
// particle is in free fall from the emitter,
//   p(t) = p0 + v t + g t^2 / 2        (t = the particle's age)
// drawn as a round point sprite (gl_PointSize, gl_PointCoord).
//
// The particles of an emitter: particle k = 0, 1, 2, ... is born at time k / rate and alive
// while 0 <= t - birth < lifetime. Its initial velocity v is the emitter's velocity turned
// into a cone of half-angle `spread` about itself, by a hash of (seed, k): no global random
// state, so the picture at time t is the same whatever frames were drawn before it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "texel/hash.hpp"
#include "texel/pipeline/fragment.hpp"
#include "texel/pipeline/vertex_array.hpp"
#include "texel/scene/scene.hpp"
#include "texel/texture/sample.hpp"

namespace texel {

// Particle k of an emitter at time t.
struct ParticleState {
  vec3 position{0};  // p0 + v age + g age^2 / 2 (meaningful only while alive)
  vec3 velocity{0};  // v, the initial velocity it left the emitter with (now v + g age)
  float birth = 0;   // k / rate, seconds
  float age = 0;     // t - birth
  bool alive = false;
};

// The slides' free fall: the vertex shader's object_pos.
inline vec3 freeFall(vec3 p0, vec3 v, vec3 g, float t) { return p0 + v * t + g * (t * t * 0.5f); }

// A 32-bit integer hash (Wang/Jenkins style mixing; lowbias32 by C. Wellons) of (seed, k,
// salt): the particles' only source of randomness.
inline uint32_t particleHash(uint32_t seed, uint32_t k, uint32_t salt) {
  return lowbias32(seed * 0x9E3779B9u ^ (k + 0x7F4A7C15u) * 0x85EBCA6Bu ^ salt * 0xC2B2AE35u);
}
// A uniform number in [0, 1) from the hash (its top 24 bits).
inline float particleRandom(uint32_t seed, uint32_t k, uint32_t salt) {
  return hashToUnit(particleHash(seed, k, salt));
}

// The initial velocity of particle k: the emitter's velocity V turned by an angle alpha
// from its own direction, uniformly over the spherical cap of half-angle `spread`
// (cos alpha uniform in [cos spread, 1]), azimuth uniform; |v| = |V|. With spread 0 (or
// V = 0) it is V exactly.
vec3 particleVelocity(const ParticleEmitter& e, int k);

// Particle k at time t (seconds). Throws texel::Error for a negative k, a rate or lifetime
// that is negative or not finite.
ParticleState particleAt(const ParticleEmitter& e, int k, float t);

// The indices [first, last] of the particles that may be alive at time t (every k outside
// is dead; those inside are checked with particleAt). Empty (first > last) when none.
// Throws texel::Error when rate * lifetime > 1e6 (an absurd number of particles) or when
// t * rate overflows the particle index.
struct ParticleRange {
  int first = 0, last = -1;
};
ParticleRange particleRange(const ParticleEmitter& e, float t);

namespace shaders {

// The particle point sprite. Attributes: 0 p0 (vec3, where it was born), 1 v (vec3, its
// initial velocity), 2 age (float, seconds). The vertex shader is the slides' free fall;
// the fragment shader cuts the point's square to a disc through gl_PointCoord, fades the
// alpha with age (fade), and modulates by the sprite texture at gl_PointCoord.
struct ParticleSprite {
  struct Uniforms {
    mat4 viewProjection{1};
    vec3 gravity{0, -9.8f, 0};
    float size = 6.0f;  // gl_PointSize, pixels
    float lifetime = 1.0f;
    vec4 color{1};
    bool fade = true;
    const Texture2D* sprite = nullptr;  // modulates the colour, if set
    SamplerState sampler;
  };
  struct Varyings {
    float ageFraction;  // age / lifetime, 0 at birth, 1 at death
  };
  static constexpr int kAttribOrigin = 0, kAttribVelocity = 1, kAttribAge = 2;

  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    const float age = in[kAttribAge].x;
    const vec3 p = freeFall(vec3(in[kAttribOrigin]), vec3(in[kAttribVelocity]), u.gravity, age);
    gl.position = u.viewProjection * vec4(p, 1.0f);
    gl.pointSize = u.size;
    return {u.lifetime > 0.0f ? age / u.lifetime : 0.0f};
  }

  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    // gl_PointCoord runs over [0, 1]^2 across the point's square, origin at the upper left.
    const vec2 d = f.pointCoord - vec2(0.5f);
    const float r = 2.0f * std::sqrt(dot(d, d));  // 0 at the centre, 1 on the inscribed circle
    if (r > 1.0f) {
      f.discard();
      return vec4(0);
    }
    vec4 c = u.color;
    // A soft rim one pixel wide, so that large sprites are not jagged.
    c.a *= std::clamp((1.0f - r) * u.size * 0.5f, 0.0f, 1.0f);
    if (u.fade) c.a *= std::clamp(1.0f - f.in().ageFraction, 0.0f, 1.0f);
    if (u.sprite) {
      // gl_PointCoord's t grows downward; the texture's t grows upward (row 0 at the bottom),
      // so (s, 1 - t) shows the image upright. Its derivatives are exact: 1/size per pixel.
      const float inv = 1.0f / std::max(u.size, 1.0f);
      c *= textureGrad(*u.sprite, u.sampler, vec2(f.pointCoord.x, 1.0f - f.pointCoord.y), vec2(inv, 0),
                       vec2(0, inv));
    }
    return c;
  }
};

}  // namespace shaders
}  // namespace texel
