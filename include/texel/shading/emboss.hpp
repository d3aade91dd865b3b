// texel/shading/emboss.hpp — embossing (the slides' "Image Processing": "Embossing:
// multipass approach using floating point buffer"), ShaderKind::Emboss: the height map's
// finite difference along the light direction as a grey relief,
//   relief = 0.5 + k (d(u, v) - d(u - D l_u, v - D l_v))
// with k = material.bumpStrength (the relief's gain), d = material.height's red channel,
// D = one level-0 texel (1/W along u, 1/H along v), and (l_u, l_v) the unit direction the
// first scene light travels, projected into the tangent plane and written in the tangent
// frame's (T, B) axes (T = dP/du, B = w cross(N, T): texture space).
//
// Sign: d(p) - d(p - D l) ~ D (grad d . l). On a slope that faces the light d falls towards
// the light, i.e. grows along l (the way the light travels), so the relief is brighter than
// 0.5 there and darker on the slopes that face away: the usual raised look, and the first
// order of what bump mapping gives (N'.L = N.L - grad d . L, shading/bump_mapping.hpp).
// Where the projected direction vanishes (the light along the normal, or no light) the fixed
// direction l = (1, -1)/sqrt(2) is used: light from the upper left of the texture, as the
// classic emboss filter has it.
//
// How this relates to the slides' multipass approach: there, pass 1 renders the height map,
// pass 2 renders it again with its texture coordinates shifted by D l and subtracts it (the
// difference is signed: hence a floating-point buffer), and a last pass adds the 0.5 bias,
// scales, and multiplies with the surface colour. Here one fragment shader reads the height
// map twice, at (u, v) and at the shifted (u, v), and does the same arithmetic at once; the
// signed difference lives in a float register instead of a float buffer.
//
// Colour: without a colour texture the fragment is baseColor.rgb * relief (the default
// white base gives the grey relief: 0.5 where the height is flat). With material.color, the
// texture is modulated by twice the relief, Ct * baseColor * 2 relief, so flat parts show the
// texture as it is and the relief lightens and darkens it (GL's modulate with scale 2). No
// lighting is applied beyond the relief. Without a height texture the relief is 0.5 (flat).
#pragma once

#include <cmath>

#include "texel/shading/bump_mapping.hpp"

namespace texel::shaders {

// The direction the first light travels at the eye-space point P, in the tangent plane, in
// (T, B) coordinates, unit length; the fixed (1, -1)/sqrt(2) where it vanishes.
inline vec2 embossDirection(const SceneUniforms& u, vec3 P, const TangentFrame& fr) {
  vec2 l(0);
  if (u.lightCount > 0) {
    const EyeLight& light = u.lights[0];
    vec3 towards;
    lightArriving(light, P, towards);
    l = vec2(dot(-towards, fr.T), dot(-towards, fr.B));
  }
  const float len = length(l);
  if (!(len > 1e-4f)) return vec2(1.0f, -1.0f) * 0.70710678f;
  return l / len;
}

// ShaderKind::Emboss. Reads material.height (red channel, with its sampler),
// material.bumpStrength (k), material.color and baseColor; the first scene light's direction.
struct EmbossRelief {
  using Uniforms = SceneUniforms;
  using Varyings = TangentSpaceVaryings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return tangentSpaceVertex(u, in, gl); }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const ShaderMaterial& m = *u.material;
    const Varyings& v = f.in();
    float relief = 0.5f;
    if (m.height) {
      const Texture2D& h = *m.height.texture;
      const vec2 texel(1.0f / float(h.width(h.baseLevel())), 1.0f / float(h.height(h.baseLevel())));
      const vec2 shift = embossDirection(u, v.eyePos, tangentFrame(faceForward(v.normal, true), v.tangent)) * texel;
      const float d = texture(h, m.height.sampler, f, &Varyings::uv).r;
      const float ds = texture(h, m.height.sampler, f, [&](const Varyings& w) { return w.uv - shift; }).r;
      relief = 0.5f + m.bumpStrength * (d - ds);
    }
    if (!m.color) return vec4(vec3(m.baseColor) * relief, m.baseColor.a);
    const vec4 ct = texture(*m.color.texture, m.color.sampler, f, &Varyings::uv);
    return vec4(vec3(ct) * vec3(m.baseColor) * (2.0f * relief), ct.a * m.baseColor.a);
  }
};

}  // namespace texel::shaders
