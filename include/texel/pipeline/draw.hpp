// texel/pipeline/draw.hpp — one draw call through the whole pipeline (the slides' "Texture
// Mapping and the OpenGL Pipeline"):
//
//   vertex fetch -> vertex shader -> primitive assembly -> clipping (clip.hpp)
//   -> divide + viewport -> culling + set-up (setup.hpp) -> binning into tiles
//   -> per tile (a deferred clear first, tile_buffer.hpp): 2x2 quads, interpolation, fragment
//      shader, depth, blend (rasterizer.hpp),
//      or a depth pass first and then only the visible fragments shaded (hidden_surface.hpp)
//
// A shader is a type (see shading/ for examples):
//   struct MyShader {
//     struct Uniforms { ... };
//     struct Varyings { vec2 uv; ... };                 // floats only
//     static constexpr Qualifiers<Varyings> qualifiers = ...;   // optional, default smooth
//     static Varyings vertex(const Uniforms&, const VertexIn&, VertexOut& gl);
//     static vec4 fragment(const Uniforms&, Fragment<Varyings>& f);
//     // optional, the same shader on a whole 2x2 quad (QuadFragment in fragment.hpp):
//     static void fragmentQuad(const Uniforms&, QuadFragment<Varyings>& q, vec4 color[4]);
//     // optional with it: two quads, and two pairs of them (QuadPair, QuadPairs)
//     static void fragmentQuadPair(const Uniforms&, QuadPair<Varyings>& p, vec4 color[8]);
//     static void fragmentQuadPairs(const Uniforms&, QuadPairs<Varyings>& p, vec4 color[16]);
//     // optional: never discards, no side effects, so hidden fragments may go unshaded
//     static constexpr bool hiddenSurfaceRemoval = true;
//     // optional: the quad forms read the varyings only across the lanes (rasterizer.hpp)
//     static constexpr bool varyingsAcrossLanes = true;
//   };
// draw<MyShader>(...) instantiates the pipeline for it, so its functions are inlined into
// the vertex loop and the raster loop: no virtual call, no std::function per pixel. When the
// quad forms exist the rasterizer runs them instead of fragment(); all must agree bit for
// bit on every running lane (tests/unit/test_quad_shaders.cpp holds texel's own to that).
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "texel/error.hpp"
#include "texel/pipeline/clip.hpp"
#include "texel/pipeline/context.hpp"
#include "texel/pipeline/fragment.hpp"
#include "texel/pipeline/framebuffer.hpp"
#include "texel/pipeline/hidden_surface.hpp"
#include "texel/pipeline/rasterizer.hpp"
#include "texel/pipeline/setup.hpp"
#include "texel/pipeline/simd.hpp"
#include "texel/pipeline/state.hpp"
#include "texel/pipeline/tile_buffer.hpp"
#include "texel/pipeline/tile_cover.hpp"
#include "texel/pipeline/tile_order.hpp"
#include "texel/pipeline/triangle_store.hpp"
#include "texel/pipeline/vertex_array.hpp"

namespace texel {

template <class S>
concept ShaderType = requires(const typename S::Uniforms& u, const VertexIn& in, VertexOut& gl,
                              Fragment<typename S::Varyings>& f) {
  requires VaryingStruct<typename S::Varyings>;
  { S::vertex(u, in, gl) } -> std::convertible_to<typename S::Varyings>;
  { S::fragment(u, f) } -> std::convertible_to<vec4>;
};

// glDrawArrays(mode, first, count) when indices is empty, else glDrawElements over indices.
struct DrawCall {
  size_t first = 0;
  size_t count = 0;
  std::span<const uint32_t> indices;

