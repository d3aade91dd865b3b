// texel/pipeline/rasterizer.hpp — walks a set-up triangle over one tile in 2x2 quads,
// interpolates the varyings, runs the fragment shader, and does the per-fragment operations
// (depth test §17.3.4, blending §17.3.6, writes).
//
// Every quad that touches the triangle is shaded on all four pixels, the uncovered ones as
// helper invocations whose results are only used for derivatives, as on a GPU.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "texel/pipeline/context.hpp"  // kTileSize
#include "texel/pipeline/fragment.hpp"
#include "texel/pipeline/framebuffer.hpp"
#include "texel/pipeline/quad_lanes.hpp"
#include "texel/pipeline/setup.hpp"
#include "texel/pipeline/state.hpp"

namespace texel::raster {

inline bool depthPasses(DepthFunc func, float z, float stored) {
  switch (func) {
    case DepthFunc::Never: return false;
    case DepthFunc::Less: return z < stored;
    case DepthFunc::Equal: return z == stored;
    case DepthFunc::LEqual: return z <= stored;
    case DepthFunc::Greater: return z > stored;
    case DepthFunc::NotEqual: return z != stored;
    case DepthFunc::GEqual: return z >= stored;
    case DepthFunc::Always: return true;
  }
  return false;
}
// The same test on a quad's four lanes: bit k set where lane k passes.
inline unsigned depthPasses(DepthFunc func, Lanes4 z, Lanes4 stored) {
  switch (func) {
    case DepthFunc::Never: return 0u;
    case DepthFunc::Less: return (z < stored).bits();
    case DepthFunc::Equal: return (z == stored).bits();
    case DepthFunc::LEqual: return (z <= stored).bits();
    case DepthFunc::Greater: return (z > stored).bits();
    case DepthFunc::NotEqual: return (z != stored).bits();
    case DepthFunc::GEqual: return (z >= stored).bits();
    case DepthFunc::Always: return 0xfu;
  }
  return 0u;
}

inline vec4 blendFactor(BlendFactor f, vec4 src, vec4 dst) {
  switch (f) {
    case BlendFactor::Zero: return vec4(0);
    case BlendFactor::One: return vec4(1);
    case BlendFactor::SrcColor: return src;
    case BlendFactor::OneMinusSrcColor: return vec4(1) - src;
    case BlendFactor::DstColor: return dst;
    case BlendFactor::OneMinusDstColor: return vec4(1) - dst;
    case BlendFactor::SrcAlpha: return vec4(src.a);
    case BlendFactor::OneMinusSrcAlpha: return vec4(1 - src.a);
    case BlendFactor::DstAlpha: return vec4(dst.a);
    case BlendFactor::OneMinusDstAlpha: return vec4(1 - dst.a);
  }
  return vec4(0);
}

// §17.3.6: the source is clamped to [0, 1] for a UNORM colour buffer before blending.
inline vec4 blend(const BlendState& b, vec4 src, vec4 dst) {
  src = clamp(src, vec4(0), vec4(1));
  const vec4 fs(vec3(blendFactor(b.srcRGB, src, dst)), blendFactor(b.srcAlpha, src, dst).a);
  const vec4 fd(vec3(blendFactor(b.dstRGB, src, dst)), blendFactor(b.dstAlpha, src, dst).a);
  switch (b.equation) {
    case BlendEquation::Add: return src * fs + dst * fd;
    case BlendEquation::Subtract: return src * fs - dst * fd;
    case BlendEquation::ReverseSubtract: return dst * fd - src * fs;
    case BlendEquation::Min: return min(src, dst);
    case BlendEquation::Max: return max(src, dst);
  }
  return src;
}

// Lanes of a quad at (qx, qy), in reading order (see Fragment): offsets in pixels.
inline constexpr int kLaneDX[4] = {0, 1, 0, 1};
inline constexpr int kLaneDY[4] = {1, 1, 0, 0};

// The raster area of one tile: [x0, x1) x [y0, y1), already inside framebuffer and scissor.
struct TileRect {
  int x0, y0, x1, y1;
};

// Which lanes of the quad at (qx, qy) lie inside the tile rectangle.
inline unsigned lanesInside(const TileRect& r, int qx, int qy) {
  const unsigned left = qx >= r.x0 && qx < r.x1, right = qx + 1 >= r.x0 && qx + 1 < r.x1;
  const unsigned top = qy + 1 >= r.y0 && qy + 1 < r.y1, bottom = qy >= r.y0 && qy < r.y1;
  return (left & top) | (right & top) << 1 | (left & bottom) << 2 | (right & bottom) << 3;
}

// Whether a shader has the optional quad form (QuadFragment in fragment.hpp).
template <class Shader>
concept HasQuadForm = requires(const typename Shader::Uniforms& u, QuadFragment<typename Shader::Varyings>& q,
                               vec4* colors) { Shader::fragmentQuad(u, q, colors); };
// A triangle's interpolation planes with each value already in all four lanes: made once per
// triangle and tile, used by every quad. DepthPlanes is the depth plane alone, what QuadDepth
// and the depth pass (depth_pass.hpp) read.
struct DepthPlanes {
  Lanes4 invArea, z0, dz1, dz2;

  template <int N>
  static DepthPlanes of(const setup::Triangle<N>& t) {
    return {Lanes4::splat(t.invArea), Lanes4::splat(t.z0), Lanes4::splat(t.dz1), Lanes4::splat(t.dz2)};
  }
};
template <int N>
struct LanePlanes : DepthPlanes {
  Lanes4 invW0, invW1, invW2;
  Lanes4 a0[N > 0 ? N : 1], d1[N > 0 ? N : 1], d2[N > 0 ? N : 1];  // a0 holds a flat varying's value

