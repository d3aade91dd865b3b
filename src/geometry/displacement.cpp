// Displacement mapping: midpoint subdivision with shared edge midpoints, then p' = p + s d n
// (geometry/displacement.hpp).
#include "texel/geometry/displacement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "texel/error.hpp"
#include "texel/geometry/tangents.hpp"
#include "texel/texture/sample.hpp"

namespace texel {

namespace {

constexpr int kMaxSubdivisions = 8;

void checkSubdivisions(int subdivisions, const char* what) {
  if (subdivisions < 0 || subdivisions > kMaxSubdivisions)
    throw Error(std::string(what) + ": subdivisions must be in 0.." + std::to_string(kMaxSubdivisions) + ", got " +
                std::to_string(subdivisions));
}

vec3 unitOr(vec3 v, vec3 fallback) {
  const float len = length(v);
  return len > 0.0f && std::isfinite(len) ? v / len : fallback;
}

// The midpoint of edge (a, b) on the smooth surface the normals describe: Phong tessellation
// (Boubekeur & Alexa 2008) at the edge's midpoint, p = m + alpha (p* - m) with
// p* = (pi_a(m) + pi_b(m)) / 2, pi_i(q) = q - ((q - p_i).n_i) n_i, and shape factor 1/2, with
// which the midpoint of a circle's chord lands on the circle to fourth order in the angle.
vec3 smoothMidpoint(vec3 pa, vec3 pb, vec3 na, vec3 nb) {
  const vec3 m = (pa + pb) * 0.5f;
  const vec3 star = ((m - dot(m - pa, na) * na) + (m - dot(m - pb, nb) * nb)) * 0.5f;
  const vec3 p = m + 0.5f * (star - m);
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) ? p : m;
}

// One round of midpoint subdivision.
Mesh subdivideOnce(const Mesh& in, bool smooth) {
  Mesh out;
  out.positions = in.positions;
  out.normals = in.normals;
  out.texcoords = in.texcoords;
  out.tangents = in.tangents;
  out.materials = in.materials;
  const bool hasN = !in.normals.empty(), hasT = !in.texcoords.empty(), hasTan = !in.tangents.empty();
  std::unordered_map<uint64_t, uint32_t> midpoints;
  midpoints.reserve(in.indices.size());
  // The midpoint of edge (a, b), made once per sorted pair. The averages are symmetric in a
  // and b (float addition commutes), so the two copies of a seam edge get the same position.
  auto midpoint = [&](uint32_t a, uint32_t b) -> uint32_t {
    const uint64_t key = a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a);
    auto [it, inserted] = midpoints.try_emplace(key, uint32_t(out.positions.size()));
    if (!inserted) return it->second;
    const uint32_t first = a < b ? a : b;  // w from the edge's first vertex
    out.positions.push_back(smooth ? smoothMidpoint(in.positions[a], in.positions[b], unitOr(in.normals[a], vec3(0)),
                                                    unitOr(in.normals[b], vec3(0)))
                                   : (in.positions[a] + in.positions[b]) * 0.5f);
    if (hasN) out.normals.push_back(unitOr(in.normals[a] + in.normals[b], in.normals[first]));
    if (hasT) out.texcoords.push_back((in.texcoords[a] + in.texcoords[b]) * 0.5f);
    if (hasTan) {
      const vec3 t = unitOr(vec3(in.tangents[a]) + vec3(in.tangents[b]), vec3(in.tangents[first]));
      out.tangents.push_back(vec4(t, in.tangents[first].w));
    }
    return it->second;
  };
  out.indices.reserve(in.indices.size() * 4);
  for (size_t i = 0; i + 2 < in.indices.size(); i += 3) {
    const uint32_t a = in.indices[i], b = in.indices[i + 1], c = in.indices[i + 2];
    const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    const uint32_t tris[12] = {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca};
    out.indices.insert(out.indices.end(), tris, tris + 12);
  }
  for (Submesh p : in.parts) {
    p.firstIndex *= 4;
    p.indexCount *= 4;
    out.parts.push_back(p);
  }
  return out;
}

