// Shared helper of the unit tests that run a path on each SIMD level (pipeline/simd.hpp):
// the levels this CPU supports, and a guard that restores the level a test started with.
#pragma once

#include <vector>

#include "texel/pipeline/simd.hpp"

namespace texel::test {

struct LevelGuard {  // restores the SIMD level the test started with
  simd::Level saved = simd::active();
  ~LevelGuard() { simd::setLevel(saved); }
};

// Scalar, AVX2 and AVX-512, as far as the CPU has them.
inline std::vector<simd::Level> simdLevels() {
  std::vector<simd::Level> all;
  for (simd::Level l : {simd::Level::Scalar, simd::Level::AVX2, simd::Level::AVX512})
    if (int(l) <= int(simd::supported())) all.push_back(l);
  return all;
}

}  // namespace texel::test
