// Google Benchmark suite of texel's hot kernels: the edge walk (rasterizer), triangle
// set-up, hidden-surface removal's depth pass, a quad's preparation (one, two or a stamp at a
// time), the vertex stage, and the sampler per filter mode and format, each on the SIMD level
// TEXEL_SIMD selects (the default: the best the CPU has).
//
//   build/bin/texel_benchmarks [--benchmark_filter=Sample]
// Figures, not tests: nothing here fails because the machine is slow.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include "texel/pipeline/depth_pass.hpp"
#include "texel/pipeline/draw.hpp"
#include "texel/pipeline/simd.hpp"
#include "texel/scene/camera.hpp"
#include "texel/shading/basic.hpp"
#include "texel/texture/sample.hpp"

namespace texel {
namespace {

// --- the edge walk: a flat-coloured shader, so the rasterizer is what is timed -----------------
struct Flat {
  struct Uniforms {};
  struct Varyings {
    float shade;
  };
  static Varyings vertex(const Uniforms&, const VertexIn& in, VertexOut& gl) {
    gl.position = in[0];
    return {in[0].x};
  }
  static vec4 fragment(const Uniforms&, Fragment<Varyings>& f) { return vec4(f.in().shade, 0.5f, 0.25f, 1.0f); }
};

// n x n triangles over the viewport: big ones (n = 1) test the block walk, small ones set-up.
std::vector<vec4> triangleGrid(int n) {
  std::vector<vec4> p;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x0 = -1.0f + 2.0f * float(i) / float(n), x1 = -1.0f + 2.0f * float(i + 1) / float(n);
      const float y0 = -1.0f + 2.0f * float(j) / float(n), y1 = -1.0f + 2.0f * float(j + 1) / float(n);
      p.insert(p.end(), {vec4(x0, y0, 0, 1), vec4(x1, y0, 0, 1), vec4(x1, y1, 0, 1)});
      p.insert(p.end(), {vec4(x0, y0, 0, 1), vec4(x1, y1, 0, 1), vec4(x0, y1, 0, 1)});
    }
  return p;
}

void BM_EdgeWalk(benchmark::State& state) {
  const int n = int(state.range(0));
  const std::vector<vec4> pos = triangleGrid(n);
  VertexArray va;
  va.setAttrib<vec4>(0, pos, 4);
  Context ctx(1);
  Framebuffer fb(1024, 1024);
  DrawState st;
  for (auto _ : state) draw<Flat>(ctx, fb, st, va, {}, DrawCall::arrays(0, pos.size()));
  state.SetItemsProcessed(int64_t(state.iterations()) * 1024 * 1024);  // pixels
  state.SetLabel(std::to_string(2 * n * n) + " triangles");
}
BENCHMARK(BM_EdgeWalk)->Arg(1)->Arg(16)->Arg(128)->Unit(benchmark::kMillisecond);

// --- set-up: fixed point, edge functions, planes --------------------------------------------
void BM_Setup(benchmark::State& state) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.0f, 1000.0f);
  std::vector<setup::WindowVertex> v(3 * 1024);
  const float varyings[4] = {0, 1, 2, 3};
  for (auto& w : v) w = {u(rng), u(rng), 0.5f, 1.0f, varyings};
  setup::Triangle<4> t;
  for (auto _ : state)
    for (size_t i = 0; i < v.size(); i += 3)
      benchmark::DoNotOptimize(setup::triangle<4>(v[i], v[i + 1], v[i + 2], varyings, CullFace::None, FrontFace::CCW,
                                                  0, 0, 1024, 1024, t));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(v.size() / 3));
}
BENCHMARK(BM_Setup);

