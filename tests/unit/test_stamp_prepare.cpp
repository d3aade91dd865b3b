// Two quads prepared at once (texel/pipeline/stamp_prepare.hpp): where two quads side by side
// lie wholly inside a triangle and the tile, the walk hands them over together as a 4x2 stamp
// (prepareStamp); the small triangles' quads are taken two at a time (prepareQuadPair). Both
// interpolate and depth-test the two quads on eight AVX2 lanes, and their contract is identity
// with two prepareQuad calls, so every float is compared by its bits:
//   - the walk: with a stamp callback it visits the very quads, masks and order it visits
//     without one, each stamp two quads wholly covered;
//   - prepareStamp and prepareQuadPair on AVX2 against the scalar level's two prepareQuad
//     calls, and prepareRun (four quads side by side, AVX-512) against four: depth, 1/w,
//     every varying of each qualifier (smooth with both perspective hints, noperspective,
//     flat), the lanes that pass each of the eight depth functions (ties included), partly
//     covered quads, the pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <tuple>
#include <vector>

#include "simd_levels.hpp"
#include "texel/pipeline/rasterizer.hpp"

namespace texel::raster {
namespace {

using test::LevelGuard;


// Varyings of every qualifier, read across the lanes only, so that stamps take the AVX2 path.
struct StampShader {
  struct Uniforms {};
  struct Varyings {
    float smoothA, smoothB, noPerspective, flat, smoothC;
  };
  static constexpr Qualifiers<Varyings> qualifiers = {Qualifier::Smooth, Qualifier::Smooth, Qualifier::NoPerspective,
                                                      Qualifier::Flat, Qualifier::Smooth};
  static constexpr bool varyingsAcrossLanes = true;
  static vec4 fragment(const Uniforms&, Fragment<Varyings>&) { return vec4(1.0f); }
  static void fragmentQuad(const Uniforms&, QuadFragment<Varyings>&, vec4[4]) {}
};
constexpr int kN = 5;
using Prepared = PreparedQuad<StampShader, kN>;

// The buffers: an odd width (the last column's quads have a lane past the row, and on the top
// row past the buffer's end: never read) and an odd height (the last row has no quad row above).
constexpr int kW = 161, kH = 97;

struct Vertex {
  setup::WindowVertex window;
  float varyings[kN];
};

// A random triangle over and around the buffer, from a few pixels to past the guard band's
// edge functions (below2p51 false), with a depth slope and 1/w that differs per vertex.
bool randomTriangle(std::mt19937& rng, Vertex v[3], setup::Triangle<kN>& t) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float sizes[] = {6.0f, 30.0f, 90.0f, 300.0f, 4.0e5f};
  const float size = sizes[rng() % 5];
  const float cx = float(kW) * u(rng), cy = float(kH) * u(rng);
  const float z = -0.1f + 1.2f * u(rng), slope = 0.4f * (u(rng) - 0.5f);
  for (int i = 0; i < 3; ++i) {
    for (float& f : v[i].varyings) f = 8.0f * (u(rng) - 0.5f);
    v[i].window = {cx + size * (u(rng) - 0.5f), cy + size * (u(rng) - 0.5f), z + slope * float(i),
                   0.05f + 2.0f * u(rng), v[i].varyings};
  }
  return setup::triangle<kN>(v[0].window, v[1].window, v[2].window, v[2].varyings, CullFace::None, FrontFace::CCW, 0,
                             0, kW, kH, t) == setup::Result::Kept;
}

// The tiles the tests walk: whole, inside the buffer, and at its top row.
constexpr TileRect kTiles[] = {{0, 0, kW, kH}, {32, 16, 96, 80}, {64, 64, 128, kH}};

TEST(StampPrepare, TheWalkVisitsTheSameQuadsWithStamps) {
  std::mt19937 rng(11);
  int stamps = 0;
  for (int n = 0; n < 300; ++n) {
    Vertex v[3];
    setup::Triangle<kN> t;
    if (!randomTriangle(rng, v, t)) continue;
    const EdgeSteps steps = EdgeSteps::of(t);
    const LaneCoverage coverage(t, steps);
    for (const TileRect& r : kTiles) {
      std::vector<std::tuple<int, int, unsigned, int64_t, int64_t, int64_t>> alone, stamped;
      forEachCoveredQuad(t, steps, r, [&](int qx, int qy, const int64_t e[3], unsigned mask) {
        alone.emplace_back(qx, qy, mask, e[0], e[1], e[2]);
      });
      forEachCoveredQuad(
          t, steps, r,
          [&](int qx, int qy, const int64_t e[3], unsigned mask) {
            stamped.emplace_back(qx, qy, mask, e[0], e[1], e[2]);
          },
          [&](int qx, int qy, const int64_t e[3]) {
            if ((qx / 2) % 3 == 0) return false;  // some declined: those quads come one by one
            int64_t next[3];
            for (int i = 0; i < 3; ++i) next[i] = e[i] + 2 * steps.stepX[i];
            // Both wholly covered, both inside the tile.
            EXPECT_EQ(coverage.of(e) & lanesInside(r, qx, qy), 0xfu) << qx << "," << qy;
            EXPECT_EQ(coverage.of(next) & lanesInside(r, qx + 2, qy), 0xfu) << qx + 2 << "," << qy;
            stamped.emplace_back(qx, qy, 0xfu, e[0], e[1], e[2]);
            stamped.emplace_back(qx + 2, qy, 0xfu, next[0], next[1], next[2]);
            ++stamps;
            return true;
          });
      ASSERT_EQ(alone, stamped) << "triangle " << n << ", tile " << r.x0 << "," << r.y0;
    }
  }
  EXPECT_GT(stamps, 1000);  // the large triangles are mostly stamps
}

bool sameBits(const void* a, const void* b, size_t bytes) { return std::memcmp(a, b, bytes) == 0; }

// A prepared quad's fields that the shader and writeQuad read.
void expectSame(const Prepared& a, const Prepared& b, const char* what) {
  EXPECT_EQ(a.qx, b.qx) << what;
  EXPECT_EQ(a.qy, b.qy) << what;
  EXPECT_EQ(a.live, b.live) << what << " at " << a.qx << "," << a.qy;
  EXPECT_TRUE(sameBits(a.z, b.z, sizeof a.z)) << what << ": depth at " << a.qx << "," << a.qy;
  EXPECT_TRUE(sameBits(a.oneOverW, b.oneOverW, sizeof a.oneOverW)) << what << ": 1/w at " << a.qx << "," << a.qy;
  for (int k = 0; k < kN; ++k)
    EXPECT_TRUE(sameBits(&a.varyingLanes[k], &b.varyingLanes[k], sizeof a.varyingLanes[k]))
        << what << ": varying " << k << " at " << a.qx << "," << a.qy;
  EXPECT_EQ(a.px.depth[0], b.px.depth[0]) << what;
  EXPECT_EQ(a.px.depth[1], b.px.depth[1]) << what;
  EXPECT_EQ(a.px.color[0], b.px.color[0]) << what;
  EXPECT_EQ(a.px.color[1], b.px.color[1]) << what;
}

// The draw state of case n: each depth function with and without the test, both hints.
DrawState stateOf(int n) {
  DrawState st;
  st.depth.test = n % 9 != 0;
  st.depth.func = DepthFunc((n / 2) % 8);  // each with and without ties (tieDepths)
  st.perspective = (n / 16) % 2 ? PerspectiveHint::Fastest : PerspectiveHint::Nicest;
  return st;
}

// Stored depths: random, and for every other case the triangle's own depths on two thirds of
// its quads (written by a first walk), so that GL_EQUAL, GL_LEQUAL and GL_GEQUAL meet ties.
void storeDepths(std::mt19937& rng, int n, const setup::Triangle<kN>& t, const TileRect& r,
                 const PixelTarget& target, std::vector<float>& depth) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (float& d : depth) d = u(rng);
  if (n % 2) return;
  const LanePlanes<kN> planes = LanePlanes<kN>::of<StampShader>(t);
  const EdgeSteps steps = EdgeSteps::of(t);
  DrawState always;
  forEachCoveredQuad(t, steps, r, [&](int qx, int qy, const int64_t e[3], unsigned mask) {
    Prepared p;
    if (prepareQuad<StampShader, kN>(planes, always, target, qx, qy, e, steps, mask, p) && (qx / 2 + qy) % 3)
      writeLanes(p.px.depth, p.z, mask);
  });
}