  template <class Shader>
  static LanePlanes of(const setup::Triangle<N>& t) {
    static constexpr auto kQualifiers = shaderQualifiers<Shader>();
    LanePlanes p;
    static_cast<DepthPlanes&>(p) = DepthPlanes::of(t);
    p.invW0 = Lanes4::splat(t.invW[0]);
    p.invW1 = Lanes4::splat(t.invW[1]);
    p.invW2 = Lanes4::splat(t.invW[2]);
    for (int k = 0; k < N; ++k) {
      const bool flat = kQualifiers[size_t(k)] == Qualifier::Flat;
      p.a0[k] = Lanes4::splat(flat ? t.flat[k] : t.a0[size_t(k)]);
      p.d1[k] = Lanes4::splat(t.d1[size_t(k)]);
      p.d2[k] = Lanes4::splat(t.d2[size_t(k)]);
    }
    return p;
  }
};

// Stores the values of the lanes in `lanes` of a quad to the buffer rows[0] (lanes 0, 1: the
// top row) and rows[1] (lanes 2, 3).
template <class T>
void writeLanes(T* const rows[2], const T v[4], unsigned lanes) {
  if (lanes == 0xfu) {
    std::memcpy(rows[0], v, 2 * sizeof(T));
    std::memcpy(rows[1], v + 2, 2 * sizeof(T));
    return;
  }
  for (int l = 0; l < 4; ++l)
    if (lanes & (1u << l)) rows[l >> 1][l & 1] = v[l];
}

// The edge functions at the centre of the pixel (x, y), exactly (integers), of a triangle's
// edges t.A, t.B, t.C (setup::Triangle, DepthTriangle).
template <class Edges>
void edgesAt(const Edges& t, int x, int y, int64_t e[3]) {
  const int64_t px = int64_t(x) * setup::kOne + setup::kHalf, py = int64_t(y) * setup::kOne + setup::kHalf;
  for (int i = 0; i < 3; ++i) e[i] = t.A[size_t(i)] * px + t.B[size_t(i)] * py + t.C[size_t(i)];
}

// Each edge function's step over one pixel in x and in y, and each lane's offset from lane 2
// (the quad's bottom-left pixel), for one triangle; edges 1 and 2 also by lane (lanes1,
// lanes2), for QuadDepth's conversion.
struct EdgeSteps {
  int64_t stepX[3], stepY[3], laneOffset[4][3];
  alignas(16) int64_t lanes1[4], lanes2[4];
  // Whether edges 1 and 2 lie in [-2^51, 2^51) on every pixel that a quad of the triangle
  // can reach (its box, two pixels wider on each side), so that Lanes4::fromInt64Below2p51
  // takes them: true but for triangles of about 2^17 pixels or more, which the guard band allows.
  bool below2p51;

  template <int N>
  static EdgeSteps of(const setup::Triangle<N>& t) {
    EdgeSteps s;
    for (int i = 0; i < 3; ++i) {
      s.stepX[i] = t.A[size_t(i)] * setup::kOne;
      s.stepY[i] = t.B[size_t(i)] * setup::kOne;
      for (int l = 0; l < 4; ++l) s.laneOffset[l][i] = s.stepX[i] * kLaneDX[l] + s.stepY[i] * kLaneDY[l];
    }
    for (int l = 0; l < 4; ++l) {
      s.lanes1[l] = s.laneOffset[l][1];
      s.lanes2[l] = s.laneOffset[l][2];
    }
    // An edge function is linear: over the box, |E| <= |E(corner)| + |A| width + |B| height.
    constexpr int64_t kLimit = int64_t(1) << 51;
    int64_t e[3];
    edgesAt(t, t.minX - 2, t.minY - 2, e);
    const int64_t w = int64_t(t.maxX - t.minX + 4), h = int64_t(t.maxY - t.minY + 4);
    auto bound = [&](int i) { return std::abs(e[i]) + std::abs(s.stepX[i]) * w + std::abs(s.stepY[i]) * h; };
    s.below2p51 = bound(1) < kLimit && bound(2) < kLimit;
    return s;
  }
};

// The screen-space barycentrics l1, l2 of a quad's four lanes and their window depth, from
// the edge functions e at lane 2.
struct QuadDepth {
  Lanes4 l1, l2, z;

  static QuadDepth of(const DepthPlanes& planes, const int64_t e[3], const EdgeSteps& s) {
    QuadDepth d;
    if (s.below2p51) {  // the common case: the same floats, converted two lanes at a time
      d.l1 = Lanes4::fromInt64Below2p51(e[1], s.lanes1) * planes.invArea;
      d.l2 = Lanes4::fromInt64Below2p51(e[2], s.lanes2) * planes.invArea;
    } else {
      int64_t e1[4], e2[4];
      for (int l = 0; l < 4; ++l) {
        e1[l] = e[1] + s.laneOffset[l][1];
        e2[l] = e[2] + s.laneOffset[l][2];
      }
      d.l1 = Lanes4::fromInt64(e1) * planes.invArea;
      d.l2 = Lanes4::fromInt64(e2) * planes.invArea;
    }
    d.z = clamp01(planes.z0 + d.l1 * planes.dz1 + d.l2 * planes.dz2);  // within the depth range (NaN -> 0)
    return d;
  }
};

// The colour and depth pixels that a tile's quads test and write: pixel (x, y) is
// color[offset(x, y)] and depth[offset(x, y)], rows `pitch` pixels apart from (x0, y0). Either
// the framebuffer's own rows (of(fb): the draw has carried out its deferred clears, if any, on
// the tile) or a tile buffer's (tile_buffer.hpp).
struct PixelTarget {
  uint32_t* color;
  float* depth;
  size_t pitch;
  int x0, y0;
  int lastRow;  // the framebuffer's top row

  static PixelTarget of(Framebuffer& fb) {
    return {fb.storedColorRow(0), fb.storedDepthRow(0), fb.pitch(), 0, 0, fb.height() - 1};
  }
  size_t offset(int x, int y) const { return size_t(y - y0) * pitch + size_t(x - x0); }
};

// The quad's pixels in the target: lane l is pixel l & 1 of the top row (lanes 0, 1) or of
// the bottom row (lanes 2, 3). (Above the framebuffer's last row the top lanes are never
// covered; their row pointer then stays inside the buffer.)
struct QuadPixels {
  float* depth[2];
  uint32_t* color[2];

