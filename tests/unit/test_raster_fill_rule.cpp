// Fill rule: 24.8 fixed-point vertices, pixel centres on shared edges covered exactly once.
//
// Most tests check properties that hold for any consistent tie-breaking rule (a mesh covers
// each pixel inside it exactly once, nothing outside it, both windings alike), with exact
// integer geometry so that "inside" is decided without tolerance. Where a test compares a
// single triangle against the reference rasterizer (test_raster_helpers.hpp), its geometry
// has no horizontal edge through a pixel centre, so only the rules both conventions share
// (strict inside, left edges own their centres, right edges do not) are being checked. The
// two tests at the end pin the conventions themselves against Mesa's llvmpipe.
#include <numbers>

#include "test_raster_helpers.hpp"

namespace rt {
namespace {

// Exact orientation of c relative to a->b on the fixed-point grid (> 0: c on the left).
int64_t orient(Fixed2 a, Fixed2 b, Fixed2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }
Fixed2 centreOf(int px, int py) { return {int64_t(px) * 256 + 128, int64_t(py) * 256 + 128}; }

// Checks a capture against a convex polygon (counter-clockwise, fixed point) that the drawn
// mesh exactly tiles: centres strictly inside are covered once, strictly outside never, on
// the boundary at most once. Returns how many boundary centres were covered.
int expectTilesConvexPolygon(const Capture& cap, const std::vector<Fixed2>& poly, const std::string& what) {
  int boundaryCovered = 0, bad = 0;
  for (int py = 0; py < cap.h; ++py) {
    for (int px = 0; px < cap.w; ++px) {
      const Fixed2 c = centreOf(px, py);
      bool strictlyInside = true, outside = false;
      for (size_t i = 0; i < poly.size(); ++i) {
        const int64_t o = orient(poly[i], poly[(i + 1) % poly.size()], c);
        if (o < 0) outside = true;
        if (o <= 0) strictlyInside = false;
      }
      const int n = cap.n(px, py);
      const bool ok = outside ? n == 0 : strictlyInside ? n == 1 : n <= 1;
      if (!outside && !strictlyInside) boundaryCovered += n;
      if (!ok && ++bad <= 10)
        ADD_FAILURE() << what << ": pixel (" << px << "," << py << ") covered " << n << " times, expected "
                      << (outside ? "0" : strictlyInside ? "1" : "0 or 1");
    }
  }
  EXPECT_EQ(bad, 0) << what;
  return boundaryCovered;
}

// A closed fan of `spokes` triangles around `centre`, rim on a circle; random winding per triangle.
void drawFan(Context& ctx, Framebuffer& fb, Capture& cap, vec2 centre, int spokes, double radius, double phase,
             uint32_t seed, std::vector<Fixed2>& rimFixed) {
  const int W = fb.width(), H = fb.height();
  std::mt19937 rng(seed);
  std::vector<vec2> rim;
  for (int k = 0; k < spokes; ++k) {
    const double t = phase + 2.0 * std::numbers::pi * k / spokes;
    // Snap the rim to the 1/256 grid ourselves so the reference polygon is the drawn one.
    const double x = std::round((centre.x + radius * std::cos(t)) * 256.0) / 256.0;
    const double y = std::round((centre.y + radius * std::sin(t)) * 256.0) / 256.0;
    rim.emplace_back(float(x), float(y));
  }
  Verts v;
  for (int k = 0; k < spokes; ++k) {
    vec2 p = rim[size_t(k)], q = rim[size_t((k + 1) % spokes)];
    if (rng() & 1) std::swap(p, q);  // both windings; culling is off
    v.addWin(centre.x, centre.y, W, H);
    v.addWin(p.x, p.y, W, H);
    v.addWin(q.x, q.y, W, H);
  }
  ProbeUniforms u;
  u.cap = &cap;
  drawVerts(ctx, fb, DrawState{}, v, u);
  rimFixed.clear();
  for (vec2 p : rim) rimFixed.push_back(snap(p.x, p.y));
}

struct FanCase {
  float cx, cy;
  int spokes;
  double phase;
  const char* name;
};

class FanFillRule : public ::testing::TestWithParam<FanCase> {};

TEST_P(FanFillRule, ClosedFanCoversEveryPixelOfItsRimPolygonOnce) {
  const FanCase fc = GetParam();
  Context ctx(2);
  Framebuffer fb(128, 128);
  Capture cap(128, 128);
  std::vector<Fixed2> rim;
  drawFan(ctx, fb, cap, vec2(fc.cx, fc.cy), fc.spokes, 40.0, fc.phase, 7u + uint32_t(fc.spokes), rim);
  // The snapped rim must still be convex for the polygon test to be the exact union.
  for (size_t i = 0; i < rim.size(); ++i)
    ASSERT_GT(orient(rim[i], rim[(i + 1) % rim.size()], rim[(i + 2) % rim.size()]), 0);
  expectTilesConvexPolygon(cap, rim, fc.name);
  // The shared vertex itself: when it is a pixel centre, exactly one triangle owns it.
  const int px = int(std::floor(fc.cx)), py = int(std::floor(fc.cy));
  EXPECT_EQ(cap.n(px, py), 1) << "pixel holding the fan's centre";
}

INSTANTIATE_TEST_SUITE_P(
    Fans, FanFillRule,
    ::testing::Values(FanCase{64.5f, 64.5f, 8, 0.0, "centre on a pixel centre, axis-aligned spokes"},
                      FanCase{64.5f, 64.5f, 64, 0.0, "centre on a pixel centre, 64 spokes"},
                      FanCase{64.5f, 64.5f, 37, 0.3, "centre on a pixel centre, 37 spokes"},
                      FanCase{64.0f, 64.0f, 16, 0.0, "centre on a pixel corner = tile corner"},
                      FanCase{64.0f, 64.0f, 24, 0.7853981633974483, "centre on a pixel corner, diagonal spokes"},
                      FanCase{51.3359375f, 70.70703125f, 29, 0.11, "centre at a sub-pixel position"},
                      FanCase{64.5f, 63.5f, 12, 0.5235987755982988, "centre on a pixel centre, 30-degree spokes"}),
    [](const ::testing::TestParamInfo<FanCase>& i) { return "fan" + std::to_string(i.index); });

// ---------------------------------------------------------------------------------------
// Grids of shared-edge triangles tiling a rectangle.
struct GridCase {
  int fbW, fbH;
  double x0, y0, cell;
  int cols, rows;
  const char* name;
};

class GridFillRule : public ::testing::TestWithParam<GridCase> {};

TEST_P(GridFillRule, GridTilesItsRectangleExactlyOnce) {
  const GridCase g = GetParam();
  Context ctx(2);
  Framebuffer fb(g.fbW, g.fbH);
  fb.clearColor(vec4(0, 0, 0, 0));
  Capture cap(g.fbW, g.fbH);
  Verts v;
  std::mt19937 rng(42);
  for (int j = 0; j < g.rows; ++j) {
    for (int i = 0; i < g.cols; ++i) {
      const double xa = g.x0 + i * g.cell, xb = xa + g.cell, ya = g.y0 + j * g.cell, yb = ya + g.cell;
      vec2 p00(xa, ya), p10(xb, ya), p01(xa, yb), p11(xb, yb);
      std::array<vec2, 6> t;
      if ((i + j) % 2 == 0)  // alternate the diagonal's direction
        t = {p00, p10, p11, p00, p11, p01};
      else
        t = {p00, p10, p01, p10, p11, p01};
      for (int k = 0; k < 6; k += 3) {
        if (rng() & 1) std::swap(t[size_t(k + 1)], t[size_t(k + 2)]);  // random winding
        for (int m = 0; m < 3; ++m) v.addWin(t[size_t(k + m)].x, t[size_t(k + m)].y, g.fbW, g.fbH);
      }
    }
  }
  // Count twice: per-pixel slots in the shader, and additive blending of 1/255 in red.
  DrawState st;
  st.blend = {true, BlendFactor::One, BlendFactor::One, BlendFactor::One, BlendFactor::One, BlendEquation::Add};
  ProbeUniforms u;
  u.cap = &cap;
  u.color = vec4(1.0f / 255.0f, 0, 0, 0);
  drawVerts(ctx, fb, st, v, u);

  const double x1 = g.x0 + g.cols * g.cell, y1 = g.y0 + g.rows * g.cell;
  const std::vector<Fixed2> rect = {snap(g.x0, g.y0), snap(x1, g.y0), snap(x1, y1), snap(g.x0, y1)};
  expectTilesConvexPolygon(cap, rect, g.name);
  for (int y = 0; y < g.fbH; ++y)
    for (int x = 0; x < g.fbW; ++x)
      ASSERT_EQ(rgba(fb, x, y)[0], cap.n(x, y)) << "additive blend count at " << x << "," << y;

  // The rectangle's sides have integer lengths, so a consistent half-open rule covers
  // exactly width*height pixels, whether or not its sides run through pixel centres.
  const double area = (x1 - g.x0) * (y1 - g.y0);
  if (area == std::floor(area) && g.x0 >= 0 && g.y0 >= 0 && x1 <= g.fbW && y1 <= g.fbH) {
    EXPECT_EQ(cap.total(), int(area)) << g.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Grids, GridFillRule,
    ::testing::Values(
        GridCase{128, 128, 8.5, 8.5, 8.0, 13, 13, "vertices on pixel centres"},
        GridCase{128, 128, 8.0, 8.0, 4.0, 28, 28, "vertices on pixel edges; diagonals through centres"},
        GridCase{128, 128, 0.0, 0.0, 1.0, 128, 128, "one-pixel cells over the whole framebuffer"},
        GridCase{128, 128, 10.5, 3.5, 1.0, 100, 20, "one-pixel cells on pixel centres"},
        GridCase{128, 128, 5.37109375, 9.8203125, 3.25390625, 35, 33, "sub-pixel vertices"},
        GridCase{200, 150, 0.0, 0.0, 8.0, 25, 18, "200x150: vertices on tile boundaries, partial tiles"},
        GridCase{200, 150, 31.5, 31.5, 32.0, 5, 3, "cells crossing tile boundaries, on centres"},
        GridCase{200, 150, -20.25, -13.75, 17.0, 14, 11, "grid running off the framebuffer"}),
    [](const ::testing::TestParamInfo<GridCase>& i) { return "grid" + std::to_string(i.index); });

// ---------------------------------------------------------------------------------------
// Random triangulations of a rectangle: boundary points on every side, interior points
// inserted by splitting the triangle that contains them. All on the 1/256 grid (or, with
// `coarse`, on the half-pixel grid so that many edges run through pixel centres).
std::vector<std::array<Fixed2, 3>> randomTriangulation(Fixed2 lo, Fixed2 hi, int boundaryPerSide, int interior,
                                                       bool coarse, uint32_t seed) {
  std::mt19937 rng(seed);
  const int64_t step = coarse ? 128 : 1;
  auto randIn = [&](int64_t a, int64_t b) {  // multiple of step strictly inside (a, b)
    std::uniform_int_distribution<int64_t> d(a / step + 1, (b - 1) / step);
    return d(rng) * step;
  };
  // Boundary polygon, counter-clockwise.
  std::vector<Fixed2> poly;
  auto side = [&](Fixed2 from, Fixed2 to) {
    std::vector<int64_t> ts;
    const bool horizontal = from.y == to.y;
    for (int k = 0; k < boundaryPerSide; ++k)
      ts.push_back(horizontal ? randIn(std::min(from.x, to.x), std::max(from.x, to.x))
                              : randIn(std::min(from.y, to.y), std::max(from.y, to.y)));
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    const bool reverse = horizontal ? to.x < from.x : to.y < from.y;
    if (reverse) std::reverse(ts.begin(), ts.end());
    poly.push_back(from);
    for (int64_t t : ts) poly.push_back(horizontal ? Fixed2{t, from.y} : Fixed2{from.x, t});
  };
  side(lo, {hi.x, lo.y});
  side({hi.x, lo.y}, hi);
  side(hi, {lo.x, hi.y});
  side({lo.x, hi.y}, lo);
  // Fan from an interior point: a star-shaped split of the convex polygon.
  const Fixed2 c{randIn(lo.x + (hi.x - lo.x) / 3, hi.x - (hi.x - lo.x) / 3),
                 randIn(lo.y + (hi.y - lo.y) / 3, hi.y - (hi.y - lo.y) / 3)};
  std::vector<std::array<Fixed2, 3>> tris;
  for (size_t i = 0; i < poly.size(); ++i) tris.push_back({c, poly[i], poly[(i + 1) % poly.size()]});
  for (int k = 0; k < interior; ++k) {
    const Fixed2 p{randIn(lo.x, hi.x), randIn(lo.y, hi.y)};
    for (size_t t = 0; t < tris.size(); ++t) {
      const auto [a, b, d] = tris[t];
      if (orient(a, b, p) > 0 && orient(b, d, p) > 0 && orient(d, a, p) > 0) {  // strictly inside
        tris[t] = {a, b, p};
        tris.push_back({b, d, p});
        tris.push_back({d, a, p});
        break;
      }
    }
  }
  return tris;
}

void checkTriangulation(int W, int H, Fixed2 lo, Fixed2 hi, bool coarse, uint32_t seed, int threads) {
  const auto tris = randomTriangulation(lo, hi, 12, 400, coarse, seed);
  Verts v;
  std::mt19937 rng(seed ^ 0x9e3779b9u);
  for (auto t : tris) {
    ASSERT_GT(orient(t[0], t[1], t[2]), 0);
    if (rng() & 1) std::swap(t[1], t[2]);
    for (const Fixed2& p : t) v.addWin(double(p.x) / 256.0, double(p.y) / 256.0, W, H);
  }
  Context ctx(threads);
  Framebuffer fb(W, H);
  Capture cap(W, H);
  ProbeUniforms u;
  u.cap = &cap;
  drawVerts(ctx, fb, DrawState{}, v, u);
  const std::vector<Fixed2> rect = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  expectTilesConvexPolygon(cap, rect, "triangulation seed " + std::to_string(seed));
  if (lo.x % 256 == 0 && lo.y % 256 == 0 && hi.x % 256 == 0 && hi.y % 256 == 0) {
    EXPECT_EQ(cap.total(), int((hi.x - lo.x) / 256 * (hi.y - lo.y) / 256));
  }
}

TEST(FillRule, RandomTriangulationsOfARectangleCoverEachPixelOnce) {
  // Integer corners: the covered set is exactly the pixels 3..189 x 5..139.
  for (uint32_t seed = 1; seed <= 4; ++seed) checkTriangulation(200, 150, {3 * 256, 5 * 256}, {190 * 256, 140 * 256}, false, seed, 2);
}

TEST(FillRule, RandomTriangulationsWithVerticesOnPixelCentresAndEdges) {
  // Every vertex on the half-pixel grid: edges pass through pixel centres all the time.
  for (uint32_t seed = 11; seed <= 14; ++seed)
    checkTriangulation(128, 128, {2 * 256 + 128, 4 * 256}, {120 * 256, 117 * 256 + 128}, true, seed, 2);
}

TEST(FillRule, RandomTriangulationSpanningManyTiles) {
  checkTriangulation(300, 260, {1 * 256 + 77, 2 * 256 + 3}, {298 * 256 + 200, 259 * 256 + 255}, false, 99, 4);
}

// ---------------------------------------------------------------------------------------
// Single triangles against the reference rasterizer.
void expectMatchesReference(int W, int H, const std::vector<std::array<vec2, 3>>& tris, const std::string& what) {
  Context ctx(2);
  Framebuffer fb(W, H);
  for (bool flip : {false, true}) {
    Capture cap(W, H);
    std::vector<int> want(size_t(W) * size_t(H), 0);
    Verts v;
    for (const auto& t : tris) {
      referenceRasterize(want, W, H, t[0], t[1], t[2]);
      v.addWin(t[0].x, t[0].y, W, H);
      v.addWin(flip ? t[2].x : t[1].x, flip ? t[2].y : t[1].y, W, H);
      v.addWin(flip ? t[1].x : t[2].x, flip ? t[1].y : t[2].y, W, H);
    }
    ProbeUniforms u;
    u.cap = &cap;
    drawVerts(ctx, fb, DrawState{}, v, u);
    EXPECT_TRUE(sameCounts(captureCounts(cap), want, W)) << what << (flip ? " (clockwise)" : " (counter-clockwise)");
  }
}

vec2 gridPoint(std::mt19937& rng, double lo, double hi) {  // random point on the 1/256 grid
  std::uniform_int_distribution<int> d(int(lo * 256), int(hi * 256));
  return vec2(float(d(rng)) / 256.0f, float(d(rng)) / 256.0f);
}

TEST(FillRule, TinyTrianglesMatchTheReference) {
  std::mt19937 rng(5);
  // Drawn one per draw call so that overlapping tiny triangles do not mask each other.
  int covered = 0, total = 0;
  for (int k = 0; k < 400; ++k) {
    const vec2 o = gridPoint(rng, 2, 60);
    std::array<vec2, 3> t;
    for (auto& p : t) p = o + gridPoint(rng, 0, 1.25);
    std::vector<int> want(64 * 64, 0);
    referenceRasterize(want, 64, 64, t[0], t[1], t[2]);
    for (int c : want) covered += c;
    ++total;
    expectMatchesReference(64, 64, {t}, "tiny triangle " + std::to_string(k));
    if (HasFailure()) break;
  }
  // The sample exercises both outcomes: most tiny triangles miss every centre, some hit one or two.
  EXPECT_GT(covered, 20);
  EXPECT_LT(covered, total);
}

TEST(FillRule, TinyTriangleAroundOnePixelCentreCoversExactlyIt) {
  Context ctx(1);
  Framebuffer fb(16, 16);
  Capture cap(16, 16);
  Verts v;
  v.addWin(10.4, 10.4, 16, 16);
  v.addWin(10.7, 10.45, 16, 16);
  v.addWin(10.5, 10.8, 16, 16);
  // ... and one that lies between centres: nothing.
  v.addWin(3.6, 3.6, 16, 16);
  v.addWin(4.4, 3.6, 16, 16);
  v.addWin(4.0, 4.4, 16, 16);
  ProbeUniforms u;
  u.cap = &cap;
  drawVerts(ctx, fb, DrawState{}, v, u);
  EXPECT_EQ(cap.n(10, 10), 1);
  EXPECT_EQ(cap.total(), 1);
}

TEST(FillRule, SliverTrianglesMatchTheReference) {
  std::mt19937 rng(17);
  std::vector<std::array<vec2, 3>> tris;
  for (int k = 0; k < 60; ++k) {
    const vec2 a = gridPoint(rng, 1, 250), b = gridPoint(rng, 1, 250);
    const vec2 d = normalize(b - a);
    // Third vertex 0.05..0.6 px off the long edge, near its middle.
    std::uniform_real_distribution<float> off(0.05f, 0.6f), along(0.2f, 0.8f);
    vec2 c = a + (b - a) * along(rng) + vec2(-d.y, d.x) * off(rng);
    c = glm::round(c * 256.0f) / 256.0f;
    tris.push_back({a, b, c});
  }
  for (size_t k = 0; k < tris.size() && !HasFailure(); ++k)
    expectMatchesReference(256, 256, {tris[k]}, "sliver " + std::to_string(k));
}

TEST(FillRule, SliverFanTilesAThinRectangle) {
  // 100 slivers from the corner (0, 10) to points along the opposite side of a 250x3 rectangle.
  const int W = 256, H = 32;
  Verts v;
  const double x0 = 2, y0 = 10, x1 = 252, y1 = 13;
  std::vector<vec2> rim;  // counter-clockwise from (x1, y0) to (x0, y1) via (x1, y1)
  for (int k = 0; k <= 4; ++k) rim.emplace_back(x1, y0 + (y1 - y0) * k / 4.0);
  for (int k = 1; k <= 96; ++k) rim.emplace_back(std::round((x1 - (x1 - x0) * k / 96.0) * 256) / 256, y1);
  for (size_t k = 0; k + 1 < rim.size(); ++k) {
    v.addWin(x0, y0, W, H);
    v.addWin(rim[k].x, rim[k].y, W, H);
    v.addWin(rim[k + 1].x, rim[k + 1].y, W, H);
  }
  Context ctx(2);
  Framebuffer fb(W, H);
  Capture cap(W, H);
  ProbeUniforms u;
  u.cap = &cap;
  drawVerts(ctx, fb, DrawState{}, v, u);
  const std::vector<Fixed2> rect = {snap(x0, y0), snap(x1, y0), snap(x1, y1), snap(x0, y1)};
  expectTilesConvexPolygon(cap, rect, "sliver fan");
  EXPECT_EQ(cap.total(), 250 * 3);
}

TEST(FillRule, LargeTrianglesCrossingTileBoundariesMatchTheReference) {
  // 300x200: tiles of 64 with partial tiles at the right and top.
  expectMatchesReference(300, 200, {{vec2(3.25f, 5.5f), vec2(297.75f, 40.125f), vec2(150.0f, 198.0f)}}, "big");
  expectMatchesReference(300, 200, {{vec2(63.5f, 0.25f), vec2(64.5f, 199.75f), vec2(63.75f, 100.5f)}},
                         "thin, along the tile boundary x = 64");
  expectMatchesReference(300, 200, {{vec2(-50.0f, -20.0f), vec2(400.0f, 30.0f), vec2(128.3f, 260.9f)}},
                         "bigger than the framebuffer");
}

// Long triangles from far outside the framebuffer (up to 20000 px away, inside the guard
// band, so not clipped), nearly horizontal or vertical edges among them: the edge walk's row
// spans (rasterizer.hpp), found in floating point from edge functions of up to ~2^45, must
// still hold every covered quad.
TEST(FillRule, FarAwayAndNearlyAxisAlignedEdgesMatchTheReference) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<float> far(-20000.0f, 20000.0f), near(-8.0f, 264.0f), tiny(-0.02f, 0.02f);
  auto onGrid = [](vec2 p) { return glm::round(p * 256.0f) / 256.0f; };
  for (int k = 0; k < 80 && !HasFailure(); ++k) {
    std::array<vec2, 3> t;
    if (k % 2 == 0) {  // a far vertex and two near ones
      t = {onGrid(vec2(far(rng), far(rng))), onGrid(vec2(near(rng), near(rng))), onGrid(vec2(near(rng), near(rng)))};
    } else {  // a long, nearly horizontal (or vertical) sliver across the framebuffer
      const float y = near(rng), x = near(rng);
      t = k % 4 == 1 ? std::array<vec2, 3>{onGrid(vec2(-15000.0f, y)), onGrid(vec2(15000.0f, y + tiny(rng) * 100.0f)),
                                           onGrid(vec2(near(rng), y + 3.0f + tiny(rng)))}
                     : std::array<vec2, 3>{onGrid(vec2(x, -15000.0f)), onGrid(vec2(x + tiny(rng) * 100.0f, 15000.0f)),
                                           onGrid(vec2(x - 2.5f, near(rng)))};
    }
    expectMatchesReference(256, 256, {t}, "far " + std::to_string(k));
  }
}

TEST(FillRule, BothWindingsCoverTheSamePixels) {
  // expectMatchesReference draws every case both ways; here, explicitly, one triangle with
  // vertices on pixel centres (its edges run through centres).
  const int W = 64, H = 64;
  Context ctx(2);
  std::vector<int> first;
  for (int order = 0; order < 6; ++order) {
    std::array<vec2, 3> t = {vec2(4.5f, 7.5f), vec2(60.5f, 20.5f), vec2(20.5f, 59.5f)};
    std::array<int, 3> perm = {0, 1, 2};
    for (int k = 0; k < order; ++k) std::next_permutation(perm.begin(), perm.end());
    Framebuffer fb(W, H);
    Capture cap(W, H);
    Verts v;
    for (int i : perm) v.addWin(t[size_t(i)].x, t[size_t(i)].y, W, H);
    ProbeUniforms u;
    u.cap = &cap;
    drawVerts(ctx, fb, DrawState{}, v, u);
    if (order == 0) {
      first = captureCounts(cap);
      std::vector<int> want(size_t(W) * size_t(H), 0);
      referenceRasterize(want, W, H, t[0], t[1], t[2]);
      EXPECT_TRUE(sameCounts(first, want, W));
    } else {
      EXPECT_TRUE(sameCounts(captureCounts(cap), first, W)) << "vertex order " << order;
    }
  }
}

TEST(FillRule, ZeroAreaTrianglesDrawNothing) {
  Context ctx(1);
  Framebuffer fb(32, 32);
  Capture cap(32, 32);
  Verts v;
  for (auto p : {vec2(1.5f, 1.5f), vec2(20.5f, 20.5f), vec2(10.5f, 10.5f)}) v.addWin(p.x, p.y, 32, 32);   // collinear
  for (auto p : {vec2(5.5f, 9.5f), vec2(5.5f, 9.5f), vec2(25.5f, 2.5f)}) v.addWin(p.x, p.y, 32, 32);     // repeated vertex
  for (auto p : {vec2(7.5f, 7.5f), vec2(7.5f, 7.5f), vec2(7.5f, 7.5f)}) v.addWin(p.x, p.y, 32, 32);      // a point
  ProbeUniforms u;
  u.cap = &cap;
  drawVerts(ctx, fb, DrawState{}, v, u);
  EXPECT_EQ(cap.total(), 0);
}

// ---------------------------------------------------------------------------------------
// The conventions. A vertical edge through pixel centres: the centres belong to the triangle
// on the edge's right (its left edge), in every convention, Mesa's included.
TEST(FillRule, VerticalEdgeOnPixelCentresBelongsToTheTriangleOnItsRight) {
  const int W = 8, H = 8;
  for (bool rightFirst : {false, true}) {
    Context ctx(1);
    Framebuffer fb(W, H);
    Capture right(W, H), left(W, H);
    Verts r, l;
    for (auto p : {vec2(4.5f, 0.4f), vec2(7.6f, 4.0f), vec2(4.5f, 7.6f)}) r.addWin(p.x, p.y, W, H);
    for (auto p : {vec2(4.5f, 0.4f), vec2(4.5f, 7.6f), vec2(0.4f, 4.0f)}) l.addWin(p.x, p.y, W, H);
    ProbeUniforms ur, ul;
    ur.cap = &right;
    ul.cap = &left;
    if (rightFirst) drawVerts(ctx, fb, DrawState{}, r, ur);
    drawVerts(ctx, fb, DrawState{}, l, ul);
    if (!rightFirst) drawVerts(ctx, fb, DrawState{}, r, ur);
    for (int y = 1; y <= 6; ++y) {
      EXPECT_EQ(right.n(4, y), 1) << "row " << y;
      EXPECT_EQ(left.n(4, y), 0) << "row " << y;
    }
  }
}

// A horizontal edge through pixel centres. GL leaves the choice to the implementation, but
// texel is checked against Mesa's llvmpipe (README, tools/glref). Ground truth, rendered with
// tools/glref (llvmpipe, Mesa 22.3.6, LLVM 15) on an 8x8 FBO — the masks below are its output,
// GL row 7 first:
//   triangle below the edge y = 4.5            triangle above the edge y = 4.5 (with a second
//   (-0.9,.125) (.9,.125) (0,-.9) in NDC:      one right of x = 4.5: (.125,-.9) (.9,0) (.125,.9)):
//     ........                                   ....#...
//     ........                                   ...##...
//     ........                                   ..####..
//     ........   <- row 4: NOT covered           ########   <- row 4: covered
//     .######.                                   ....###.
//     ..####..                                   ....##..
//     ...##...                                   ....#...
//     ........                                   ....#...
// i.e. llvmpipe gives the centres on a horizontal edge to the triangle ABOVE it (it applies
// its top-left rule with "top" = lower window y, as in an FBO y = 0 is the first row).
TEST(FillRule, HorizontalEdgeOnPixelCentresMatchesLlvmpipe) {
  const int W = 8, H = 8;
  Context ctx(1);
  auto render = [&](const std::vector<vec4>& ndc) {
    Framebuffer fb(W, H);
    Capture cap(W, H);
    Verts v;
    for (const vec4& p : ndc) v.add(p);
    ProbeUniforms u;
    u.cap = &cap;
    drawVerts(ctx, fb, DrawState{}, v, u);
    std::vector<std::string> rows;
    for (int y = H - 1; y >= 0; --y) {
      std::string s;
      for (int x = 0; x < W; ++x) s += cap.n(x, y) ? '#' : '.';
      rows.push_back(s);
    }
    return rows;
  };
  const std::vector<std::string> below = render({vec4(-0.9f, 0.125f, 0, 1), vec4(0.9f, 0.125f, 0, 1), vec4(0, -0.9f, 0, 1)});
  const std::vector<std::string> wantBelow = {"........", "........", "........", "........",
                                              ".######.", "..####..", "...##...", "........"};
  EXPECT_EQ(below, wantBelow) << "triangle below a horizontal edge through the centres of row 4";
  const std::vector<std::string> above =
      render({vec4(0.125f, -0.9f, 0, 1), vec4(0.9f, 0, 0, 1), vec4(0.125f, 0.9f, 0, 1), vec4(-0.9f, 0.125f, 0, 1),
              vec4(0.9f, 0.125f, 0, 1), vec4(0, 0.9f, 0, 1)});
  const std::vector<std::string> wantAbove = {"....#...", "...##...", "..####..", "########",
                                              "....###.", "....##..", "....#...", "....#..."};
  EXPECT_EQ(above, wantAbove) << "triangle above a horizontal edge through the centres of row 4";
}

}  // namespace
}  // namespace rt
