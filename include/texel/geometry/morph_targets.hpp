// texel/geometry/morph_targets.hpp — morph partners for the slides' "Morphing" vertex
// application: meshes of the same topology (the same vertex count and order, the same
// indices, texture coordinates and parts) as the mesh they are made from, with their
// positions and normals moved, so that p = mix(p0, p1, w) (shading/deform.hpp) blends the
// two vertex by vertex. Use one as SceneObject::morph's target.
//
// Each works about c, the centre of the mesh's bounding box (bounds(mesh).center()); a
// vertex at c stays there with its normal. Tangents, when the mesh has them, are recomputed
// for the new shape (geometry/tangents.hpp).
#pragma once

#include "texel/geometry/mesh.hpp"

namespace texel {

// Every vertex pushed radially onto the sphere of `radius` about c:
//   p' = c + radius (p - c) / |p - c|,  n' = (p - c) / |p - c|.
// Throws texel::Error for a radius that is not a finite number > 0.
Mesh spherify(const Mesh& mesh, float radius);

// Every vertex pushed radially onto the axis-aligned cube of half-size `halfSize` about c:
//   q = p - c,  p' = c + q halfSize / max(|q.x|, |q.y|, |q.z|),
// and n' = the cube's normal there: the unit axis of the largest |q| component, signed;
// on an edge or corner (components tied within 1e-6) the normalised sum of the tied axes.
// Throws texel::Error for a halfSize that is not a finite number > 0.
Mesh cubify(const Mesh& mesh, float halfSize);

// A twist about the vertical axis through c: each vertex turned about +y by
//   theta(p) = radians(degreesPerUnit) (p.y - c.y),
// and its normal carried by the inverse transpose of the map's Jacobian,
//   n' = R(theta) (n - (a . n) e_y),  a = radians(degreesPerUnit) e_y x (p - c)
// (exact: J = R (I + a e_y^T) with a . e_y = 0). Throws texel::Error for a rate that is not
// finite.
Mesh twist(const Mesh& mesh, float degreesPerUnit);

}  // namespace texel
