// texel/shading/reflection_pair.hpp — the reflection vector of ReflectionMap (environment.hpp)
// for a quad pair's eight lanes in one pass of 256-bit registers, where the CPU has AVX2 and
// the SIMD level allows it (pipeline/simd.hpp):
//
//   R = invViewRotation * reflect(normalize(posEye), normalize(normalEye))
//
// The quad form computes it on each quad's four SSE lanes in turn: two normalizations a quad,
// each a square root and a division. Eight lanes to a register halve those instructions. Each
// lane's operations are lane_vec.hpp's normalize, reflect and matrix product in their order,
// with no multiply-add fused, so every lane gets the four-lane (and the one-lane) code's bits.
#pragma once

#include "texel/math.hpp"
#include "texel/pipeline/lane_vec.hpp"

namespace texel::shaders {

// R of each lane of a quad pair into r[q] (lane l of quad q), from each quad's varyings
// across its lanes (QuadFragment::varyingLanes: float k of lane l at [4 k + l]); posEye and
// normalEye: each vec3's first float in the varyings. Returns false, writing nothing, where
// the active SIMD level is below AVX2 (the caller then takes the four-lane functions).
bool reflectedPair(const float* const varyings[2], int posEye, int normalEye, const mat3& invViewRotation,
                   Vec3x4 r[2]);

}  // namespace texel::shaders
