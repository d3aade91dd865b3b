// Geometric silhouette edges (findEdgeLines in shading/silhouette.hpp, drawEdgeLines in
// scene/scene_passes.hpp): edges between front- and back-facing triangles plus boundary
// edges, counted on a cube and placed on a sphere's outline, with wave and morph applied.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "texel/error.hpp"
#include "texel/geometry/parametric.hpp"
#include "texel/geometry/primitives.hpp"
#include "texel/scene/scene.hpp"
#include "texel/scene/scene_passes.hpp"
#include "texel/shading/silhouette.hpp"

using namespace texel;
using namespace texel::shaders;

namespace {

SceneUniforms lookingFrom(vec3 eye, const mat4& model = mat4(1)) {
  SceneUniforms u;
  u.model = model;
  u.view = lookAt(eye, vec3(0), vec3(0, 1, 0));
  u.modelView = u.view * u.model;
  u.normalMatrix = glm::transpose(glm::inverse(mat3(u.modelView)));
  u.projection = perspective(30.0f, 1.0f, 0.1f, 100.0f);
  return u;
}

}  // namespace

// The cube (24 vertices: each face its own four) seen from the direction of a corner: three
// faces front-facing, three back-facing, and the outline is the hexagon of the six edges
// between them. The face diagonals and the edges between two front (or two back) faces are
// not drawn, nor is anything a boundary once the faces' corners are welded.
TEST(EdgeLines, CubeFromACornerHasSixSilhouetteEdges) {
  const Mesh cube = makeCube(1.0f);
  for (vec3 eye : {vec3(3, 3, 3), vec3(-4, 4, -4), vec3(2.5f, -2.5f, 2.5f)}) {
    const SceneUniforms u = lookingFrom(eye);
    const std::vector<EdgeSegment> edges = findEdgeLines(cube, nullptr, u);
    ASSERT_EQ(edges.size(), 6u);
    // Every end is a corner of the cube, neither the one nearest the eye nor the farthest.
    const mat4 toObject = glm::inverse(u.modelView);
    const vec3 nearest = 0.5f * glm::sign(eye);
    for (const EdgeSegment& e : edges) {
      EXPECT_FALSE(e.boundary);
      for (vec3 p : {e.a, e.b}) {
        const vec3 c = vec3(toObject * vec4(p, 1.0f));
        EXPECT_NEAR(std::abs(c.x), 0.5f, 1e-5f);
        EXPECT_NEAR(std::abs(c.y), 0.5f, 1e-5f);
        EXPECT_NEAR(std::abs(c.z), 0.5f, 1e-5f);
        EXPECT_GT(length(c - nearest), 0.5f);
        EXPECT_GT(length(c + nearest), 0.5f);
      }
    }
  }
  // Seen face-on (from +z, far away) the outline is the front face's four edges.
  EXPECT_EQ(findEdgeLines(cube, nullptr, lookingFrom({0, 0, 10})).size(), 4u);
}

// A UV sphere seen head-on from distance D: the outline is the circle where the eye rays are
// tangent, at angle asin(R / D) off the axis, i.e. radius tan(asin(R/D)) in projected units
// (x_ndc / P[0][0]). The polyhedron's silhouette edges run through vertices near that circle:
// a vertex at angle g from the tangent circle (on the sphere) projects inside it by a
// relative ~g^2/2, with g below one step 2 pi / segments, so every end lies within
// 1 - (2 pi / 64)^2 of the outline radius and not outside it (up to rounding).
TEST(EdgeLines, SphereHeadOnEdgesLieOnTheOutline) {
  const Mesh sphere = makeUVSphere(1.0f, 64, 32);
  const float D = 4.0f;
  for (vec3 dir : {vec3(0, 0, 1), vec3(1, 0, 0), normalize(vec3(1, 2, 3))}) {
    const SceneUniforms u = lookingFrom(D * dir);
    const std::vector<EdgeSegment> edges = findEdgeLines(sphere, nullptr, u);
    const float expected = std::tan(std::asin(1.0f / D));
    const float step = 2.0f * 3.14159265f / 64.0f;
    ASSERT_GT(edges.size(), 64u);  // a closed ring of edges, one or more per longitude or ring step
    double total = 0.0;
    for (const EdgeSegment& e : edges) {
      EXPECT_FALSE(e.boundary);  // the seam and the poles are welded
      for (vec3 p : {e.a, e.b}) {
        const float r = std::hypot(p.x, p.y) / -p.z;  // projected radius (tan of the angle off the axis)
        EXPECT_LE(r, expected * (1.0f + 1e-5f));
        EXPECT_GE(r, expected * (1.0f - step * step));
      }
      total += length(e.b - e.a);
    }
    // The ring's length is about the outline circle's, 2 pi sqrt(1 - (R/D)^2) R (in eye
    // space, at the tangent points), within the zig-zag of the polygon's edges.
    const double circle = 2.0 * 3.14159265 * std::sqrt(1.0 - 1.0 / (D * D));
    EXPECT_GT(total, circle * 0.99);
    EXPECT_LT(total, circle * 1.6);
  }
}

