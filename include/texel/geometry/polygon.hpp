// texel/geometry/polygon.hpp — a planar polygon (an OBJ face of n corners) as n - 2 triangles.
//
// Ear clipping (Meisters' two-ears theorem, 1975: a simple polygon of n > 3 corners has at
// least two ears; cutting one off leaves a simple polygon of n - 1), so that concave faces
// come out right: a fan (0, k, k+1) from a corner that cannot see the whole polygon puts
// triangles outside it and over each other.
//
//   * The polygon's plane: its normal N by Newell's method, N = sum over edges (i, j = i+1)
//     of ((y_i - y_j)(z_i + z_j), (z_i - z_j)(x_i + x_j), (x_i - x_j)(y_i + y_j)) = twice the
//     vector area. The corners are projected by dropping N's largest axis (an affine map of
//     the plane, exact on the float coordinates), mirrored where N points down that axis, so
//     that the projected polygon is counter-clockwise; every test below is then a sign.
//   * n == 3: the triangle (0, 1, 2). A strictly convex polygon (every turn strictly to the
//     left, and turning once around: the edges' components along the first projected axis
//     change sign twice): the fan (0, k, k+1), k = 1 .. n-2, the triangulation OBJ readers
//     have always given it.
//   * Otherwise an ear is a corner b, with neighbours a and c, that turns strictly left and
//     whose triangle (a, b, c) holds no other remaining corner, the boundary counting as
//     inside (only corners that do not turn left can lie in it: it is enough to test those).
//     Walking on from b after each cut (the fan for a convex polygon), the ear's triangle
//     (a, b, c) is appended and b removed until three corners are left, the last triangle.
//     The tests are in double on the float coordinates, and a point nearer a line than 2^-20
//     times the polygon's largest coordinate (8 to 16 float ulps of it) counts as on it: a
//     turn that small is no turn, a corner that close to an ear's triangle is in it. So the
//     rounding of a polygon in a tilted plane neither makes slivers of collinear corners nor
//     lets a diagonal graze a reflex corner: it is cut as it would be in an axis plane.
//
// Every triangle keeps the polygon's winding: counter-clockwise seen from the side N points
// to stays counter-clockwise. Always exactly n - 2 triangles for n >= 3 corners (none for
// fewer); degenerate input gives zero-area (or, self-intersecting, overlapping) triangles,
// never fewer, and always terminates:
//   * a corner at the position of the next one (a repeated corner): cut when the walk reaches
//     it, a zero-area triangle (n corners with a repeat cannot make n - 2 proper triangles);
//   * when a whole pass round the polygon finds no ear (collinear corners on the diagonals,
//     self-intersecting input), the least bad corner is cut: one that does not turn (a
//     collinear corner, a zero-area triangle that leaves the area unchanged), else a left
//     turn whose triangle has other corners only on its boundary, else any left turn, else
//     the current corner;
//   * zero net area (all corners collinear or coincident, a figure-eight whose loops cancel,
//     non-finite coordinates): the fan, as for convex polygons; it covers nothing.
// Cost: O(n) for triangles and convex polygons, no allocation up to 32 corners; ear clipping
// tries up to n corners per cut at O(n) each: O(n^2) for the usual face, O(n^3) at worst.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "texel/math.hpp"

namespace texel {

// Appends to `triangles` three corner indices (0-based, into `corners`) per triangle, n - 2
// triangles for n = corners.size() >= 3, none for n < 3.
void triangulatePolygon(std::span<const vec3> corners, std::vector<uint32_t>& triangles);

}  // namespace texel
