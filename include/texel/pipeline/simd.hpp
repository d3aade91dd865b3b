// texel/pipeline/simd.hpp — which instruction set the hot kernels run on, chosen at run time.
//
// The library is compiled for the baseline x86-64 (or any other) target; the kernels that
// have AVX2 or AVX-512 versions carry them as functions compiled with
// __attribute__((target(...))) and are picked by the CPU's features (__builtin_cpu_supports).
// Every version performs the same IEEE operations in the same order (no FMA contraction), so
// the pictures are bit-identical whichever runs; the scalar one is the readable reference.
//
// TEXEL_SIMD=scalar|avx2|avx512 in the environment forces a level (capped by the CPU);
// setLevel() does the same from code (tests).
#pragma once

#include <atomic>
#include <cmath>

namespace texel::simd {

enum class Level { Scalar = 0, AVX2 = 1, AVX512 = 2 };

namespace detail {
extern std::atomic<int> gActive;  // set from TEXEL_SIMD and the CPU before main, by setLevel after
extern const bool gPrefetchW;     // prefetchW(): set from the CPU before main
extern const bool gFma;           // whether the CPU has FMA3: set before main
}

// The best level this CPU runs (Scalar off x86-64).
Level supported();
// The level the kernels use now: TEXEL_SIMD if set, else supported().
inline Level active() { return Level(detail::gActive.load(std::memory_order_relaxed)); }
// Forces a level (capped by supported()); returns the level now active.
Level setLevel(Level level);
const char* name(Level level);

// Whether the CPU has PREFETCHW (CPUID 8000_0001h, ECX bit 8: every AMD64 CPU of AMD's, Intel's
// since Broadwell), which asks for a cache line to be written: the line is fetched for
// ownership, with the other cores' copies dropped, rather than shared as a read's is.
inline bool prefetchW() { return detail::gPrefetchW; }

// a * b + c rounded once, as std::fma: by the FMA3 instruction where the CPU has one (the
// library is built for the baseline x86-64, where std::fma is a call into libm), the same
// bits either way.
inline float fusedMulAdd(float a, float b, float c) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (detail::gFma) {
    asm("vfmadd213ss %2, %1, %0" : "+x"(a) : "x"(b), "x"(c));  // a = b a + c
    return a;
  }
#endif
  return std::fma(a, b, c);
}

}  // namespace texel::simd