// --- hidden-surface removal's depth pass: one 64x64 tile, many small triangles -----------------
// Arg 0: the portable quad walk (the AVX2 level), 1: the AVX-512 stamps (where the CPU has
// them). Triangles of about `cubes`' size (some 100 pixels) stacked over the tile, 40 deep.
void BM_DepthPass(benchmark::State& state) {
  const simd::Level saved = simd::active();
  const simd::Level level = state.range(0) ? simd::Level::AVX512 : simd::Level::AVX2;
  if (simd::setLevel(level) != level) {
    simd::setLevel(saved);
    state.SkipWithError("this CPU lacks that SIMD level");
    return;
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<setup::Triangle<0>> bin;
  while (bin.size() < 1600) {
    const float cx = 64.0f * u(rng), cy = 64.0f * u(rng), z = u(rng);
    setup::WindowVertex v[3];
    for (auto& w : v) w = {cx + 16.0f * (u(rng) - 0.5f), cy + 16.0f * (u(rng) - 0.5f), z, 1.0f, nullptr};
    setup::Triangle<0> t;
    if (setup::triangle<0>(v[0], v[1], v[2], nullptr, CullFace::None, FrontFace::CCW, 0, 0, 64, 64, t) ==
        setup::Result::Kept)
      bin.push_back(t);
  }
  std::vector<float> depth(64 * 64);
  const raster::PixelTarget target{nullptr, depth.data(), 64, 0, 0, 63};
  const raster::TileRect r{0, 0, 64, 64};
  const DepthState test{true, DepthFunc::Less, true};
  auto owners = std::make_unique<raster::TileOwners>(r);
  uint64_t quads = 0;
  for (auto _ : state) {
    std::fill(depth.begin(), depth.end(), 1.0f);
    for (size_t k = 0; k < bin.size(); ++k) quads += raster::depthPass(bin[k], r, test, target, *owners, uint32_t(k));
  }
  benchmark::DoNotOptimize(quads);
  simd::setLevel(saved);
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(bin.size()));  // triangles
}
BENCHMARK(BM_DepthPass)->Arg(0)->Arg(1);

// --- a quad's preparation: interpolation and depth test (rasterizer.hpp, stamp_prepare.hpp) ----
// A shader whose quad form reads its varyings across the lanes (so that pairs take AVX2), with
// `plane`'s two varyings and Blinn bump's eleven.
template <int N>
struct AcrossLanes {
  struct Uniforms {};
  struct Varyings {
    float v[N];
  };
  static constexpr bool varyingsAcrossLanes = true;
  static vec4 fragment(const Uniforms&, Fragment<Varyings>&) { return vec4(1.0f); }
  static void fragmentQuad(const Uniforms&, QuadFragment<Varyings>&, vec4[4]) {}
};
// prepareTile's runs: each stamp held back until the next, and the two prepared as one run
// where they lie side by side, as rasterizeTriangle takes them.
template <class Shader, int N>
void prepareRuns(benchmark::State& state, const setup::Triangle<N>& t, const raster::LanePlanes<N>& planes,
                 const raster::EdgeSteps& steps, const DrawState& st, const raster::PixelTarget& target,
                 const raster::TileRect& r) {
  raster::PreparedQuad<Shader, N> p[4];
  unsigned live = 0;
  for (auto _ : state) {
    int heldX = -1, heldY = -1;
    int64_t held[3] = {};
    auto quad = [&](int qx, int qy, const int64_t e[3], unsigned mask) {
      live += raster::prepareQuad<Shader, N>(planes, st, target, qx, qy, e, steps, mask, p[0]) ? p[0].live : 0;
    };
    raster::forEachCoveredQuad(t, steps, r, quad, [&](int qx, int qy, const int64_t e[3]) {
      if (heldY == qy && heldX + 4 == qx) {
        live += raster::prepareRun<Shader, N>(planes, st, target, heldX, qy, held, steps, p) ? p[3].live : 0;
        heldY = -1;
        return true;
      }
      if (heldY >= 0)
        live += raster::prepareStamp<Shader, N>(planes, st, target, heldX, heldY, held, steps, p) ? p[1].live : 0;
      heldX = qx, heldY = qy;
      std::copy(e, e + 3, held);
      return true;
    });
    if (heldY >= 0)
      live += raster::prepareStamp<Shader, N>(planes, st, target, heldX, heldY, held, steps, p) ? p[1].live : 0;
  }
  benchmark::DoNotOptimize(live);
  state.SetItemsProcessed(int64_t(state.iterations()) * 32 * 32);  // quads
}

