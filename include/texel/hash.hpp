// texel/hash.hpp — the integer hash behind every procedural random choice (particles'
// velocities, terrain offsets, noise lattices): the same bits on every machine and in any
// order, unlike <random>'s distributions. lowbias32 is C. Wellons' 32-bit finaliser.
#pragma once

#include <cstdint>

namespace texel {

inline uint32_t lowbias32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7FEB352Du;
  x ^= x >> 15;
  x *= 0x846CA68Bu;
  x ^= x >> 16;
  return x;
}

// A uniform number in [0, 1) from a hash's top 24 bits.
inline float hashToUnit(uint32_t h) { return float(h >> 8) * (1.0f / 16777216.0f); }

}  // namespace texel
