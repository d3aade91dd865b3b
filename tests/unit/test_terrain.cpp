// The ground grid and the slides' fractal terrain (geometry/terrain.hpp): counts, layout,
// texture coordinates, winding, determinism, the midpoint-displacement corners, the
// analytic height bound, and the normals.
#include <gtest/gtest.h>

#include <cmath>

#include "texel/error.hpp"
#include "texel/geometry/terrain.hpp"

using namespace texel;

namespace {

// Every triangle counter-clockwise seen from +y: its geometric normal points up.
void expectUpwardTriangles(const Mesh& m) {
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    ASSERT_GT(cross(b - a, c - a).y, 0.0f) << "triangle " << t / 3;
  }
}

float maxAbsY(const Mesh& m) {
  float y = 0;
  for (const vec3& p : m.positions) y = std::max(y, std::abs(p.y));
  return y;
}

}  // namespace

TEST(GroundGrid, LayoutCountsAndTexcoords) {
  const Mesh g = makeGroundGrid(4.0f, 8);
  EXPECT_EQ(g.vertexCount(), 81u);
  EXPECT_EQ(g.triangleCount(), 128u);
  ASSERT_EQ(g.normals.size(), 81u);
  ASSERT_EQ(g.texcoords.size(), 81u);
  ASSERT_EQ(g.tangents.size(), 81u);
  for (size_t k = 0; k < g.positions.size(); ++k) {
    const vec3 p = g.positions[k];
    EXPECT_EQ(p.y, 0.0f);
    EXPECT_EQ(g.normals[k], vec3(0, 1, 0));
    EXPECT_EQ(g.tangents[k], vec4(1, 0, 0, 1));
    EXPECT_NEAR(g.texcoords[k].x, p.x / 4.0f + 0.5f, 1e-6f);
    EXPECT_NEAR(g.texcoords[k].y, 0.5f - p.z / 4.0f, 1e-6f);
  }
  // Vertex (i, j) = index j (n + 1) + i: row 0 at z = +size/2, column 0 at x = -size/2.
  EXPECT_EQ(g.positions[0], vec3(-2, 0, 2));
  EXPECT_EQ(g.positions[8], vec3(2, 0, 2));
  EXPECT_EQ(g.positions[80], vec3(2, 0, -2));
  expectUpwardTriangles(g);
  EXPECT_THROW(makeGroundGrid(4.0f, 0), Error);
  EXPECT_THROW(makeGroundGrid(0.0f, 4), Error);
}

TEST(FractalTerrain, CountsAndExtent) {
  TerrainParams p;
  p.detail = 5;
  p.size = 6.0f;
  const Mesh m = makeFractalTerrain(p);
  EXPECT_EQ(m.vertexCount(), 33u * 33u);
  EXPECT_EQ(m.triangleCount(), 2u * 32u * 32u);
  const Bounds b = bounds(m);
  EXPECT_FLOAT_EQ(b.min.x, -3.0f);
  EXPECT_FLOAT_EQ(b.max.x, 3.0f);
  EXPECT_FLOAT_EQ(b.min.z, -3.0f);
  EXPECT_FLOAT_EQ(b.max.z, 3.0f);
  for (size_t k = 0; k < m.positions.size(); ++k) {
    EXPECT_NEAR(m.texcoords[k].x, m.positions[k].x / 6.0f + 0.5f, 1e-6f);
    EXPECT_NEAR(m.texcoords[k].y, 0.5f - m.positions[k].z / 6.0f, 1e-6f);
  }
  expectUpwardTriangles(m);
}

TEST(FractalTerrain, DeterministicPerSeed) {
  for (auto method : {TerrainParams::Method::MidpointDisplacement, TerrainParams::Method::FBm}) {
    TerrainParams p;
    p.detail = 6;
    p.method = method;
    p.seed = 7;
    const Mesh a = makeFractalTerrain(p), b = makeFractalTerrain(p);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    p.seed = 8;
    const Mesh c = makeFractalTerrain(p);
    int differ = 0;
    for (size_t k = 0; k < a.positions.size(); ++k) differ += a.positions[k].y != c.positions[k].y;
    EXPECT_GT(differ, int(a.positions.size()) / 2);
  }
}

