// Shared helper of the unit tests that hold a shader's faster forms to its per-lane form:
// wrappers that hide a shader's two-pair form (PairOnly: the rasterizer's batches go two
// quads at a time), its pair and two-pair forms (QuadOnly: quad by quad) or all of its quad
// forms (PerLane: fragment() lane by lane, always forward — the reference).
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
struct PairOnly : QuadOnly<S> {
  static void fragmentQuadPair(const typename S::Uniforms& u, QuadPair<typename S::Varyings>& p, vec4 c[8]) {
    S::fragmentQuadPair(u, p, c);
  }
};

template <class S>
struct PerLane {
  using Uniforms = typename S::Uniforms;
  using Varyings = typename S::Varyings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return S::vertex(u, in, gl); }
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) { return S::fragment(u, f); }
};

}  // namespace texel::test
