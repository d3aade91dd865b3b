// texel/geometry/obj.hpp — Wavefront OBJ + MTL import (texel's own reader: geometry/obj_reader.hpp).
//
// v / vt / vn / f with every index form (v, v/vt, v//vn, v/vt/vn, negative = relative to the
// list so far), polygons triangulated in their plane with their winding kept (convex ones as
// the fan (1, k, k+1), concave ones by ear clipping: geometry/polygon.hpp), one part per
// material (usemtl, in ascending material order), map_Kd as the base-colour texture and norm
// (or map_Bump / bump) as the normal texture (paths relative to the folder of the .mtl that
// names them). Numbers are correctly rounded (std::from_chars). Missing normals are computed
// smooth. vt (0, 0) is the image's bottom-left, OBJ's convention.
#pragma once

#include <string>

#include "texel/geometry/mesh.hpp"

namespace texel {

// Throws texel::Error, one line "PATH:LINE: what is wrong" (unreadable, a number that is not
// finite, an index past the last vertex, index 0) or "PATH: no faces". Warnings (a missing
// .mtl, a usemtl no .mtl defines: its faces get material -1), one per line, replace
// `*warnings` when given.
Mesh loadObj(const std::string& path, std::string* warnings = nullptr);

}  // namespace texel
