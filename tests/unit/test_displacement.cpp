// Displacement mapping (geometry/displacement.hpp): midpoint subdivision's counts and shared
// edge midpoints, p' = p + scale d n on known height maps, closed (crack-free) spheres, the
// recomputed normals against bump mapping's equation (1), and the input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <tuple>

#include "texel/error.hpp"
#include "texel/geometry/displacement.hpp"
#include "texel/geometry/parametric.hpp"
#include "texel/shading/bump_mapping.hpp"

using namespace texel;

namespace {

template <class F>
Texture2D floatTexture(int w, int h, F f) {
  std::vector<vec4> texels(size_t(w) * size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) texels[size_t(y) * size_t(w) + size_t(x)] = f((x + 0.5) / w, (y + 0.5) / h);
  Texture2D t(InternalFormat::RGBA32F);
  t.setLevel(0, w, h, texels);
  return t;
}

size_t edgeCount(const Mesh& m) {
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (size_t i = 0; i < m.indices.size(); i += 3)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = m.indices[i + size_t(k)], b = m.indices[i + size_t(k + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  return edges.size();
}

// Each position's index in a list of distinct positions (bit-exact): the mesh welded.
std::vector<uint32_t> weldByPosition(const Mesh& m) {
  std::map<std::tuple<float, float, float>, uint32_t> ids;
  std::vector<uint32_t> id(m.positions.size());
  for (size_t v = 0; v < m.positions.size(); ++v) {
    const vec3 p = m.positions[v] + vec3(0.0f);
    id[v] = ids.try_emplace({p.x, p.y, p.z}, uint32_t(ids.size())).first->second;
  }
  return id;
}

}  // namespace

TEST(Displacement, SubdivisionCountsOnAPlane) {
  const Mesh plane = makePlanePatch(1, 1, 1, 1);  // 4 vertices, 2 triangles, 5 edges
  for (int s = 0; s <= 4; ++s) {
    const Mesh m = subdivideMidpoint(plane, s);
    const size_t n = (size_t(1) << s) + 1;  // a (2^s + 1)^2 grid: midpoints shared along edges
    EXPECT_EQ(m.triangleCount(), 2u << (2 * s)) << s;
    EXPECT_EQ(m.vertexCount(), n * n) << s;
    EXPECT_EQ(m.normals.size(), m.vertexCount());
    EXPECT_EQ(m.texcoords.size(), m.vertexCount());
    EXPECT_EQ(m.tangents.size(), m.vertexCount());
  }
}

// One round: V + E vertices, 4 T triangles, and 2 E + 3 T edges (each edge halves, each
// triangle adds three inner ones), on an open sphere mesh with seams and poles.
TEST(Displacement, SubdivisionCountsOnASphere) {
  Mesh m = makeUVSphere(1.0f, 12, 6);
  for (int s = 1; s <= 3; ++s) {
    const Mesh next = subdivideMidpoint(m, 1);
    EXPECT_EQ(next.vertexCount(), m.vertexCount() + edgeCount(m)) << s;
    EXPECT_EQ(next.triangleCount(), 4 * m.triangleCount()) << s;
    EXPECT_EQ(edgeCount(next), 2 * edgeCount(m) + 3 * m.triangleCount()) << s;
    m = next;
  }
  const Mesh sphere = makeUVSphere(1.0f, 12, 6);
  EXPECT_EQ(subdivideMidpoint(sphere, 3).triangleCount(), sphere.triangleCount() * 64);
  EXPECT_EQ(subdivideMidpoint(sphere, 3).vertexCount(), m.vertexCount());
}

// Midpoints carry the averages: texture coordinates at the edge midpoints, unit normals.
TEST(Displacement, SubdivisionInterpolatesAttributes) {
  const Mesh m = subdivideMidpoint(makePlanePatch(2, 2, 1, 1), 2);
  for (size_t v = 0; v < m.vertexCount(); ++v) {
    const vec2 uv = m.texcoords[v];
    EXPECT_NEAR(m.positions[v].x, (uv.x - 0.5f) * 2.0f, 1e-6f);
    EXPECT_NEAR(m.positions[v].y, (uv.y - 0.5f) * 2.0f, 1e-6f);
    EXPECT_NEAR(length(m.normals[v]), 1.0f, 1e-6f);
    EXPECT_NEAR(m.normals[v].z, 1.0f, 1e-6f);
    // on the (1/4)-grid
    EXPECT_NEAR(uv.x * 4.0f, std::round(uv.x * 4.0f), 1e-6f);
  }
}

// Smooth subdivision of a sphere puts the midpoints on it to fourth order in the edge's angle
// 2 phi: the radius is cos(phi) (1 + sin^2(phi) / 2) = 1 - 3 phi^4 / 8 + ..., for the longest
// edges here (the quads' diagonals, ~32 degrees) 2.3e-3; the chords' midpoints lie up to
// 1 - cos(16 deg) = 0.04 inside. A plane stays the plane.
TEST(Displacement, SmoothSubdivisionFollowsTheSurface) {
  const Mesh linear = subdivideMidpoint(makeUVSphere(1.0f, 16, 8), 2);
  const Mesh smooth = subdivideMidpoint(makeUVSphere(1.0f, 16, 8), 2, true);
  float worstLinear = 0.0f, worstSmooth = 0.0f;
  for (size_t v = 0; v < smooth.vertexCount(); ++v) {
    worstLinear = std::max(worstLinear, std::abs(length(linear.positions[v]) - 1.0f));
    worstSmooth = std::max(worstSmooth, std::abs(length(smooth.positions[v]) - 1.0f));
  }
  EXPECT_GT(worstLinear, 0.015f);
  EXPECT_LT(worstSmooth, 3e-3f);
  const Mesh plane = subdivideMidpoint(makePlanePatch(2, 2, 2, 2), 3, true);
  for (const vec3& p : plane.positions) EXPECT_EQ(p.z, 0.0f);
  Mesh noNormals = makePlanePatch(1, 1, 1, 1);
  noNormals.normals.clear();
  EXPECT_THROW(subdivideMidpoint(noNormals, 1, true), Error);
}

// A constant height: every vertex moves by scale d along its normal, exactly.
TEST(Displacement, ConstantHeightMovesAlongTheNormal) {
  const float d = 0.25f, scale = 0.4f;
  const Texture2D h = floatTexture(8, 8, [&](double, double) { return vec4(d); });
  const Mesh plane = makePlanePatch(2, 1, 3, 2);
  const Mesh sub = subdivideMidpoint(plane, 2);
  const Mesh out = displace(plane, h, SamplerState::linear(), scale, 2);
  ASSERT_EQ(out.vertexCount(), sub.vertexCount());
  for (size_t v = 0; v < out.vertexCount(); ++v) {
    EXPECT_FLOAT_EQ(out.positions[v].x, sub.positions[v].x);
    EXPECT_FLOAT_EQ(out.positions[v].y, sub.positions[v].y);
    EXPECT_FLOAT_EQ(out.positions[v].z, scale * d);
    EXPECT_NEAR(out.normals[v].z, 1.0f, 1e-6f);
  }
  // On a sphere: every vertex of the smoothly subdivided sphere moves out by scale d along
  // its interpolated, radial normal, and the recomputed normals stay close to radial.
  const Mesh sphereSub = subdivideMidpoint(makeUVSphere(1.0f, 16, 8), 2, true);
  const Mesh sphere = displace(makeUVSphere(1.0f, 16, 8), h, SamplerState::linear(), scale, 2);
  for (size_t v = 0; v < sphere.vertexCount(); ++v) {
    EXPECT_NEAR(length(sphere.positions[v]), length(sphereSub.positions[v]) + scale * d, 1e-5f);
    EXPECT_GT(dot(sphere.normals[v], normalize(sphere.positions[v])), 0.995f);
    EXPECT_NEAR(dot(vec3(sphere.tangents[v]), sphere.normals[v]), 0.0f, 1e-5f);
  }
}

// A ramp d = a u on a w x h plane: the displaced plane z = scale a u is tilted, and its
// recomputed normals are bump mapping's equation (1), N - (scale a / w) T, where the ramp is
// linear (away from the clamped half texel at its ends).
TEST(Displacement, RampNormalsAreBumpMappingsNormal) {
  const float a = 0.7f, scale = 0.5f, w = 2.0f;
  const Texture2D h = floatTexture(256, 4, [&](double u, double) { return vec4(float(a * u)); });
  const Mesh out = displace(makePlanePatch(w, 1.5f, 4, 4), h, SamplerState::linear(Wrap::ClampToEdge), scale, 2);
  const shaders::TangentFrame frame{vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)};
  const vec3 expected = normalize(shaders::bumpNormal(frame, {scale * a, 0.0f}, {w, 1.5f}));
  int checked = 0;
  for (size_t v = 0; v < out.vertexCount(); ++v) {
    const float u = out.texcoords[v].x;
    EXPECT_NEAR(out.positions[v].z, scale * a * std::clamp(u, 0.5f / 256, 1 - 0.5f / 256), 1e-5f);
    if (u < 0.1f || u > 0.9f) continue;
    EXPECT_NEAR(out.normals[v].x, expected.x, 1e-5f);
    EXPECT_NEAR(out.normals[v].z, expected.z, 1e-5f);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// A closed sphere displaced by a noisy height map that does not wrap (clamp to edge): the
// seam copies and the pole vertices are displaced alike, so with vertices welded by position
// every edge belongs to exactly two triangles.
TEST(Displacement, SphereStaysClosed) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> r(0.0f, 1.0f);
  const Texture2D h = floatTexture(32, 16, [&](double, double) { return vec4(r(rng)); });
  for (int s : {0, 1, 3}) {
    const Mesh out = displace(makeUVSphere(1.0f, 16, 8), h, SamplerState::linear(Wrap::ClampToEdge), 0.2f, s);
    const std::vector<uint32_t> id = weldByPosition(out);
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (size_t i = 0; i < out.indices.size(); i += 3)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = id[out.indices[i + size_t(k)]], b = id[out.indices[i + size_t(k + 1) % 3]];
        ASSERT_NE(a, b) << "a triangle collapsed";
        ++uses[{std::min(a, b), std::max(a, b)}];
      }
    int open = 0;
    for (const auto& [edge, n] : uses) open += n != 2;
    EXPECT_EQ(open, 0) << "subdivisions " << s;
    // Welded: V - E + F = 2 (a sphere).
    std::set<uint32_t> verts(id.begin(), id.end());
    EXPECT_EQ(int(verts.size()) - int(uses.size()) + int(out.triangleCount()), 2) << s;
    // Coincident vertices share their normal (no lit seam).
    std::map<uint32_t, vec3> normalAt;
    int mismatched = 0;
    for (size_t v = 0; v < out.vertexCount(); ++v)
      mismatched += normalAt.try_emplace(id[v], out.normals[v]).first->second != out.normals[v];
    EXPECT_EQ(mismatched, 0) << s;
  }
}

TEST(Displacement, RejectsBadInput) {
  const Texture2D h = floatTexture(4, 4, [](double, double) { return vec4(0.5f); });
  const Mesh sphere = makeUVSphere(1.0f, 8, 4);
  auto message = [&](const Mesh& m, float scale, int s) {
    try {
      displace(m, h, SamplerState{}, scale, s);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  Mesh noNormals = sphere;
  noNormals.normals.clear();
  EXPECT_NE(message(noNormals, 1, 1).find("normals"), std::string::npos) << message(noNormals, 1, 1);
  Mesh noUV = sphere;
  noUV.texcoords.clear();
  EXPECT_NE(message(noUV, 1, 1).find("texture coordinates"), std::string::npos) << message(noUV, 1, 1);
  EXPECT_NE(message(sphere, 1, 9).find("subdivisions"), std::string::npos);
  EXPECT_NE(message(sphere, 1, -1).find("subdivisions"), std::string::npos);
  EXPECT_NE(message(sphere, NAN, 1).find("scale"), std::string::npos);
  Mesh bad = sphere;
  bad.indices.push_back(9999);
  bad.indices.push_back(0);
  bad.indices.push_back(1);
  EXPECT_NE(message(bad, 1, 1).find("past the last"), std::string::npos) << message(bad, 1, 1);
  EXPECT_EQ(message(sphere, 1, 0), "no error");  // 0 subdivisions is fine
  EXPECT_THROW(subdivideMidpoint(sphere, 9), Error);
  const Texture2D empty;
  EXPECT_THROW(displace(sphere, empty, SamplerState{}, 1.0f, 0), Error);
}
