// texel/shading/light_model.hpp — the slides' lighting model summed over the scene's
// lights, in eye space, as the fixed-function pipeline evaluates it (GL 2.1 §2.14.1, eq. 2.1
// with one white global ambient light and the material's ka, kd, ks):
//
//   I = ka + sum_lights att * spot * ( kd max(N.L, 0) Cl + f ks max(R.V, 0)^n Cl Cs )   (Phong)
//   with N.H, H = normalize(L + V), in place of R.V                                    (Blinn-Phong)
//
//   L    unit vector towards the light: normalize(Plight - P), or -direction (directional)
//   R    reflect(-L, N), the mirror direction of L;  V  unit vector towards the eye (-P)
//   f    1 where N.L > 0, else 0 (no highlight on the unlit side, GL's f_i)
//   att  1 / (kc + kl d + kq d^2) with d = |Plight - P| for point and spot lights, 1 for
//        directional ones (GL: light position w = 0)
//   spot (-L . D)^exponent inside the cone (-L . D >= cos cutoff), 0 outside; 1 for a cutoff
//        of 180 degrees (GL's "no spot"), D the unit spot direction
//
// The viewer is local (GL_LIGHT_MODEL_LOCAL_VIEWER): V depends on P. Ambient is the material's
// ka under a white global ambient light, neither attenuated nor cut by the spot cone, so a
// point outside every light's cone is lit by ka alone.
//
// And the texture environment's combine modes (GL 2.1 §3.8.13, table 3.22), see combine().
#pragma once

#include <algorithm>
#include <cmath>

#include "texel/shading/scene_uniforms.hpp"
#include "texel/shading/specular_pow.hpp"

namespace texel::shaders {

enum class Specular { Phong, Blinn };

// The lit colour's two parts: `diffuse` = ka + sum att spot kd max(N.L, 0) Cl multiplies the
// surface colour (GL's primary colour over the material colour), `specular` is added on top
// (GL's secondary colour, GL_SEPARATE_SPECULAR_COLOR).
struct LitTerms {
  vec3 diffuse{0}, specular{0};
};

// The unit direction towards light l from the eye-space point P, in `towards`, and the
// light's attenuation there (distance and spot cone) as the return value.
inline float lightArriving(const EyeLight& l, vec3 P, vec3& towards) {
  if (l.type == LightType::Directional) {
    towards = -l.direction;
    return 1.0f;
  }
  const vec3 d = l.position - P;
  const float dist = length(d);
  towards = dist > 0.0f ? d / dist : vec3(0, 0, 1);
  // GL: 1 / (k0 + k1 |VP| + k2 |VP|^2); the clamp only guards a zero denominator.
  float a = 1.0f / std::max(l.attenuation.x + l.attenuation.y * dist + l.attenuation.z * dist * dist, 1e-6f);
  if (l.type == LightType::Spot && l.cosCutoff > -0.9999f) {  // cutoff 180 (cos = -1): no cone (GL)
    const float c = dot(-towards, l.direction);             // cos of the angle off the spot axis
    a *= c < l.cosCutoff ? 0.0f : specularPow(std::max(c, 0.0f), l.exponent);
  }
  return a;
}

// P the eye-space point, N and V unit, eye space; V from the surface to the eye.
inline LitTerms illuminate(const SceneUniforms& u, const ShaderMaterial& m, vec3 P, vec3 N, vec3 V,
                           Specular model = Specular::Phong) {
  LitTerms t;
  t.diffuse = vec3(m.ambient);
  for (int i = 0; i < u.lightCount; ++i) {
    const EyeLight& l = u.lights[size_t(i)];
    vec3 L;
    const float a = lightArriving(l, P, L);
    if (a <= 0.0f) continue;
    const float nl = dot(N, L);
    if (nl <= 0.0f) continue;  // max(N.L, 0) = 0 and f = 0
    t.diffuse += a * m.diffuse * nl * l.color;
    const float s = model == Specular::Blinn ? dot(N, normalize(L + V)) : dot(reflect(-L, N), V);
    if (s > 0.0f) t.specular += a * m.specular * specularPow(s, m.shininess) * l.color * m.specularColor;
  }
  return t;
}

// The fragment colour from the lit terms, the material's base colour Cb and the texture
// colour Ct (null: no colour texture). With Cf = Cb * diffuse (the lit primary colour,
// alpha Af = Cb.a) and Cs = specular, GL's table 3.22 for an RGBA texture:
//   no texture  C = Cf + Cs                      A = Af
//   Modulate    C = Ct Cf + Cs                   A = At Af
//   Decal       C = Cf (1 - At) + Ct At + Cs     A = Af   (the texture is not lit; RGB = Replace)
//   Replace     C = Ct                           A = At   (the texture as it is, no lighting)
// "+ Cs" is GL's colour sum with GL_SEPARATE_SPECULAR_COLOR (§3.9), so highlights stay the
// specular colour over a dark texture; Replace leaves it out, as GL's default single-colour
// model does (the specular is part of Cf, which Replace discards), since Replace is the
// mode that shows a texture unlit.
inline vec4 combine(CombineMode mode, const LitTerms& t, vec4 base, const vec4* texColor) {
  const vec3 cf = vec3(base) * t.diffuse;
  if (!texColor) return vec4(cf + t.specular, base.a);
  const vec4 ct = *texColor;
  switch (mode) {
    case CombineMode::Replace: return ct;
    case CombineMode::Decal: return vec4(mix(cf, vec3(ct), ct.a) + t.specular, base.a);
    case CombineMode::Modulate: break;
  }
  return vec4(vec3(ct) * cf + t.specular, ct.a * base.a);
}

}  // namespace texel::shaders