// Every quad of a 64x64 tile wholly inside one triangle, depth-tested (GL_LESS) and
// interpolated with perspective: Arg 0 one quad at a time (prepareQuad), 1 two at a time
// (prepareQuadPair: AVX2 where the CPU has it), 2 as stamps (prepareStamp), 3 as runs of two
// stamps side by side (prepareRun, where the CPU has AVX-512; else stamps); Arg 1: N.
template <int N>
void prepareTile(benchmark::State& state) {
  using Shader = AcrossLanes<N>;
  float varyings[3][N];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < N; ++k) varyings[i][k] = float(i + k);
  const setup::WindowVertex v[3] = {{-10.0f, -10.0f, 0.2f, 1.0f, varyings[0]},
                                    {200.0f, -10.0f, 0.4f, 0.5f, varyings[1]},
                                    {-10.0f, 200.0f, 0.6f, 0.25f, varyings[2]}};
  setup::Triangle<N> t{};
  if (setup::triangle<N>(v[0], v[1], v[2], varyings[2], CullFace::None, FrontFace::CCW, 0, 0, 64, 64, t) !=
      setup::Result::Kept) {
    state.SkipWithError("the triangle was not kept");
    return;
  }
  const raster::LanePlanes<N> planes = raster::LanePlanes<N>::template of<Shader>(t);
  const raster::EdgeSteps steps = raster::EdgeSteps::of(t);
  std::vector<float> depth(64 * 64, 1.0f);
  std::vector<uint32_t> color(64 * 64);
  const raster::PixelTarget target{color.data(), depth.data(), 64, 0, 0, 63};
  const raster::TileRect r{0, 0, 64, 64};
  DrawState st;
  st.depth = {true, DepthFunc::Less, false};
  raster::PreparedQuad<Shader, N> p[2];
  raster::CoveredQuad covered[2];
  unsigned live = 0;
  const int form = int(state.range(0));
  if (form == 3 && raster::preparesRuns<Shader>(steps)) return prepareRuns<Shader>(state, t, planes, steps, st, target, r);
  for (auto _ : state) {
    int waiting = 0;
    auto quad = [&](int qx, int qy, const int64_t e[3], unsigned mask) {
      if (form == 0) {
        live += raster::prepareQuad<Shader, N>(planes, st, target, qx, qy, e, steps, mask, p[0]) ? p[0].live : 0;
        return;
      }
      covered[waiting++] = {qx, qy, {e[0], e[1], e[2]}, mask};
      if (waiting < 2) return;
      waiting = 0;
      live += raster::prepareQuadPair<Shader, N>(planes, steps, st, target, covered, p) ? p[1].live : 0;
    };
    if (form == 2 || form == 3) {
      raster::forEachCoveredQuad(t, steps, r, quad, [&](int qx, int qy, const int64_t e[3]) {
        live += raster::prepareStamp<Shader, N>(planes, st, target, qx, qy, e, steps, p) ? p[1].live : 0;
        return true;
      });
    } else {
      raster::forEachCoveredQuad(t, steps, r, quad);
    }
  }
  benchmark::DoNotOptimize(live);
  state.SetItemsProcessed(int64_t(state.iterations()) * 32 * 32);  // quads
}
void BM_PrepareQuads(benchmark::State& state) {
  switch (state.range(1)) {
    case 2: return prepareTile<2>(state);
    case 3: return prepareTile<3>(state);
    case 6: return prepareTile<6>(state);
    default: return prepareTile<11>(state);
  }
}
BENCHMARK(BM_PrepareQuads)->ArgsProduct({{0, 1, 2, 3}, {2, 3, 6, 11}});