  QuadPixels() = default;
  QuadPixels(const PixelTarget& p, int qx, int qy) {
    const size_t bottom = p.offset(qx, qy), top = qy < p.lastRow ? bottom + p.pitch : bottom;
    depth[0] = p.depth + top;
    depth[1] = p.depth + bottom;
    color[0] = p.color + top;
    color[1] = p.color + bottom;
  }
};

// §17.3.4: the lanes of `mask` whose fragments pass the depth test (all of them when the
// test is off or GL_ALWAYS, without reading the stored depths).
inline unsigned depthTest(const DepthState& depth, const QuadPixels& px, Lanes4 z, unsigned mask) {
  if (!depth.test || depth.func == DepthFunc::Always) return mask;
  // The stored depths put together in registers, not in an array: a partial quad's array,
  // stored lane by lane and then loaded whole, stalls store-to-load forwarding.
  const Lanes4 stored = mask == 0xfu  // the common case, without a branch per lane
                            ? Lanes4::set(px.depth[0][0], px.depth[0][1], px.depth[1][0], px.depth[1][1])
                            : Lanes4::set(mask & 1u ? px.depth[0][0] : 0.0f, mask & 2u ? px.depth[0][1] : 0.0f,
                                          mask & 4u ? px.depth[1][0] : 0.0f, mask & 8u ? px.depth[1][1] : 0.0f);
  return mask & depthPasses(depth.func, z, stored);
}
inline unsigned depthTest(const DrawState& st, const QuadPixels& px, Lanes4 z, unsigned mask) {
  return depthTest(st.depth, px, z, mask);
}

// How shadeQuad treats the depth buffer.
enum class QuadPass {
  Forward,   // depth test, shading, depth and colour writes: the whole of chapter 17 per quad
  Resolved,  // the lanes given are the visible ones, their depth already written
             // (hidden_surface.hpp): shading and colour writes only
};

// Whether a shader has the optional pair form (QuadPair in fragment.hpp), which the
// rasterizer then calls on two quads at a time.
template <class Shader>
concept HasQuadPairForm = HasQuadForm<Shader> && requires(const typename Shader::Uniforms& u,
                                                           QuadPair<typename Shader::Varyings>& p, vec4* colors) {
  Shader::fragmentQuadPair(u, p, colors);
};

// Whether a shader has the optional two-pair form (QuadPairs in fragment.hpp), which the
// rasterizer then calls on four quads at a time where it batches them.
template <class Shader>
concept HasQuadPairsForm = HasQuadPairForm<Shader> && requires(const typename Shader::Uniforms& u,
                                                             QuadPairs<typename Shader::Varyings>& p, vec4* colors) {
  Shader::fragmentQuadPairs(u, p, colors);
};

// Whether a shader's quad and pair forms read the varyings only across the lanes
// (QuadFragment::inQuad, inLanes), never a lane's struct (in, dFdx, dFdy): it says so with
//   static constexpr bool varyingsAcrossLanes = true;
// and prepareQuad then leaves the structs unwritten (transposing Blinn bump's 11 floats into
// them was some 4 % of the `bump` scene; the bench scenes' shaders all say so).
template <class Shader>
concept ReadsVaryingsAcrossLanes = HasQuadForm<Shader> && requires { requires bool(Shader::varyingsAcrossLanes); };

// A quad interpolated and depth-tested, ready to shade: its lanes' varyings (each lane's
// struct, and each float across the lanes for the quad form), depth and 1/w, and the lanes
// that run.
template <class Shader, int N>
struct PreparedQuad {
  std::array<typename Shader::Varyings, 4> quad;
  Lanes4 varyingLanes[N > 0 ? N : 1];
  float z[4], oneOverW[4];
  unsigned live;
  int qx, qy;
  QuadPixels px;
};

// Interpolates and depth-tests one quad whose lanes in `mask` are covered; e holds the edge
// functions at the centre of its bottom-left pixel (lane 2). Returns false where no lane
// passes the depth test (Forward).
template <class Shader, int N, QuadPass kPass = QuadPass::Forward>
bool prepareQuad(const LanePlanes<N>& planes, const DrawState& st, const PixelTarget& target, int qx, int qy,
                 const int64_t e[3], const EdgeSteps& steps, unsigned mask, PreparedQuad<Shader, N>& p) {
  static constexpr Qualifiers<typename Shader::Varyings> kQualifiers = shaderQualifiers<Shader>();
  const bool perspective = st.perspective == PerspectiveHint::Nicest;

  // Interpolate all four lanes (helpers included), the lanes side by side (quad_lanes.hpp).
  const QuadDepth d = QuadDepth::of(planes, e, steps);
  const Lanes4 l1 = d.l1, l2 = d.l2;
  const Lanes4 l0 = Lanes4::splat(1.0f) - l1 - l2;
  p.px = QuadPixels(target, qx, qy);
  p.qx = qx;
  p.qy = qy;
  p.live = mask;
  if constexpr (kPass == QuadPass::Forward) {
    p.live = depthTest(st, p.px, d.z, mask);
    if (!p.live) return false;
  }
  const Lanes4 p0 = l0 * planes.invW0, p1 = l1 * planes.invW1, p2 = l2 * planes.invW2;
  const Lanes4 sum = p0 + p1 + p2;
  // Perspective-correct barycentrics, eq. 14.9; where 1/w overflows (w near 1e-30 after
  // clipping) the screen-space ones stand in.
  const Mask4 finiteSum = (sum > Lanes4::splat(0.0f)) & (sum < Lanes4::splat(3.0e38f));
  const Lanes4 b1 = select(finiteSum, p1 / sum, l1), b2 = select(finiteSum, p2 / sum, l2);
  d.z.store(p.z);
  sum.store(p.oneOverW);
  if constexpr (N > 0) {
    // Varying k of lane l is float k of quad[l] (Varyings is a struct of floats): four
    // varyings at a time are transposed from across the lanes into each lane's struct.
    auto varying = [&](int k) {
      const Qualifier q = kQualifiers[size_t(k)];
      if (q == Qualifier::Flat) return planes.a0[k];
      const bool smooth = q == Qualifier::Smooth && perspective;
      return planes.a0[k] + (smooth ? b1 : l1) * planes.d1[k] + (smooth ? b2 : l2) * planes.d2[k];
    };
    if constexpr (ReadsVaryingsAcrossLanes<Shader>) {  // no lane's struct is read: none is written
      for (int k = 0; k < N; ++k) p.varyingLanes[k] = varying(k);
      return true;
    }
    unsigned char* lanesOut[4] = {reinterpret_cast<unsigned char*>(&p.quad[0]), reinterpret_cast<unsigned char*>(&p.quad[1]),
                                  reinterpret_cast<unsigned char*>(&p.quad[2]), reinterpret_cast<unsigned char*>(&p.quad[3])};
    int k = 0;
    for (; k + 4 <= N; k += 4) {
      Lanes4* v = p.varyingLanes + k;
      for (int j = 0; j < 4; ++j) v[j] = varying(k + j);
      float values[4][4];  // [lane][j]: varying k + j
      storeTransposed(v, values);
      for (int l = 0; l < 4; ++l) std::memcpy(lanesOut[l] + sizeof(float) * size_t(k), values[l], sizeof values[l]);
    }
    for (; k < N; ++k) {
      float lanes[4];
      p.varyingLanes[k] = varying(k);
      p.varyingLanes[k].store(lanes);
      for (int l = 0; l < 4; ++l) std::memcpy(lanesOut[l] + sizeof(float) * size_t(k), &lanes[l], sizeof(float));
    }
  }
  return true;
}

}  // namespace texel::raster