  static DrawCall arrays(size_t first, size_t count) { return {first, count, {}}; }
  static DrawCall elements(std::span<const uint32_t> indices) { return {0, indices.size(), indices}; }
};

namespace detail {

// Shaded vertex record: clip position (4 floats), point size, then the varyings.
inline constexpr size_t kPositionFloats = 4;
inline constexpr size_t kPointSizeFloat = 4;
inline constexpr size_t kVaryingsOffset = 5;

// Tags of the draws' working buffers (Context::scratch): the shaded vertices, and per chunk of
// primitives its bins and its estimate of the area covered in each tile.
struct ShadedVertices {};
struct ChunkBins {};
struct ChunkCoverage {};

// A shaded vertex's clip outcode and, when that is 0, its window coordinates.
// Trivial (no member initialisers), so that the kept vector of them grows without writing.
struct WindowCoords {
  float x, y, z, invW;
  unsigned outcode;
  setup::WindowVertex at(const float* varyings) const { return {x, y, z, invW, varyings}; }
};

struct Viewport {
  float x, y, w, h, n, f;
  // §13.8: x_w = (w/2) x_ndc + (x + w/2), y_w likewise, z_w = ((f - n)/2) z_ndc + (n + f)/2,
  // with x_ndc = x_c * (1/w_c); each a fused multiply-add, as llvmpipe evaluates them, so
  // that the same window coordinates come out to the last bit.
  setup::WindowVertex toWindow(const float* clipPos, const float* varyings) const {
    const float invW = 1.0f / clipPos[3];
    return {simd::fusedMulAdd(clipPos[0] * invW, 0.5f * w, x + 0.5f * w),
            simd::fusedMulAdd(clipPos[1] * invW, 0.5f * h, y + 0.5f * h),
            simd::fusedMulAdd(clipPos[2] * invW, 0.5f * (f - n), 0.5f * (n + f)), invW, varyings};
  }
  WindowCoords windowCoords(const float* clipPos, unsigned outcode) const {
    WindowCoords c{};
    c.outcode = outcode;
    if (outcode == 0) {
      const setup::WindowVertex v = toWindow(clipPos, nullptr);
      c.x = v.x;
      c.y = v.y;
      c.z = v.z;
      c.invW = v.invW;
    }
    return c;
  }
};

}  // namespace detail

template <ShaderType Shader>
void draw(Context& ctx, Framebuffer& fb, const DrawState& st, const VertexArray& va,
          const typename Shader::Uniforms& uniforms, const DrawCall& call) {
  using V = typename Shader::Varyings;
  constexpr int N = varyingFloats<V>;
  constexpr size_t S = detail::kVaryingsOffset + size_t(N);  // floats per shaded vertex
  constexpr size_t C = detail::kPositionFloats + size_t(N);  // floats per clip vertex

  // --- Which vertices: validate before doing any work. ---
  const size_t available = va.vertexCount();
  const bool indexed = !call.indices.empty();
  size_t lo = call.first, hi = call.first + call.count;  // [lo, hi) of vertex indices
  if (indexed) {
    if (call.count > call.indices.size()) throw Error("draw: count exceeds the index buffer");
    lo = SIZE_MAX;
    hi = 0;
    for (size_t i = 0; i < call.count; ++i) {
      const uint32_t index = call.indices[i];
      if (index >= available)
        throw Error("draw: index " + std::to_string(index) + " at position " + std::to_string(i) +
                    " is past the last vertex (" + std::to_string(available) + " vertices)");
      lo = std::min<size_t>(lo, index);
      hi = std::max<size_t>(hi, size_t(index) + 1);
    }
  } else if (call.count > 0 && (hi > available || hi < lo)) {
    throw Error("draw: vertices " + std::to_string(lo) + ".." + std::to_string(hi - 1) +
                " exceed the vertex buffers (" + std::to_string(available) + " vertices)");
  }
  if (call.count == 0 || lo >= hi) return;

  // --- Raster area: the framebuffer, cut by the scissor and the viewport. ---
  int rx0 = 0, ry0 = 0, rx1 = fb.width(), ry1 = fb.height();
  if (st.scissor.width > 0 && st.scissor.height > 0) {
    rx0 = std::max(rx0, st.scissor.x);
    ry0 = std::max(ry0, st.scissor.y);
    rx1 = std::min(rx1, st.scissor.x + st.scissor.width);
    ry1 = std::min(ry1, st.scissor.y + st.scissor.height);
  }
  const Rect vpRect = st.viewport.width > 0 && st.viewport.height > 0 ? st.viewport
                                                                     : Rect{0, 0, fb.width(), fb.height()};
  // Clipping to the clip volume keeps triangles inside the viewport (§13.7); the guard band
  // leaves that to the raster area, so the viewport bounds it too.
  rx0 = std::max(rx0, vpRect.x);
  ry0 = std::max(ry0, vpRect.y);
  rx1 = std::min(rx1, vpRect.x + vpRect.width);
  ry1 = std::min(ry1, vpRect.y + vpRect.height);
  if (rx0 >= rx1 || ry0 >= ry1) return;
  const detail::Viewport vp{float(vpRect.x), float(vpRect.y), float(vpRect.width), float(vpRect.height),
                            std::clamp(st.depthRangeNear, 0.0f, 1.0f), std::clamp(st.depthRangeFar, 0.0f, 1.0f)};
  const clip::Planes planes = clip::Planes::forViewport(vpRect.width, vpRect.height);

  // --- Vertex shader over every vertex in [lo, hi), in parallel chunks. ---
  // Every float of `shaded` and every entry of `windowed` in use is written here.
  const size_t vertexCount = hi - lo;
  // Both are left unwritten as they grow (BufferAllocator): the workers write them first.
  auto& shaded = ctx.kept<std::vector<float, BufferAllocator<float>>, detail::ShadedVertices>();
  shaded.resize(vertexCount * S);
  // For triangles, each vertex's outcode and (inside the clip volume) window coordinates
  // once, not once per triangle that shares it.
  const bool triangles = st.primitive == Primitive::Triangles;
  auto& windowed = ctx.kept<std::vector<detail::WindowCoords, BufferAllocator<detail::WindowCoords>>>();
  windowed.resize(triangles ? vertexCount : 0);
  constexpr size_t kChunk = 1024;
  ctx.pool().parallelFor((vertexCount + kChunk - 1) / kChunk, [&](size_t chunk) {
    VertexIn in;
    const size_t end = std::min(vertexCount, (chunk + 1) * kChunk);
    for (size_t i = chunk * kChunk; i < end; ++i) {
      if (i == chunk * kChunk)
        va.fetch(uint32_t(lo + i), in);
      else
        va.fetchEnabled(uint32_t(lo + i), in);  // the disabled attributes' values stay
      VertexOut gl;
      const V varyings = Shader::vertex(uniforms, in, gl);
      float* out = &shaded[i * S];
      for (int c = 0; c < 4; ++c) out[c] = gl.position[c];
      out[detail::kPointSizeFloat] = gl.pointSize > 0.0f ? gl.pointSize : st.pointSize;
      if constexpr (N > 0) std::memcpy(out + detail::kVaryingsOffset, &varyings, sizeof(V));
      if (triangles) windowed[i] = vp.windowCoords(out, planes.outcode(out));
    }
  }, Schedule::ByThread);  // each core's vertices, then its triangles of them (thread_pool.hpp)
  auto slotOf = [&](size_t i) { return (indexed ? call.indices[i] : call.first + i) - lo; };
  auto vertexAt = [&](size_t i) -> const float* { return &shaded[slotOf(i) * S]; };

  // --- Primitive assembly, clipping and set-up, in parallel chunks of primitives. ---
  // Chunk c's set-up triangles go to chunk c of the store in the chunk's order, so the
  // chunks one after the other are the submission order whatever the thread count. A
  // triangle is named by (c << 16) | its index in chunk c: a chunk of kPrimitiveChunk
  // primitives gives fewer than 2^16 triangles (a clipped triangle, a polygon of at most
  // kMax corners, gives kMax - 2).
  constexpr size_t kPrimitiveChunk = 2048;
  static_assert(kPrimitiveChunk * (clip::Polygon<C>::kMax - 2) < (size_t(1) << 16));
  const size_t verticesPerPrimitive = st.primitive == Primitive::Triangles ? 3 : st.primitive == Primitive::Lines ? 2 : 1;
  const size_t primitives = call.count / verticesPerPrimitive;
  const size_t chunks = (primitives + kPrimitiveChunk - 1) / kPrimitiveChunk;
  using Triangles = typename TriangleStore<N>::Chunk;
  TriangleStore<N>& store = ctx.kept<TriangleStore<N>>();
  const size_t trianglesPerPrimitive = st.primitive == Primitive::Triangles ? 1 : 2;  // unclipped
  store.reset(chunks, [&](size_t c) {
    return (std::min(primitives, (c + 1) * kPrimitiveChunk) - c * kPrimitiveChunk) * trianglesPerPrimitive;
  });
  auto finite = [](const float* p) {
    return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]) && std::isfinite(p[3]);
  };
  auto emit = [&](Triangles& tris, setup::WindowVertex a, setup::WindowVertex b,
                  setup::WindowVertex c, const float* provoking, CullFace cull) -> bool {
    setup::Triangle<N> t;
    if (setup::triangle<N>(a, b, c, provoking, cull, st.frontFace, rx0, ry0, rx1, ry1, t) != setup::Result::Kept)
      return false;
    tris.push(t);
    return true;
  };

  auto assembleTriangles = [&](size_t begin, size_t end, Triangles& tris) {
    clip::Polygon<C> poly;
    for (size_t i = 3 * begin; i < 3 * end; i += 3) {
      const size_t slot[3] = {slotOf(i), slotOf(i + 1), slotOf(i + 2)};
      const float* v[3] = {&shaded[slot[0] * S], &shaded[slot[1] * S], &shaded[slot[2] * S]};
      if (!finite(v[0]) || !finite(v[1]) || !finite(v[2])) continue;
      const float* provoking = v[2] + detail::kVaryingsOffset;  // GL_LAST_VERTEX_CONVENTION
      const detail::WindowCoords& c0 = windowed[slot[0]], &c1 = windowed[slot[1]], &c2 = windowed[slot[2]];
      const unsigned o0 = c0.outcode, o1 = c1.outcode, o2 = c2.outcode;
      if (o0 & o1 & o2) continue;  // wholly outside one plane
      if (!(o0 | o1 | o2)) {
        emit(tris, c0.at(v[0] + detail::kVaryingsOffset), c1.at(v[1] + detail::kVaryingsOffset),
             c2.at(v[2] + detail::kVaryingsOffset), provoking, st.cull);
        continue;
      }
      poly.count = 3;
      for (int k = 0; k < 3; ++k) {
        std::copy_n(v[k], 4, poly.v[size_t(k)].begin());
        std::copy_n(v[k] + detail::kVaryingsOffset, N, poly.v[size_t(k)].begin() + 4);
      }
      clip::clipPolygon(poly, planes, o0 | o1 | o2);
      if (poly.count < 3) continue;
      // Back to float (inside the guard band everything is in float's range), then a fan from
      // the first vertex: the clipped polygon is convex and keeps the winding.
      std::array<std::array<float, C>, clip::Polygon<C>::kMax> clipped;
      for (int k = 0; k < poly.count; ++k)
        for (size_t c = 0; c < C; ++c) clipped[size_t(k)][c] = float(poly.v[size_t(k)][c]);
      const setup::WindowVertex w0 = vp.toWindow(clipped[0].data(), clipped[0].data() + 4);
      for (int k = 1; k + 1 < poly.count; ++k)
        emit(tris, w0, vp.toWindow(clipped[size_t(k)].data(), clipped[size_t(k)].data() + 4),
             vp.toWindow(clipped[size_t(k + 1)].data(), clipped[size_t(k + 1)].data() + 4), provoking, st.cull);
    }
  };
  auto assemblePoints = [&](size_t begin, size_t end, Triangles& tris) {
    for (size_t i = begin; i < end; ++i) {
      const float* v = vertexAt(i);
      if (!finite(v)) continue;
      // §14.4: a point is discarded when its centre is outside the clip volume.
      const float w = v[3];
      if (!(w > clip::kMinW) || std::abs(v[0]) > w || std::abs(v[1]) > w || std::abs(v[2]) > w) continue;
      const float size = std::clamp(v[detail::kPointSizeFloat], 1.0f, 2048.0f);
      const float* varyings = v + detail::kVaryingsOffset;
      const setup::WindowVertex c = vp.toWindow(v, varyings);
      // The square in 24.8 fixed point as llvmpipe lays it out (lp_setup_point.c): the centre
      // rounded half up, X0 = round((x - 1/2) * 256) - w/2 with w = max(1, size) * 256, then
      // [X0, X0 + w); its left and bottom edges are in, as for triangles.
      auto iround = [](float f) { return f >= 0.0f ? int64_t(f + 0.5f) : int64_t(f - 0.5f); };
      const int64_t fw = std::max<int64_t>(setup::kOne, iround(size * float(setup::kOne)));
      const int64_t X0 = iround((c.x - 0.5f) * float(setup::kOne)) + setup::kHalf - fw / 2;
      const int64_t Y0 = iround((c.y - 0.5f) * float(setup::kOne)) + setup::kHalf - fw / 2;
      auto window = [](int64_t fixed) {  // exactly representable, so set-up snaps it back to `fixed`
        return float(fixed - setup::kHalf) / float(setup::kOne) + 0.5f;
      };
      auto corner = [&](int64_t dx, int64_t dy) {
        setup::WindowVertex p = c;
        p.x = window(X0 + dx);
        p.y = window(Y0 + dy);
        return p;
      };
      const size_t first = tris.size();
      emit(tris, corner(0, 0), corner(fw, 0), corner(fw, fw), varyings, CullFace::None);
      emit(tris, corner(0, 0), corner(fw, fw), corner(0, fw), varyings, CullFace::None);
      for (size_t k = first; k < tris.size(); ++k) {
        tris[k].frontFacing = true;
        tris[k].isPoint = true;
        tris[k].pointX = c.x;
        tris[k].pointY = c.y;
        tris[k].pointSize = size;
      }
    }
  };
  // Lines: §14.5, each segment a parallelogram of lineWidth across its minor axis.
  auto assembleLines = [&](size_t begin, size_t end, Triangles& tris) {
    const float width = std::clamp(st.lineWidth, 1.0f, 64.0f);
    std::array<float, C> a, b;
    for (size_t i = 2 * begin; i < 2 * end; i += 2) {
      const float* v[2] = {vertexAt(i), vertexAt(i + 1)};
      if (!finite(v[0]) || !finite(v[1])) continue;
      float t0, t1;
      if (!clip::clipSegment(v[0], v[1], planes, t0, t1)) continue;
      auto lerp = [&](float t, std::array<float, C>& out) {
        for (size_t k = 0; k < 4; ++k) out[k] = v[0][k] + t * (v[1][k] - v[0][k]);
        for (size_t k = 0; k < size_t(N); ++k)
          out[4 + k] = v[0][detail::kVaryingsOffset + k] +
                       t * (v[1][detail::kVaryingsOffset + k] - v[0][detail::kVaryingsOffset + k]);
      };
      lerp(t0, a);
      lerp(t1, b);
      const setup::WindowVertex p = vp.toWindow(a.data(), a.data() + 4), q = vp.toWindow(b.data(), b.data() + 4);
      const bool xMajor = std::abs(q.x - p.x) >= std::abs(q.y - p.y);
      const float ox = xMajor ? 0.0f : width * 0.5f, oy = xMajor ? width * 0.5f : 0.0f;
      auto offset = [](setup::WindowVertex w, float dx, float dy) {
        w.x += dx;
        w.y += dy;
        return w;
      };
      const float* provoking = v[1] + detail::kVaryingsOffset;
      const size_t first = tris.size();
      emit(tris, offset(p, -ox, -oy), offset(q, -ox, -oy), offset(q, ox, oy), provoking, CullFace::None);
      emit(tris, offset(p, -ox, -oy), offset(q, ox, oy), offset(p, ox, oy), provoking, CullFace::None);
      for (size_t k = first; k < tris.size(); ++k) tris[k].frontFacing = true;  // lines face the viewer
    }
  };
  // --- Binning, in the same tasks: each triangle's bounding box onto the tiles it touches. ---
  // Chunk c bins its own triangles in its own bins, in its order; a tile then reads the
  // chunks' bins in chunk order, which is the submission order. Where hidden-surface removal
  // may apply, each chunk also estimates the area its triangles cover in each tile
  // (hidden_surface.hpp), and a tile adds the chunks' estimates in chunk order.
  const HiddenSurfaces hiddenSurfaces =
      HiddenSurfaceRemovable<Shader> && !st.blend.enabled ? ctx.hiddenSurfaces() : HiddenSurfaces::Off;
  const bool estimate = hiddenSurfaces == HiddenSurfaces::Auto;
  const int tilesX = fb.tilesX(), tilesY = fb.tilesY();  // the framebuffer's tiles
  const size_t tiles = size_t(tilesX) * size_t(tilesY);
  auto& chunkBins = ctx.scratch<std::vector<std::vector<uint32_t>>, detail::ChunkBins>();
  auto& chunkCoverage = ctx.scratch<std::vector<float>, detail::ChunkCoverage>();
  if (chunkBins.size() < chunks) chunkBins.resize(chunks);
  if (estimate && chunkCoverage.size() < chunks) chunkCoverage.resize(chunks);
  ctx.pool().parallelFor(chunks, [&](size_t c) {
    const size_t first = c * kPrimitiveChunk, last = std::min(primitives, first + kPrimitiveChunk);
    Triangles& tris = store.chunk(c);
    if (st.primitive == Primitive::Triangles)
      assembleTriangles(first, last, tris);
    else if (st.primitive == Primitive::Points)
      assemblePoints(first, last, tris);
    else
      assembleLines(first, last, tris);
    std::vector<std::vector<uint32_t>>& bins = chunkBins[c];
    bins.resize(tiles);
    for (auto& bin : bins) bin.clear();
    if (estimate) chunkCoverage[c].assign(tiles, 0.0f);
    for (size_t i = 0; i < tris.size(); ++i) {
      const setup::Triangle<N>& t = tris[i];
      for (int ty = t.minY / kTileSize; ty <= t.maxY / kTileSize; ++ty)
        for (int tx = t.minX / kTileSize; tx <= t.maxX / kTileSize; ++tx)
          bins[size_t(ty) * size_t(tilesX) + size_t(tx)].push_back(uint32_t(c << 16 | i));
      if (estimate) raster::addCoverage(t, tilesX, rx0, ry0, rx1, ry1, chunkCoverage[c]);
    }
  }, Schedule::ByThread);
  if (store.empty()) return;

  // --- Rasterization: a tile per task, each thread a band of tasks first (ByThread, as the
  // --- stages above: every T-th tile row, tile_order.hpp); within a tile, triangles in
  // --- submission order. ---
  // The deferred clears (Framebuffer::clearColor, clearDepth) are carried out here on every
  // tile with triangles inside the scissor: the tile is cleared in its task's tile buffer,
  // rasterized there while it stays in cache and written back by streaming stores
  // (tile_buffer.hpp). Any other tile keeps the clears it holds (Framebuffer::deferredOn)
  // until a later draw or an access carries them out.
  const Framebuffer::DeferredClear& deferred = fb.deferred();
  raster::ResolveChoice choice(hiddenSurfaces);
  auto triangleOf = [&](uint32_t name) -> const setup::Triangle<N>& { return store(name); };
  auto& bins = ctx.bins();
  bins.resize(tiles);
  const raster::PixelTarget framebufferTarget = raster::PixelTarget::of(fb);
  const bool clearMayBeNeedless = raster::clearMayBeNeedless<Shader>(st, deferred);
  const int threads = ctx.pool().size();
  ctx.pool().parallelFor(tiles, [&](size_t task) {
    const size_t tile = raster::tileOfTask(task, tilesX, tilesY, threads);  // every T-th row a band
    std::vector<uint32_t>& bin = bins[tile];
    bin.clear();
    float coverage = 0.0f;
    for (size_t c = 0; c < chunks; ++c) {
      const std::vector<uint32_t>& part = chunkBins[c][tile];
      bin.insert(bin.end(), part.begin(), part.end());
      if (estimate) coverage += chunkCoverage[c][tile];
    }
    const int tx = int(tile % size_t(tilesX)), ty = int(tile / size_t(tilesX));
    const int x0 = tx * kTileSize, y0 = ty * kTileSize;  // the whole tile, inside the framebuffer
    const int x1 = std::min(fb.width(), x0 + kTileSize), y1 = std::min(fb.height(), y0 + kTileSize);
    const raster::TileRect r{std::max(rx0, x0), std::max(ry0, y0), std::min(rx1, x1), std::min(ry1, y1)};
    if (bin.empty() || r.x0 >= r.x1 || r.y0 >= r.y1) return;  // its clears, if any, stay deferred
    const Framebuffer::DeferredClear clear = fb.deferredOn(tile);
    bool resolved = false;
    if constexpr (HiddenSurfaceRemovable<Shader>)
      resolved = choice.resolve(coverage, float((r.x1 - r.x0) * (r.y1 - r.y0)));
    // A cleared tile that one of its triangles covers whole is not filled first, and the
    // triangles before that one reach none of its pixels (tile_cover.hpp).
    const bool wholeTile = r.x0 == x0 && r.y0 == y0 && r.x1 == x1 && r.y1 == y1;
    const size_t clearing = clearMayBeNeedless && !resolved && wholeTile
                                ? raster::clearingTriangle<N>(bin, triangleOf, clear, x0, y0, x1, y1)
                                : bin.size();
    TileBuffer& buffer = TileBuffer::ofThisThread();
    if (clear.any() && clearing == bin.size()) buffer.load(fb, clear, x0, y0, x1, y1);
    const raster::PixelTarget target = clear.any() ? buffer.target(fb, x0, y0) : framebufferTarget;
    if (resolved) {
      choice.record(raster::rasterizeTileResolved<Shader, N>(bin, triangleOf, r, st, uniforms, target));
    } else if (clearing < bin.size()) {
      DrawState passes = st;  // the depth test's result it is known to have at every pixel
      passes.depth.func = DepthFunc::Always;
      raster::rasterizeTriangle<Shader, N>(triangleOf(bin[clearing]), r, passes, uniforms, target);
      for (size_t i = clearing + 1; i < bin.size(); ++i)
        raster::rasterizeTriangle<Shader, N>(triangleOf(bin[i]), r, st, uniforms, target);
    } else {
      for (uint32_t name : bin) raster::rasterizeTriangle<Shader, N>(triangleOf(name), r, st, uniforms, target);
    }
    if (clear.any()) {
      buffer.store(fb, x0, y0, x1, y1);
      fb.carriedOut(tile);
    }
  }, Schedule::ByThread);
}

}  // namespace texel