// --- the vertex stage: fetch (float attributes) and a transform ----------------------------
void BM_VertexStage(benchmark::State& state) {
  const size_t n = 65536;
  std::vector<float> data(n * 8);
  for (size_t i = 0; i < data.size(); ++i) data[i] = float(i % 97) * 0.01f;
  VertexArray va;
  va.setAttrib<float>(0, data, 3, AttribType::Float, false, 32, 0);
  va.setAttrib<float>(1, data, 3, AttribType::Float, false, 32, 12);
  va.setAttrib<float>(2, data, 2, AttribType::Float, false, 32, 24);
  const mat4 m = perspective(60.0f, 16.0f / 9.0f, 0.1f, 100.0f);
  for (auto _ : state) {
    VertexIn in;
    vec4 sum(0);
    for (uint32_t i = 0; i < n; ++i) {
      va.fetch(i, in);
      sum += m * vec4(vec3(in[0]), 1.0f);
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
}
BENCHMARK(BM_VertexStage);

// --- the sampler: per filter mode and format -------------------------------------------------
Texture2D makeTexture(InternalFormat format, int size = 256) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> c(0.0f, 1.0f);
  std::vector<vec4> rgba(size_t(size) * size_t(size));
  for (vec4& v : rgba) v = vec4(c(rng), c(rng), c(rng), 1.0f);
  Texture2D tex(format);
  tex.setLevel(0, size, size, rgba);
  tex.generateMipmaps();
  return tex;
}

const char* const kFilterNames[] = {"nearest", "linear", "trilinear", "aniso8", "ewa"};
const InternalFormat kFormats[] = {InternalFormat::RGBA8, InternalFormat::R8, InternalFormat::SRGB8_ALPHA8,
                                   InternalFormat::RGBA16F};

SamplerState makeSampler(int filter) {
  SamplerState s;
  s.minFilter = filter == 0 ? MinFilter::Nearest : filter == 1 ? MinFilter::Linear
                : filter == 4                   ? MinFilter::EWA
                                                : MinFilter::LinearMipmapLinear;
  s.magFilter = filter == 0 ? MagFilter::Nearest : MagFilter::Linear;
  if (filter == 3) s.maxAnisotropy = 8.0f;
  return s;
}

// 1024 quads' lookups a pass, each as a fragment shader's texture() makes them (textureQuad),
// or, with `pairs`, two quads at a time as a pair form's texture() makes them
// (textureQuadPair): quad q's four lanes at at(q) + {0, dx, -dy, dx - dy}. Counts lookups.
template <class Tex, class C, class At>
void lookUpQuads(benchmark::State& state, const Tex& tex, const SamplerState& s, C dx, C dy, At&& at,
                 bool pairs = false) {
  for (auto _ : state) {
    vec4 sum(0);
    for (int q = 0; q < 1024; q += 2) {
      C c[8];
      for (int k = 0; k < 2; ++k) {
        const C p = at(q + k);
        c[4 * k] = p, c[4 * k + 1] = p + dx, c[4 * k + 2] = p - dy, c[4 * k + 3] = p + dx - dy;
      }
      vec4 out[8];
      if (pairs) {
        textureQuadPair(tex, s, c, 0.0f, out);
      } else {
        textureQuad(tex, s, c, 0.0f, out);
        textureQuad(tex, s, c + 4, 0.0f, out + 4);
      }
      for (const vec4& o : out) sum += o;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * 4096);
}

// Quads of a minified, rotated plane.
void BM_Sample2D(benchmark::State& state) {
  const int filter = int(state.range(0));
  const Texture2D tex = makeTexture(kFormats[state.range(1)]);
  const SamplerState s = makeSampler(filter);
  lookUpQuads(state, tex, s, vec2(0.011f, 0.004f), vec2(-0.002f, 0.017f),
              [](int q) { return vec2(float(q) * 0.0137f, float(q) * 0.0071f); });
  state.SetLabel(std::string(kFilterNames[filter]) + " " + formatInfo(kFormats[state.range(1)]).name + " " +
                 simd::name(simd::active()));
}
BENCHMARK(BM_Sample2D)->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1, 2, 3}});

// Trilinear RGBA8 quads by wrap mode, on a 256 x 256 texture and on a 250 x 250 one (sides
// that are not powers of two), one quad at a time or two (arg 2: textureQuadPair).
void BM_Sample2DWrap(benchmark::State& state) {
  const Wrap wraps[] = {Wrap::Repeat, Wrap::ClampToEdge, Wrap::MirroredRepeat, Wrap::ClampToBorder};
  const char* const names[] = {"repeat", "clamp-to-edge", "mirrored-repeat", "clamp-to-border"};
  const int size = state.range(1) ? 250 : 256;
  const Texture2D tex = makeTexture(InternalFormat::RGBA8, size);
  SamplerState s = makeSampler(2);
  s.wrapS = s.wrapT = wraps[state.range(0)];
  // Inside [0, 1] mostly, so that clamping wraps rarely, as on a model's UV atlas.
  lookUpQuads(state, tex, s, vec2(0.011f, 0.004f), vec2(-0.002f, 0.017f), [](int q) {
    return vec2(std::fmod(float(q) * 0.0137f, 0.97f), std::fmod(float(q) * 0.0071f, 0.97f));
  }, state.range(2) != 0);
  state.SetLabel(std::string(names[state.range(0)]) + " " + std::to_string(size) + "^2 " +
                 (state.range(2) ? "pairs " : "quads ") + simd::name(simd::active()));
}
BENCHMARK(BM_Sample2DWrap)->ArgsProduct({{0, 1, 2, 3}, {0, 1}, {0, 1}});

