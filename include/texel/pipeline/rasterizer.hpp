// texel/pipeline/rasterizer.hpp — walks a set-up triangle over one tile in 2x2 quads,
// interpolates the varyings, runs the fragment shader, and does the per-fragment operations
// (depth test §17.3.4, blending §17.3.6, writes).
//
// Every quad that touches the triangle is shaded on all four pixels, the uncovered ones as
// helper invocations whose results are only used for derivatives, as on a GPU.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>

#include "texel/pipeline/fragment.hpp"
#include "texel/pipeline/framebuffer.hpp"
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

// The block the edge walk tests as a whole: kBlock x kBlock pixels, (kBlock/2)^2 quads.
inline constexpr int kBlock = 8;

// Which lanes of the quad at (qx, qy) lie inside the tile rectangle.
inline unsigned lanesInside(const TileRect& r, int qx, int qy) {
  const unsigned left = qx >= r.x0 && qx < r.x1, right = qx + 1 >= r.x0 && qx + 1 < r.x1;
  const unsigned top = qy + 1 >= r.y0 && qy + 1 < r.y1, bottom = qy >= r.y0 && qy < r.y1;
  return (left & top) | (right & top) << 1 | (left & bottom) << 2 | (right & bottom) << 3;
}

// Interpolates, tests and shades one quad whose lanes in `mask` are covered; e holds the
// edge functions at the centre of its bottom-left pixel (lane 2).
template <class Shader, int N>
void shadeQuad(const setup::Triangle<N>& t, const DrawState& st, const typename Shader::Uniforms& u, Framebuffer& fb,
               int qx, int qy, const int64_t e[3], const int64_t laneOffset[4][3], unsigned mask,
               std::array<typename Shader::Varyings, 4>& quad, QuadScratch& scratch) {
  using V = typename Shader::Varyings;
  static constexpr Qualifiers<V> kQualifiers = shaderQualifiers<Shader>();
  const bool perspective = st.perspective == PerspectiveHint::Nicest;

  // Interpolate all four lanes (helpers included).
  float z[4], oneOverW[4];
  for (int l = 0; l < 4; ++l) {
    const float l1 = float(e[1] + laneOffset[l][1]) * t.invArea, l2 = float(e[2] + laneOffset[l][2]) * t.invArea;
    const float l0 = 1.0f - l1 - l2;
    const float zi = t.z0 + l1 * t.dz1 + l2 * t.dz2;
    z[l] = zi > 0.0f ? (zi < 1.0f ? zi : 1.0f) : 0.0f;  // within the depth range (NaN -> 0)
    const float p0 = l0 * t.invW[0], p1 = l1 * t.invW[1], p2 = l2 * t.invW[2];
    const float sum = p0 + p1 + p2;
    oneOverW[l] = sum;
    // Perspective-correct barycentrics, eq. 14.9; where 1/w overflows (w near 1e-30 after
    // clipping) the screen-space ones stand in.
    const bool finiteSum = sum > 0.0f && sum < 3.0e38f;
    const float b1 = finiteSum ? p1 / sum : l1, b2 = finiteSum ? p2 / sum : l2;
    if constexpr (N > 0) {
      float values[N];
      for (int k = 0; k < N; ++k) {
        const Qualifier q = kQualifiers[size_t(k)];
        if (q == Qualifier::Flat) {
          values[k] = t.flat[size_t(k)];
        } else if (q == Qualifier::Smooth && perspective) {
          values[k] = t.a0[size_t(k)] + b1 * t.d1[size_t(k)] + b2 * t.d2[size_t(k)];
        } else {
          values[k] = t.a0[size_t(k)] + l1 * t.d1[size_t(k)] + l2 * t.d2[size_t(k)];
        }
      }
      std::memcpy(&quad[size_t(l)], values, sizeof(typename Shader::Varyings));
    }
  }
  // The depth test of every covered lane first (each is its own pixel, so this is the
  // order-independent part), so that texture() knows which lanes will ask.
  unsigned live = 0;
  for (int l = 0; l < 4; ++l) {
    if (!(mask & (1u << l))) continue;
    const float stored = fb.depthRow(qy + kLaneDY[l])[qx + kLaneDX[l]];
    if (!st.depth.test || depthPasses(st.depth.func, z[l], stored)) live |= 1u << l;
  }
  if (!live) return;
  scratch.used = 0;
  scratch.lanes = live;
  for (int l = 0; l < 4; ++l) {
    if (!(live & (1u << l))) continue;
    const int x = qx + kLaneDX[l], y = qy + kLaneDY[l];
    Fragment<V> f;
    f.quad = &quad;
    f.lane = l;
    f.scratch = &scratch;
    f.fragCoord = vec4(float(x) + 0.5f, float(y) + 0.5f, z[l], oneOverW[l]);
    f.frontFacing = t.frontFacing;
    if (t.isPoint)  // §14.4: gl_PointCoord, origin at the upper left
      f.pointCoord = vec2(0.5f + (f.fragCoord.x - t.pointX) / t.pointSize, 0.5f - (f.fragCoord.y - t.pointY) / t.pointSize);
    const vec4 color = Shader::fragment(u, f);
    if (f.discarded) continue;
    if (st.depth.test && st.depth.write) fb.depthRow(y)[x] = z[l];
    if (!st.colorWrite) continue;
    uint32_t& pixel = fb.colorRow(y)[x];
    pixel = packRGBA8(st.blend.enabled ? blend(st.blend, color, unpackRGBA8(pixel)) : color);
  }
}

