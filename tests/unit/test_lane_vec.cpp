// The quad forms' four-lane arithmetic (texel/pipeline/lane_vec.hpp, quad_lanes.hpp) gives
// each lane exactly what the one-lane glm code gives: the same bits for ordinary, tiny, huge,
// zero and infinite inputs, and a NaN where it gives a NaN. The four-colour packRGBA8 equals
// the one-colour one. The edge functions' conversion to floats two lanes at a time
// (Lanes4::fromInt64Below2p51) gives cvtsi2ss's floats, and the rasterizer takes it only
// where it may.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "texel/pipeline/framebuffer.hpp"
#include "texel/pipeline/lane_vec.hpp"
#include "texel/pipeline/rasterizer.hpp"
#include "texel/pipeline/setup.hpp"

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

// Every int64 in [-2^51, 2^51) converts to the float that float(int64_t) gives: the values
// that round (more than 24 significant bits, ties included) and the range's ends.
TEST(LaneVec, EdgeValuesConvertAsCvtsi2ss) {
  const int64_t limit = int64_t(1) << 51;
  std::vector<int64_t> values = {0, 1, -1, limit - 1, -limit, -limit + 1, (int64_t(1) << 24) + 1,
                                 (int64_t(1) << 25) + 1, (int64_t(1) << 25) + 3,  // ties to even, both ways
                                 -((int64_t(1) << 25) + 1), (int64_t(1) << 50) + 12345, 16777217, -16777217};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 4000; ++i) {
    const int bits = int(rng() % 52);  // magnitudes of every size up to 2^51
    const int64_t v = int64_t(rng() & ((uint64_t(1) << bits) - 1));
    values.push_back(rng() & 1 ? v : -v);
  }
  for (size_t i = 0; i + 4 <= values.size(); i += 2) {
    const int64_t base = values[i] / 2;  // base + offset stays in range
    alignas(16) int64_t offset[4];
    int64_t sums[4];
    for (int l = 0; l < 4; ++l) {
      sums[l] = values[i + size_t(l)];
      offset[l] = sums[l] - base;
    }
    const raster::Lanes4 got = raster::Lanes4::fromInt64Below2p51(base, offset);
    for (int l = 0; l < 4; ++l)
      ASSERT_EQ(std::bit_cast<uint32_t>(got[l]), std::bit_cast<uint32_t>(float(sums[l]))) << sums[l];
  }
}

// EdgeSteps says which triangles' edge functions fromInt64Below2p51 may take, and QuadDepth
// gives the same barycentrics and depth either way.
TEST(LaneVec, QuadDepthTakesTheFastConversionWhereItMay) {
  auto triangleOf = [](float x0, float y0, float x1, float y1, float x2, float y2) {
    setup::Triangle<0> t;
    const float* none = nullptr;
    const auto r = setup::triangle<0>({x0, y0, 0.25f, 1, none}, {x1, y1, 0.5f, 1, none}, {x2, y2, 0.75f, 1, none},
                                      none, CullFace::None, FrontFace::CCW, 0, 0, 1024, 1024, t);
    EXPECT_EQ(r, setup::Result::Kept);
    return t;
  };
  const setup::Triangle<0> small = triangleOf(3.3f, 5.1f, 900.7f, 40.2f, 300.9f, 1000.4f);
  EXPECT_TRUE(raster::EdgeSteps::of(small).below2p51);
  // A triangle reaching far into the guard band (about 2^24 pixels): its edge functions over
  // the framebuffer pass 2^51.
  const setup::Triangle<0> huge = triangleOf(-16.0e6f, -16.0e6f, 16.0e6f, -16.0e6f, 0.0f, 16.0e6f);
  EXPECT_FALSE(raster::EdgeSteps::of(huge).below2p51);
  // QuadDepth reads the depth plane and 1 / area of LanePlanes.
  raster::LanePlanes<0> planes{};
  planes.invArea = raster::Lanes4::splat(small.invArea);
  planes.z0 = raster::Lanes4::splat(small.z0);
  planes.dz1 = raster::Lanes4::splat(small.dz1);
  planes.dz2 = raster::Lanes4::splat(small.dz2);
  const raster::EdgeSteps fast = raster::EdgeSteps::of(small);
  raster::EdgeSteps exact = fast;
  exact.below2p51 = false;
  for (int qy = 0; qy < 1024; qy += 34)
    for (int qx = 0; qx < 1024; qx += 30) {
      int64_t e[3];
      raster::edgesAt(small, qx, qy, e);
      const raster::QuadDepth got = raster::QuadDepth::of(planes, e, fast);
      const raster::QuadDepth want = raster::QuadDepth::of(planes, e, exact);
      for (int l = 0; l < 4; ++l) {
        ASSERT_EQ(std::bit_cast<uint32_t>(got.l1[l]), std::bit_cast<uint32_t>(want.l1[l]));
        ASSERT_EQ(std::bit_cast<uint32_t>(got.l2[l]), std::bit_cast<uint32_t>(want.l2[l]));
        ASSERT_EQ(std::bit_cast<uint32_t>(got.z[l]), std::bit_cast<uint32_t>(want.z[l]));
      }
    }
}

}  // namespace
}  // namespace texel