// RGBA8 quads of BM_Sample2D's plane one at a time (arg 0 = 0) and two at a time (1,
// textureQuadPair: both quads' lookups in one AVX-512 kernel), with GL_NEAREST, GL_LINEAR or
// trilinear filtering (arg 1, as BM_Sample2D's arg 0).
void BM_Sample2DPair(benchmark::State& state) {
  const Texture2D tex = makeTexture(InternalFormat::RGBA8);
  const int filter = int(state.range(1));
  const SamplerState s = makeSampler(filter);
  lookUpQuads(
      state, tex, s, vec2(0.011f, 0.004f), vec2(-0.002f, 0.017f),
      [](int q) { return vec2(float(q) * 0.0137f, float(q) * 0.0071f); }, state.range(0) != 0);
  state.SetLabel(std::string(state.range(0) ? "pairs " : "quads ") + kFilterNames[filter] + " " +
                 simd::name(simd::active()));
}
BENCHMARK(BM_Sample2DPair)->ArgsProduct({{0, 1}, {0, 1, 2}});

// A height map's three lookups a quad, as Blinn's bump mapping makes them (uv, uv + (D, 0),
// uv + (0, D), D one texel): R8, trilinear, GL_REPEAT, each quad magnified (arg 1 = 0: a
// quarter of a texel a pixel, the bench scene's common case, GL_LINEAR on the base level) or
// minified (1: 1.6 texels a pixel, two levels blended); three textureQuad calls (arg 0 = 0),
// one textureQuads batch of three (1: the magnified quads' twelve lanes in one AVX-512 kernel,
// the minified in the pair kernel and the quad kernel) or one textureQuadsRed batch of three
// (2: the red channel alone, as the bump shader reads it). Counts lookups.
void BM_Sample2DBatch(benchmark::State& state) {
  const Texture2D tex = makeTexture(InternalFormat::R8, 512);
  const SamplerState s = makeSampler(2);
  const float D = 1.0f / 512.0f, scale = state.range(1) ? 1.6f : 0.25f;
  const vec2 dx = vec2(0.9f, 0.3f) * (scale * D), dy = vec2(-0.3f, 0.9f) * (scale * D);
  const bool batch = state.range(0) == 1, red = state.range(0) == 2;
  for (auto _ : state) {
    vec4 sum(0);
    for (int q = 0; q < 1024; ++q) {
      const vec2 p(float(q) * 0.0137f, float(q) * 0.0071f);
      vec2 c[12];
      for (int k = 0; k < 3; ++k) {
        const vec2 o = p + (k == 1 ? vec2(D, 0) : k == 2 ? vec2(0, D) : vec2(0));
        c[4 * k] = o, c[4 * k + 1] = o + dx, c[4 * k + 2] = o - dy, c[4 * k + 3] = o + dx - dy;
      }
      vec4 out[12];
      if (red) {
        float heights[12];
        textureQuadsRed(tex, s, c, 3, 0.0f, heights);
        for (int l = 0; l < 12; ++l) sum.r += heights[l];
        continue;
      }
      if (batch) {
        textureQuads(tex, s, c, 3, 0.0f, out);
      } else {
        for (int k = 0; k < 3; ++k) textureQuad(tex, s, c + 4 * k, 0.0f, out + 4 * k);
      }
      for (const vec4& o : out) sum += o;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * 1024 * 12);
  state.SetLabel(std::string(red ? "red batch of 3 " : batch ? "batch of 3 " : "3 quads ") +
                 (state.range(1) ? "minified " : "magnified ") + simd::name(simd::active()));
}
BENCHMARK(BM_Sample2DBatch)->ArgsProduct({{0, 1, 2}, {0, 1}});

// One lane at a time (textureGrad), the reference the quad path must equal.
void BM_Sample2DPerLane(benchmark::State& state) {
  const Texture2D tex = makeTexture(InternalFormat::RGBA8);
  const SamplerState s = makeSampler(2);
  const vec2 dx(0.011f, 0.004f), dy(-0.002f, 0.017f);
  for (auto _ : state) {
    vec4 sum(0);
    for (int q = 0; q < 4096; ++q) sum += textureGrad(tex, s, vec2(float(q) * 0.0137f, float(q) * 0.0071f), dx, dy);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * 4096);
}
BENCHMARK(BM_Sample2DPerLane);

// A mipmapped 128^2 cube map of one colour.
TextureCube benchCube() {
  std::vector<vec4> rgba(6 * 128 * 128, vec4(0.5f, 0.25f, 0.75f, 1.0f));
  TextureCube cube;
  cube.setLevel(0, 128, rgba);
  cube.generateMipmaps();
  return cube;
}
// A quad's directions sweeping round the cube map.
vec3 sweep(int q) {
  const float a = float(q) * 0.0061f;
  return vec3(std::cos(a), 0.3f, std::sin(a));
}

void BM_SampleCube(benchmark::State& state) {
  const TextureCube cube = benchCube();
  const SamplerState s;
  for (auto _ : state) {
    vec4 sum(0);
    for (int q = 0; q < 4096; ++q) {
      const float a = float(q) * 0.0031f;
      sum += textureGrad(cube, s, vec3(std::cos(a), 0.3f, std::sin(a)), vec3(0.003f, 0, 0), vec3(0, 0.003f, 0));
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * 4096);
}
BENCHMARK(BM_SampleCube);

// Quads of directions sweeping round a cube map (textureQuad, as texture() in a quad form),
// with GL_TEXTURE_CUBE_MAP_SEAMLESS on (arg 1) and off (arg 0, GL's default).
void BM_SampleCubeQuad(benchmark::State& state) {
  const TextureCube cube = benchCube();
  SamplerState s;
  s.cubeMapSeamless = state.range(0) != 0;
  lookUpQuads(state, cube, s, vec3(0.006f, 0, 0), vec3(0, 0.006f, 0), sweep);
  state.SetLabel(std::string(s.cubeMapSeamless ? "seamless " : "per face ") + simd::name(simd::active()));
}
BENCHMARK(BM_SampleCubeQuad)->Arg(0)->Arg(1);

// BM_SampleCubeQuad's seamless quads one at a time (arg 0) and two at a time (arg 1,
// textureQuadPair: both quads' sixteen footprints in one AVX-512 kernel).
void BM_SampleCubePair(benchmark::State& state) {
  const TextureCube cube = benchCube();
  SamplerState s;
  s.cubeMapSeamless = true;
  lookUpQuads(state, cube, s, vec3(0.006f, 0, 0), vec3(0, 0.006f, 0), sweep, state.range(0) != 0);
  state.SetLabel(std::string(state.range(0) ? "pairs " : "quads ") + simd::name(simd::active()));
}
BENCHMARK(BM_SampleCubePair)->Arg(0)->Arg(1);

// BM_SampleCubePair's pairs by filter (min and mag): GL_NEAREST, GL_LINEAR, the mipmap-nearest
// filters, GL_NEAREST_MIPMAP_LINEAR and GL_LINEAR_MIPMAP_LINEAR.
void BM_SampleCubeFilter(benchmark::State& state) {
  const struct {
    MinFilter min;
    MagFilter mag;
    const char* name;
  } filters[] = {{MinFilter::Nearest, MagFilter::Nearest, "nearest"},
                 {MinFilter::Linear, MagFilter::Linear, "linear"},
                 {MinFilter::NearestMipmapNearest, MagFilter::Nearest, "nearest-mipmap-nearest"},
                 {MinFilter::LinearMipmapNearest, MagFilter::Linear, "linear-mipmap-nearest"},
                 {MinFilter::NearestMipmapLinear, MagFilter::Linear, "nearest-mipmap-linear"},
                 {MinFilter::LinearMipmapLinear, MagFilter::Linear, "linear-mipmap-linear"}};
  const auto& f = filters[state.range(0)];
  const TextureCube cube = benchCube();
  SamplerState s;
  s.cubeMapSeamless = true;
  s.minFilter = f.min;
  s.magFilter = f.mag;
  lookUpQuads(state, cube, s, vec3(0.006f, 0, 0), vec3(0, 0.006f, 0), sweep, true);
  state.SetLabel(std::string(f.name) + " " + simd::name(simd::active()));
}
BENCHMARK(BM_SampleCubeFilter)->DenseRange(0, 5);

// --- a whole draw: a --shading shader on two large triangles ----------------------------------
// A shader with its two-pair form hidden: the rasterizer batches four quads, two at a time.
template <class S>
struct PairsOnly {
  using Uniforms = typename S::Uniforms;
  using Varyings = typename S::Varyings;
  static constexpr bool hiddenSurfaceRemoval = HiddenSurfaceRemovable<S>;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) { return S::vertex(u, in, gl); }
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) { return S::fragment(u, f); }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 c[4]) { S::fragmentQuad(u, q, c); }
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 c[8]) { S::fragmentQuadPair(u, p, c); }
};

