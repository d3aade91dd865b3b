// texel/shading/light.hpp — the light sources of the slides' lighting model: directional,
// point and spot lights, each with a colour, an intensity and (point, spot) the distance
// attenuation 1 / (kc + kl d + kq d^2) of the fixed-function pipeline (GL 2.1 §2.14.1).
#pragma once

#include "texel/math.hpp"

namespace texel {

enum class LightType { Directional, Point, Spot };

// A light as a scene file gives it: world space.
struct Light {
  LightType type = LightType::Point;
  vec3 position{3, 4, 5};     // point and spot lights
  vec3 direction{0, -1, 0};   // the way the light travels (directional, spot); need not be unit
  vec3 color{1};
  float intensity = 1.0f;
  vec3 attenuation{1, 0, 0};  // kc, kl, kq
  float spotCutoff = 30.0f;   // half-angle of the spot's cone, degrees
  float spotExponent = 8.0f;  // the falloff inside the cone: (cos angle)^exponent
};

}  // namespace texel
