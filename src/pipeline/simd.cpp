#include "texel/pipeline/simd.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <cpuid.h>
#endif

namespace texel::simd {

namespace {

Level detect() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  // AVX-512: F, BW (the 16-bit lerps), VL (256-bit EVEX) and DQ (the pair kernels' 256-bit
  // extracts), which every AVX-512 CPU with BW and VL also has.
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512dq"))
    return Level::AVX512;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return Level::AVX2;
#endif
  return Level::Scalar;
}

Level fromEnvironment(Level best) {
  const char* env = std::getenv("TEXEL_SIMD");
  if (!env || !*env) return best;
  Level wanted = best;
  if (std::strcmp(env, "scalar") == 0) wanted = Level::Scalar;
  else if (std::strcmp(env, "avx2") == 0) wanted = Level::AVX2;
  else if (std::strcmp(env, "avx512") == 0) wanted = Level::AVX512;
  return std::min(wanted, best);
}

bool detectPrefetchW() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (__get_cpuid(0x80000001u, &eax, &ebx, &ecx, &edx)) return (ecx & bit_PRFCHW) != 0;
#endif
  return false;
}

}  // namespace

std::atomic<int> detail::gActive{int(fromEnvironment(supported()))};
const bool detail::gPrefetchW = detectPrefetchW();
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
const bool detail::gFma = (__builtin_cpu_init(), __builtin_cpu_supports("fma"));
#else
const bool detail::gFma = false;
#endif

Level supported() {
  static const Level level = detect();
  return level;
}

Level setLevel(Level level) {
  const Level l = std::min(level, supported());
  detail::gActive.store(int(l), std::memory_order_relaxed);
  return l;
}

const char* name(Level level) {
  switch (level) {
    case Level::Scalar: return "scalar";
    case Level::AVX2: return "avx2";
    case Level::AVX512: return "avx512";
  }
  return "scalar";
}

}  // namespace texel::simd