// Walks the triangle over the tile in kBlock x kBlock blocks: a block that no pixel centre of
// can be inside an edge is skipped, one wholly inside all three edges needs no edge test per
// quad (E is linear, so its extremes over a block are at the block's corners).
template <class Shader, int N>
void rasterizeTriangle(const setup::Triangle<N>& t, const TileRect& r, const DrawState& st,
                       const typename Shader::Uniforms& u, Framebuffer& fb) {
  // Quads are aligned to even pixel coordinates; tiles are too.
  const int qx0 = std::max(t.minX, r.x0) & ~1, qy0 = std::max(t.minY, r.y0) & ~1;
  const int qx1 = std::min(t.maxX, r.x1 - 1), qy1 = std::min(t.maxY, r.y1 - 1);
  if (qx0 > qx1 || qy0 > qy1) return;

  // One pixel's step of each edge function, and each lane's offset from lane 2.
  int64_t stepX[3], stepY[3], laneOffset[4][3], blockMin[3], blockMax[3];
  for (int i = 0; i < 3; ++i) {
    stepX[i] = t.A[size_t(i)] * setup::kOne;
    stepY[i] = t.B[size_t(i)] * setup::kOne;
    for (int l = 0; l < 4; ++l) laneOffset[l][i] = stepX[i] * kLaneDX[l] + stepY[i] * kLaneDY[l];
    const int64_t dx = stepX[i] * (kBlock - 1), dy = stepY[i] * (kBlock - 1);
    blockMin[i] = std::min<int64_t>(dx, 0) + std::min<int64_t>(dy, 0);
    blockMax[i] = std::max<int64_t>(dx, 0) + std::max<int64_t>(dy, 0);
  }

  std::array<typename Shader::Varyings, 4> quad;
  QuadScratch scratch;

  for (int by = qy0; by <= qy1; by += kBlock) {
    // Edge functions at the centre of the block row's bottom-left pixel.
    const int64_t py = int64_t(by) * setup::kOne + setup::kHalf;
    const int64_t px = int64_t(qx0) * setup::kOne + setup::kHalf;
    int64_t eb[3];
    for (int i = 0; i < 3; ++i) eb[i] = t.A[size_t(i)] * px + t.B[size_t(i)] * py + t.C[size_t(i)];
    for (int bx = qx0; bx <= qx1; bx += kBlock, eb[0] += kBlock * stepX[0], eb[1] += kBlock * stepX[1],
             eb[2] += kBlock * stepX[2]) {
      bool any = true, all = true;
      for (int i = 0; i < 3; ++i) {
        any = any && eb[i] + blockMax[i] >= t.bias[size_t(i)];
        all = all && eb[i] + blockMin[i] >= t.bias[size_t(i)];
      }
      if (!any) continue;
      const int yEnd = std::min(by + kBlock - 1, qy1), xEnd = std::min(bx + kBlock - 1, qx1);
      const bool inRect = bx >= r.x0 && by >= r.y0 && bx + kBlock <= r.x1 && by + kBlock <= r.y1;
      int64_t row[3] = {eb[0], eb[1], eb[2]};
      for (int qy = by; qy <= yEnd; qy += 2, row[0] += 2 * stepY[0], row[1] += 2 * stepY[1], row[2] += 2 * stepY[2]) {
        int64_t e[3] = {row[0], row[1], row[2]};
        for (int qx = bx; qx <= xEnd; qx += 2, e[0] += 2 * stepX[0], e[1] += 2 * stepX[1], e[2] += 2 * stepX[2]) {
          unsigned mask = inRect ? 0xfu : lanesInside(r, qx, qy);
          if (!all) {
            unsigned covered = 0;
            for (int l = 0; l < 4; ++l)
              covered |= unsigned(e[0] + laneOffset[l][0] >= t.bias[0] && e[1] + laneOffset[l][1] >= t.bias[1] &&
                                  e[2] + laneOffset[l][2] >= t.bias[2])
                         << l;
            mask &= covered;
          }
          if (mask) shadeQuad<Shader, N>(t, st, u, fb, qx, qy, e, laneOffset, mask, quad, scratch);
        }
      }
    }
  }
}

}  // namespace texel::raster