struct Buffers {
  std::vector<float> depth = std::vector<float>(size_t(kW) * kH);
  std::vector<uint32_t> color = std::vector<uint32_t>(size_t(kW) * kH);
  PixelTarget target{color.data(), depth.data(), size_t(kW), 0, 0, kH - 1};
};

// Case n: a random triangle (its vertices kept: the flat varyings are read from the last), the
// draw state and tile of stateOf and kTiles, the stored depths of storeDepths, the planes and
// steps. False where the triangle has no area.
struct Case {
  Vertex v[3];
  setup::Triangle<kN> t;
  DrawState st;
  TileRect r;
  LanePlanes<kN> planes;
  EdgeSteps steps;

  bool make(std::mt19937& rng, int n, Buffers& b) {
    if (!randomTriangle(rng, v, t)) return false;
    st = stateOf(n);
    r = kTiles[size_t(n) % 3];
    storeDepths(rng, n, t, r, b.target, b.depth);
    planes = LanePlanes<kN>::of<StampShader>(t);
    steps = EdgeSteps::of(t);
    return true;
  }
};

TEST(StampPrepare, StampsAreTwoPreparedQuadsForEveryDepthFunctionAndHint) {
  if (simd::supported() < simd::Level::AVX2) GTEST_SKIP() << "no AVX2 on this CPU";
  LevelGuard guard;
  std::mt19937 rng(5);
  Buffers b;
  int stamps = 0, partial = 0;
  for (int n = 0; n < 160; ++n) {
    Case c;
    if (!c.make(rng, n, b)) continue;
    const auto& [planes, steps, st] = std::tie(c.planes, c.steps, c.st);
    forEachCoveredQuad(
        c.t, steps, c.r, [](int, int, const int64_t*, unsigned) {},
        [&](int qx, int qy, const int64_t e[3]) {
          Prepared stamp[2], quads[2];
          simd::setLevel(simd::Level::AVX2);
          const unsigned ready = prepareStamp<StampShader, kN>(planes, st, b.target, qx, qy, e, steps, stamp);
          simd::setLevel(simd::Level::Scalar);  // two prepareQuad calls
          const unsigned expected = prepareStamp<StampShader, kN>(planes, st, b.target, qx, qy, e, steps, quads);
          EXPECT_EQ(ready, expected) << "at " << qx << "," << qy;
          for (int q = 0; q < 2; ++q)
            if (expected & (1u << q)) expectSame(stamp[q], quads[q], q ? "quad 1" : "quad 0");
          ++stamps;
          if (stamp[0].live != 0xfu || stamp[1].live != 0xfu) ++partial;
          return true;
        });
  }
  EXPECT_GT(stamps, 1000);
  EXPECT_GT(partial, 100);  // the depth test left some quads partly (or not) live
}