// An open mesh: a flat quad's four sides are boundary edges, the diagonal between its two
// front-facing triangles is not drawn.
TEST(EdgeLines, BoundaryEdgesOfAnOpenMesh) {
  const Mesh quad = makeQuad(2.0f, 1.0f);
  const std::vector<EdgeSegment> edges = findEdgeLines(quad, nullptr, lookingFrom({0.3f, 0.2f, 5}));
  ASSERT_EQ(edges.size(), 4u);
  for (const EdgeSegment& e : edges) EXPECT_TRUE(e.boundary);
}

// The edges follow the vertex stage: the wave moves the quad's ends, the morph the cube.
TEST(EdgeLines, WaveAndMorphMoveTheEdges) {
  Mesh quad = makeQuad(2.0f, 2.0f);
  // Lie the quad in the xz plane (the wave displaces y).
  for (vec3& p : quad.positions) p = vec3(p.x, 0.0f, -p.y);
  for (vec3& n : quad.normals) n = vec3(0, 1, 0);
  SceneUniforms u = lookingFrom({0, 6, 0.01f});
  u.wave = true;
  u.waveParams = Wave{0.25f, 1.0f, 2.0f, 1.0f};
  u.time = 0.5f;
  const mat4 toObject = glm::inverse(u.modelView);
  for (const EdgeSegment& e : findEdgeLines(quad, nullptr, u))
    for (vec3 p : {e.a, e.b}) {
      const vec3 c = vec3(toObject * vec4(p, 1.0f));
      const float want = 0.25f * std::sin(0.5f + c.x) + 0.25f * std::sin(0.5f + 2.0f * c.z);
      EXPECT_NEAR(c.y, want, 1e-5f);
    }
  // Morph a unit cube halfway to a cube of side 3: the outline's corners at |x| = 1.
  const Mesh small = makeCube(1.0f);
  const Mesh big = makeCube(3.0f);
  SceneUniforms m = lookingFrom({6, 6, 6});
  m.morph = true;
  m.morphWeight = 0.5f;
  const std::vector<EdgeSegment> edges = findEdgeLines(small, &big, m);
  ASSERT_EQ(edges.size(), 6u);
  const mat4 back = glm::inverse(m.modelView);
  for (const EdgeSegment& e : edges) EXPECT_NEAR(std::abs(vec3(back * vec4(e.a, 1.0f)).x), 1.0f, 1e-5f);
  const Mesh other = makeUVSphere(1.0f, 8, 4);
  EXPECT_THROW(findEdgeLines(small, &other, m), Error);
  EXPECT_THROW(findEdgeLines(small, nullptr, m), Error);
}

// Drawn: a sphere's edge lines over it, in a colour of their own, lie on its outline.
TEST(EdgeLines, DrawnLinesLieOnTheOutline) {
  Scene s;
  s.width = s.height = 200;
  s.background = vec3(0, 0, 1);
  s.camera.eye = {0, 0, 5};
  s.camera.fovY = 30.0f;
  SceneObject o;
  o.mesh = std::make_shared<Mesh>(makeUVSphere(1.0f, 64, 32));
  o.material.shader = ShaderKind::Toon;
  o.edges = {true, vec3(1, 0, 0), 3.0f};
  s.objects.push_back(o);
  Context ctx(2);
  Framebuffer fb(s.width, s.height);
  renderScene(ctx, fb, s, 0.0f);
  // The outline's radius in pixels: (h/2) tan(asin(1/5)) / tan(15 degrees).
  const float outline = 100.0f * std::tan(std::asin(0.2f)) / std::tan(15.0f * 3.14159265f / 180.0f);
  const uint32_t red = packRGBA8({1, 0, 0, 1});
  int count = 0, far = 0;
  int hitsPerOctant[8] = {};
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      if (fb.color(x, y) != red) continue;
      const float dx = float(x) + 0.5f - 100.0f, dy = float(y) + 0.5f - 100.0f;
      ++count;
      // A 3-pixel line about a polygon within 0.3 % of the circle: within 2.5 pixels.
      if (std::abs(std::hypot(dx, dy) - outline) > 2.5f) ++far;
      const float a = std::atan2(dy, dx) + 3.14159265f;
      ++hitsPerOctant[std::min(7, int(a / (3.14159265f / 4.0f)))];
    }
  EXPECT_EQ(far, 0);
  // The ring is closed all round (2 pi r * ~2-3 pixels of it show; at least half of them).
  EXPECT_GT(count, int(3.14159265f * outline * 2.0f));
  for (int h : hitsPerOctant) EXPECT_GT(h, 20);
}
