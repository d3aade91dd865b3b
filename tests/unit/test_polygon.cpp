// Polygon triangulation (geometry/polygon.hpp): the triangle as is, convex polygons as the fan
// (0, k, k+1), concave ones by ear clipping in their plane. For each concave shape, in every
// cyclic order of its corners, in the XY plane and in a tilted plane off the origin, in both
// windings: n - 2 triangles, each one turning the polygon's way (in 3D too, against the plane's
// normal), their areas adding up to the shoelace area, their centroids inside the polygon, and
// every sample point of a grid inside the polygon in exactly one triangle (outside: in none).
// Degenerate input (collinear and repeated corners, zero area, self-intersecting) terminates
// with n - 2 triangles. And a concave OBJ face through texel::loadObj.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "texel/geometry/obj.hpp"
#include "texel/geometry/polygon.hpp"

namespace fs = std::filesystem;
using texel::vec2;
using texel::vec3;

namespace {

using Shape = std::vector<vec2>;  // a polygon in the XY plane, counter-clockwise

std::vector<uint32_t> triangulate(const std::vector<vec3>& corners) {
  std::vector<uint32_t> triangles;
  texel::triangulatePolygon(corners, triangles);
  return triangles;
}

std::vector<vec3> inXY(const Shape& shape) {
  std::vector<vec3> corners;
  for (const vec2& p : shape) corners.emplace_back(p, 0.0f);
  return corners;
}

// Twice the signed area of (a, b, c).
double turn(vec2 a, vec2 b, vec2 c) {
  return (double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x);
}

// The shoelace formula: the signed area, > 0 counter-clockwise.
double shoelace(const Shape& shape) {
  double twice = 0.0;
  for (size_t i = 0; i < shape.size(); ++i) {
    const vec2 a = shape[i], b = shape[(i + 1) % shape.size()];
    twice += double(a.x) * b.y - double(b.x) * a.y;
  }
  return twice / 2.0;
}

// The crossing-number test (Shimrat 1962): a ray to +x crosses the boundary an odd number of times.
bool insidePolygon(const Shape& shape, double x, double y) {
  bool inside = false;
  for (size_t i = 0, j = shape.size() - 1; i < shape.size(); j = i++) {
    const double xi = shape[i].x, yi = shape[i].y, xj = shape[j].x, yj = shape[j].y;
    if ((yi > y) != (yj > y) && x < xi + (y - yi) * (xj - xi) / (yj - yi)) inside = !inside;
  }
  return inside;
}

// Where the polygon is put: rotated, moved, and its corners listed starting at `start`,
// forwards or backwards.
struct Placement {
  texel::mat3 rotation{1.0f};
  vec3 offset{0.0f};
  size_t start = 0;
  bool reversed = false;
};

// A rotation about a slanted axis: no axis of the plane is a coordinate axis.
texel::mat3 tilt() {
  return texel::mat3(glm::rotate(texel::mat4(1.0f), 0.9f, glm::normalize(vec3(1.0f, -2.0f, 0.5f))));
}

std::string describe(const Placement& p) {
  return std::string(p.rotation == texel::mat3(1.0f) ? "XY" : "tilted") + ", from corner " +
         std::to_string(p.start) + (p.reversed ? ", reversed" : "");
}

// Triangulates `shape` as `placement` puts it, and checks that the triangles are a partition
// of the polygon in its winding. `zeroAreaAllowed`: how many triangles may have no area (a
// polygon with a repeated corner needs one).
void expectPartition(const Shape& shape, const Placement& placement, int zeroAreaAllowed = 0) {
  SCOPED_TRACE(describe(placement));
  const size_t n = shape.size();
  std::vector<size_t> shapeIndex(n);  // of each corner given to triangulatePolygon
  std::vector<vec3> corners(n);
  for (size_t k = 0; k < n; ++k) {
    shapeIndex[k] = placement.reversed ? (placement.start + n - k) % n : (placement.start + k) % n;
    corners[k] = placement.rotation * vec3(shape[shapeIndex[k]], 0.0f) + placement.offset;
  }
  const std::vector<uint32_t> triangles = triangulate(corners);
  ASSERT_EQ(triangles.size(), 3 * (n - 2));
  for (const uint32_t k : triangles) ASSERT_LT(k, n);

  const double area = std::abs(shoelace(shape));
  const double winding = placement.reversed ? -1.0 : 1.0;  // of the given corners, in the shape's XY
  const vec3 normal = placement.rotation * vec3(0.0f, 0.0f, float(winding));  // they turn left about it
  double sum = 0.0;
  int zeroArea = 0;
  std::vector<std::array<vec2, 3>> proper;
  for (size_t t = 0; t < triangles.size(); t += 3) {
    const std::array<vec2, 3> tri = {shape[shapeIndex[triangles[t]]], shape[shapeIndex[triangles[t + 1]]],
                                     shape[shapeIndex[triangles[t + 2]]]};
    const double signedArea = winding * turn(tri[0], tri[1], tri[2]) / 2.0;
    if (std::abs(signedArea) <= 1e-6 * area) {
      ++zeroArea;
      continue;
    }
    EXPECT_GT(signedArea, 0.0) << "triangle " << t / 3 << " turns against the polygon";
    sum += std::abs(signedArea);
    // In 3D: the triangle's normal points the polygon's way.
    const vec3 a = corners[triangles[t]], b = corners[triangles[t + 1]], c = corners[triangles[t + 2]];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), normal), 0.0f) << "triangle " << t / 3;
    const vec2 centroid = (tri[0] + tri[1] + tri[2]) / 3.0f;
    EXPECT_TRUE(insidePolygon(shape, centroid.x, centroid.y))
        << "triangle " << t / 3 << "'s centroid (" << centroid.x << ", " << centroid.y << ") is outside";
    proper.push_back(tri);
  }
  EXPECT_LE(zeroArea, zeroAreaAllowed);
  EXPECT_NEAR(sum, area, 1e-5 * area);

  // A grid of about 1600 sample points (offset by irrational fractions of a step; points within
  // 1e-4 of the extent of a triangle's boundary are not decided): inside the polygon, in
  // exactly one triangle; outside, in none.
  vec2 lo = shape[0], hi = shape[0];
  for (const vec2& p : shape) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y), margin = 1e-4 * extent;
  const double step = std::sqrt((double(hi.x) - lo.x) * (double(hi.y) - lo.y) / 1600.0);
  // Each proper triangle's edges as lines: the signed distance inside is dot(n, p) + d.
  std::vector<std::array<glm::dvec3, 3>> lines;
  for (const auto& tri : proper) {
    const double orientation = turn(tri[0], tri[1], tri[2]) > 0 ? 1.0 : -1.0;
    std::array<glm::dvec3, 3>& l = lines.emplace_back();
    for (int e = 0; e < 3; ++e) {
      const glm::dvec2 a(tri[e]), b(tri[(e + 1) % 3]);
      const glm::dvec2 inward = orientation * glm::dvec2(a.y - b.y, b.x - a.x) / glm::length(b - a);
      l[e] = glm::dvec3(inward, -glm::dot(inward, a));
    }
  }
  int decided = 0;
  for (double y = lo.y - step * 0.618; y < hi.y + step; y += step)
    for (double x = lo.x - step * 0.414; x < hi.x + step; x += step) {
      bool nearEdge = false;
      int in = 0;
      for (const auto& l : lines) {
        double least = 1e300;  // the distance inside the nearest edge's line
        for (const glm::dvec3& e : l) least = std::min(least, e.x * x + e.y * y + e.z);
        if (least > margin) ++in;
        nearEdge |= std::abs(least) <= margin;
      }
      if (nearEdge) continue;
      ++decided;
      EXPECT_EQ(in, insidePolygon(shape, x, y) ? 1 : 0) << "at (" << x << ", " << y << ")";
    }
  EXPECT_GT(decided, 1000);
}