TEST(StampPrepare, RunsAreFourPreparedQuadsForEveryDepthFunctionAndHint) {
  if (simd::supported() < simd::Level::AVX512) GTEST_SKIP() << "no AVX-512 on this CPU";
  LevelGuard guard;
  std::mt19937 rng(7);
  Buffers b;
  int runs = 0, partial = 0;
  for (int n = 0; n < 160; ++n) {
    Case c;
    if (!c.make(rng, n, b)) continue;
    const auto& [planes, steps, st] = std::tie(c.planes, c.steps, c.st);
    simd::setLevel(simd::Level::AVX512);
    if (!preparesRuns<StampShader>(steps)) continue;  // beyond 2^51: stamps and quads only
    const LaneCoverage coverage(c.t, steps);
    forEachCoveredQuad(
        c.t, steps, c.r, [](int, int, const int64_t*, unsigned) {},
        [&](int qx, int qy, const int64_t e[3]) {
          // A run where the stamp after this one is wholly covered and inside the tile too.
          int64_t at[4][3];
          bool whole = true;
          for (int j = 0; j < 4; ++j) {
            for (int i = 0; i < 3; ++i) at[j][i] = e[i] + 2 * j * steps.stepX[i];
            whole = whole && (coverage.of(at[j]) & lanesInside(c.r, qx + 2 * j, qy)) == 0xfu;
          }
          if (!whole) return false;
          Prepared run[4], quads[4];
          const unsigned ready = prepareRun<StampShader, kN>(planes, st, b.target, qx, qy, e, steps, run);
          unsigned expected = 0;
          for (int j = 0; j < 4; ++j)
            if (prepareQuad<StampShader, kN>(planes, st, b.target, qx + 2 * j, qy, at[j], steps, 0xfu, quads[j]))
              expected |= 1u << j;
          EXPECT_EQ(ready, expected) << "at " << qx << "," << qy;
          const char* names[] = {"quad 0", "quad 1", "quad 2", "quad 3"};
          for (int j = 0; j < 4; ++j) {
            if (expected & (1u << j)) expectSame(run[j], quads[j], names[j]);
            if (run[j].live != 0xfu) ++partial;
          }
          ++runs;
          return false;  // the walk goes on quad by quad: the next stamp may start a run too
        });
  }
  EXPECT_GT(runs, 1000);
  EXPECT_GT(partial, 100);  // the depth test left some quads partly (or not) live
}

