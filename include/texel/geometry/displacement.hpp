// texel/geometry/displacement.hpp — displacement mapping (the slides' "Displacement mapping:
// displaces and retessellates geometry along normal (perpendicular to surface) according to
// value range in image map"): the mesh is subdivided, then every vertex moves along its
// normal by the height map, p' = p + scale d(u, v) n, and the normals are recomputed. The
// same p' = p + d n that bump mapping (shading/bump_mapping.hpp) only pretends, through the
// normal; with scale = material.bumpStrength the two show the same relief.
#pragma once

#include "texel/geometry/mesh.hpp"
#include "texel/texture/sampler.hpp"
#include "texel/texture/texture2d.hpp"

namespace texel {

// The mesh's indices after `subdivisions` rounds of midpoint subdivision (each triangle
// a, b, c becomes a, ab, ca / ab, b, bc / ca, bc, c / ab, bc, ca, counter-clockwise kept).
// A new vertex is made once per edge, keyed by the edge's sorted index pair, so triangles that
// share an edge share its midpoints (no cracks, no T-junctions): one round turns V vertices,
// E edges and T triangles into V + E vertices and 4 T triangles. Positions, normals
// (renormalised), texture coordinates and tangents (xyz renormalised, w from the edge's first
// vertex) are averaged at each midpoint; the parts' ranges are scaled by 4 per round and the
// materials kept. With `smooth`, a midpoint is not the chord's but lies on the smooth surface
// the normals describe (Phong tessellation, Boubekeur & Alexa 2008, at the edge midpoint with
// shape factor 1/2: m + ((pi_a(m) + pi_b(m)) / 2 - m) / 2, pi_i the projection onto vertex i's
// tangent plane; on a sphere the midpoints land on it to fourth order in the edge's angle, and
// flat parts stay flat), so a coarse mesh's facets do not survive the subdivision; it needs
// normals. Needs 0 <= subdivisions <= 8 (throws texel::Error otherwise, or when the result
// would pass 2^32 indices).
Mesh subdivideMidpoint(const Mesh& mesh, int subdivisions, bool smooth = false);

// Displacement mapping: subdivideMidpoint(mesh, subdivisions, smooth = true) (the smooth
// surface's midpoints: the displaced relief is not laid over the base mesh's flat facets),
// then for every vertex
//   p' = p + scale d(u, v) n,   d = textureLod(height, sampler, uv, 0).r
// (n the interpolated unit normal, (u, v) the vertex's texture coordinates), then smooth
// normals (computeNormals) and tangents (computeTangents) of the displaced surface.
// Vertices that share a position (to a millionth of the mesh's size) and a normal (a UV seam's
// two copies, a pole's per-segment vertices) are displaced by their mean height and get their mean recomputed normal, so the
// seam stays closed and unlit seams do not show, even where the height map does not wrap.
// Throws texel::Error when the mesh has no normals or no texture coordinates (naming which),
// is malformed (validate()), the height texture has no level 0, scale is not finite, or
// subdivisions is outside 0..8.
Mesh displace(const Mesh& mesh, const Texture2D& height, const SamplerState& sampler, float scale, int subdivisions);

}  // namespace texel
