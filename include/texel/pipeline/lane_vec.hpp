// texel/pipeline/lane_vec.hpp — GLSL's vec3 over the four lanes of a quad, for the arithmetic
// of a shader's quad form (QuadFragment in fragment.hpp).
//
// Each component is a Lanes4 and each function performs glm's operations on every lane in
// glm's order, so that a lane's result is bit for bit what the one-lane vec3 code computes:
//   dot(a, b) = (ax bx + ay by) + az bz,   length(v) = sqrt(dot(v, v)),
//   normalize(v) = v * (1 / sqrt(dot(v, v))),   reflect(I, N) = I - N * dot(N, I) * 2,
//   cross(a, b) = (ay bz - by az, az bx - bz ax, ax by - bx ay),
//   m * v = ((m[0][c] vx + m[1][c] vy) + m[2][c] vz) for each component c.
#pragma once

#include "texel/math.hpp"
#include "texel/pipeline/quad_lanes.hpp"

namespace texel {

using raster::Lanes4;
using raster::Mask4;

struct Vec3x4 {
  Lanes4 x, y, z;

  static Vec3x4 splat(vec3 v) { return {Lanes4::splat(v.x), Lanes4::splat(v.y), Lanes4::splat(v.z)}; }
  vec3 lane(int l) const { return vec3(x[l], y[l], z[l]); }

  friend Vec3x4 operator+(const Vec3x4& a, const Vec3x4& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3x4 operator-(const Vec3x4& a, const Vec3x4& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3x4 operator*(const Vec3x4& a, const Vec3x4& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
  friend Vec3x4 operator*(const Vec3x4& a, Lanes4 s) { return {a.x * s, a.y * s, a.z * s}; }
  friend Vec3x4 operator/(const Vec3x4& a, Lanes4 s) { return {a.x / s, a.y / s, a.z / s}; }
  friend Vec3x4 operator-(const Vec3x4& a) { return {-a.x, -a.y, -a.z}; }
};

inline Lanes4 dot(const Vec3x4& a, const Vec3x4& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Lanes4 length(const Vec3x4& v) { return sqrt(dot(v, v)); }
inline Vec3x4 normalize(const Vec3x4& v) { return v * (Lanes4::splat(1.0f) / sqrt(dot(v, v))); }
inline Vec3x4 reflect(const Vec3x4& i, const Vec3x4& n) { return i - n * dot(n, i) * Lanes4::splat(2.0f); }
inline Vec3x4 cross(const Vec3x4& a, const Vec3x4& b) {
  return {a.y * b.z - b.y * a.z, a.z * b.x - b.z * a.x, a.x * b.y - b.x * a.y};
}
// The matrix product m * v, each lane's vector by the same matrix.
inline Vec3x4 operator*(const mat3& m, const Vec3x4& v) {
  auto component = [&](int c) {
    return Lanes4::splat(m[0][c]) * v.x + Lanes4::splat(m[1][c]) * v.y + Lanes4::splat(m[2][c]) * v.z;
  };
  return {component(0), component(1), component(2)};
}
// m ? a : b, lane by lane.
inline Vec3x4 select(Mask4 m, const Vec3x4& a, const Vec3x4& b) {
  return {raster::select(m, a.x, b.x), raster::select(m, a.y, b.y), raster::select(m, a.z, b.z)};
}

}  // namespace texel
