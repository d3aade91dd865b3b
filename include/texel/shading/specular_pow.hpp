// texel/shading/specular_pow.hpp — x^e for the lighting's exponents: the specular shininess
// (the slides' max(R.V, 0)^n, Blinn's max(N.H, 0)^n) and a spot light's falloff exponent.
//
// GLSL leaves pow's precision to the implementation: it is "inherited from exp2(y * log2(x))"
// (GLSL 4.60 §4.7.1), and llvmpipe evaluates it that way, by polynomials. texel takes a whole
// exponent 1 <= e <= 4096 by binary exponentiation: the squares x, x^2, x^4, ... multiplied
// together for e's set bits, lowest first, x^48 = x^16 * x^32. Every product rounds once, so
// the result is within about (e - 1) * 2^-24 of x^e, relative (x^48: 2.8e-6, a hundredth of
// an 8-bit step even on a full-white highlight); any other e takes std::pow. On a quad's four
// lanes (Lanes4) the same multiplications run in the same order, so every lane gets exactly
// the one-lane result — and one quad's powers cost seven multiplications instead of four
// calls of powf.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "texel/pipeline/quad_lanes.hpp"

namespace texel {

// Whether specularPow multiplies for e (a whole number in [1, 4096]).
inline bool isWholePowExponent(float e) { return e >= 1.0f && e <= 4096.0f && e == float(int(e)); }

// x[i]^e of each value, for a whole e >= 1, by binary exponentiation (T: float or Lanes4): the
// values' chains of squares and products side by side, each the same multiplications as one
// value's alone.
template <class T, size_t N>
std::array<T, N> powWhole(const std::array<T, N>& x, unsigned e) {
  std::array<T, N> square = x, result = x;
  bool started = false;
  for (;;) {
    if (e & 1u) {
      for (size_t i = 0; i < N; ++i) result[i] = started ? result[i] * square[i] : square[i];
      started = true;
    }
    e >>= 1;
    if (e == 0) return result;
    for (size_t i = 0; i < N; ++i) square[i] = square[i] * square[i];
  }
}
template <class T>
T powWhole(T x, unsigned e) {
  return powWhole(std::array<T, 1>{x}, e)[0];
}

inline float specularPow(float x, float e) {
  return isWholePowExponent(e) ? powWhole(x, unsigned(e)) : std::pow(x, e);
}

// specularPow on the lanes in `lanes` (bit l for lane l); the others are 0.
inline raster::Lanes4 specularPow(raster::Lanes4 x, float e, unsigned lanes) {
  if (isWholePowExponent(e)) return powWhole(x, unsigned(e));
  float out[4] = {0, 0, 0, 0};
  for (int l = 0; l < 4; ++l)
    if (lanes & (1u << l)) out[l] = std::pow(x[l], e);
  return raster::Lanes4::load(out);
}
// The same for a pair's two quads (x[q], lanes bits 4q .. 4q + 3), their multiplications side by side.
inline std::array<raster::Lanes4, 2> specularPow(const std::array<raster::Lanes4, 2>& x, float e, unsigned lanes) {
  if (isWholePowExponent(e)) return powWhole(x, unsigned(e));
  return {specularPow(x[0], e, lanes & 0xfu), specularPow(x[1], e, lanes >> 4 & 0xfu)};
}

}  // namespace texel
