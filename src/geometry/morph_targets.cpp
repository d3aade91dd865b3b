// src/geometry/morph_targets.cpp — morph partners of the same topology (spherify, cubify,
// twist) for the slides' morphing vertex shader.
#include "texel/geometry/morph_targets.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "texel/error.hpp"
#include "texel/geometry/tangents.hpp"

namespace texel {

namespace {

void requirePositive(const char* what, const char* name, float value) {
  if (!std::isfinite(value) || value <= 0.0f)
    throw Error(std::string(what) + ": " + name + " must be a finite number > 0, got " + std::to_string(value));
}

// The copy every generator starts from: same indices, texcoords, parts and materials;
// normals sized to the positions.
Mesh partnerOf(const Mesh& mesh, const char* what) {
  validate(mesh, what);
  Mesh m = mesh;
  if (m.normals.size() != m.positions.size()) computeNormals(m);
  return m;
}

void finish(Mesh& m) {
  if (!m.tangents.empty()) computeTangents(m);
}

}  // namespace

Mesh spherify(const Mesh& mesh, float radius) {
  requirePositive("spherify", "radius", radius);
  Mesh m = partnerOf(mesh, "spherify");
  const vec3 c = bounds(mesh).center();
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const vec3 q = m.positions[i] - c;
    const float len = length(q);
    if (!(len > 0.0f) || !std::isfinite(len)) continue;  // at the centre: stays
    const vec3 d = q / len;
    m.positions[i] = c + radius * d;
    m.normals[i] = d;
  }
  finish(m);
  return m;
}

Mesh cubify(const Mesh& mesh, float halfSize) {
  requirePositive("cubify", "halfSize", halfSize);
  Mesh m = partnerOf(mesh, "cubify");
  const vec3 c = bounds(mesh).center();
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const vec3 q = m.positions[i] - c;
    const vec3 a = glm::abs(q);
    const float big = std::max(a.x, std::max(a.y, a.z));
    if (!(big > 0.0f) || !std::isfinite(big)) continue;
    m.positions[i] = c + q * (halfSize / big);
    // The face (or faces, on an edge or corner) the vertex lies on.
    vec3 n(0);
    for (int k = 0; k < 3; ++k)
      if (a[k] >= big * (1.0f - 1e-6f)) n[k] = q[k] > 0.0f ? 1.0f : -1.0f;
    m.normals[i] = normalize(n);
  }
  finish(m);
  return m;
}

Mesh twist(const Mesh& mesh, float degreesPerUnit) {
  if (!std::isfinite(degreesPerUnit))
    throw Error("twist: degreesPerUnit must be a finite number, got " + std::to_string(degreesPerUnit));
  Mesh m = partnerOf(mesh, "twist");
  const vec3 c = bounds(mesh).center();
  const float k = glm::radians(degreesPerUnit);
  const vec3 ey(0, 1, 0);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const vec3 q = m.positions[i] - c;
    const float theta = k * q.y;
    const mat3 R = mat3(glm::rotate(mat4(1), theta, ey));
    m.positions[i] = c + R * q;
    const vec3 a = k * cross(ey, q);
    const vec3 n = R * (m.normals[i] - dot(a, m.normals[i]) * ey);
    const float len = length(n);
    if (len > 0.0f) m.normals[i] = n / len;
  }
  finish(m);
  return m;
}

}  // namespace texel
