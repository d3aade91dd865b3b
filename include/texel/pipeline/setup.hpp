// texel/pipeline/setup.hpp — triangle set-up: window coordinates in fixed point, the edge
// functions with the top-left fill rule, and the interpolation planes.
//
// Window coordinates are snapped to 24.8 fixed point (8 bits of sub-pixel precision), as
// llvmpipe snaps them: relative to the pixel centre and rounded to nearest even,
// X = rint((x - 1/2) * 256) + 128. The edge function of the directed edge a->b at p is
//     E(p) = (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x),
// exact in 64-bit integers; it is positive on the left of the edge, which for a triangle
// that is counter-clockwise in window space (y up) is the inside. A pixel centre exactly on
// an edge belongs to the triangle only if that edge is a left edge or a bottom edge
// (horizontal, the triangle above it): so triangles that share an edge cover each pixel
// once. GL leaves the rule open (§14.6.1); this one is llvmpipe's for framebuffer objects —
// its top-left rule applied to rows in memory order, row 0 being window y = 0 — and is the
// familiar top-left rule in the rows of the written picture.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "texel/pipeline/state.hpp"

#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace texel::setup {

inline constexpr int kSubPixelBits = 8;
inline constexpr int64_t kOne = 1 << kSubPixelBits;  // one pixel in fixed point
inline constexpr int64_t kHalf = kOne / 2;            // pixel centres at i + 0.5

// A vertex after the perspective divide and the viewport transform (§13.8).
struct WindowVertex {
  float x, y, z;       // window coordinates, z already in the depth range
  float invW;          // 1 / w_clip
  const float* varyings;
};

// Everything the rasterizer needs to cover and interpolate one triangle. A draw keeps all of
// its triangles (pipeline/triangle_store.hpp), so they are packed: A and B are differences of
// coordinates within the guard band (|X| <= 2^29 + 1/2 pixel, toFixed), which int32 holds.
template <int N>
struct Triangle {
  std::array<int32_t, 3> A, B;      // E_i(X, Y) = A X + B Y + C, edge i opposite vertex i
  std::array<int64_t, 3> C;
  int minX, minY, maxX, maxY;       // pixels whose centres may be covered, inclusive
  float invArea;                    // 1 / (2 * area) in fixed-point units: lambda_i = E_i * invArea
  float z0, dz1, dz2;               // window z at v0 and its differences to v1, v2
  std::array<float, 3> invW;
  std::array<float, N> a0, d1, d2;  // varyings at v0, and v1 - v0, v2 - v0
  const float* flat = nullptr;      // the provoking vertex's N varyings (the draw's shaded vertex)
  float pointX = 0, pointY = 0, pointSize = 0;  // window-space centre and size (points)
  std::array<int8_t, 3> bias;       // inside where E_i >= bias_i (0 for left and bottom edges, else 1)
  bool frontFacing = true;
  bool isPoint = false;
};

// Window coordinate -> 24.8 fixed point (pixel i's centre at i * kOne + kHalf). The
// arithmetic is float, as llvmpipe's; rint rounds ties to even.
inline int64_t toFixed(float v) {
  // Inside the guard band |t| < 2^24; the clamp at 2^29 (NaN to 0) keeps every edge product
  // of set-up within int64 whatever reaches it.
  constexpr float kLimit = 536870912.0f;  // 2^29
  const float t = (v - 0.5f) * float(kOne);
  if (!(std::abs(t) < kLimit)) return t > 0.0f ? int64_t(kLimit) : (t < 0.0f ? -int64_t(kLimit) : 0);
#if defined(__x86_64__)
  return int64_t(_mm_cvtss_si64(_mm_set_ss(t))) + kHalf;  // llrint's instruction, without the libm call
#else
  return int64_t(std::llrint(t)) + kHalf;
#endif
}

inline int64_t floorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

enum class Result { Kept, Culled, Empty };

// Sets up the triangle (v0, v1, v2) for the raster area [rx0, rx1) x [ry0, ry1). The flat
// varyings are read from `provoking` (N floats) while the triangle is rasterized: it must outlive
// the triangle (draw.hpp passes a shaded vertex of the draw).
// Face orientation comes from the window-space winding; culled and zero-area triangles
// give no output.
template <int N>
Result triangle(WindowVertex v0, WindowVertex v1, WindowVertex v2, const float* provoking, CullFace cull,
                FrontFace frontFace, int rx0, int ry0, int rx1, int ry1, Triangle<N>& t) {
  int64_t X[3] = {toFixed(v0.x), toFixed(v1.x), toFixed(v2.x)};
  int64_t Y[3] = {toFixed(v0.y), toFixed(v1.y), toFixed(v2.y)};
  int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area == 0) return Result::Empty;
  const bool ccw = area > 0;
  t.frontFacing = ccw == (frontFace == FrontFace::CCW);
  if (cull == CullFace::FrontAndBack || (cull == CullFace::Back && !t.frontFacing) ||
      (cull == CullFace::Front && t.frontFacing))
    return Result::Culled;
  if (!ccw) {  // make the winding counter-clockwise so that the inside is E >= 0
    std::swap(v1, v2);
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    area = -area;
  }
  for (int i = 0; i < 3; ++i) {  // edge i runs from vertex i+1 to vertex i+2
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    const int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
    t.A[size_t(i)] = int32_t(-dy);
    t.B[size_t(i)] = int32_t(dx);
    t.C[size_t(i)] = dy * X[a] - dx * Y[a];
    const bool leftOrBottom = dy < 0 || (dy == 0 && dx > 0);  // (CCW: left edges go down, bottom edges right)
    t.bias[size_t(i)] = int8_t(leftOrBottom ? 0 : 1);
  }
  // Pixel i has its centre at i * kOne + kHalf.
  const int64_t minXf = std::min({X[0], X[1], X[2]}), maxXf = std::max({X[0], X[1], X[2]});
  const int64_t minYf = std::min({Y[0], Y[1], Y[2]}), maxYf = std::max({Y[0], Y[1], Y[2]});
  t.minX = int(std::max<int64_t>(rx0, floorDiv(minXf - kHalf + kOne - 1, kOne)));
  t.maxX = int(std::min<int64_t>(rx1 - 1, floorDiv(maxXf - kHalf, kOne)));
  t.minY = int(std::max<int64_t>(ry0, floorDiv(minYf - kHalf + kOne - 1, kOne)));
  t.maxY = int(std::min<int64_t>(ry1 - 1, floorDiv(maxYf - kHalf, kOne)));
  if (t.minX > t.maxX || t.minY > t.maxY) return Result::Empty;

  t.invArea = float(1.0 / double(area));
  t.z0 = v0.z;
  t.dz1 = v1.z - v0.z;
  t.dz2 = v2.z - v0.z;
  t.invW = {v0.invW, v1.invW, v2.invW};
  t.flat = provoking;
  for (int k = 0; k < N; ++k) {
    t.a0[size_t(k)] = v0.varyings[k];
    t.d1[size_t(k)] = v1.varyings[k] - v0.varyings[k];
    t.d2[size_t(k)] = v2.varyings[k] - v0.varyings[k];
  }
  return Result::Kept;
}

}  // namespace texel::setup