// Every cyclic order, both windings, in the XY plane and tilted off the origin.
void expectPartitionEverywhere(const Shape& shape, int zeroAreaAllowed = 0, int tiltedZeroAreaAllowed = 0,
                               size_t startStep = 1) {
  for (size_t start = 0; start < shape.size(); start += startStep)
    for (const bool reversed : {false, true}) {
      expectPartition(shape, {texel::mat3(1.0f), vec3(0.0f), start, reversed}, zeroAreaAllowed);
      expectPartition(shape, {tilt(), vec3(3.0f, -1.0f, 7.0f), start, reversed}, tiltedZeroAreaAllowed);
    }
}

std::vector<uint32_t> fan(uint32_t n) {
  std::vector<uint32_t> triangles;
  for (uint32_t k = 1; k + 1 < n; ++k) triangles.insert(triangles.end(), {0u, k, k + 1});
  return triangles;
}

// Each triangle rotated to start at its smallest index, the triangles sorted: a triangulation
// as a set, the winding kept.
std::vector<std::array<uint32_t, 3>> asSet(const std::vector<uint32_t>& triangles) {
  std::vector<std::array<uint32_t, 3>> set;
  for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
    std::array<uint32_t, 3> tri = {triangles[t], triangles[t + 1], triangles[t + 2]};
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    set.push_back(tri);
  }
  std::sort(set.begin(), set.end());
  return set;
}