#include "texel/pipeline/stamp_prepare.hpp"  // prepareQuadPair, prepareStamp: prepareQuad for two quads

namespace texel::raster {

// The quad form's view of a prepared quad of triangle t.
template <class Shader, int N>
QuadFragment<typename Shader::Varyings> quadFragment(const setup::Triangle<N>& t, const PreparedQuad<Shader, N>& p) {
  QuadFragment<typename Shader::Varyings> q;
  q.quad = &p.quad;
  q.lanes = p.live;
  q.x = p.qx;
  q.y = p.qy;
  q.z = p.z;
  q.oneOverW = p.oneOverW;
  q.frontFacing = t.frontFacing;
  q.isPoint = t.isPoint;
  q.pointX = t.pointX;
  q.pointY = t.pointY;
  q.pointSize = t.pointSize;
  q.varyingLanes = p.varyingLanes;
  return q;
}

// The per-fragment operations of a shaded quad's lanes that ran and kept their fragment
// (live, less `discarded`): depth write (Forward), blend, colour write.
template <class Shader, int N, QuadPass kPass = QuadPass::Forward>
void writeQuad(const DrawState& st, const PreparedQuad<Shader, N>& p, const vec4 colors[4], unsigned discarded) {
  const unsigned written = p.live & ~discarded;
  if (!written) return;
  if (kPass == QuadPass::Forward && st.depth.test && st.depth.write) writeLanes(p.px.depth, p.z, written);
  if (!st.colorWrite) return;
  uint32_t packed[4];
  if (st.blend.enabled) {
    for (int l = 0; l < 4; ++l)
      if (written & (1u << l))
        packed[l] = packRGBA8(blend(st.blend, colors[l], unpackRGBA8(p.px.color[l >> 1][l & 1])));
  } else {
    packRGBA8(colors, packed);
  }
  writeLanes(p.px.color, packed, written);
}

// writeQuad of two shaded quads, p[0] and p[1] (colours 4 q .. 4 q + 3 and discarded[q] quad
// q's): without blending, their eight colours packed at once (packRGBA8Pair).
template <class Shader, int N, QuadPass kPass = QuadPass::Forward>
void writeQuadPair(const DrawState& st, const PreparedQuad<Shader, N>* p, const vec4 colors[8],
                   const unsigned discarded[2]) {
  if (st.blend.enabled || !st.colorWrite) {
    writeQuad<Shader, N, kPass>(st, p[0], colors, discarded[0]);
    writeQuad<Shader, N, kPass>(st, p[1], colors + 4, discarded[1]);
    return;
  }
  uint32_t packed[8];
  packRGBA8Pair(colors, packed);
  for (int q = 0; q < 2; ++q) {
    const unsigned written = p[q].live & ~discarded[q];
    if (!written) continue;
    if (kPass == QuadPass::Forward && st.depth.test && st.depth.write) writeLanes(p[q].px.depth, p[q].z, written);
    writeLanes(p[q].px.color, packed + 4 * q, written);
  }
}

// writeQuad of a run's four shaded quads, p[0] .. p[3] side by side in one row (p[j] at
// (p[0].qx + 2 j, p[0].qy)), every lane live and none discarded, without blending: the sixteen
// colours packed at once and each row's eight pixels written in one store (packRGBA8Run).
template <class Shader, int N, QuadPass kPass = QuadPass::Forward>
void writeRun(const DrawState& st, const PreparedQuad<Shader, N>* p, const vec4 colors[16]) {
  if (kPass == QuadPass::Forward && st.depth.test && st.depth.write)
    for (int j = 0; j < 4; ++j) writeLanes(p[j].px.depth, p[j].z, 0xfu);
  packRGBA8Run(colors, p[0].px.color[0], p[0].px.color[1]);
}

// A prepared quad's colours before its shader runs: 0 in the lanes that do not run (the
// shader writes only the running ones; packRGBA8 converts all four), nothing written for a
// whole quad. (Zeroing a batch's 256 bytes of colours, which GCC does with rep stos, cost
// `plane` 7 %.)
template <class Shader, int N>
void clearIdleColors(const PreparedQuad<Shader, N>& p, vec4 colors[4]) {
  if (p.live != 0xfu) std::fill(colors, colors + 4, vec4(0));
}

// Shades a prepared quad of triangle t, by the shader's quad form or lane by lane, and writes it.
template <class Shader, int N, QuadPass kPass = QuadPass::Forward>
void shadePrepared(const setup::Triangle<N>& t, const DrawState& st, const typename Shader::Uniforms& u,
                   PreparedQuad<Shader, N>& p, QuadScratch& scratch) {
  using V = typename Shader::Varyings;
  vec4 colors[4] = {};  // lanes that do not run stay 0 (packRGBA8 converts all four)
  unsigned discarded = 0;
  if constexpr (HasQuadForm<Shader>) {  // the shader's quad form: all running lanes in one call
    QuadFragment<V> q = quadFragment(t, p);
    Shader::fragmentQuad(u, q, colors);
    discarded = q.discarded;
  } else {
    scratch.used = 0;
    scratch.lanes = p.live;
    for (int l = 0; l < 4; ++l) {
      if (!(p.live & (1u << l))) continue;
      Fragment<V> f;
      f.quad = &p.quad;
      f.lane = l;
      f.scratch = &scratch;
      f.fragCoord = vec4(float(p.qx + kLaneDX[l]) + 0.5f, float(p.qy + kLaneDY[l]) + 0.5f, p.z[l], p.oneOverW[l]);
      f.frontFacing = t.frontFacing;
      if (t.isPoint) f.pointCoord = pointCoordOf(f.fragCoord, t.pointX, t.pointY, t.pointSize);
      colors[l] = Shader::fragment(u, f);
      if (f.discarded) discarded |= 1u << l;
    }
  }
  writeQuad<Shader, N, kPass>(st, p, colors, discarded);
}

// Prepared quads waiting to be shaded by a shader's pair form: up to kMax of them, shaded four
// at a time by the two-pair form where the shader has one, else two at a time (a leftover
// one by the quad form), and then written. The lookups run back to back, so that the core
// overlaps one pair's chain of latencies (derivatives, lambda, the levels, the gathers) with
// the next pair's work. The caller batches only quads whose order does not matter: no pixel
// in common, and no depth test that another's depth write could change.
template <class Shader, int N, QuadPass kPass = QuadPass::Forward, int kSize = 4>
struct QuadBatch {
  static_assert(kSize >= 2 && kSize % 2 == 0);
  static constexpr int kMax = kSize;
  PreparedQuad<Shader, N> quads[kMax];
  const setup::Triangle<N>* triangles[kMax] = {};
  int count = 0;
  unsigned runs = 0;  // bit k: quads k .. k + 3 are a run (addRun), all four ready