// Every covered quad of a triangle over the tile, in the walk's order.
std::vector<CoveredQuad> coveredQuads(const setup::Triangle<kN>& t, const EdgeSteps& steps, const TileRect& r) {
  std::vector<CoveredQuad> out;
  forEachCoveredQuad(t, steps, r, [&](int qx, int qy, const int64_t e[3], unsigned mask) {
    out.push_back({qx, qy, {e[0], e[1], e[2]}, mask});
  });
  return out;
}

TEST(StampPrepare, PairsOfQuadsAreTwoPreparedQuads) {
  if (simd::supported() < simd::Level::AVX2) GTEST_SKIP() << "no AVX2 on this CPU";
  LevelGuard guard;
  std::mt19937 rng(9);
  Buffers b;
  int pairs = 0, partial = 0;
  for (int n = 0; n < 240; ++n) {
    Case c;
    if (!c.make(rng, n, b)) continue;
    const auto& [planes, steps, st] = std::tie(c.planes, c.steps, c.st);
    // The covered quads two at a time, as rasterizeTriangle takes a small triangle's.
    const std::vector<CoveredQuad> quads = coveredQuads(c.t, steps, c.r);
    for (size_t k = 0; k + 1 < quads.size(); k += 2, ++pairs) {
      Prepared pair[2], twoQuads[2];
      simd::setLevel(simd::Level::AVX2);
      const unsigned ready = prepareQuadPair<StampShader, kN>(planes, steps, st, b.target, &quads[k], pair);
      simd::setLevel(simd::Level::Scalar);  // two prepareQuad calls
      const unsigned expected = prepareQuadPair<StampShader, kN>(planes, steps, st, b.target, &quads[k], twoQuads);
      EXPECT_EQ(ready, expected) << "at " << quads[k].qx << "," << quads[k].qy;
      for (int q = 0; q < 2; ++q) {
        if (expected & (1u << q)) expectSame(pair[q], twoQuads[q], q ? "quad 1" : "quad 0");
        if (quads[k + size_t(q)].mask != 0xfu) ++partial;
      }
    }
  }
  EXPECT_GT(pairs, 2000);
  EXPECT_GT(partial, 500);
}

}  // namespace
}  // namespace texel::raster
