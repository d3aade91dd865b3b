// texel/pipeline/fragment.hpp — what a fragment shader sees: its interpolated varyings, the
// GLSL built-ins, and the other pixels of its 2x2 quad, from which dFdx/dFdy come.
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <type_traits>

#include "texel/math.hpp"
#include "texel/pipeline/lane_vec.hpp"

namespace texel {

// GLSL interpolation qualifiers (§4.5 of the GLSL spec).
enum class Qualifier : unsigned char {
  Smooth,         // perspective-correct, unless the draw asks for PerspectiveHint::Fastest
  NoPerspective,  // linear in screen space
  Flat,           // the provoking (last) vertex's value
};

// A shader's Varyings is a struct of floats (float, vec2, vec3, vec4 members).
template <class V>
inline constexpr int varyingFloats = int(sizeof(V) / sizeof(float));

template <class V>
concept VaryingStruct = std::is_trivially_copyable_v<V> && sizeof(V) % sizeof(float) == 0 &&
                        alignof(V) <= alignof(float);

// One qualifier per float of Varyings, in member order. Spans list (qualifier, floats):
//   qualifierSpans<V>({{Qualifier::Flat, 3}, {Qualifier::Smooth, 2}})
template <class V>
using Qualifiers = std::array<Qualifier, size_t(varyingFloats<V>)>;

struct QualifierSpan {
  Qualifier qualifier;
  int floats;
};
template <class V>
constexpr Qualifiers<V> qualifierSpans(std::initializer_list<QualifierSpan> spans) {
  Qualifiers<V> q{};
  size_t i = 0;
  for (const QualifierSpan& s : spans)
    for (int k = 0; k < s.floats && i < q.size(); ++k) q[i++] = s.qualifier;
  return q;
}

// The shader's qualifiers: Shader::qualifiers if it declares them, all smooth otherwise.
template <class Shader>
constexpr Qualifiers<typename Shader::Varyings> shaderQualifiers() {
  if constexpr (requires { Shader::qualifiers; }) {
    return Shader::qualifiers;
  } else {
    Qualifiers<typename Shader::Varyings> q{};
    q.fill(Qualifier::Smooth);
    return q;
  }
}

// Memory shared by the four invocations of one 2x2 quad and emptied for each quad: lookups
// that depend only on the quad (texture() in texture/sample.hpp keeps each 2D lookup of the
// quad there, computed once for all four lanes) go in it. Not GLSL; an implementation aid.
struct QuadScratch {
  static constexpr size_t kBytes = 1024;
  alignas(16) unsigned char bytes[kBytes];
  size_t used = 0;
  unsigned lanes = 0xfu;  // the lanes that will run the shader (bit k: lane k); others are helpers
};

// The four pixels of a quad in the image's reading order: 0 top-left, 1 top-right,
// 2 bottom-left, 3 bottom-right (window y grows upward, so "top" is y + 1). Derivatives
// are coarse, one per quad, as llvmpipe computes them:
//   dFdx = v[1] - v[0],  dFdy = v[0] - v[2].
template <class V>
struct Fragment {
  const std::array<V, 4>* quad = nullptr;
  int lane = 0;
  vec4 fragCoord{};          // gl_FragCoord: window x, y (pixel centre), depth z, 1/w_clip
  bool frontFacing = true;   // gl_FrontFacing
  vec2 pointCoord{};         // gl_PointCoord (points only)
  bool discarded = false;
  QuadScratch* scratch = nullptr;  // the quad's shared memory, when the rasterizer gives one

  const V& in() const { return (*quad)[size_t(lane)]; }
  const V& laneIn(int i) const { return (*quad)[size_t(i)]; }

  void discard() { discarded = true; }  // GLSL's discard

  // dFdx/dFdy of a varying member: f.dFdx(&Varyings::uv)
  template <class T>
  T dFdx(T V::*member) const { return (*quad)[1].*member - (*quad)[0].*member; }
  template <class T>
  T dFdy(T V::*member) const { return (*quad)[0].*member - (*quad)[2].*member; }
  // dFdx/dFdy of any expression of the varyings, evaluated on the quad's lanes exactly as a
  // GPU evaluates it in lockstep: f.dFdx([&](const Varyings& v) { return reflect(...); })
  template <class Fn>
    requires std::is_invocable_v<Fn, const V&>
  auto dFdx(Fn&& fn) const { return fn((*quad)[1]) - fn((*quad)[0]); }
  template <class Fn>
    requires std::is_invocable_v<Fn, const V&>
  auto dFdy(Fn&& fn) const { return fn((*quad)[0]) - fn((*quad)[2]); }
};

// §14.4: gl_PointCoord of a fragment at window position c of a point centred at (x, y) of the
// given size, origin at the point's upper left.
inline vec2 pointCoordOf(vec4 c, float x, float y, float size) {
  return vec2(0.5f + (c.x - x) / size, 0.5f - (c.y - y) / size);
}

// The whole quad, for a shader's optional quad form (draw.hpp): all four lanes' varyings and
// built-ins at once, so that what the lanes share (a 2D lookup's lambda and levels) is computed
// once, without QuadScratch's bookkeeping:
//   static void fragmentQuad(const Uniforms&, QuadFragment<Varyings>& q, vec4 color[4]);
// writes color[k] for each lane k in q.lanes. It must give each running lane exactly what
// fragment() gives it; the helpers (lanes not in q.lanes) only supply derivatives.
template <class V>
struct QuadFragment {
  const std::array<V, 4>* quad = nullptr;
  unsigned lanes = 0xfu;       // bit k: lane k runs (covered, past the depth test)
  int x = 0, y = 0;            // window position of the quad's bottom-left pixel (lane 2)
  const float* z = nullptr;    // window depth per lane
  const float* oneOverW = nullptr;  // 1 / w_clip per lane
  bool frontFacing = true;     // gl_FrontFacing (one triangle: the same for every lane)
  bool isPoint = false;
  float pointX = 0, pointY = 0, pointSize = 0;  // the point's window centre and size (points)
  unsigned discarded = 0;      // bit k: lane k called discard
  // Float k of Varyings in all four lanes, as the rasterizer interpolated them (the same
  // values as in(l)), for arithmetic on whole quads (lane_vec.hpp).
  const Lanes4* varyingLanes = nullptr;

