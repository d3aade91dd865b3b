// texel/shading/lighting.hpp — the Phong reflection model (the slides' flat / Gouraud /
// Phong comparison): I = ka + kd max(N.L, 0) + ks max(R.V, 0)^shininess, R = reflect(-L, N).
#pragma once

#include <cmath>

#include "texel/math.hpp"
#include "texel/pipeline/lane_vec.hpp"
#include "texel/shading/specular_pow.hpp"

namespace texel {

struct PhongLight {
  vec3 direction = normalize(vec3(-0.35f, 0.55f, 1.0f));  // towards the light, eye space
  float ambient = 0.2f, diffuse = 0.8f, specular = 0.25f, shininess = 32.0f;
};

// Diffuse (ambient + diffuse term, multiplies the surface colour) and specular (added).
struct PhongTerms {
  float diffuse, specular;
};

// N and V unit vectors in eye space; V points from the surface to the eye.
inline PhongTerms phong(const PhongLight& light, vec3 N, vec3 V) {
  const vec3 L = light.direction;
  const float nl = dot(N, L);
  const float d = light.ambient + light.diffuse * std::max(nl, 0.0f);
  float s = 0.0f;
  if (nl > 0.0f) {
    const vec3 R = reflect(-L, N);
    s = light.specular * specularPow(std::max(dot(R, V), 0.0f), light.shininess);
  }
  return {d, s};
}

// phong() on the four lanes of a quad at once (lane_vec.hpp and specular_pow.hpp: each lane
// gets exactly the scalar result); the specular term is computed for the lanes in `lanes`
// that face the light.
struct PhongTerms4 {
  float diffuse[4], specular[4];  // lane l's PhongTerms
};
inline PhongTerms4 phong(const PhongLight& light, const Vec3x4& N, const Vec3x4& V, unsigned lanes) {
  const Vec3x4 L = Vec3x4::splat(light.direction);
  const Lanes4 zero = Lanes4::splat(0.0f);
  const Lanes4 nl = dot(N, L);
  PhongTerms4 t{{}, {0, 0, 0, 0}};
  (Lanes4::splat(light.ambient) + Lanes4::splat(light.diffuse) * raster::maxOf(nl, zero)).store(t.diffuse);
  const unsigned facing = (nl > zero).bits() & lanes;
  if (facing) {
    const Lanes4 rv = raster::maxOf(dot(reflect(-L, N), V), zero);
    float s[4];
    (Lanes4::splat(light.specular) * specularPow(rv, light.shininess, facing)).store(s);
    for (int l = 0; l < 4; ++l)
      if (facing & (1u << l)) t.specular[l] = s[l];
  }
  return t;
}

}  // namespace texel
