// texel/shading/toon.hpp — the slides' "Toon Shading Vertex/Fragment Shader": a few flat
// tones chosen by the cosine of the angle between the light direction and the normal,
//
//   intensity = max(dot(lightDir, n), 0)
//   colour    = tones[0] if intensity > thresholds[0], else tones[1] if > thresholds[1], ...,
//               else the last tone
//
// with the slides' thresholds 0.98 / 0.5 / 0.25 and tones (0.8,0.8,0.8), (0.4,0.4,0.8),
// (0.2,0.2,0.4), (0.1,0.1,0.1) as ShaderMaterial's defaults (toonThresholds, toonTones; any
// number of bands: tones.size() == thresholds.size() + 1, thresholds strictly descending,
// see validateToon).
//
// lightDir is the unit direction from the fragment towards the scene's first light (for a
// directional light, -direction: the slides' normalize(LightPosition.xyz) for a light at
// infinity); n the interpolated normal, normalised per fragment and turned towards the side
// the viewer sees (two-sided, so an open mesh's inside is toon-shaded too).
//
// Colour: as the slides, the tone replaces the surface colour — baseColor is not used. When
// the material has a colour texture, the tone multiplies the texture colour (Ct * tone,
// alpha At), so a textured object keeps its pattern in bands of light. No specular, no
// ambient term: the tones are the whole shading.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "texel/error.hpp"
#include "texel/shading/lit.hpp"

namespace texel {

// Throws texel::Error unless the material's toon bands are well formed: at least one tone,
// toonTones.size() == toonThresholds.size() + 1, thresholds finite and strictly descending.
inline void validateToon(const ShaderMaterial& m) {
  if (m.toonTones.empty()) throw Error("toon: toonTones is empty (it needs toonThresholds.size() + 1 colours)");
  if (m.toonTones.size() != m.toonThresholds.size() + 1)
    throw Error("toon: toonTones has " + std::to_string(m.toonTones.size()) + " colours, toonThresholds has " +
                std::to_string(m.toonThresholds.size()) + " values; toonTones needs one more than toonThresholds");
  for (size_t i = 0; i < m.toonThresholds.size(); ++i) {
    const float t = m.toonThresholds[i];
    if (!std::isfinite(t)) throw Error("toon: toonThresholds[" + std::to_string(i) + "] is not a finite number");
    if (i > 0 && !(t < m.toonThresholds[i - 1]))
      throw Error("toon: toonThresholds must be strictly descending, but toonThresholds[" + std::to_string(i) +
                  "] = " + std::to_string(t) + " is not below toonThresholds[" + std::to_string(i - 1) +
                  "] = " + std::to_string(m.toonThresholds[i - 1]));
  }
}

// The index of the tone for an intensity: the first i with intensity > thresholds[i], else
// thresholds.size() (the last tone). Exactly at a threshold is the darker tone (">", as the
// slides' if/else chain).
inline size_t toonBand(const std::vector<float>& thresholds, float intensity) {
  size_t i = 0;
  while (i < thresholds.size() && !(intensity > thresholds[i])) ++i;
  return i;
}

namespace shaders {

struct ToonShader {
  using Uniforms = SceneUniforms;
  using Varyings = SurfaceVaryings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return surfaceVaryings(u, in, gl); }
  // The intensity max(dot(lightDir, n), 0) at an eye-space point with unit normal n (0 when
  // the scene has no light).
  static float intensity(const Uniforms& u, vec3 P, vec3 n) {
    if (u.lightCount < 1) return 0.0f;
    vec3 lightDir;
    lightArriving(u.lights[0], P, lightDir);  // the direction only: the slides' tones ignore attenuation
    return std::max(dot(lightDir, n), 0.0f);
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const ShaderMaterial& m = *u.material;
    const Varyings& v = f.in();
    const vec3 n = faceForward(v.normal, f.frontFacing);
    const vec3 tone = m.toonTones[toonBand(m.toonThresholds, intensity(u, v.eyePos, n))];
    if (!m.color) return vec4(tone, 1.0f);
    const vec4 ct = texture(*m.color.texture, m.color.sampler, f, &Varyings::uv);
    return vec4(vec3(ct) * tone, ct.a);
  }
};

}  // namespace shaders
}  // namespace texel