// Vertices that share a position (within a millionth of the mesh's size: a parametric
// surface's pole or seam copies, computed from sin(pi) or cos(2 pi), differ in the last bits)
// and a normal (within about 2.6 degrees): each group lists its vertices. A grid of cells of
// that size, each vertex compared with those in its 27 neighbouring cells.
std::vector<std::vector<uint32_t>> coincidentGroups(const Mesh& mesh) {
  const Bounds b = bounds(mesh);
  const float extent = std::max({b.max.x - b.min.x, b.max.y - b.min.y, b.max.z - b.min.z, 1e-30f});
  const float eps = 1e-6f * extent;
  struct Cell {
    int64_t x, y, z;
    bool operator==(const Cell&) const = default;
  };
  struct CellHash {
    size_t operator()(const Cell& c) const {
      return size_t(c.x) * 0x9E3779B97F4A7C15ull ^ size_t(c.y) * 0xC2B2AE3D27D4EB4Full ^ size_t(c.z) * 0x165667B19E3779F9ull;
    }
  };
  auto cellOf = [&](vec3 p) {
    return Cell{int64_t(std::floor(double(p.x - b.min.x) / eps)), int64_t(std::floor(double(p.y - b.min.y) / eps)),
                int64_t(std::floor(double(p.z - b.min.z) / eps))};
  };
  std::unordered_map<Cell, std::vector<uint32_t>, CellHash> grid;  // cell -> vertices placed there
  std::vector<size_t> groupOf(mesh.positions.size(), 0);
  std::vector<std::vector<uint32_t>> groups;
  grid.reserve(mesh.positions.size());
  for (uint32_t v = 0; v < mesh.positions.size(); ++v) {
    const vec3 p = mesh.positions[v];
    const vec3 n = unitOr(mesh.normals[v], vec3(0, 0, 1));
    bool placed = false;
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      const Cell c = cellOf(p);
      for (int dz = -1; dz <= 1 && !placed; ++dz)
        for (int dy = -1; dy <= 1 && !placed; ++dy)
          for (int dx = -1; dx <= 1 && !placed; ++dx) {
            auto it = grid.find(Cell{c.x + dx, c.y + dy, c.z + dz});
            if (it == grid.end()) continue;
            for (uint32_t o : it->second) {
              const vec3 q = mesh.positions[o];
              if (std::abs(q.x - p.x) <= eps && std::abs(q.y - p.y) <= eps && std::abs(q.z - p.z) <= eps &&
                  dot(unitOr(mesh.normals[o], vec3(0, 0, 1)), n) > 0.999f) {
                groupOf[v] = groupOf[o];
                groups[groupOf[v]].push_back(v);
                placed = true;
                break;
              }
            }
          }
      grid[c].push_back(v);
    }
    if (!placed) {
      groupOf[v] = groups.size();
      groups.push_back({v});
    }
  }
  return groups;
}

}  // namespace

Mesh subdivideMidpoint(const Mesh& mesh, int subdivisions, bool smooth) {
  checkSubdivisions(subdivisions, "subdivideMidpoint");
  validate(mesh, "subdivideMidpoint");
  const double indices = double(mesh.indices.size()) * std::pow(4.0, subdivisions);
  if (indices > double(std::numeric_limits<uint32_t>::max()))
    throw Error("subdivideMidpoint: " + std::to_string(subdivisions) + " subdivisions of " +
                std::to_string(mesh.triangleCount()) + " triangles pass 2^32 indices");
  if (smooth && mesh.normals.size() != mesh.positions.size())
    throw Error("subdivideMidpoint: smooth subdivision needs the mesh's normals");
  Mesh out = mesh;
  for (int s = 0; s < subdivisions; ++s) out = subdivideOnce(out, smooth);
  return out;
}

Mesh displace(const Mesh& mesh, const Texture2D& height, const SamplerState& sampler, float scale, int subdivisions) {
  checkSubdivisions(subdivisions, "displace");
  validate(mesh, "displace");
  if (mesh.normals.size() != mesh.positions.size() || mesh.positions.empty())
    throw Error("displace: the mesh has no normals (displacement moves vertices along them)");
  if (mesh.texcoords.size() != mesh.positions.size())
    throw Error("displace: the mesh has no texture coordinates (the height map is read at them)");
  if (height.levelCount() == 0) throw Error("displace: the height texture has no image");
  if (!std::isfinite(scale)) throw Error("displace: scale is not finite");

  Mesh out = subdivideMidpoint(mesh, subdivisions, true);
  const std::vector<std::vector<uint32_t>> groups = coincidentGroups(out);
  // p' = p + scale d(u, v) n, one height and one normal per group of coincident vertices.
  for (const std::vector<uint32_t>& g : groups) {
    float d = 0.0f;
    vec3 n(0);
    for (uint32_t v : g) {
      d += textureLod(height, sampler, out.texcoords[v], 0.0f).r;
      n += unitOr(out.normals[v], vec3(0, 0, 1));
    }
    d /= float(g.size());
    n = unitOr(n, unitOr(out.normals[g.front()], vec3(0, 0, 1)));
    const vec3 p = out.positions[g.front()] + (scale * d) * n;
    for (uint32_t v : g) out.positions[v] = p;
  }
  computeNormals(out);
  for (const std::vector<uint32_t>& g : groups) {
    if (g.size() < 2) continue;
    vec3 n(0);
    for (uint32_t v : g) n += out.normals[v];
    n = unitOr(n, out.normals[g.front()]);
    for (uint32_t v : g) out.normals[v] = n;
  }
  computeTangents(out);
  return out;
}

}  // namespace texel