  PreparedQuad<Shader, N>& next() { return quads[count]; }
  void add(const setup::Triangle<N>& t) { triangles[count++] = &t; }  // next() was prepared for t
  // A stamp of t prepared at next() and the quad after it (prepareStamp; room for two): the
  // quads that are ready (bit q of `ready`) join the batch, in their order.
  void addStamp(const setup::Triangle<N>& t, unsigned ready) {
    if (ready == 2u) quads[count] = quads[count + 1];
    if (ready & 1u) add(t);
    if (ready & 2u) add(t);
  }
  // A run of t prepared at next() and the three quads after it (prepareRun; room for four):
  // the quads that are ready (bit j of `ready`) join the batch, in their order.
  void addRun(const setup::Triangle<N>& t, unsigned ready) {
    if (ready == 0xfu) {  // the common case, without a branch per quad
      for (int j = 0; j < 4; ++j) triangles[count + j] = &t;
      runs |= 1u << count;
      count += 4;
      return;
    }
    const int first = count;
    for (int j = 0; j < 4; ++j) {
      if (!(ready & (1u << j))) continue;
      if (count != first + j) quads[count] = quads[first + j];
      add(t);
    }
  }

  void shade(const DrawState& st, const typename Shader::Uniforms& u) {
    vec4 colors[4 * kMax];
    for (int i = 0; i < count; ++i) clearIdleColors(quads[i], colors + 4 * i);
    unsigned discarded[kMax] = {};
    int k = 0;
    if constexpr (HasQuadPairsForm<Shader>) {
      for (; k + 4 <= count; k += 4) {
        using Pair = QuadPair<typename Shader::Varyings>;
        QuadPairs<typename Shader::Varyings> pairs{
            {Pair{{quadFragment(*triangles[k], quads[k]), quadFragment(*triangles[k + 1], quads[k + 1])}},
             Pair{{quadFragment(*triangles[k + 2], quads[k + 2]), quadFragment(*triangles[k + 3], quads[k + 3])}}}};
        Shader::fragmentQuadPairs(u, pairs, colors + 4 * k);
        for (int q = 0; q < 4; ++q) discarded[k + q] = pairs.quad(q).discarded;
      }
    }
    for (; k + 2 <= count; k += 2) {
      QuadPair<typename Shader::Varyings> pair{{quadFragment(*triangles[k], quads[k]),
                                                quadFragment(*triangles[k + 1], quads[k + 1])}};
      Shader::fragmentQuadPair(u, pair, colors + 4 * k);
      discarded[k] = pair.quad[0].discarded;
      discarded[k + 1] = pair.quad[1].discarded;
    }
    if (k < count) {
      QuadFragment<typename Shader::Varyings> q = quadFragment(*triangles[k], quads[k]);
      Shader::fragmentQuad(u, q, colors + 4 * k);
      discarded[k] = q.discarded;
    }
    // A run whose sixteen lanes all passed the depth test and none discarded is written a row
    // at a time (writeRun); the other quads two at a time, short of a run's first. (A batch
    // without runs, as on the AVX2 level, goes straight to the pairs.)
    int i = 0;
    while (runs && !st.blend.enabled && st.colorWrite && i < count) {
      if ((runs & (1u << i)) &&
          (quads[i].live & quads[i + 1].live & quads[i + 2].live & quads[i + 3].live) == 0xfu &&
          (discarded[i] | discarded[i + 1] | discarded[i + 2] | discarded[i + 3]) == 0) {
        writeRun<Shader, N, kPass>(st, quads + i, colors + 4 * i);
        i += 4;
      } else if (i + 1 < count && !(runs & (2u << i))) {
        writeQuadPair<Shader, N, kPass>(st, quads + i, colors + 4 * i, discarded + i);
        i += 2;
      } else {
        writeQuad<Shader, N, kPass>(st, quads[i], colors + 4 * i, discarded[i]);
        ++i;
      }
    }
    for (; i + 2 <= count; i += 2) writeQuadPair<Shader, N, kPass>(st, quads + i, colors + 4 * i, discarded + i);
    if (i < count) writeQuad<Shader, N, kPass>(st, quads[i], colors + 4 * i, discarded[i]);
    count = 0;
    runs = 0;
  }
};

// Shades two prepared quads of triangle t, p[0] and p[1], in one call of the shader's pair
// form, and writes them (QuadBatch's work for one pair, without its bookkeeping).
template <class Shader, int N>
void shadePreparedPair(const setup::Triangle<N>& t, const DrawState& st, const typename Shader::Uniforms& u,
                       PreparedQuad<Shader, N>* p) {
  QuadPair<typename Shader::Varyings> pair{{quadFragment(t, p[0]), quadFragment(t, p[1])}};
  vec4 colors[8];
  clearIdleColors(p[0], colors);
  clearIdleColors(p[1], colors + 4);
  Shader::fragmentQuadPair(u, pair, colors);
  const unsigned discarded[2] = {pair.quad[0].discarded, pair.quad[1].discarded};
  writeQuadPair<Shader, N>(st, p, colors, discarded);
}

// Interpolates, tests and shades one quad whose lanes in `mask` are covered; e holds the
// edge functions at the centre of its bottom-left pixel (lane 2).
template <class Shader, int N, QuadPass kPass = QuadPass::Forward>
void shadeQuad(const setup::Triangle<N>& t, const LanePlanes<N>& planes, const DrawState& st,
               const typename Shader::Uniforms& u, const PixelTarget& target, int qx, int qy, const int64_t e[3],
               const EdgeSteps& steps, unsigned mask, PreparedQuad<Shader, N>& p, QuadScratch& scratch) {
  if (prepareQuad<Shader, N, kPass>(planes, st, target, qx, qy, e, steps, mask, p))
    shadePrepared<Shader, N, kPass>(t, st, u, p, scratch);
}

// Narrows [lo, hi], a span of quads j of a quad row, to the quads where an edge's value
// v + j * step is >= 0, given t = -v / step, the j where it crosses 0 (step != 0). t comes
// from double arithmetic, so the bound is moved one quad outward (`widen`: the span keeps
// every such quad, perhaps one more) or inward (it keeps only such quads); t's error is far
// below a quad wherever the bound lands inside a tile's row, and beyond the row it is clamped.
inline void narrowSpan(double t, bool rising, bool widen, int& lo, int& hi) {
  t = std::clamp(t, -4.0, double(hi) + 4.0);
  const int below = int(t + 8.0) - 8;  // floor(t): t + 8 > 0 truncates down
  const int above = below + (double(below) < t ? 1 : 0);  // ceil(t)
  if (rising)  // step > 0: j >= t
    lo = std::max(lo, widen ? above - 1 : above + 1);
  else  // j <= t
    hi = std::min(hi, widen ? below + 1 : below - 1);
}

// The lanes of a quad inside all three edges, bit l for lane l: those where every
// E_i + laneOffset[l][i] - bias_i >= 0, given the edge functions e at lane 2. A lane is
// inside when the OR of its three values has its sign bit clear.
struct LaneCoverage {
  alignas(16) int64_t offset[3][4];  // [edge][lane]: laneOffset[lane][edge] - bias[edge]