Shape regular(int n, float radius, float phase = 0.0f) {
  Shape shape;
  for (int k = 0; k < n; ++k) {
    const float a = phase + 2.0f * 3.14159265f * float(k) / float(n);
    shape.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return shape;
}

// The concave shapes, counter-clockwise.
const Shape kL = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};                          // area 3
const Shape kDart = {{0, 0}, {2, 1}, {4, 0}, {2, 3}};                                       // area 4
const Shape kArrow = {{0, 1}, {2, 1}, {2, 0}, {4, 2}, {2, 4}, {2, 3}, {0, 3}};              // area 8
const Shape kU = {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};          // area 7
const Shape kChevron = {{0, 0}, {2, 1.5f}, {4, 0}, {4, 1}, {2, 2.5f}, {0, 1}};              // area 4

Shape star() {  // 10 corners, alternately at radius 2 and 0.8
  Shape shape;
  for (int k = 0; k < 10; ++k) {
    const float a = 3.14159265f / 2.0f + 3.14159265f * float(k) / 5.0f, r = k % 2 ? 0.8f : 2.0f;
    shape.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return shape;
}

// A comb: a bar of height 1 and `teeth` teeth of width 1 and height 2 (area 4 teeth).
Shape comb(int teeth) {
  const float w = float(2 * teeth);
  Shape shape = {{0, 0}, {w, 0}, {w, 1}};
  for (int t = teeth - 1; t >= 0; --t) {
    shape.insert(shape.end(), {{float(2 * t + 1), 1}, {float(2 * t + 1), 3}, {float(2 * t), 3}});
    if (t > 0) shape.emplace_back(float(2 * t), 1);
  }
  return shape;
}

}  // namespace

// --- what the fan gives ---------------------------------------------------------------------

