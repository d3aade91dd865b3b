// src/geometry/terrain.cpp — the ground grid and the slides' fractal terrain (midpoint
// displacement / diamond-square, and fBm of value noise) as x-z height fields.
#include "texel/geometry/terrain.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "texel/error.hpp"
#include "texel/hash.hpp"

namespace texel {

namespace {

// lowbias32 (C. Wellons) over the mixed inputs: the terrain's only randomness.
uint32_t hash4(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  return lowbias32(a * 0x9E3779B9u ^ (b + 0x632BE59Bu) * 0x85EBCA6Bu ^ (c + 0x1B873593u) * 0xC2B2AE35u ^ d * 0x27D4EB2Fu);
}
// Uniform in [-1, 1).
float signedRandom(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
  return 2.0f * hashToUnit(hash4(a, b, c, d)) - 1.0f;
}

void requireSize(const char* what, float size) {
  if (!std::isfinite(size) || size <= 0.0f)
    throw Error(std::string(what) + ": size must be a finite number > 0, got " + std::to_string(size));
}

// The (n + 1)^2 grid of heights y[j (n + 1) + i] as a mesh (layout in terrain.hpp).
Mesh heightFieldMesh(float size, int n, const std::vector<float>& y) {
  const int row = n + 1;
  const float step = size / float(n);
  Mesh m;
  m.positions.resize(size_t(row) * size_t(row));
  m.normals.resize(m.positions.size());
  m.texcoords.resize(m.positions.size());
  m.tangents.resize(m.positions.size());
  auto at = [&](int i, int j) { return y[size_t(j) * size_t(row) + size_t(i)]; };
  for (int j = 0; j < row; ++j) {
    const float v = float(j) / float(n);
    for (int i = 0; i < row; ++i) {
      const float u = float(i) / float(n);
      const size_t k = size_t(j) * size_t(row) + size_t(i);
      m.positions[k] = vec3((u - 0.5f) * size, at(i, j), (0.5f - v) * size);
      m.texcoords[k] = vec2(u, v);
      // Central differences (one-sided at the border). x grows with i; z falls as j grows.
      const int i0 = i > 0 ? i - 1 : i, i1 = i < n ? i + 1 : i;
      const int j0 = j > 0 ? j - 1 : j, j1 = j < n ? j + 1 : j;
      const float dydx = (at(i1, j) - at(i0, j)) / (float(i1 - i0) * step);
      const float dydz = (at(i, j1) - at(i, j0)) / (-float(j1 - j0) * step);
      const vec3 N = normalize(vec3(-dydx, 1.0f, -dydz));
      m.normals[k] = N;
      // T along dP/du = (1, dy/dx, 0) per unit x, made orthogonal to N; B = cross(N, T)
      // points along dP/dv (toward -z), so w = +1.
      const vec3 T = vec3(1.0f, dydx, 0.0f);
      m.tangents[k] = vec4(normalize(T - dot(T, N) * N), 1.0f);
    }
  }
  m.indices.reserve(size_t(n) * size_t(n) * 6);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = uint32_t(j * row + i), b = a + 1, c = a + uint32_t(row), d = c + 1;
      // Counter-clockwise seen from +y: (i, j) -> (i+1, j) -> (i, j+1), as row j+1 lies toward -z.
      m.indices.insert(m.indices.end(), {a, b, c, b, d, c});
    }
  return m;
}

float amplitudeSum(float roughness, int levels) {
  double s = 0.0, a = 1.0;
  for (int l = 0; l < levels; ++l, a *= double(roughness)) s += a;
  return float(s);
}

void checkParams(const TerrainParams& p) {
  requireSize("terrain", p.size);
  if (p.detail < 1 || p.detail > 11)
    throw Error("terrain: detail must be 1..11 (2^detail + 1 vertices per side), got " + std::to_string(p.detail));
  if (!std::isfinite(p.height))
    throw Error("terrain: height must be a finite number, got " + std::to_string(p.height));
  if (!std::isfinite(p.roughness) || p.roughness < 0.0f)
    throw Error("terrain: roughness must be a finite number >= 0, got " + std::to_string(p.roughness));
  if (p.method == TerrainParams::Method::FBm && (p.octaves < 1 || p.octaves > 16))
    throw Error("terrain: octaves must be 1..16, got " + std::to_string(p.octaves));
  if (p.method == TerrainParams::Method::FBm && (!std::isfinite(p.frequency) || p.frequency <= 0.0f))
    throw Error("terrain: frequency must be a finite number > 0, got " + std::to_string(p.frequency));
}

// Diamond-square on the (2^detail + 1)^2 grid, corners 0; unit amplitude at level 0.
std::vector<float> midpointDisplacement(int detail, float roughness, uint32_t seed) {
  const int n = 1 << detail, row = n + 1;
  std::vector<float> h(size_t(row) * size_t(row), 0.0f);
  auto at = [&](int i, int j) -> float& { return h[size_t(j) * size_t(row) + size_t(i)]; };
  auto r = [&](int i, int j) { return signedRandom(seed, uint32_t(i), uint32_t(j), 0x7E77A1Du); };
  float a = 1.0f;
  for (int s = n; s > 1; s /= 2, a *= roughness) {
    const int half = s / 2;
    // Diamond step: the centre of each s x s square.
    for (int j = half; j < n; j += s)
      for (int i = half; i < n; i += s)
        at(i, j) = 0.25f * (at(i - half, j - half) + at(i + half, j - half) + at(i - half, j + half) +
                            at(i + half, j + half)) +
                   a * r(i, j);
    // Square step: the edge midpoints, from the neighbours half a step away that exist.
    for (int j = 0; j <= n; j += half)
      for (int i = (j / half) % 2 == 0 ? half : 0; i <= n; i += s) {
        float sum = 0.0f;
        int count = 0;
        if (i >= half) sum += at(i - half, j), ++count;
        if (i + half <= n) sum += at(i + half, j), ++count;
        if (j >= half) sum += at(i, j - half), ++count;
        if (j + half <= n) sum += at(i, j + half), ++count;
        at(i, j) = sum / float(count) + a * r(i, j);
      }
  }
  return h;
}

// Value noise: hashed lattice values in [-1, 1) blended with the quintic fade.
float valueNoise(float x, float z, uint32_t seed, uint32_t octave) {
  const float fx = std::floor(x), fz = std::floor(z);
  const int ix = int(fx), iz = int(fz);
  auto fade = [](float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); };
  const float tx = fade(x - fx), tz = fade(z - fz);
  auto L = [&](int i, int k) { return signedRandom(seed, uint32_t(ix + i), uint32_t(iz + k), octave); };
  const float a = L(0, 0) + (L(1, 0) - L(0, 0)) * tx;
  const float b = L(0, 1) + (L(1, 1) - L(0, 1)) * tx;
  return a + (b - a) * tz;
}

}  // namespace