  template <int N>
  LaneCoverage(const setup::Triangle<N>& t, const EdgeSteps& s) {
    for (int i = 0; i < 3; ++i)
      for (int l = 0; l < 4; ++l) offset[i][l] = s.laneOffset[l][i] - t.bias[size_t(i)];
  }
  unsigned of(const int64_t e[3]) const {
#if defined(__SSE2__)  // two lanes to a register: 64-bit adds and ORs, the sign bits by movmskpd
    __m128i low = _mm_setzero_si128(), high = _mm_setzero_si128();
    for (int i = 0; i < 3; ++i) {
      const __m128i ei = _mm_set1_epi64x(e[i]);
      low = _mm_or_si128(low, _mm_add_epi64(ei, _mm_load_si128(reinterpret_cast<const __m128i*>(offset[i]))));
      high = _mm_or_si128(high, _mm_add_epi64(ei, _mm_load_si128(reinterpret_cast<const __m128i*>(offset[i] + 2))));
    }
    const unsigned outside = unsigned(_mm_movemask_pd(_mm_castsi128_pd(low))) |
                             unsigned(_mm_movemask_pd(_mm_castsi128_pd(high))) << 2;
    return ~outside & 0xfu;
#else
    unsigned covered = 0;
    for (int l = 0; l < 4; ++l)
      covered |= unsigned(((e[0] + offset[0][l]) | (e[1] + offset[1][l]) | (e[2] + offset[2][l])) >= 0) << l;
    return covered;
#endif
  }
};

// forEachCoveredQuad's default: no stamps, every quad by quadFn.
struct NoStamps {
  bool operator()(int, int, const int64_t*) const { return false; }
};
// forEachCoveredQuad's default: no runs, every stamp by stampFn.
struct NoRuns {
  void operator()(int, int, const int64_t*) const {}
};

// Walks the triangle over the tile a quad row at a time and calls quadFn(qx, qy, e, mask)
// for every quad with a covered lane inside the tile (mask: those lanes; e: the edge functions
// at lane 2). Where a row is wide enough to pay for it, only the span of quads that can touch
// all three edges' insides is visited, and inside the span of quads that lie wholly inside
// them no quad needs an edge test (E is linear: along a row a quad is inside an edge from
// some quad on, or up to one, and that quad moves by the same amount from row to row).
// There, two quads side by side, (qx, qy) and (qx + 2, qy), both wholly inside the triangle
// and the tile, go to stampFn(qx, qy, e) as one 4x2 stamp, in their order; where it returns
// false (not taken), each goes to quadFn. Where a runFn is given, four such quads side by side
// from (qx, qy) go to runFn(qx, qy, e) as one run (two stamps), in their order.
template <int N, class QuadFn, class StampFn = NoStamps, class RunFn = NoRuns>
void forEachCoveredQuad(const setup::Triangle<N>& t, const EdgeSteps& s, const TileRect& r, QuadFn&& quadFn,
                        StampFn&& stampFn = {}, RunFn&& runFn = {}) {
  constexpr bool kStamps = !std::is_same_v<std::decay_t<StampFn>, NoStamps>;
  constexpr bool kRuns = !std::is_same_v<std::decay_t<RunFn>, NoRuns>;
  // Quads are aligned to even pixel coordinates; tiles are too.
  const int qx0 = std::max(t.minX, r.x0) & ~1, qy0 = std::max(t.minY, r.y0) & ~1;
  const int qx1 = std::min(t.maxX, r.x1 - 1), qy1 = std::min(t.maxY, r.y1 - 1);
  if (qx0 > qx1 || qy0 > qy1) return;
  const int last = (qx1 - qx0) / 2;  // the row's last quad
  constexpr int kSpanFrom = 4;       // rows of fewer quads are tested quad by quad
  const bool spans = last + 1 >= kSpanFrom;

  int64_t first[3];  // the edge functions at the centre of the first row's first quad's lane 2
  edgesAt(t, qx0, qy0, first);
  int64_t quadStep[3], someOff[3], allOff[3], rowStep[3];
  for (int i = 0; i < 3; ++i) {
    quadStep[i] = 2 * s.stepX[i];
    rowStep[i] = 2 * s.stepY[i];
    // The offsets that make "some lane inside" and "all four lanes inside" a sign test of
    // the value at lane 2.
    someOff[i] = std::max({s.laneOffset[0][i], s.laneOffset[1][i], s.laneOffset[2][i], s.laneOffset[3][i]}) - t.bias[size_t(i)];
    allOff[i] = std::min({s.laneOffset[0][i], s.laneOffset[1][i], s.laneOffset[2][i], s.laneOffset[3][i]}) - t.bias[size_t(i)];
  }

  const LaneCoverage coverage(t, s);

  // The quads whose lanes are all inside the tile in x: qx >= r.x0 and qx + 1 < r.x1.
  const int rectLo = std::max(0, (r.x0 - qx0 + 1) / 2);
  const int rectHi = r.x1 - 2 - qx0 >= 0 ? std::min(last, (r.x1 - 2 - qx0) / 2) : -1;
  const int rows = (qy1 - qy0) / 2 + 1;
  int64_t row[3] = {first[0], first[1], first[2]};  // at the row's first quad
  // A tile's rows at a time (a rectangle taller than a tile in several goes).
  constexpr int kRows = kTileSize / 2 + 1;
  for (int k0 = 0; k0 < rows; k0 += kRows) {
    const int n = std::min(kRows, rows - k0);
    // The rows' spans first: [lo, hi] may touch all three insides, [allLo, allHi] is wholly
    // inside them. For an edge, the crossing t = -(E + offset) / step moves by the same
    // amount from row to row.
    struct Span {
      int lo, hi, allLo, allHi;
    };
    Span span[kRows];
    for (int k = 0; k < n; ++k) span[k] = {0, last, spans ? 0 : last + 1, last};
    if (spans) {
      for (int i = 0; i < 3; ++i) {
        const int64_t e0 = row[i];  // at row k0
        if (quadStep[i] == 0) {  // a horizontal edge: the same for a whole row
          for (int k = 0; k < n; ++k) {
            const int64_t e = e0 + k * rowStep[i];
            if (e + someOff[i] < 0) span[k].lo = last + 1;
            if (e + allOff[i] < 0) span[k].allLo = last + 1;
          }
          continue;
        }
        const double inv = 1.0 / double(quadStep[i]), dt = -double(rowStep[i]) * inv;
        double tSome = -double(e0 + someOff[i]) * inv, tAll = -double(e0 + allOff[i]) * inv;
        const bool rising = quadStep[i] > 0;
        for (int k = 0; k < n; ++k, tSome += dt, tAll += dt) {
          narrowSpan(tSome, rising, true, span[k].lo, span[k].hi);
          narrowSpan(tAll, rising, false, span[k].allLo, span[k].allHi);
        }
      }
    }
    for (int k = 0; k < n; ++k, row[0] += rowStep[0], row[1] += rowStep[1], row[2] += rowStep[2]) {
      const Span sp = span[k];
      if (sp.lo > sp.hi) continue;
      const int qy = qy0 + 2 * (k0 + k);
      const bool rowInRect = qy >= r.y0 && qy + 1 < r.y1;
      const int fullLo = rowInRect ? rectLo : last + 1, fullHi = rectHi;  // quads wholly inside the tile
      int64_t e[3] = {row[0], row[1], row[2]};
      if (sp.lo > 0)
        for (int i = 0; i < 3; ++i) e[i] += sp.lo * quadStep[i];
      // Stamps start at quads j with j and j + 1 in [stampLo, stampHi]: wholly inside both.
      const int stampLo = std::max(fullLo, sp.allLo), stampHi = std::min(fullHi, sp.allHi);
      for (int j = sp.lo; j <= sp.hi; ++j, e[0] += quadStep[0], e[1] += quadStep[1], e[2] += quadStep[2]) {
        const int qx = qx0 + 2 * j;
        if constexpr (kRuns) {
          if (j >= stampLo && j + 2 < stampHi) {  // quads j .. j + 3: stamps at j and j + 2
            runFn(qx, qy, e);
            j += 3;
            for (int i = 0; i < 3; ++i) e[i] += 3 * quadStep[i];
            continue;
          }
        }
        if constexpr (kStamps) {
          if (j >= stampLo && j < stampHi && stampFn(qx, qy, e)) {  // quads j and j + 1
            ++j;
            for (int i = 0; i < 3; ++i) e[i] += quadStep[i];
            continue;
          }
        }
        unsigned mask = j >= fullLo && j <= fullHi ? 0xfu : lanesInside(r, qx, qy);
        if (j < sp.allLo || j > sp.allHi) {  // lane l is inside where E_i + offset_i - bias_i >= 0 for all three
          if (e[0] + someOff[0] < 0 || e[1] + someOff[1] < 0 || e[2] + someOff[2] < 0) continue;
          mask &= coverage.of(e);
        }
        if (mask) quadFn(qx, qy, e, mask);
      }
    }
  }
}

// The area in pixels, of a triangle's bounding box within a tile, from which the forward
// pass batches quads (QuadBatch) rather than shading one pair at a time: measured on the
// bench scenes, batches of four gain 10 % on `plane`'s two large triangles and lose 5 % on
// `envmap`'s 30-pixel ones.
inline constexpr int kLargeTriangle = 1024;
// The forward pass's batch: eight quads for a shader with the two-pair form, shaded four at a
// time (`plane` 7 % faster than four quads two at a time; eight two at a time gained 2 %),
// else four.
template <class Shader>
inline constexpr int kForwardBatch = HasQuadPairsForm<Shader> ? 8 : 4;

// Rasterizes the triangle over the tile: every covered quad interpolated, depth-tested,
// shaded and written in turn — or, for a shader with a pair form, in batches shaded two quads
// at a time, four with a two-pair form (the quads of one triangle share no pixel, so one's
// depth write cannot change another's test), prepared two at a time too (stamp_prepare.hpp:
// a large triangle's stamps, a small one's quads as they come).
template <class Shader, int N>
void rasterizeTriangle(const setup::Triangle<N>& t, const TileRect& r, const DrawState& st,
                       const typename Shader::Uniforms& u, const PixelTarget& target) {
  const LanePlanes<N> planes = LanePlanes<N>::template of<Shader>(t);
  const EdgeSteps steps = EdgeSteps::of(t);
  if constexpr (HasQuadPairForm<Shader>) {
    // Batches where the triangle covers much of the tile; for the small triangles
    // of a finely tessellated mesh, whose quads come a few at a time, one pair at a time.
    const int w = std::min(t.maxX + 1, r.x1) - std::max(t.minX, r.x0);
    const int h = std::min(t.maxY + 1, r.y1) - std::max(t.minY, r.y0);
    if (w * h >= kLargeTriangle) {
      QuadBatch<Shader, N, QuadPass::Forward, kForwardBatch<Shader>> batch;
      auto quad = [&](int qx, int qy, const int64_t e[3], unsigned mask) {
        if (!prepareQuad<Shader, N>(planes, st, target, qx, qy, e, steps, mask, batch.next())) return;
        batch.add(t);
        if (batch.count == batch.kMax) batch.shade(st, u);
      };
      auto stamp = [&](int qx, int qy, const int64_t e[3]) {
        if (batch.count + 2 > batch.kMax) batch.shade(st, u);
        batch.addStamp(t, prepareStamp<Shader, N>(planes, st, target, qx, qy, e, steps, &batch.next()));
        if (batch.count == batch.kMax) batch.shade(st, u);
        return true;
      };
      if (preparesRuns<Shader>(steps)) {
        // Where the CPU has AVX-512, two stamps side by side are a run of four quads
        // prepared at once (prepareRun).
        forEachCoveredQuad(t, steps, r, quad, stamp, [&](int qx, int qy, const int64_t e[3]) {
          if (batch.count + 4 > batch.kMax) batch.shade(st, u);
          batch.addRun(t, prepareRun<Shader, N>(planes, st, target, qx, qy, e, steps, &batch.next()));
          if (batch.count == batch.kMax) batch.shade(st, u);
        });
      } else {
        forEachCoveredQuad(t, steps, r, quad, stamp);
      }
      if (batch.count) batch.shade(st, u);
    } else {
      // The covered quads two at a time as the walk finds them (prepareQuadPair), and those
      // ready shaded two at a time, in their order.
      CoveredQuad covered[2];
      int waiting = 0;  // covered, not prepared yet
      PreparedQuad<Shader, N> ready[3];
      int count = 0;  // prepared, not shaded yet
      auto shadeReady = [&] {
        if (count < 2) return;
        shadePreparedPair<Shader, N>(t, st, u, ready);
        if (count == 3) ready[0] = ready[2];
        count -= 2;
      };
      forEachCoveredQuad(t, steps, r, [&](int qx, int qy, const int64_t e[3], unsigned mask) {
        covered[waiting++] = {qx, qy, {e[0], e[1], e[2]}, mask};
        if (waiting < 2) return;
        waiting = 0;
        const unsigned prepared = prepareQuadPair<Shader, N>(planes, steps, st, target, covered, ready + count);
        if (prepared == 2u) ready[count] = ready[count + 1];
        count += int(prepared & 1u) + int(prepared >> 1);  // not std::popcount: a libgcc call on the baseline target
        shadeReady();
      });
      if (waiting &&
          prepareQuad<Shader, N>(planes, st, target, covered[0].qx, covered[0].qy, covered[0].e, steps,
                                 covered[0].mask, ready[count]))
        ++count;
      shadeReady();
      if (count) {
        QuadScratch scratch;
        shadePrepared<Shader, N>(t, st, u, ready[0], scratch);
      }
    }
  } else {
    PreparedQuad<Shader, N> quad;
    QuadScratch scratch;
    forEachCoveredQuad(t, steps, r, [&](int qx, int qy, const int64_t e[3], unsigned mask) {
      shadeQuad<Shader, N>(t, planes, st, u, target, qx, qy, e, steps, mask, quad, scratch);
    });
  }
}

}  // namespace texel::raster