TEST(PolygonFan, TriangleAsIs) {
  EXPECT_EQ(triangulate({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(triangulate({{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}), (std::vector<uint32_t>{0, 1, 2}));  // clockwise too
  EXPECT_EQ(triangulate({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}), (std::vector<uint32_t>{0, 1, 2}));  // and degenerate
}

TEST(PolygonFan, FewerThanThreeCornersGiveNothing) {
  EXPECT_TRUE(triangulate({}).empty());
  EXPECT_TRUE(triangulate({{0, 0, 0}, {1, 0, 0}}).empty());
}

TEST(PolygonFan, AppendsToWhatIsThere) {
  std::vector<uint32_t> triangles = {7, 8, 9};
  const std::vector<vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  texel::triangulatePolygon(quad, triangles);
  EXPECT_EQ(triangles, (std::vector<uint32_t>{7, 8, 9, 0, 1, 2, 0, 2, 3}));
}

TEST(PolygonFan, ConvexPolygonsGiveExactlyTheFan) {
  const Shape quad = {{0, 0}, {1, 0}, {1.2f, 1}, {0, 0.8f}};
  const Shape pentagon = {{0, 0}, {2, 0}, {3, 1}, {1, 2}, {-1, 1}};  // test_obj_reader's pentagon
  for (const Shape& shape : {quad, pentagon, regular(12, 1.5f, 0.3f), regular(64, 10.0f)}) {
    const uint32_t n = uint32_t(shape.size());
    EXPECT_EQ(triangulate(inXY(shape)), fan(n)) << n << " corners";
    std::vector<vec3> clockwise = inXY(shape);
    std::reverse(clockwise.begin(), clockwise.end());
    EXPECT_EQ(triangulate(clockwise), fan(n)) << n << " corners, clockwise";
    std::vector<vec3> tilted;
    for (const vec3& p : inXY(shape)) tilted.push_back(tilt() * p + vec3(3.0f, -1.0f, 7.0f));
    EXPECT_EQ(triangulate(tilted), fan(n)) << n << " corners, tilted";
    expectPartitionEverywhere(shape, 0, 0, shape.size() > 12 ? 13 : 1);
  }
}

TEST(PolygonFan, ConvexQuadInEveryAxisPlane) {
  // Projected along x, y or z (the normal's largest axis), facing either way: still the fan.
  const std::vector<vec3> xy = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int axis = 0; axis < 3; ++axis)
    for (const float facing : {1.0f, -1.0f}) {
      std::vector<vec3> quad;
      for (const vec3& p : xy) {
        vec3 q(0.0f);
        q[(axis + 1) % 3] = facing * p.x;
        q[(axis + 2) % 3] = p.y;
        quad.push_back(q);
      }
      EXPECT_EQ(triangulate(quad), fan(4)) << "axis " << axis << ", facing " << facing;
    }
}

// --- concave polygons -----------------------------------------------------------------------

TEST(PolygonEarClipping, DartQuadCutsAlongTheInnerDiagonal) {
  // (2, 1) is reflex: the only triangulation is (0, 1, 3), (1, 2, 3); the fan (0, 1, 2) would
  // be clockwise, (0, 2, 3) would cover the notch.
  EXPECT_EQ(asSet(triangulate(inXY(kDart))), asSet({0, 1, 3, 1, 2, 3}));
  expectPartitionEverywhere(kDart);
}

TEST(PolygonEarClipping, LHexagon) {
  EXPECT_DOUBLE_EQ(shoelace(kL), 3.0);
  expectPartitionEverywhere(kL);
}

TEST(PolygonEarClipping, ArrowAndChevron) {
  EXPECT_DOUBLE_EQ(shoelace(kArrow), 8.0);
  expectPartitionEverywhere(kArrow);
  EXPECT_DOUBLE_EQ(shoelace(kChevron), 4.0);
  expectPartitionEverywhere(kChevron);
}

TEST(PolygonEarClipping, UOctagon) {
  EXPECT_DOUBLE_EQ(shoelace(kU), 7.0);
  expectPartitionEverywhere(kU);
}

TEST(PolygonEarClipping, TenPointedStar) {
  // Five points of radius 2, five notches of radius 0.8: 10 * (1/2) 2 * 0.8 sin(36 degrees).
  EXPECT_NEAR(shoelace(star()), 8.0 * std::sin(3.14159265358979 / 5.0), 1e-5);
  expectPartitionEverywhere(star());
}

TEST(PolygonEarClipping, CombOfTwentyTeeth) {
  const Shape shape = comb(20);
  ASSERT_EQ(shape.size(), 82u);
  EXPECT_DOUBLE_EQ(shoelace(shape), 80.0);
  expectPartitionEverywhere(shape, 0, 0, 7);
}

// --- degenerate polygons --------------------------------------------------------------------

TEST(PolygonDegenerate, CollinearCornerOnAnEdge) {
  // A square with the midpoint of its bottom side as a corner: three triangles, none of them
  // flat in the XY plane (the corner that does not turn is never an ear; it is cut last, with
  // area). Tilted, rounding may make it turn a hair: one triangle may then be near-flat.
  const Shape square = {{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}};
  expectPartitionEverywhere(square, 0, 0);
  const Shape twoOnEdges = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {0, 2}};
  expectPartitionEverywhere(twoOnEdges, 0, 0);
}

TEST(PolygonDegenerate, RepeatedConsecutiveCorners) {
  // A repeated corner needs one zero-area triangle (5 corners, 3 triangles, the square's area
  // covered once by the other two). In every cyclic order: a repeat of the last corner as the
  // first one (as some exporters close a face) among them.
  const Shape square = {{0, 0}, {2, 0}, {2, 0}, {2, 2}, {0, 2}};
  expectPartitionEverywhere(square, 1, 1);
  const Shape l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 1}, {1, 2}, {0, 2}};  // at the reflex corner
  expectPartitionEverywhere(l, 1, 1);
  const Shape thrice = {{0, 0}, {2, 0}, {2, 1}, {2, 1}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  expectPartitionEverywhere(thrice, 2, 2);
}

TEST(PolygonDegenerate, ZeroAreaGivesTheFan) {
  // All corners on a line, or on one point, or a figure-eight whose loops cancel: the fan, n - 2
  // triangles that cover nothing.
  EXPECT_EQ(triangulate({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {1.5f, 0, 0}}), fan(5));
  EXPECT_EQ(triangulate({{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {2.5f, 3.5f, 4.5f}}), fan(4));  // on a slanted line
  EXPECT_EQ(triangulate(std::vector<vec3>(6, vec3(1.0f, 2.0f, 3.0f))), fan(6));
  EXPECT_EQ(triangulate({{0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 2, 0}}), fan(4));  // a bow tie
  const float nan = std::nanf("");
  EXPECT_EQ(triangulate({{0, 0, 0}, {1, 0, 0}, {nan, 1, 0}, {0, 1, 0}}), fan(4));
}

TEST(PolygonDegenerate, SelfIntersectingPolygonsTerminate) {
  // No triangulation exists; what matters is n - 2 triangles of valid corners, and an end.
  Shape pentagram;  // {5/2}: every turn to the left, round twice
  for (int k = 0; k < 5; ++k) {
    const float a = 2.0f * 3.14159265f * float(2 * k) / 5.0f;
    pentagram.emplace_back(std::cos(a), std::sin(a));
  }
  const Shape lopsided = {{0, 0}, {3, 3}, {3, 0}, {0, 1}, {-1, 2}, {-2, 0}};  // crossing, net area not 0
  Shape zigzag;  // back and forth over itself
  for (int k = 0; k < 30; ++k) zigzag.emplace_back(float(k % 3) + 0.1f * float(k), float((k * 7) % 5));
  for (const Shape& shape : {pentagram, lopsided, zigzag}) {
    const std::vector<uint32_t> triangles = triangulate(inXY(shape));
    ASSERT_EQ(triangles.size(), 3 * (shape.size() - 2));
    for (const uint32_t k : triangles) EXPECT_LT(k, shape.size());
    for (size_t t = 0; t < triangles.size(); t += 3) {  // three different corners each
      EXPECT_NE(triangles[t], triangles[t + 1]);
      EXPECT_NE(triangles[t + 1], triangles[t + 2]);
      EXPECT_NE(triangles[t], triangles[t + 2]);
    }
  }
}

TEST(PolygonDegenerate, NonPlanarQuadGetsTheDiagonalItsProjectionNeeds) {
  // A quad bent along one diagonal so that, seen along the Newell normal, it is a dart: the cut
  // is along the other, inner diagonal (from the reflex corner 1).
  const std::vector<vec3> bent = {{0, 0, 0}, {2, 1, 0.3f}, {4, 0, 0}, {2, 3, -0.2f}};
  EXPECT_EQ(asSet(triangulate(bent)), asSet({0, 1, 3, 1, 2, 3}));
}

// --- through the OBJ reader -----------------------------------------------------------------

TEST(PolygonObj, ConcaveFaceIsEarClipped) {
  // The U octagon (area 7) as one face, listed from a corner whose fan would leave the polygon,
  // plus a convex quad that keeps its fan.
  const fs::path dir = fs::temp_directory_path() / "texel_polygon_obj";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "u.obj";
  std::ofstream(file, std::ios::binary) << "v 2 1 0\nv 1 1 0\nv 1 3 0\nv 0 3 0\nv 0 0 0\nv 3 0 0\nv 3 3 0\nv 2 3 0\n"
                                           "v 5 0 0\nv 6 0 0\nv 6 1 0\nv 5 1 0\n"
                                           "f 1 2 3 4 5 6 7 8\nf 9 10 11 12\n";
  const texel::Mesh mesh = texel::loadObj(file.string());
  ASSERT_EQ(mesh.indices.size(), 3u * (6 + 2));
  ASSERT_EQ(mesh.positions.size(), 12u);
  double area = 0.0;
  for (size_t t = 0; t < 18; t += 3) {
    const vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
               c = mesh.positions[mesh.indices[t + 2]];
    const vec3 twice = glm::cross(b - a, c - a);
    EXPECT_GT(twice.z, 0.0f) << "triangle " << t / 3 << " is not counter-clockwise";
    EXPECT_EQ(twice.x, 0.0f);
    EXPECT_EQ(twice.y, 0.0f);
    area += twice.z / 2.0;
  }
  EXPECT_NEAR(area, 7.0, 7e-5);
  // The quad (vertices 8 .. 11 in first use): the fan (1, 2, 3), (1, 3, 4).
  EXPECT_EQ(std::vector<uint32_t>(mesh.indices.begin() + 18, mesh.indices.end()),
            (std::vector<uint32_t>{8, 9, 10, 8, 10, 11}));
  fs::remove_all(dir);
}
