// The quad forms' four-lane arithmetic (texel/pipeline/lane_vec.hpp, quad_lanes.hpp) gives
// each lane exactly what the one-lane glm code gives: the same bits for ordinary, tiny, huge,
// zero and infinite inputs, and a NaN where it gives a NaN. The four-colour packRGBA8 equals
// the one-colour one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "texel/pipeline/framebuffer.hpp"
#include "texel/pipeline/lane_vec.hpp"

namespace texel {
namespace {

// The same bits, except that any NaN matches any NaN: IEEE 754 leaves the sign and payload
// of an arithmetic NaN result open, and the compiler does not keep them (it may swap the
// operands of a commutative + or *, and does so differently under the sanitizers), so only
// NaN-ness is the one-lane code's result to reproduce.
bool same(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }

// Random components, with the special values mixed in.
float component(std::mt19937& rng) {
  static const float kSpecial[] = {0.0f, -0.0f, 1e-40f, 3e38f, -3e38f, std::numeric_limits<float>::infinity(),
                                   std::numeric_limits<float>::quiet_NaN(), 1.0f};
  std::uniform_real_distribution<float> d(-4.0f, 4.0f);
  return rng() % 8 == 0 ? kSpecial[rng() % 8] : d(rng);
}

Vec3x4 lanesOf(const vec3 v[4]) {
  float x[4], y[4], z[4];
  for (int l = 0; l < 4; ++l) x[l] = v[l].x, y[l] = v[l].y, z[l] = v[l].z;
  return {Lanes4::load(x), Lanes4::load(y), Lanes4::load(z)};
}

void expectLanes(const Vec3x4& got, const vec3 want[4], const char* what) {
  for (int l = 0; l < 4; ++l)
    for (int c = 0; c < 3; ++c)
      ASSERT_TRUE(same(got.lane(l)[c], want[l][c])) << what << " lane " << l << " component " << c << ": "
                                                    << got.lane(l)[c] << " vs " << want[l][c];
}
void expectLanes(Lanes4 got, const float want[4], const char* what) {
  for (int l = 0; l < 4; ++l) ASSERT_TRUE(same(got[l], want[l])) << what << " lane " << l << ": " << got[l] << " vs " << want[l];
}

TEST(LaneVec, EachOperationIsGlmsOnEveryLane) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    vec3 a[4], b[4];
    float s[4];
    for (int l = 0; l < 4; ++l) {
      a[l] = vec3(component(rng), component(rng), component(rng));
      b[l] = vec3(component(rng), component(rng), component(rng));
      s[l] = component(rng);
    }
    const Vec3x4 A = lanesOf(a), B = lanesOf(b);
    const Lanes4 S = Lanes4::load(s);
    vec3 want[4];
    float wantF[4];
    for (int l = 0; l < 4; ++l) want[l] = a[l] + b[l];
    expectLanes(A + B, want, "+");
    for (int l = 0; l < 4; ++l) want[l] = a[l] - b[l];
    expectLanes(A - B, want, "-");
    for (int l = 0; l < 4; ++l) want[l] = a[l] * b[l];
    expectLanes(A * B, want, "*");
    for (int l = 0; l < 4; ++l) want[l] = a[l] * s[l];
    expectLanes(A * S, want, "* scalar");
    for (int l = 0; l < 4; ++l) want[l] = a[l] / s[l];
    expectLanes(A / S, want, "/ scalar");
    for (int l = 0; l < 4; ++l) want[l] = -a[l];
    expectLanes(-A, want, "negation");
    for (int l = 0; l < 4; ++l) wantF[l] = dot(a[l], b[l]);
    expectLanes(dot(A, B), wantF, "dot");
    for (int l = 0; l < 4; ++l) wantF[l] = length(a[l]);
    expectLanes(length(A), wantF, "length");
    for (int l = 0; l < 4; ++l) want[l] = normalize(a[l]);
    expectLanes(normalize(A), want, "normalize");
    for (int l = 0; l < 4; ++l) want[l] = reflect(a[l], b[l]);
    expectLanes(reflect(A, B), want, "reflect");
    const mat3 m(a[0], b[1], vec3(s[2], s[3], s[0]));
    for (int l = 0; l < 4; ++l) want[l] = m * a[l];
    expectLanes(m * A, want, "mat3 *");
    for (int l = 0; l < 4; ++l) want[l] = s[l] > 0.0f ? a[l] : b[l];
    expectLanes(select(S > Lanes4::splat(0.0f), A, B), want, "select");
    for (int l = 0; l < 4; ++l) wantF[l] = std::max(s[l], a[l].x);
    expectLanes(raster::maxOf(S, A.x), wantF, "std::max");
    for (int l = 0; l < 4; ++l) wantF[l] = std::min(s[l], a[l].x);
    expectLanes(raster::minOf(S, A.x), wantF, "std::min");
    for (int l = 0; l < 4; ++l) wantF[l] = std::sqrt(s[l]);
    expectLanes(sqrt(S), wantF, "sqrt");
    for (int l = 0; l < 4; ++l) wantF[l] = std::abs(s[l]);
    expectLanes(abs(S), wantF, "abs");
    const Mask4 pos = S > Lanes4::splat(0.0f), big = A.x > Lanes4::splat(1.0f);
    unsigned wantOr = 0, wantNot = 0;
    for (int l = 0; l < 4; ++l) {
      wantOr |= unsigned(s[l] > 0.0f || a[l].x > 1.0f) << l;
      wantNot |= unsigned(!(s[l] > 0.0f)) << l;
    }
    ASSERT_EQ((pos | big).bits(), wantOr);
    ASSERT_EQ((!pos).bits(), wantNot);
  }
}

// std::max(NaN, 0) is NaN and std::max(0, NaN) is 0: maxOf keeps that order, as maxps would not.
TEST(LaneVec, MaxAndMinKeepStdsNanRules) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Lanes4 n = Lanes4::splat(nan), zero = Lanes4::splat(0.0f);
  EXPECT_TRUE(std::isnan(raster::maxOf(n, zero)[0]));
  EXPECT_TRUE(same(raster::maxOf(zero, n)[0], 0.0f));
  EXPECT_TRUE(std::isnan(raster::minOf(n, zero)[0]));
  EXPECT_TRUE(same(raster::minOf(zero, n)[0], 0.0f));
}

TEST(LaneVec, FourColourPackEqualsOneColourPack) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> d(-0.25f, 1.25f);
  for (int trial = 0; trial < 5000; ++trial) {
    vec4 c[4];
    for (vec4& v : c) v = vec4(d(rng), d(rng), d(rng), d(rng));
    if (trial % 7 == 0) c[trial % 4].g = std::numeric_limits<float>::quiet_NaN();
    if (trial % 11 == 0) c[(trial + 1) % 4].b = 0.5f / 255.0f * float(1 + 2 * (trial % 50));  // ties
    uint32_t packed[4];
    packRGBA8(c, packed);
    for (int l = 0; l < 4; ++l) ASSERT_EQ(packed[l], packRGBA8(c[l])) << "trial " << trial << " lane " << l;
  }
}

}  // namespace
}  // namespace texel
