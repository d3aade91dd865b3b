// specularPow (shading/specular_pow.hpp): which exponents are multiplied out, exact powers,
// the stated error bound of binary exponentiation against a double-precision pow, the
// fallback to std::pow, and the four-lane form giving every lane the one-lane bits.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <random>

#include "texel/shading/specular_pow.hpp"

using namespace texel;

namespace {

TEST(SpecularPow, WholeExponentsAreMultipliedOthersAreNot) {
  for (float e : {1.0f, 2.0f, 5.0f, 48.0f, 128.0f, 4096.0f}) EXPECT_TRUE(isWholePowExponent(e)) << e;
  for (float e : {0.0f, 0.5f, 47.5f, -2.0f, 4097.0f, 1e30f, NAN, INFINITY}) EXPECT_FALSE(isWholePowExponent(e)) << e;
}

TEST(SpecularPow, ExactWherePowersAreExact) {
  EXPECT_EQ(specularPow(0.5f, 48.0f), std::ldexp(1.0f, -48));
  EXPECT_EQ(specularPow(2.0f, 10.0f), 1024.0f);
  EXPECT_EQ(specularPow(-2.0f, 3.0f), -8.0f) << "odd whole exponent keeps the sign, as pow";
  EXPECT_EQ(specularPow(-2.0f, 4.0f), 16.0f);
  EXPECT_EQ(specularPow(1.0f, 4096.0f), 1.0f);
  EXPECT_EQ(specularPow(0.0f, 48.0f), 0.0f);
  EXPECT_EQ(specularPow(0.75f, 1.0f), 0.75f);
  EXPECT_TRUE(std::isnan(specularPow(NAN, 48.0f)));
}

TEST(SpecularPow, OtherExponentsAreStdPow) {
  for (float x : {0.0f, 0.3f, 0.9f, 1.0f})
    for (float e : {0.0f, 0.5f, 47.5f, -2.0f, 5000.0f})
      EXPECT_EQ(std::bit_cast<uint32_t>(specularPow(x, e)), std::bit_cast<uint32_t>(std::pow(x, e))) << x << "^" << e;
}

// Binary exponentiation rounds once per product, and the relative errors add up along the
// chain to (e - 1) u to first order (u = 2^-24; a squaring doubles its input's error): the
// bound checked is (e - 1) u (1 + 1e-3), the second-order terms being far below the 1e-3
// (they are at most ((e - 1) u)^2 ~ 6e-8 relative at e = 4096). Results are kept in float's
// normal range, where the bound holds.
TEST(SpecularPow, WithinTheStatedBoundOfTheExactPower) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const double u = std::ldexp(1.0, -24);
  for (unsigned e : {2u, 3u, 7u, 16u, 32u, 48u, 100u, 127u, 128u, 1000u, 4095u, 4096u}) {
    double worst = 0.0;
    for (int i = 0; i < 4000; ++i) {
      // x^e >= 2^-100: x >= 2^(-100 / e), drawn across [that, 1].
      const float lo = float(std::exp2(-100.0 / e)), x = lo + (1.0f - lo) * unit(rng);
      const double exact = std::pow(double(x), double(e));
      worst = std::max(worst, std::abs(double(specularPow(x, float(e))) - exact) / exact);
    }
    EXPECT_LE(worst, double(e - 1) * u * (1.0 + 1e-3)) << "e = " << e;
  }
}

TEST(SpecularPow, FourLanesGiveTheOneLaneBits) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float e : {1.0f, 5.0f, 48.0f, 4096.0f, 47.5f, 0.0f}) {
    for (int i = 0; i < 500; ++i) {
      const float x[4] = {unit(rng), unit(rng), 0.0f, 1.0f - unit(rng) * 1e-3f};
      const unsigned lanes = unsigned(i) & 0xfu;
      float out[4];
      specularPow(raster::Lanes4::load(x), e, lanes).store(out);
      for (int l = 0; l < 4; ++l) {
        if (!isWholePowExponent(e) && !(lanes & (1u << l))) {
          EXPECT_EQ(out[l], 0.0f) << "a lane not asked for is 0";
          continue;
        }
        ASSERT_EQ(std::bit_cast<uint32_t>(out[l]), std::bit_cast<uint32_t>(specularPow(x[l], e)))
            << x[l] << "^" << e << " lane " << l;
      }
    }
  }
}

// A pair's two quads at once (their chains side by side): each lane the one-lane bits, the
// lanes not asked for 0 where std::pow is taken.
TEST(SpecularPow, TwoQuadsGiveTheOneLaneBits) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float e : {1.0f, 2.0f, 7.0f, 48.0f, 4096.0f, 47.5f, 0.0f}) {
    for (int i = 0; i < 500; ++i) {
      const float x[8] = {unit(rng), 0.0f, 1.0f, unit(rng), unit(rng), unit(rng) * 1e-3f, 1.0f - unit(rng) * 1e-3f,
                          unit(rng)};
      const unsigned lanes = unsigned(i * 37) & 0xffu;
      float out[8];
      const std::array<raster::Lanes4, 2> pair =
          specularPow(std::array<raster::Lanes4, 2>{raster::Lanes4::load(x), raster::Lanes4::load(x + 4)}, e, lanes);
      pair[0].store(out);
      pair[1].store(out + 4);
      for (int l = 0; l < 8; ++l) {
        const float want = !isWholePowExponent(e) && !(lanes & (1u << l)) ? 0.0f : specularPow(x[l], e);
        ASSERT_EQ(std::bit_cast<uint32_t>(out[l]), std::bit_cast<uint32_t>(want)) << x[l] << "^" << e << " lane " << l;
      }
    }
  }
}

}  // namespace
