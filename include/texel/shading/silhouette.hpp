// texel/shading/silhouette.hpp — the slides' "Silhouette?": two ways to outline an object.
//
// 1. SilhouetteShader, per fragment: "find the points where |v . n| is small, i.e. where the
//    view vector is almost perpendicular to the surface normal". With V = normalize(-P) (the
//    eye-space point P towards the eye) and n the interpolated normal, normalised,
//      |dot(V, n)| < material.silhouetteThreshold  ->  material.silhouetteColor
//      otherwise                                   ->  Phong-lit (PhongLit, texture and combine mode included)
//    On a sphere the dark band is the ring whose normals are within asin(threshold) of
//    perpendicular to the view; its width on screen therefore depends on the curvature (wide
//    on round parts, thin on flat ones), as the slides' picture shows.
//
// 2. findEdgeLines, geometric: the mesh edges shared by a front-facing and a back-facing
//    triangle as seen from the eye (the silhouette of the polyhedron), plus the boundary
//    edges (used by one triangle only: the rim of an open mesh). renderScene draws them as
//    lines over the object when SceneObject::edges.enabled (drawEdgeLines, scene_passes.hpp;
//    implemented with this in src/scene/edge_lines.cpp).
#pragma once

#include <vector>

#include "texel/geometry/mesh.hpp"
#include "texel/shading/lit.hpp"

namespace texel {

// An edge line's two ends, eye space.
struct EdgeSegment {
  vec3 a, b;
  bool boundary = false;  // used by one triangle only (else a front/back silhouette edge)
};

// The edge lines of `mesh` as drawn with the uniforms u: positions moved as the vertex stage
// moves them (u.morph towards morphTarget's positions with u.morphWeight, then u.wave at
// u.time; shading/deform.hpp) and taken to eye space by u.modelView. A triangle is front-facing
// when its eye-space normal cross(p1 - p0, p2 - p0) points to the eye, dot(n, -p0) > 0
// (counter-clockwise fronts, GL's default). Vertices at the same object-space position
// (within 1e-5 of the mesh's size: UV seams, a cube's per-face corners) are one vertex for
// the adjacency, so seams are not boundaries; triangles with no area after that are left out.
// An edge used by three or more triangles is drawn when their facings differ.
// Throws texel::Error when u.morph is set and morphTarget is null or has another vertex count.
std::vector<EdgeSegment> findEdgeLines(const Mesh& mesh, const Mesh* morphTarget, const shaders::SceneUniforms& u);

namespace shaders {

struct SilhouetteShader {
  using Uniforms = SceneUniforms;
  using Varyings = SurfaceVaryings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return surfaceVaryings(u, in, gl); }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const ShaderMaterial& m = *u.material;
    const Varyings& v = f.in();
    const vec3 V = normalize(-v.eyePos);
    const vec3 n = faceForward(v.normal, f.frontFacing);
    if (std::abs(dot(V, n)) < m.silhouetteThreshold) return vec4(m.silhouetteColor, 1.0f);
    return shadeSurface(u, f, &Varyings::uv, illuminate(u, m, v.eyePos, n, V, Specular::Phong));
  }
};

}  // namespace shaders
}  // namespace texel