// One 1920x1080 frame (clear + draw) of a textured floor receding to the horizon, as the bench
// scene `plane` frames it (trilinear, GL_REPEAT, a 1024-texel checkerboard), lit by the
// shader; forward, one thread. Counts pixels.
template <class S>
void drawFloor(benchmark::State& state) {
  const int w = 1920, h = 1080;
  std::vector<vec4> checker(size_t(1024) * 1024);
  for (int y = 0; y < 1024; ++y)
    for (int x = 0; x < 1024; ++x)
      checker[size_t(y) * 1024 + size_t(x)] = ((x >> 7) + (y >> 7)) & 1 ? vec4(1) : vec4(0.86f, 0.16f, 0.16f, 1.0f);
  Texture2D tex(InternalFormat::RGBA8);
  tex.setLevel(0, 1024, 1024, checker);
  tex.generateMipmaps();
  const std::vector<vec3> pos = {{-100, 0, -100}, {100, 0, -100}, {100, 0, 50}, {-100, 0, 50}};
  const std::vector<vec3> normal(4, vec3(0, 1, 0));
  const std::vector<vec2> uv = {{0, 0}, {50, 0}, {50, 37.5f}, {0, 37.5f}};
  const std::vector<uint32_t> indices = {0, 2, 1, 0, 3, 2};
  VertexArray va;
  va.setAttrib<vec3>(shaders::kPosition, std::span<const vec3>(pos), 3);
  va.setAttrib<vec3>(shaders::kNormal, std::span<const vec3>(normal), 3);
  va.setAttrib<vec2>(shaders::kTexCoord, std::span<const vec2>(uv), 2);
  Camera cam;
  cam.eye = vec3(0, 1.5f, 0);
  cam.target = cam.eye + vec3(0, std::sin(glm::radians(-10.0f)), -std::cos(glm::radians(-10.0f)));
  cam.fovY = 60.0f;
  cam.zNear = 0.1f;
  cam.zFar = 500.0f;
  shaders::MaterialUniforms u;
  u.modelView = cam.view();
  u.projection = cam.projection(float(w) / float(h));
  u.normalMatrix = glm::transpose(glm::inverse(mat3(u.modelView)));
  u.texture = &tex;
  Context ctx(1);
  ctx.setHiddenSurfaces(HiddenSurfaces::Off);
  Framebuffer fb(w, h);
  DrawState st;
  st.depth = {true, DepthFunc::Less, true};
  for (auto _ : state) {
    fb.clearColor(vec4(0.53f, 0.72f, 0.92f, 1.0f));
    fb.clearDepth(1.0f);
    draw<S>(ctx, fb, st, va, u, DrawCall::elements(indices));
    benchmark::DoNotOptimize(fb.colorRow(h / 2));
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * w * h);
}
// Arg 0: unlit, flat, gouraud, phong; arg 1: without (0) or with (1) the two-pair form.
void BM_DrawFloor(benchmark::State& state) {
  static const char* const names[] = {"unlit", "flat", "gouraud", "phong"};
  const bool pairs = state.range(1) != 0;
  switch (state.range(0)) {
    case 0: pairs ? drawFloor<shaders::Unlit>(state) : drawFloor<PairsOnly<shaders::Unlit>>(state); break;
    case 1: pairs ? drawFloor<shaders::Flat>(state) : drawFloor<PairsOnly<shaders::Flat>>(state); break;
    case 2: pairs ? drawFloor<shaders::Gouraud>(state) : drawFloor<PairsOnly<shaders::Gouraud>>(state); break;
    default: pairs ? drawFloor<shaders::Phong>(state) : drawFloor<PairsOnly<shaders::Phong>>(state); break;
  }
  state.SetLabel(std::string(names[state.range(0)]) + (pairs ? ", two-pair form " : ", pair form ") +
                 simd::name(simd::active()));
}
BENCHMARK(BM_DrawFloor)->ArgsProduct({{0, 1, 2, 3}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace texel

BENCHMARK_MAIN();
