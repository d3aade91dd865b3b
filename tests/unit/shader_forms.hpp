// Shared helper of the unit tests that hold a shader's faster forms to its per-lane form:
// wrappers that hide a shader's pair form (QuadOnly: the rasterizer shades quad by quad) or
// both its quad and pair forms (PerLane: fragment() lane by lane, always forward — the
// reference).
#pragma once

#include "texel/pipeline/draw.hpp"

namespace texel::test {

template <class S>
struct QuadOnly {
  using Uniforms = typename S::Uniforms;
  using Varyings = typename S::Varyings;
  static constexpr bool hiddenSurfaceRemoval = HiddenSurfaceRemovable<S>;
  static constexpr bool varyingsAcrossLanes = raster::ReadsVaryingsAcrossLanes<S>;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return S::vertex(u, in, gl); }
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) { return S::fragment(u, f); }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 c[4]) { S::fragmentQuad(u, q, c); }
};

template <class S>
struct PerLane {
  using Uniforms = typename S::Uniforms;
  using Varyings = typename S::Varyings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return S::vertex(u, in, gl); }
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) { return S::fragment(u, f); }
};

}  // namespace texel::test