Mesh makeGroundGrid(float size, int n) {
  requireSize("ground grid", size);
  if (n < 1 || n > 4096) throw Error("ground grid: n must be 1..4096 quads per side, got " + std::to_string(n));
  return heightFieldMesh(size, n, std::vector<float>(size_t(n + 1) * size_t(n + 1), 0.0f));
}

float terrainHeightBound(const TerrainParams& p) {
  checkParams(p);
  const int levels = p.method == TerrainParams::Method::FBm ? p.octaves : p.detail;
  return std::abs(p.height) * amplitudeSum(p.roughness, levels);
}

Mesh makeFractalTerrain(const TerrainParams& p) {
  checkParams(p);
  const int n = 1 << p.detail, row = n + 1;
  std::vector<float> h;
  if (p.method == TerrainParams::Method::MidpointDisplacement) {
    h = midpointDisplacement(p.detail, p.roughness, p.seed);
  } else {
    h.assign(size_t(row) * size_t(row), 0.0f);
    // Octave o: frequency 2^o f, its lattice turned by kTurn o radians (so the value noise's
    // axis-aligned creases of different octaves do not line up) and shifted by a hash.
    constexpr float kTurn = 1.1f;
    std::vector<vec2> axisU(size_t(p.octaves)), axisV(size_t(p.octaves)), shift(size_t(p.octaves));
    float freq = p.frequency / p.size;
    for (int o = 0; o < p.octaves; ++o, freq *= 2.0f) {
      const float c = std::cos(kTurn * float(o)), s = std::sin(kTurn * float(o));
      axisU[size_t(o)] = freq * vec2(c, s);
      axisV[size_t(o)] = freq * vec2(-s, c);
      shift[size_t(o)] = 64.0f * vec2(signedRandom(p.seed, uint32_t(o), 1, 0x5A17u), signedRandom(p.seed, uint32_t(o), 2, 0x5A17u));
    }
    for (int j = 0; j < row; ++j)
      for (int i = 0; i < row; ++i) {
        const vec2 q(float(i) / float(n) * p.size, float(j) / float(n) * p.size);
        float sum = 0.0f, a = 1.0f;
        for (int o = 0; o < p.octaves; ++o, a *= p.roughness) {
          const size_t k = size_t(o);
          sum += a * valueNoise(dot(axisU[k], q) + shift[k].x, dot(axisV[k], q) + shift[k].y, p.seed, uint32_t(o));
        }
        h[size_t(j) * size_t(row) + size_t(i)] = sum;
      }
  }
  for (float& y : h) y *= p.height;
  return heightFieldMesh(p.size, n, h);
}

}  // namespace texel
