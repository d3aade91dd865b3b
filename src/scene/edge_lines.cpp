// edge_lines.cpp — the geometric silhouette of the slides' "Silhouette?" as lines: the mesh
// edges between a front-facing and a back-facing triangle as seen from the eye, plus the
// boundary edges (findEdgeLines, shading/silhouette.hpp), drawn with the pipeline's line
// primitive over the shaded object (drawEdgeLines, scene/scene_passes.hpp).
//
// The lines are drawn with depth test GL_LEQUAL and depth writes (so that an object drawn
// later behind the outline does not cover its outer half), pulled towards the eye in
// clip space by z_clip -= kEdgeDepthBias * w_clip, i.e. z_ndc -= kEdgeDepthBias (window depth
// -= kEdgeDepthBias / 2 with the default depth range), as glPolygonOffset's constant term does
// for the object under them. Why a bias at all: a silhouette edge lies on the surface, and a
// line wider than a pixel spreads over the front triangles beside it, which near a silhouette
// are seen at a grazing angle and so come closer to the eye within a pixel or two; without the
// bias those pixels of the line fail the depth test and the line looks thin and broken.
// 2e-3 in NDC is about 0.08 eye-space units at distance 3 with the default near/far planes
// (0.1, 100): a 2-pixel line's inner half over a unit sphere at that distance. The price: an
// edge less than that behind another surface shows through it.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "texel/error.hpp"
#include "texel/pipeline/draw.hpp"
#include "texel/scene/scene_passes.hpp"
#include "texel/shading/deform.hpp"
#include "texel/shading/silhouette.hpp"

namespace texel {

namespace {

constexpr float kEdgeDepthBias = 2e-3f;

// The canonical vertex of each vertex: the first vertex at the same position (within eps,
// found through a hash grid of cells of side eps, checking the 27 cells around).
std::vector<uint32_t> weldByPosition(const std::vector<vec3>& positions) {
  const size_t n = positions.size();
  std::vector<uint32_t> canon(n);
  vec3 lo(INFINITY), hi(-INFINITY);
  for (const vec3& p : positions)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      lo = min(lo, p);
      hi = max(hi, p);
    }
  const float size = lo.x <= hi.x ? std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) : 0.0f;
  const float eps = std::max(size * 1e-5f, 1e-12f);
  auto cellOf = [&](float c, float origin) { return int64_t(std::floor((c - origin) / eps)); };
  auto key = [](int64_t x, int64_t y, int64_t z) {
    return uint64_t(x) * 0x9E3779B97F4A7C15ull ^ uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^ uint64_t(z) * 0x165667B19E3779F9ull;
  };
  std::unordered_map<uint64_t, std::vector<uint32_t>> grid;
  grid.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const vec3 p = positions[i];
    canon[i] = uint32_t(i);
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) continue;
    const int64_t cx = cellOf(p.x, lo.x), cy = cellOf(p.y, lo.y), cz = cellOf(p.z, lo.z);
    bool found = false;
    for (int64_t dz = -1; dz <= 1 && !found; ++dz)
      for (int64_t dy = -1; dy <= 1 && !found; ++dy)
        for (int64_t dx = -1; dx <= 1 && !found; ++dx) {
          const auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
          if (it == grid.end()) continue;
          for (uint32_t j : it->second) {
            const vec3 d = glm::abs(positions[j] - p);
            if (d.x <= eps && d.y <= eps && d.z <= eps) {
              canon[i] = j;
              found = true;
              break;
            }
          }
        }
    if (!found) grid[key(cx, cy, cz)].push_back(uint32_t(i));  // hash collisions only cost a compare
  }
  return canon;
}

// A line's ends are eye-space positions; the vertex stage projects them and pulls them
// towards the eye by the bias (see the file comment).
struct EdgeLineShader {
  struct Uniforms {
    mat4 projection{1};
    vec4 color{0, 0, 0, 1};
    float bias = kEdgeDepthBias;
  };
  struct Varyings {
    float unused;  // the colour is uniform; a varying struct has at least one float
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    gl.position = u.projection * vec4(vec3(in[0]), 1.0f);
    gl.position.z -= u.bias * gl.position.w;  // z_ndc -= bias
    return {0.0f};
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>&) { return u.color; }
};

}  // namespace