// Midpoint displacement starts from the four corners at height 0, and nothing later moves them.
TEST(FractalTerrain, MidpointCornersAsInitialised) {
  TerrainParams p;
  p.detail = 6;
  const int row = 65;
  for (unsigned seed : {1u, 2u, 99u}) {
    p.seed = seed;
    const Mesh m = makeFractalTerrain(p);
    for (int k : {0, row - 1, row * (row - 1), row * row - 1}) EXPECT_EQ(m.positions[size_t(k)].y, 0.0f) << k;
    EXPECT_GT(maxAbsY(m), 0.0f);
  }
}

// |y| <= height * sum of the amplitudes (roughness^l over the levels), for both methods and
// several seeds and roughnesses; and the bound is not vacuous (the terrain reaches a fifth of it).
TEST(FractalTerrain, HeightWithinTheAnalyticBound) {
  for (auto method : {TerrainParams::Method::MidpointDisplacement, TerrainParams::Method::FBm})
    for (float rough : {0.3f, 0.55f, 0.9f})
      for (unsigned seed : {1u, 5u, 12345u}) {
        TerrainParams p;
        p.detail = 6;
        p.height = 1.5f;
        p.roughness = rough;
        p.method = method;
        p.octaves = 5;
        p.seed = seed;
        const int levels = method == TerrainParams::Method::FBm ? 5 : 6;
        const float bound = 1.5f * float((1.0 - std::pow(double(rough), levels)) / (1.0 - rough));
        EXPECT_NEAR(terrainHeightBound(p), bound, 1e-5f);
        const Mesh m = makeFractalTerrain(p);
        const float top = maxAbsY(m);
        EXPECT_LE(top, bound * (1.0f + 1e-6f));
        EXPECT_GT(top, 0.2f * bound);
      }
}

// Normals: unit, upward, and the central-difference normal of the height field at an
// interior vertex, normalize(-dy/dx, 1, -dy/dz).
TEST(FractalTerrain, NormalsUnitUpwardAndFromTheHeights) {
  for (auto method : {TerrainParams::Method::MidpointDisplacement, TerrainParams::Method::FBm}) {
    TerrainParams p;
    p.detail = 5;
    p.method = method;
    const Mesh m = makeFractalTerrain(p);
    for (const vec3& n : m.normals) {
      EXPECT_NEAR(length(n), 1.0f, 1e-5f);
      EXPECT_GT(n.y, 0.0f);
    }
    const int row = 33, i = 10, j = 20;
    auto P = [&](int ii, int jj) { return m.positions[size_t(jj * row + ii)]; };
    const float dydx = (P(i + 1, j).y - P(i - 1, j).y) / (P(i + 1, j).x - P(i - 1, j).x);
    const float dydz = (P(i, j + 1).y - P(i, j - 1).y) / (P(i, j + 1).z - P(i, j - 1).z);
    const vec3 want = normalize(vec3(-dydx, 1, -dydz));
    EXPECT_NEAR(dot(m.normals[size_t(j * row + i)], want), 1.0f, 1e-5f);
  }
}

TEST(FractalTerrain, BadParamsThrow) {
  TerrainParams p;
  p.detail = 0;
  EXPECT_THROW(makeFractalTerrain(p), Error);
  p.detail = 12;
  EXPECT_THROW(makeFractalTerrain(p), Error);
  p = TerrainParams{};
  p.size = -1;
  EXPECT_THROW(makeFractalTerrain(p), Error);
  p = TerrainParams{};
  p.roughness = NAN;
  EXPECT_THROW(makeFractalTerrain(p), Error);
  p = TerrainParams{};
  p.method = TerrainParams::Method::FBm;
  p.octaves = 0;
  EXPECT_THROW(makeFractalTerrain(p), Error);
}
