// texel/shading/blinn_bump_pair.hpp — the lighting of Blinn's bump mapping (bump.hpp) for a
// quad pair's eight lanes in one pass of 256-bit registers, where the CPU has AVX2 and the
// SIMD level allows it (pipeline/simd.hpp): the perturbed normal and the terms, the specular
// power and the clamped colour.
//
// BlinnBump's pair form otherwise computes them on each quad's four SSE lanes in turn: six
// normalizations a quad, each a square root and a division, which were the largest part of
// the `bump` scene's frame (30 % after round 13, docs/performance.md). Eight lanes to a
// register halve those instructions. Each lane's operations are BlinnBump::litTerms's,
// specularPow's and litColor's, in their order (lane_vec.hpp's dot, cross and normalize),
// with no multiply-add fused, so every lane gets the four-lane code's bits.
//
// They come in two steps: the five normalizations that need no height (the frame) before the
// pair's height lookups, so that their chain of square roots and divisions runs while the
// lookups do, and the perturbed normal, the terms and the colour after.
#pragma once

#include "texel/math.hpp"

namespace texel::shaders {

// A quad pair's inputs: pair lane 4 q + l is lane l of quad q.
struct BlinnBumpPairInputs {
  const float* varyings[2];        // quad q's varyings across its lanes: float k of lane l at [4 k + l]
  int posW, normalW, tangentW;     // each vec3's first float in the varyings
  const float* heights;            // d(uv) of the eight lanes, then d(uv + (D, 0)), d(uv + (0, D))
  vec3 light, eye;                 // world space
  float strength;                  // k
  vec3 baseColor;
  float ambient, diffuse, specular, shininess;
};

// What of litTerms needs no height, per pair lane (float 8 k + lane of each row k = x, y, z):
// the tangent frame T, B = cross(T, N), N, and the light's directions L and H.
struct BlinnBumpPairFrame {
  alignas(32) float T[24], B[24], N[24], L[24], H[24];
};

// The frame of each pair lane, from the varyings alone: to be called before the height
// lookups, so that the CPU computes its five normalizations while the lookups run. Returns
// false, writing nothing, where the active SIMD level is below AVX2 (the caller then takes the
// four-lane functions).
bool blinnBumpFramePair(const BlinnBumpPairInputs& in, BlinnBumpPairFrame& frame);

// BlinnBump's colour of each pair lane in `lanes` (bit 4 q + l) into color, from its frame
// (blinnBumpFramePair's, which returned true) and heights: its terms max(N'.L, 0) and
// max(N'.H, 0) (litTerms), the specular power (specularPow) and the clamped colour (litColor).
void blinnBumpLitPair(const BlinnBumpPairInputs& in, const BlinnBumpPairFrame& frame, unsigned lanes, vec4 color[8]);

}  // namespace texel::shaders