  // gl_FragCoord of a lane: the pixel centre, depth, 1/w (lanes in Fragment's order).
  vec4 fragCoord(int lane) const {
    return vec4(float(x + (lane & 1)) + 0.5f, float(y + 1 - (lane >> 1)) + 0.5f, z[lane], oneOverW[lane]);
  }
  // gl_PointCoord of a lane (points only).
  vec2 pointCoord(int lane) const { return pointCoordOf(fragCoord(lane), pointX, pointY, pointSize); }
  const V& in(int lane) const { return (*quad)[size_t(lane)]; }
  bool runs(int lane) const { return (lanes >> lane) & 1u; }
  void discard(int lane) { discarded |= 1u << lane; }

  // fn(lane) for each running lane, in lane order.
  template <class Fn>
  void forEachLane(Fn&& fn) const {
    for (int l = 0; l < 4; ++l)
      if (runs(l)) fn(l);
  }
  // The per-quad derivatives, as Fragment's: dFdx = v[1] - v[0], dFdy = v[0] - v[2].
  template <class T>
  T dFdx(T V::*member) const { return (*quad)[1].*member - (*quad)[0].*member; }
  template <class T>
  T dFdy(T V::*member) const { return (*quad)[0].*member - (*quad)[2].*member; }

  // A float or vec3 varying of all four lanes at once: q.inQuad(&Varyings::normal).
  Lanes4 inQuad(float V::*member) const { return varyingLanes[floatIndex(member)]; }
  Vec3x4 inQuad(vec3 V::*member) const {
    const Lanes4* p = varyingLanes + floatIndex(member);
    return {p[0], p[1], p[2]};
  }
  // A vec2 varying of each lane, out[l] == in(l).*member, from the floats across the lanes.
  void inLanes(vec2 V::*member, vec2 out[4]) const {
    const Lanes4* p = varyingLanes + floatIndex(member);
    storeInterleaved(p[0], p[1], &out[0].x);
  }

 private:
  template <class T>
  size_t floatIndex(T V::*member) const {
    const V& v = (*quad)[0];
    return size_t(reinterpret_cast<const char*>(&(v.*member)) - reinterpret_cast<const char*>(&v)) / sizeof(float);
  }
};

// Two quads shaded in one call — a 4x2 stamp — for a shader's optional pair form:
//   static void fragmentQuadPair(const Uniforms&, QuadPair<Varyings>& p, vec4 color[8]);
// writes color[4 q + k] for each running lane k of p.quad[q], exactly what fragmentQuad gives
// that lane, so that the rasterizer may shade any two quads of a draw either way. The quads
// need not be neighbours, nor of one triangle: each carries its own built-ins. A pair lane
// l is lane l % 4 of quad l / 4; what the lanes share per quad (lambda, the levels) is still
// per quad, but the texture kernels run both quads in one pass (texture/sample.hpp).
template <class V>
struct QuadPair {
  QuadFragment<V> quad[2];

  unsigned lanes() const { return quad[0].lanes | quad[1].lanes << 4; }  // bit l: pair lane l runs
  bool runs(int l) const { return quad[l >> 2].runs(l & 3); }
  const V& in(int l) const { return quad[l >> 2].in(l & 3); }
  void discard(int l) { quad[l >> 2].discard(l & 3); }
  // fn(l) for each running pair lane, in lane order.
  template <class Fn>
  void forEachLane(Fn&& fn) const {
    for (int l = 0; l < 8; ++l)
      if (runs(l)) fn(l);
  }
};

// Two pairs — four quads — shaded in one call, for a shader's optional two-pair form:
//   static void fragmentQuadPairs(const Uniforms&, QuadPairs<Varyings>& p, vec4 color[16]);
// writes color[8 h + l] for each running lane l of p.pair[h], exactly what fragmentQuadPair
// gives that lane. The rasterizer calls it where it batches a large triangle's quads
// (QuadBatch in rasterizer.hpp); a 2D lookup then chooses the four quads' levels side by side
// before their kernels run (texture/sample.hpp). Lane l is lane l % 8 of pair l / 8.
template <class V>
struct QuadPairs {
  QuadPair<V> pair[2];

  unsigned lanes() const { return pair[0].lanes() | pair[1].lanes() << 8; }  // bit l: lane l runs
  const QuadFragment<V>& quad(int q) const { return pair[q >> 1].quad[q & 1]; }
  bool runs(int l) const { return pair[l >> 3].runs(l & 7); }
  const V& in(int l) const { return pair[l >> 3].in(l & 7); }
  void discard(int l) { pair[l >> 3].discard(l & 7); }
  // fn(l) for each running lane, in lane order.
  template <class Fn>
  void forEachLane(Fn&& fn) const {
    for (int l = 0; l < 16; ++l)
      if (runs(l)) fn(l);
  }
};

// What a vertex shader writes besides its varyings: gl_Position and gl_PointSize.
struct VertexOut {
  vec4 position{0, 0, 0, 1};  // gl_Position, clip space
  float pointSize = 0.0f;     // gl_PointSize; 0 = use DrawState::pointSize
};

}  // namespace texel