std::vector<EdgeSegment> findEdgeLines(const Mesh& mesh, const Mesh* morphTarget, const shaders::SceneUniforms& u) {
  const size_t n = mesh.positions.size();
  if (u.morph && (!morphTarget || morphTarget->positions.size() != n))
    throw Error("edge lines: the morph target's vertex count (" +
                std::to_string(morphTarget ? morphTarget->positions.size() : 0) + ") differs from the mesh's (" +
                std::to_string(n) + ")");
  // Eye-space positions, moved as surfaceVertex moves them (morph, then wave).
  std::vector<vec3> eye(n);
  for (size_t i = 0; i < n; ++i) {
    vec3 p = mesh.positions[i];
    vec3 normal = i < mesh.normals.size() ? mesh.normals[i] : vec3(0, 0, 1);
    if (u.morph) {
      const vec3 tn = i < morphTarget->normals.size() ? morphTarget->normals[i] : normal;
      applyMorph(u.morphWeight, morphTarget->positions[i], tn, p, normal);
    }
    if (u.wave) applyWave(u.waveParams, u.time, p, normal);
    eye[i] = vec3(u.modelView * vec4(p, 1.0f));
  }
  const std::vector<uint32_t> canon = weldByPosition(mesh.positions);

  // Each triangle's three edges (welded index pairs, smaller first) with its facing; sorted,
  // so that the triangles of one edge are adjacent.
  struct EdgeUse {
    uint64_t key;
    uint8_t front;
  };
  std::vector<EdgeUse> uses;
  uses.reserve(mesh.indices.size());
  for (size_t t = 0; t + 3 <= mesh.indices.size(); t += 3) {
    const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    if (i0 >= n || i1 >= n || i2 >= n)
      throw Error("edge lines: index " + std::to_string(std::max({i0, i1, i2})) + " at triangle " +
                  std::to_string(t / 3) + " is past the last vertex (" + std::to_string(n) + " vertices)");
    const uint32_t c[3] = {canon[i0], canon[i1], canon[i2]};
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;  // no area once welded
    const vec3 normal = cross(eye[i1] - eye[i0], eye[i2] - eye[i0]);
    if (normal == vec3(0)) continue;
    const uint8_t front = dot(normal, -eye[i0]) > 0.0f ? 1 : 0;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = c[k], b = c[(k + 1) % 3];
      uses.push_back({uint64_t(std::min(a, b)) << 32 | uint64_t(std::max(a, b)), front});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) { return x.key < y.key; });

  std::vector<EdgeSegment> edges;
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    bool anyFront = false, anyBack = false;
    for (; j < uses.size() && uses[j].key == uses[i].key; ++j) (uses[j].front ? anyFront : anyBack) = true;
    const bool boundary = j - i == 1;
    if (boundary || (anyFront && anyBack))
      edges.push_back({eye[size_t(uses[i].key >> 32)], eye[size_t(uses[i].key & 0xffffffffu)], boundary});
    i = j;
  }
  return edges;
}

void drawEdgeLines(Context& ctx, Framebuffer& fb, const SceneObject& object, const shaders::SceneUniforms& u) {
  if (!object.mesh) throw Error("edge lines: object '" + object.name + "' has no mesh");
  const std::vector<EdgeSegment> edges =
      findEdgeLines(*object.mesh, object.morph ? object.morph->target.get() : nullptr, u);
  if (edges.empty()) return;
  std::vector<vec3> ends;
  ends.reserve(edges.size() * 2);
  for (const EdgeSegment& e : edges) {
    ends.push_back(e.a);
    ends.push_back(e.b);
  }
  VertexArray va;
  va.setAttrib<vec3>(0, std::span<const vec3>(ends), 3);
  DrawState st;
  st.primitive = Primitive::Lines;
  st.lineWidth = object.edges.width;
  st.depth = {true, DepthFunc::LEqual, true};
  EdgeLineShader::Uniforms lu;
  lu.projection = u.projection;
  lu.color = vec4(object.edges.color, 1.0f);
  draw<EdgeLineShader>(ctx, fb, st, va, lu, DrawCall::arrays(0, ends.size()));
}

}  // namespace texel
