// texel/geometry/terrain.hpp — height fields over the x-z plane: a flat ground grid (the
// finely tessellated plane the slides' wave-motion vertex shader moves), and the slides'
// "Fractals" vertex application, fractal terrain by midpoint displacement (diamond-square)
// or fractional Brownian motion (fBm, a sum of octaves of value noise).
//
// Both meshes lie in x-z centred at the origin, y up, with per vertex:
//   texcoords  u = x / size + 1/2, v = 1/2 - z / size: the image reads upright seen from
//              above with +z toward the viewer (v grows toward -z, away from the viewer);
//   normals    unit, upward (y > 0);
//   tangents   along +x (= dP/du), w = +1 (B = cross(N, T) points to -z, along dP/dv);
// and counter-clockwise triangles seen from +y. Vertices are in rows of constant z: row j
// (v = j/n) at z = (1/2 - j/n) size, from z = +size/2 toward -z; column i (u = i/n) at
// x = (i/n - 1/2) size; vertex (i, j) is index j (n + 1) + i.
#pragma once

#include "texel/geometry/mesh.hpp"

namespace texel {

// A flat square grid in the x-z plane (y = 0, facing +y), `size` on a side, n x n quads:
// (n + 1)^2 vertices, 2 n^2 triangles. Throws texel::Error for n < 1 or n > 4096, or a
// size that is not a finite number > 0.
Mesh makeGroundGrid(float size = 10.0f, int n = 64);

struct TerrainParams {
  enum class Method {
    MidpointDisplacement,  // diamond-square on the 2^detail + 1 grid
    FBm,                   // sum of `octaves` octaves of value noise
  };
  float size = 10.0f;      // side of the square, centred at the origin
  int detail = 7;          // 2^detail + 1 vertices per side (1..11)
  float height = 2.0f;     // y = height * h(x, z), |h| <= the sum of the amplitudes
  float roughness = 0.55f; // H: the amplitude factor from one level (octave) to the next, >= 0
  unsigned seed = 1;
  Method method = Method::MidpointDisplacement;
  int octaves = 6;         // FBm only (1..16)
  float frequency = 3.0f;  // FBm only: lattice cells across `size` at the first octave, > 0
};

// The fractal terrain, y = height * h over the grid.
//
// MidpointDisplacement (Fournier, Fussell & Carpenter 1982; the diamond-square form): the four
// corners start at h = 0. Level l = 0, 1, ..., detail - 1 halves the step s = 2^(detail - l):
// the diamond step sets each square's centre to the mean of its 4 corners plus a_l r, the
// square step each edge midpoint to the mean of its 3 or 4 neighbours at distance s/2 plus
// a_l r, with a_l = roughness^l and r = a hash of (seed, i, j) uniform in [-1, 1). Hence
// |h| <= sum_{l < detail} roughness^l.
//
// FBm: h(x, z) = sum_{o < octaves} roughness^o noise_o(2^o f R_o (x, z) + s_o), with
// f = frequency / size (`frequency` lattice cells across the terrain at the first octave),
// R_o a turn by 1.1 o radians and s_o a hashed shift (so that the octaves' lattices do not
// line up), noise_o = value noise: hashed lattice values in [-1, 1) (seed and octave salted)
// blended with the quintic 6t^5 - 15t^4 + 10t^3, a convex blend, so |noise_o| <= 1. Hence
// |h| <= sum_{o < octaves} roughness^o.
//
// Normals from the height field's central differences (one-sided at the border):
// normalize(-dy/dx, 1, -dy/dz). Deterministic: the same params give the same mesh.
// Throws texel::Error for a parameter outside the ranges above or not finite.
Mesh makeFractalTerrain(const TerrainParams& params);

// The bound on |y| for params: height * (sum of the amplitudes roughness^l over the levels,
// detail of them for midpoint displacement, octaves for fBm).
float terrainHeightBound(const TerrainParams& params);

}  // namespace texel
