// texel/shading/deform.hpp — the slides' vertex-shader applications that move vertices:
// wave motion and morphing. Both act in object space before the model-view transform and
// carry the normal along, so that every fragment shader lights the moved surface.
#pragma once

#include <cmath>

#include "texel/math.hpp"

namespace texel {

// The slides' wave-motion vertex shader:
//   y' = y + h sin(speed t + xs x) + h sin(speed t + zs z)
struct Wave {
  float height = 0.1f;          // h
  float xs = 4.0f, zs = 4.0f;   // spatial frequencies, radians per unit
  float speed = 1.0f;           // radians per second
};

// The displaced position. The normal follows the surface: the map (x, y, z) -> (x, y + f(x, z), z)
// has Jacobian J = I + e_y g^T with g = grad f = (df/dx, 0, df/dz),
//   df/dx = h xs cos(speed t + xs x),  df/dz = h zs cos(speed t + zs z);
// since g . e_y = 0, J^-1 = I - e_y g^T exactly, and normals transform by J^-T = I - g e_y^T:
//   n' = n - n_y g  (then normalised).
// For the flat plane (n = e_y) this is normalize(-df/dx, 1, -df/dz), the analytic normal of
// the surface y = y0 + f(x, z); for any other surface it is the normal of the moved surface,
// exactly (not a finite-difference estimate).
inline void applyWave(const Wave& w, float t, vec3& p, vec3& n) {
  const float ax = w.speed * t + w.xs * p.x, az = w.speed * t + w.zs * p.z;
  const vec3 g(w.height * w.xs * std::cos(ax), 0.0f, w.height * w.zs * std::cos(az));
  p.y += w.height * std::sin(ax) + w.height * std::sin(az);
  const vec3 m = n - n.y * g;
  const float len = length(m);
  if (len > 0.0f) n = m / len;
}

// Morphing: the position and normal blended towards the target's, p = mix(p0, p1, w).
inline void applyMorph(float weight, vec3 targetPosition, vec3 targetNormal, vec3& p, vec3& n) {
  p = mix(p, targetPosition, weight);
  const vec3 m = mix(n, targetNormal, weight);
  const float len = length(m);
  if (len > 0.0f) n = m / len;
}

}  // namespace texel
