// The pair form: two 2x2 quads (a 4x2 stamp) shaded in one call (QuadPair in
// texel/pipeline/fragment.hpp), whose 2D lookups run as one (textureQuadPair in
// texel/texture/sample.hpp; the AVX-512 kernel of src/texture/filter_rgba8_pair.cpp). Its
// contract is identity with the quad form: textureQuadPair's out[4q + k] is textureQuad's
// out[k] for quad q, and a shader's fragmentQuadPair (and two-pair fragmentQuadPairs, QuadPairs)
// gives each lane what fragmentQuad gives it. So bit-exactness is the standard here, not a
// tolerance: every float is compared by its bits (memcmp), every picture's colour and depth
// bit for bit.
//   - the sampler: textureQuadPair against two textureQuad calls on every SIMD level (the
//     kernels exist on AVX-512 only; the other levels take the fallback, and all agree), over
//     every kind of footprint, texture, wrap mode, filter and lane mask;
//   - the rasterizer: a shader with a two-pair form against its pair form, its quad form and
//     its per-lane form, forward and with hidden surfaces removed (where quads of different
//     triangles pair up);
//   - discard in the pair forms;
//   - batches: textureQuads (one to four quads at once, the quads of a shader's several
//     lookups, whose magnified quads share one AVX-512 kernel) against textureQuad quad by quad.
#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "simd_levels.hpp"
#include "shader_forms.hpp"
#include "test_pictures.hpp"
#include "texel/error.hpp"
#include "texel/pipeline/draw.hpp"
#include "texel/pipeline/simd.hpp"
#include "texel/scene/camera.hpp"
#include "texel/texture/sample.hpp"

namespace texel {
namespace {

using test::differing;
using test::LevelGuard;
using test::simdLevels;
using test::PairOnly;
using test::PerLane;
using test::QuadOnly;
using test::Picture;
using test::pictureOf;


// A mipmapped texture of random texels (each channel of each texel its own) in `format`.
Texture2D noiseTexture(int w, int h, unsigned seed, InternalFormat format = InternalFormat::RGBA8) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  std::vector<vec4> rgba(size_t(w) * size_t(h));
  for (vec4& v : rgba) v = vec4(value(rng), value(rng), value(rng), value(rng));
  Texture2D tex(format);
  tex.setLevel(0, w, h, rgba);
  tex.generateMipmaps();
  return tex;
}

bool sameBits(const vec4& a, const vec4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
const vec4 kSentinel(std::bit_cast<float>(0x7fa5a5a5u));  // a NaN with a payload: what no lookup writes

// --- 1. the sampler ----------------------------------------------------------------------
// Random pairs of quads on a texture: the footprints' sizes, the coordinates and the lanes.
struct PairMaker {
  std::mt19937 rng;
  float uniform(float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }
  template <class T, size_t N>
  T pick(const T (&list)[N]) { return list[size_t(integer(0, int(N) - 1))]; }

  // Lane 0 at o, dFdx = c1 - c0 = dx, dFdy = c0 - c2 = dy (fragment.hpp's order).
  static void quadOf(vec2 o, vec2 dx, vec2 dy, vec2 c[4]) {
    c[0] = o, c[1] = o + dx, c[2] = o - dy, c[3] = o + dx - dy;
  }
  // A quad on the base level (w x h texels) of a texture with `levels` levels past it, of the
  // kind given (the cases below) or a random one.
  void quad(int w, int h, int levels, vec2 c[4], int kind = -1) {
    const vec2 texel(1.0f / float(w), 1.0f / float(h));
    vec2 o(uniform(-2.0f, 3.0f), uniform(-2.0f, 3.0f));
    float log2Size = 0.0f;  // of the footprint, in base-level texels
    int seamLevel = -1;
    switch (kind >= 0 ? kind : integer(0, 7)) {
      case 0: log2Size = uniform(-4.0f, -0.05f); break;                           // magnified
      case 1: log2Size = uniform(0.05f, float(levels) - 0.05f); break;            // between two levels
      case 2: log2Size = uniform(float(levels) + 0.05f, float(levels) + 6); break;  // beyond the last level
      case 3: {  // lambda an integer (f == 0): 2^k texels exactly, on a grid where c1 - c0 is exact
        const float size = std::ldexp(1.0f, integer(0, levels));
        o = vec2(float(integer(-4096, 4096)), float(integer(-4096, 4096))) / 1024.0f;
        return quadOf(o, vec2(size, 0) * texel, vec2(0, size * pick({1.0f, 0.5f})) * texel, c);
      }
      case 4:  // far outside [0, 1]; 1e7 is past the kernels' range on the larger levels
        o += vec2(pick({1e5f, -3e3f, 2.5e4f, 1e7f}), pick({-3e3f, 1e5f, 0.0f}));
        log2Size = uniform(-2.0f, float(levels) + 1);
        break;
      case 5:  // the seam: i0 the last column of both levels (i0 + 1 wraps to 0), lane 3 also the last row
        seamLevel = integer(0, std::max(0, levels - 1));
        log2Size = float(seamLevel) + uniform(0.05f, 0.95f);
        o.x = float(integer(-3, 3)) + 1.0f - 0.25f / float(std::max(1, w >> seamLevel));
        break;
      case 7:  // far from [0, 1] but inside the remainders' range (2^22 texels): many periods of the wrap
        o += vec2(float(integer(-2000, 2000)), float(integer(-2000, 2000)));
        log2Size = uniform(0.05f, float(levels) - 0.05f);
        break;
      case 6: {  // rho^2 that log2Rho's fastlog2 does not take: 0, subnormal, infinite, NaN
        const float size = pick({0.0f, 1e-22f, 3e-21f, 1e20f, NAN});
        return quadOf(o, vec2(size, 0), vec2(0, size * pick({1.0f, 0.0f})), c);
      }
    }
    const float size = std::exp2(log2Size), angle = uniform(0.0f, 6.2831853f), ratio = uniform(0.1f, 1.0f);
    const vec2 dx = vec2(std::cos(angle), std::sin(angle)) * size;
    quadOf(o, dx * texel, vec2(-dx.y, dx.x) * ratio * texel, c);
    if (seamLevel >= 0)
      c[3] = vec2(float(integer(-3, 3)) + 1.0f - 0.25f / float(std::max(1, w >> seamLevel)),
                  float(integer(-3, 3)) + 1.0f - 0.25f / float(std::max(1, h >> seamLevel)));
  }
  unsigned lanes() {  // both quads, one, none, or any mix
    if (integer(0, 2) == 0) return unsigned(integer(0, 255));
    return pick({0xffu, 0xffu, 0xffu, 0x0fu, 0xf0u, 0x35u, 0x53u, 0x01u, 0x80u, 0x7fu, 0xfeu, 0x0eu, 0xe0u, 0x00u});
  }
};

struct NamedSampler {
  const char* name;
  SamplerState s;
};
// GL_LINEAR_MIPMAP_LINEAR with GL_REPEAT first (the kernel's case), then all that falls back.
std::vector<NamedSampler> samplers() {
  auto with = [](const char* name, auto&& set) {
    SamplerState s;
    set(s);
    s.borderColor = vec4(0.2f, 0.9f, 0.4f, 0.6f);
    return NamedSampler{name, s};
  };
  auto wrap = [](Wrap w) { return [w](SamplerState& s) { s.wrapS = s.wrapT = w; }; };
  auto filter = [](MinFilter f) { return [f](SamplerState& s) { s.minFilter = f; }; };
  return {with("trilinear, repeat", [](SamplerState&) {}),
          with("trilinear, clamp to edge", wrap(Wrap::ClampToEdge)),
          with("trilinear, mirrored repeat", wrap(Wrap::MirroredRepeat)),
          with("trilinear, clamp to border", wrap(Wrap::ClampToBorder)),
          with("trilinear, mirror clamp to edge", wrap(Wrap::MirrorClampToEdge)),
          with("trilinear, repeat s, clamp t", [](SamplerState& s) { s.wrapT = Wrap::ClampToEdge; }),
          with("trilinear, lod bias and clamps",
               [](SamplerState& s) { s.lodBias = 0.75f, s.minLod = 0.5f, s.maxLod = 3.25f; }),
          with("trilinear, exact log2", [](SamplerState& s) { s.lodLog2 = LodLog2::Exact; }),
          with("trilinear, nearest mag", [](SamplerState& s) { s.magFilter = MagFilter::Nearest; }),
          with("anisotropic 8", [](SamplerState& s) { s.maxAnisotropy = 8.0f; }),
          {"nearest", SamplerState::nearest()},
          with("nearest, clamp to edge",
               [](SamplerState& s) { s = SamplerState::nearest(), s.wrapS = s.wrapT = Wrap::ClampToEdge; }),
          with("nearest, mirrored repeat s, mirror clamp t",
               [](SamplerState& s) {
                 s = SamplerState::nearest(), s.wrapS = Wrap::MirroredRepeat, s.wrapT = Wrap::MirrorClampToEdge;
               }),
          with("nearest, clamp to border",
               [](SamplerState& s) { s = SamplerState::nearest(), s.wrapS = s.wrapT = Wrap::ClampToBorder; }),
          {"linear", SamplerState::linear()},
          with("nearest mipmap nearest", filter(MinFilter::NearestMipmapNearest)),
          with("nearest mipmap nearest, nearest mag, mirrored repeat",
               [](SamplerState& s) {
                 s.minFilter = MinFilter::NearestMipmapNearest, s.magFilter = MagFilter::Nearest;
                 s.wrapS = s.wrapT = Wrap::MirroredRepeat;
               }),
          with("linear mipmap nearest", filter(MinFilter::LinearMipmapNearest)),
          with("nearest mipmap linear", filter(MinFilter::NearestMipmapLinear)),
          with("EWA", filter(MinFilter::EWA))};
}
NamedSampler samplerNamed(std::string_view name) {
  for (const NamedSampler& s : samplers())
    if (name == s.name) return s;
  throw std::invalid_argument(std::string(name));
}

std::string describe(const char* sampler, const Texture2D& tex, simd::Level level, unsigned lanes, float bias,
                     const vec2 c[8], int lane, const vec4& want, const vec4& got) {
  std::ostringstream os;
  os.precision(9);
  os << sampler << ", texture " << tex.width() << "x" << tex.height() << " format " << int(tex.format())
     << ", base level " << tex.baseLevel() << ", " << simd::name(level) << ", lanes 0x" << std::hex << lanes
     << std::dec << ", bias " << bias << ", lane " << lane << ": want " << want.x << " " << want.y << " " << want.z
     << " " << want.w << ", got " << got.x << " " << got.y << " " << got.z << " " << got.w << "; c =";
  for (int l = 0; l < 8; ++l) os << " (" << c[l].x << ", " << c[l].y << ")";
  return os.str();
}

// textureQuadPair against two textureQuad calls on one pair: on each SIMD level, each running
// lane as textureQuad gives it there and as the scalar level gives it, lanes that do not run
// untouched, and a NaN in lane 3 of a quad where it does not run (it gives no derivative)
// changes nothing. Counts the lanes that differ in `failures`, reporting the first few.
void checkPair(const Texture2D& tex, const NamedSampler& ns, const vec2 c[8], unsigned lanes, float bias,
               int& failures) {
  LevelGuard guard;
  auto check = [&](const vec4& got, const vec4& want, const vec2* at, simd::Level level, int lane) {
    if (!sameBits(got, want) && ++failures <= 8)
      ADD_FAILURE() << describe(ns.name, tex, level, lanes, bias, at, lane, want, got);
  };
  auto quads = [&](const vec2* at, vec4 out[8]) {
    for (int q = 0; q < 2; ++q) textureQuad(tex, ns.s, at + 4 * q, bias, out + 4 * q, lanes >> (4 * q) & 0xfu);
  };
  vec4 reference[8];
  std::fill(reference, reference + 8, kSentinel);
  simd::setLevel(simd::Level::Scalar);
  quads(c, reference);
  vec2 idle[8];  // lane 3 NaN in each quad where it does not run
  std::copy(c, c + 8, idle);
  for (int q = 0; q < 2; ++q)
    if (!(lanes >> (4 * q + 3) & 1u)) idle[4 * q + 3] = vec2(NAN, NAN);
  for (simd::Level level : simdLevels()) {
    simd::setLevel(level);
    vec4 quad[8], pair[8], pairIdle[8];
    std::fill(quad, quad + 8, kSentinel);
    std::fill(pair, pair + 8, kSentinel);
    std::fill(pairIdle, pairIdle + 8, kSentinel);
    quads(c, quad);
    textureQuadPair(tex, ns.s, c, bias, pair, lanes);
    textureQuadPair(tex, ns.s, idle, bias, pairIdle, lanes);
    for (int l = 0; l < 8; ++l) {
      const vec4& want = lanes >> l & 1u ? quad[l] : kSentinel;
      check(pair[l], want, c, level, l);
      check(pairIdle[l], want, idle, level, l);
      check(quad[l], reference[l], c, level, l);  // the SIMD levels agree
    }
  }
}

// checkPair over `count` random pairs.
void expectPairsMatch(const Texture2D& tex, const NamedSampler& ns, int count, unsigned seed) {
  PairMaker make{std::mt19937(seed)};
  const int base = tex.baseLevel(), w = tex.width(base), h = tex.height(base), levels = tex.lastLevel() - base;
  int failures = 0;
  for (int n = 0; n < count; ++n) {
    vec2 c[8];
    make.quad(w, h, levels, c);
    make.quad(w, h, levels, c + 4);
    const unsigned lanes = make.lanes();
    const float bias = make.pick({0.0f, 0.0f, 0.5f, -1.0f, 1.0f, 1.75f});
    for (int l = 0; l < 8; ++l)  // NaN in some lanes that do not run (lanes 0-2 still give derivatives)
      if (!(lanes >> l & 1u) && make.integer(0, 5) == 0) c[l] = vec2(NAN, NAN);
    checkPair(tex, ns, c, lanes, bias, failures);
  }
  EXPECT_EQ(failures, 0) << ns.name << ", texture " << tex.width() << "x" << tex.height();
}

struct SamplerTextures {
  Texture2D pow2 = noiseTexture(256, 128, 1);  // non-square: the kernel's case
  Texture2D npot = noiseTexture(100, 60, 2);
  Texture2D pow2Base1 = noiseTexture(256, 128, 3);  // levels 1..5 only: a base level and a last level
  Texture2D red = noiseTexture(64, 64, 4, InternalFormat::R8);
  Texture2D srgb = noiseTexture(64, 32, 5, InternalFormat::SRGB8_ALPHA8);
  Texture2D half = noiseTexture(32, 64, 6, InternalFormat::RGBA16F);
  SamplerTextures() {
    pow2Base1.setBaseLevel(1);
    pow2Base1.setMaxLevel(5);
  }
};

TEST(QuadPairs, TrilinearPairsAreTwoQuadsOnEverySimdLevel) {
  const SamplerTextures t;
  const NamedSampler trilinear = samplerNamed("trilinear, repeat");
  unsigned seed = 100;
  for (const Texture2D* tex : {&t.pow2, &t.npot, &t.pow2Base1, &t.red})
    expectPairsMatch(*tex, trilinear, 6000, ++seed);
}

// The pair kernel's other wrap modes (all but GL_CLAMP_TO_BORDER, which falls back): the
// clamps, and the remainders of GL_MIRRORED_REPEAT and of GL_REPEAT on sides not powers of two.
TEST(QuadPairs, EveryWrapModeOfTheKernelGivesTwoQuads) {
  const SamplerTextures t;
  unsigned seed = 150;
  for (const char* name : {"trilinear, clamp to edge", "trilinear, mirrored repeat", "trilinear, mirror clamp to edge",
                           "trilinear, repeat s, clamp t"})
    for (const Texture2D* tex : {&t.pow2, &t.npot, &t.pow2Base1})
      expectPairsMatch(*tex, samplerNamed(name), 2000, ++seed);
}

// Either quad past the kernels' range while the other is in it: s = 2^22 + 1/2 on the
// 256-wide base level is x = u - 1/2 = 2^30 + 128, where floorToInt (sample.cpp) stops at
// 2^30 (column 0) but a plain conversion would give column 128. The footprint's derivatives
// are along t only (s is the same in all four lanes), so lambda lies between levels 0 and 1.
TEST(QuadPairs, OneQuadPastTheKernelsRange) {
  const SamplerTextures t;
  const NamedSampler trilinear = samplerNamed("trilinear, repeat");
  const float far = 4194304.5f, dt = 1.5f / 128.0f;
  const vec2 past[4] = {{far, 0.3f}, {far, 0.3f + dt}, {far, 0.3f - dt}, {far, 0.3f + 0.4f * dt}};
  const vec2 inside[4] = {{0.61f, 0.2f}, {0.61f + dt, 0.2f}, {0.61f, 0.2f - dt}, {0.61f + dt, 0.2f - dt}};
  int failures = 0;
  for (const unsigned lanes : {0xffu, 0x7fu, 0xf7u}) {
    vec2 c[8];
    std::copy(inside, inside + 4, c), std::copy(past, past + 4, c + 4);
    checkPair(t.pow2, trilinear, c, lanes, 0.0f, failures);
    std::copy(past, past + 4, c), std::copy(inside, inside + 4, c + 4);
    checkPair(t.pow2, trilinear, c, lanes, 0.0f, failures);
  }
  EXPECT_EQ(failures, 0);
}

TEST(QuadPairs, EverySamplerAndFormatGivesTwoQuads) {
  const SamplerTextures t;
  unsigned seed = 200;
  for (const Texture2D* tex : {&t.pow2, &t.npot, &t.pow2Base1, &t.red, &t.srgb, &t.half})
    for (const NamedSampler& s : samplers()) expectPairsMatch(*tex, s, 300, ++seed);
}

// The same for cube maps (textureQuadPair on a TextureCube; the kernels trilinearQuadPairCube
// and, for one level a quad, bilinearQuadPairCube), with the directions given lane by lane or across the lanes: quads
// of directions all round the cube, footprints from well inside a face to across its edges
// and corners (the per-footprint path), lambda from magnified to beyond the last level,
// GL_TEXTURE_CUBE_MAP_SEAMLESS on and off.
TextureCube noiseCube(int size, unsigned seed, InternalFormat format = InternalFormat::RGBA8) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  std::vector<vec4> rgba(6 * size_t(size) * size_t(size));
  for (vec4& v : rgba) v = vec4(value(rng), value(rng), value(rng), value(rng));
  TextureCube cube(format);
  cube.setLevel(0, size, rgba);
  cube.generateMipmaps();
  return cube;
}

void checkCubePair(const TextureCube& cube, const SamplerState& s, const vec3 r[8], unsigned lanes, float bias,
                   int& failures) {
  LevelGuard guard;
  auto quads = [&](const vec3* at, vec4 out[8]) {
    for (int q = 0; q < 2; ++q) textureQuad(cube, s, at + 4 * q, bias, out + 4 * q, lanes >> (4 * q) & 0xfu);
  };
  vec4 reference[8];
  std::fill(reference, reference + 8, kSentinel);
  simd::setLevel(simd::Level::Scalar);
  quads(r, reference);
  for (simd::Level level : simdLevels()) {
    simd::setLevel(level);
    vec4 quad[8], pair[8], quadLanes[8], pairLanes[8];  // the last two: the directions across the lanes
    for (vec4* out : {quad, pair, quadLanes, pairLanes}) std::fill(out, out + 8, kSentinel);
    quads(r, quad);
    textureQuadPair(cube, s, r, bias, pair, lanes);
    Vec3x4 across[2];
    for (int q = 0; q < 2; ++q) {
      float x[4], y[4], z[4];
      for (int k = 0; k < 4; ++k) x[k] = r[4 * q + k].x, y[k] = r[4 * q + k].y, z[k] = r[4 * q + k].z;
      across[q] = {raster::Lanes4::load(x), raster::Lanes4::load(y), raster::Lanes4::load(z)};
      textureQuad(cube, s, across[q], bias, quadLanes + 4 * q, lanes >> (4 * q) & 0xfu);
    }
    textureQuadPair(cube, s, across, bias, pairLanes, lanes);
    for (int l = 0; l < 8; ++l) {
      const vec4& want = lanes >> l & 1u ? quad[l] : kSentinel;
      if ((!sameBits(pair[l], want) || !sameBits(quad[l], reference[l]) || !sameBits(quadLanes[l], want) ||
           !sameBits(pairLanes[l], want)) &&
          ++failures <= 8)
        ADD_FAILURE() << "cube " << cube.size(0) << ", base level " << cube.baseLevel() << ", seamless " << s.cubeMapSeamless << ", " << simd::name(level)
                      << ", lanes 0x" << std::hex << lanes << std::dec << ", bias " << bias << ", lane " << l
                      << ": want " << want.x << " " << want.y << " " << want.z << " " << want.w << ", got "
                      << pair[l].x << " " << pair[l].y << " " << pair[l].z << " " << pair[l].w << "; r = ("
                      << r[l].x << ", " << r[l].y << ", " << r[l].z << ")";
    }
  }
}

TEST(QuadPairs, CubeMapPairsAreTwoQuadsOnEverySimdLevel) {
  const TextureCube cube = noiseCube(64, 7), srgb = noiseCube(16, 8, InternalFormat::SRGB8_ALPHA8);
  TextureCube base1 = noiseCube(64, 9);  // levels 1..5 only: the levels counted from a base level
  base1.setBaseLevel(1);
  base1.setMaxLevel(5);
  PairMaker make{std::mt19937(300)};
  int failures = 0;
  for (int n = 0; n < 6000; ++n) {
    SamplerState s;
    s.cubeMapSeamless = make.integer(0, 3) != 0;
    if (make.integer(0, 2) == 0) {  // now and then another filter: one level a quad (bilinearQuadPairCube), GL_NEAREST
      s.minFilter = make.pick({MinFilter::Nearest, MinFilter::Linear, MinFilter::NearestMipmapNearest,
                               MinFilter::LinearMipmapNearest, MinFilter::NearestMipmapLinear, MinFilter::EWA});
      s.magFilter = make.pick({MagFilter::Nearest, MagFilter::Linear});
    }
    if (make.integer(0, 4) == 0) {  // the LOD clamps, a range or one that pins lambda, and the sampler's bias
      s.minLod = make.pick({-1.0f, 0.5f, 1.5f});
      s.maxLod = s.minLod + make.pick({0.0f, 0.75f, 2.0f});
      s.lodBias = make.pick({0.0f, 0.6f, -0.4f});
    }
    vec3 r[8];
    for (int q = 0; q < 2; ++q) {
      // A direction anywhere (every face), a footprint of 2^k texels of the base level
      // (about 2 / 64 of a face's side per unit of direction near a face's centre).
      const vec3 o(make.uniform(-1, 1), make.uniform(-1, 1), make.uniform(-1, 1));
      const float size = std::exp2(make.uniform(-4.0f, 8.0f)) / 32.0f;
      const vec3 dx = vec3(make.uniform(-1, 1), make.uniform(-1, 1), make.uniform(-1, 1)) * size;
      const vec3 dy = vec3(make.uniform(-1, 1), make.uniform(-1, 1), make.uniform(-1, 1)) * size;
      r[4 * q] = o, r[4 * q + 1] = o + dx, r[4 * q + 2] = o - dy, r[4 * q + 3] = o + dx - dy;
    }
    const unsigned lanes = make.lanes();
    for (int l = 0; l < 8; ++l)  // NaN in some lanes that do not run
      if (!(lanes >> l & 1u) && make.integer(0, 5) == 0) r[l] = vec3(NAN);
    const float bias = make.pick({0.0f, 0.0f, 0.5f, -1.0f, 2.0f});
    checkCubePair(n % 10 == 9 ? srgb : n % 10 >= 7 ? base1 : cube, s, r, lanes, bias, failures);
  }
  EXPECT_EQ(failures, 0);
}

// A trilinear pair whose second quad's footprint crosses the edge of +Z towards +X on the
// upper level while the first lies well inside +Z: the pair kernel filters the first alone
// and leaves the second to the per-footprint path. Each as textureQuad gives it, all lanes
// running and some idle, on every SIMD level.
TEST(QuadPairs, CubeMapPairWithOneQuadAcrossAnEdgeIsTwoQuads) {
  const TextureCube cube = noiseCube(64, 11);
  SamplerState s;  // GL_LINEAR_MIPMAP_LINEAR
  s.cubeMapSeamless = true;
  int failures = 0;
  for (float x : {0.95f, 0.97f, 0.98f, 0.99f, 0.995f}) {
    for (float step : {0.03f, 0.05f, 0.08f}) {  // lambda about 0.3 to 1.3: levels 0 and 1, or 1 and 2
      vec3 r[8];
      const vec3 centre[2] = {vec3(0.2f, 0.1f, 1.0f), vec3(x, 0.1f, 1.0f)};
      const vec3 dx(step, 0.0f, 0.0f), dy(0.0f, step, 0.0f);
      for (int q = 0; q < 2; ++q) {
        const vec3 o = centre[q];
        r[4 * q] = o, r[4 * q + 1] = o + dx, r[4 * q + 2] = o - dy, r[4 * q + 3] = o + dx - dy;
      }
      for (unsigned lanes : {0xffu, 0x7fu, 0xf7u, 0x0fu, 0xf0u}) checkCubePair(cube, s, r, lanes, 0.0f, failures);
    }
  }
  EXPECT_EQ(failures, 0);
}

// --- 2. the rasterizer ---------------------------------------------------------------------
// A textured, shaded shader in all four forms, gl_FragCoord and gl_FrontFacing included (the
// scene's triangles face both ways; a pair's quads may be of different triangles). It counts
// the lanes its pair and two-pair forms shade (breaking hiddenSurfaceRemoval's promise on
// purpose, to show which paths ran).
struct ShadedPair {
  struct Uniforms {
    mat4 mvp;
    const Texture2D* tex;
    SamplerState sampler;
    std::atomic<int>* pairLanes = nullptr;   // the pair and two-pair forms'
    std::atomic<int>* pairsLanes = nullptr;  // the two-pair form's
  };
  struct Varyings {
    vec2 uv;
    float shade;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    gl.position = u.mvp * vec4(vec3(in[0]), 1.0f);
    return {vec2(in[1]), in[2].x};
  }
  static vec4 shade(vec4 texel, const Varyings& v, vec4 fragCoord, bool frontFacing) {
    const float light = frontFacing ? v.shade : 0.5f * v.shade;
    return vec4(vec3(texel) * light + vec3(0.25f * fragCoord.z), 0.5f * texel.a + 0.5f * glm::fract(v.uv.x));
  }
  static constexpr bool hiddenSurfaceRemoval = true;
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    return shade(texture(*u.tex, u.sampler, f, &Varyings::uv), f.in(), f.fragCoord, f.frontFacing);
  }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 color[4]) {
    texture(*u.tex, u.sampler, q, &Varyings::uv, color);
    q.forEachLane([&](int l) { color[l] = shade(color[l], q.in(l), q.fragCoord(l), q.frontFacing); });
  }
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 color[8]) {
    if (u.pairLanes) u.pairLanes->fetch_add(std::popcount(p.lanes()), std::memory_order_relaxed);
    texture(*u.tex, u.sampler, p, &Varyings::uv, color);
    p.forEachLane([&](int l) {
      const QuadFragment<Varyings>& q = p.quad[l >> 2];
      color[l] = shade(color[l], p.in(l), q.fragCoord(l & 3), q.frontFacing);
    });
  }
  static void fragmentQuadPairs(const Uniforms& u, QuadPairs<Varyings>& p, vec4 color[16]) {
    const int lanes = std::popcount(p.lanes());
    if (u.pairLanes) u.pairLanes->fetch_add(lanes, std::memory_order_relaxed);
    if (u.pairsLanes) u.pairsLanes->fetch_add(lanes, std::memory_order_relaxed);
    texture(*u.tex, u.sampler, p, &Varyings::uv, color);
    p.forEachLane([&](int l) {
      const QuadFragment<Varyings>& q = p.quad(l >> 2);
      color[l] = shade(color[l], p.in(l), q.fragCoord(l & 3), q.frontFacing);
    });
  }
};

static_assert(raster::HasQuadPairsForm<ShadedPair>);
static_assert(raster::HasQuadPairForm<PairOnly<ShadedPair>> && !raster::HasQuadPairsForm<PairOnly<ShadedPair>>);
static_assert(raster::HasQuadPairForm<ShadedPair>);
static_assert(!raster::HasQuadPairForm<QuadOnly<ShadedPair>> && raster::HasQuadForm<QuadOnly<ShadedPair>>);
static_assert(!raster::HasQuadForm<PerLane<ShadedPair>>);
static_assert(HiddenSurfaceRemovable<QuadOnly<ShadedPair>> && !HiddenSurfaceRemovable<PerLane<ShadedPair>>);

constexpr int kW = 157, kH = 93;  // odd: partial quads and tiles at the border

// Random triangles in perspective, many deep, tilted, some through the near plane, their
// texture coordinates from magnified to past the last level; two draws.
struct TriangleScene {
  std::vector<vec3> pos;
  std::vector<vec2> uv;
  std::vector<float> shade;
  mat4 mvp;
  TriangleScene(unsigned seed, int count) {
    std::mt19937 rng(seed);
    auto uniform = [&](float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); };
    Camera cam;
    cam.eye = vec3(0);
    cam.target = vec3(0, 0, -1);
    cam.fovY = 60.0f;
    cam.zNear = 0.5f;
    cam.zFar = 40.0f;
    mvp = cam.projection(float(kW) / float(kH)) * cam.view();
    for (int k = 0; k < count; ++k) {
      const float depth = uniform(1.0f, 20.0f), size = uniform(0.2f, 0.6f) * depth;
      const vec3 centre(uniform(-0.8f, 0.8f) * depth, uniform(-0.5f, 0.5f) * depth, -depth);
      const float uvScale = std::exp2(uniform(-4.0f, 8.0f)), s = uniform(0.3f, 1.0f);
      const vec2 uvBase(uniform(-4.0f, 4.0f), uniform(-4.0f, 4.0f));
      for (int i = 0; i < 3; ++i) {
        pos.push_back(centre + vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) * size);
        uv.push_back(uvBase + vec2(uniform(0, 1), uniform(0, 1)) * uvScale);
        shade.push_back(s);
      }
    }
  }
  template <class S>
  Picture draw(const typename S::Uniforms& u, HiddenSurfaces mode, int threads) const {
    Context ctx(threads);
    ctx.setHiddenSurfaces(mode);
    Framebuffer fb(kW, kH);
    fb.clearColor(vec4(0.1f, 0.2f, 0.3f, 1.0f));
    fb.clearDepth(1.0f);
    VertexArray va;
    va.setAttrib<vec3>(0, std::span<const vec3>(pos), 3);
    va.setAttrib<vec2>(1, std::span<const vec2>(uv), 2);
    va.setAttrib<float>(2, std::span<const float>(shade), 1);
    DrawState st;
    st.depth = {true, DepthFunc::Less, true};
    const size_t half = pos.size() / 6 * 3;
    texel::draw<S>(ctx, fb, st, va, u, DrawCall::arrays(0, half));
    texel::draw<S>(ctx, fb, st, va, u, DrawCall::arrays(half, pos.size() - half));
    return pictureOf(fb);
  }
};

TEST(QuadPairs, PairFormDrawsTheQuadAndPerLanePictures) {
  LevelGuard guard;
  const TriangleScene scene(7, 160);
  const Texture2D pow2 = noiseTexture(256, 128, 11), npot = noiseTexture(100, 60, 12);
  for (simd::Level level : simdLevels()) {
    simd::setLevel(level);
    for (const Texture2D* tex : {&pow2, &npot})
      for (const char* sampler : {"trilinear, repeat", "trilinear, clamp to edge", "anisotropic 8",
                                  "linear mipmap nearest"}) {
        const SamplerState s = samplerNamed(sampler).s;
        const std::string name =
            std::string(simd::name(level)) + ", " + sampler + ", texture " + std::to_string(tex->width());
        ShadedPair::Uniforms u{scene.mvp, tex, s};
        const Picture reference = scene.draw<PerLane<ShadedPair>>(u, HiddenSurfaces::Off, 1);
        const Picture clear = scene.draw<PerLane<ShadedPair>>({mat4(0.0f), tex, s}, HiddenSurfaces::Off, 1);
        ASSERT_GT(differing(reference, clear), size_t(kW * kH) * 8 / 10) << name << ": the scene covers the frame";
        int lanes[2] = {}, pairsLanes[2] = {};  // the pair forms' lanes, the two-pair form's; forward, resolved
        for (HiddenSurfaces mode : {HiddenSurfaces::Off, HiddenSurfaces::Always})
          for (int threads : {1, 2}) {
            const std::string how = name + (mode == HiddenSurfaces::Off ? ", forward, " : ", resolved, ") +
                                    std::to_string(threads) + " threads";
            std::atomic<int> counted{0}, countedPairs{0};
            u.pairLanes = &counted;
            u.pairsLanes = &countedPairs;
            EXPECT_EQ(differing(scene.draw<ShadedPair>(u, mode, threads), reference), 0u) << how << ", two-pair form";
            lanes[mode == HiddenSurfaces::Always] = counted.load();
            pairsLanes[mode == HiddenSurfaces::Always] = countedPairs.load();
            u.pairLanes = u.pairsLanes = nullptr;
            EXPECT_EQ(differing(scene.draw<PairOnly<ShadedPair>>(u, mode, threads), reference), 0u)
                << how << ", pair form";
            EXPECT_EQ(differing(scene.draw<QuadOnly<ShadedPair>>(u, mode, threads), reference), 0u)
                << how << ", quad form";
            EXPECT_EQ(differing(scene.draw<PerLane<ShadedPair>>(u, mode, threads), reference), 0u)
                << how << ", per lane";
          }
        EXPECT_GT(lanes[1], kW * kH / 2) << name << ": the pair forms shade the resolved pass";
        EXPECT_GT(4 * lanes[0], 5 * lanes[1]) << name << ": forward shades hidden fragments too";
        // The large triangles' batches (kLargeTriangle) and the resolved pass's full batches.
        EXPECT_GT(pairsLanes[0], lanes[0] / 10) << name << ": the two-pair form shades forward";
        EXPECT_GT(pairsLanes[1], lanes[1] / 10) << name << ": the two-pair form shades the resolved pass";
      }
  }
}

// --- 3. discard in a pair form (forward: no hiddenSurfaceRemoval) ----------------------------
// Lanes discarded by their texel and by gl_FragCoord; the coordinate an expression of the
// varyings (texture()'s other overload).
struct DiscardingPair {
  struct Uniforms {
    mat4 mvp;
    const Texture2D* tex;
    SamplerState sampler;
    bool discarding = true;
  };
  using Varyings = ShadedPair::Varyings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    gl.position = u.mvp * vec4(vec3(in[0]), 1.0f);
    return {vec2(in[1]), in[2].x};
  }
  static vec2 coord(const Varyings& v) { return v.uv * 0.5f + vec2(0.125f, 0.0f); }
  static bool cut(const Uniforms& u, vec4 texel, vec4 fragCoord) {
    return u.discarding && (texel.g < 0.35f || (int(fragCoord.x) + 2 * int(fragCoord.y)) % 7 == 0);
  }
  static vec4 color(vec4 texel, const Varyings& v) { return vec4(vec3(texel) * v.shade, 1.0f); }
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const vec4 t = texture(*u.tex, u.sampler, f, [](const Varyings& v) { return coord(v); });
    if (cut(u, t, f.fragCoord)) f.discard();
    return color(t, f.in());
  }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 c[4]) {
    texture(*u.tex, u.sampler, q, [](const Varyings& v) { return coord(v); }, c);
    q.forEachLane([&](int l) {
      if (cut(u, c[l], q.fragCoord(l))) q.discard(l);
      c[l] = color(c[l], q.in(l));
    });
  }
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 c[8]) {
    texture(*u.tex, u.sampler, p, [](const Varyings& v) { return coord(v); }, c);
    p.forEachLane([&](int l) {
      if (cut(u, c[l], p.quad[l >> 2].fragCoord(l & 3))) p.discard(l);
      c[l] = color(c[l], p.in(l));
    });
  }
  static void fragmentQuadPairs(const Uniforms& u, QuadPairs<Varyings>& p, vec4 c[16]) {
    texture(*u.tex, u.sampler, p, [](const Varyings& v) { return coord(v); }, c);
    p.forEachLane([&](int l) {
      if (cut(u, c[l], p.quad(l >> 2).fragCoord(l & 3))) p.discard(l);
      c[l] = color(c[l], p.in(l));
    });
  }
};
static_assert(raster::HasQuadPairsForm<DiscardingPair> && !HiddenSurfaceRemovable<DiscardingPair>);
static_assert(!raster::HasQuadPairForm<QuadOnly<DiscardingPair>>);

TEST(QuadPairs, DiscardInThePairFormsWritesWhatTheQuadFormWrites) {
  const TriangleScene scene(8, 160);
  const Texture2D tex = noiseTexture(128, 64, 13);
  DiscardingPair::Uniforms u{scene.mvp, &tex, SamplerState{}};
  const Picture reference = scene.draw<PerLane<DiscardingPair>>(u, HiddenSurfaces::Off, 1);
  for (HiddenSurfaces mode : {HiddenSurfaces::Off, HiddenSurfaces::Always})  // Always: forward all the same
    for (int threads : {1, 2}) {
      const std::string how =
          std::string(mode == HiddenSurfaces::Off ? "off, " : "always, ") + std::to_string(threads) + " threads";
      EXPECT_EQ(differing(scene.draw<DiscardingPair>(u, mode, threads), reference), 0u) << how << ", two-pair form";
      EXPECT_EQ(differing(scene.draw<PairOnly<DiscardingPair>>(u, mode, threads), reference), 0u)
          << how << ", pair form";
      EXPECT_EQ(differing(scene.draw<QuadOnly<DiscardingPair>>(u, mode, threads), reference), 0u)
          << how << ", quad form";
    }
  // The discards are there: without them, much of the picture differs (nearer fragments kept).
  u.discarding = false;
  const size_t changed = differing(scene.draw<DiscardingPair>(u, HiddenSurfaces::Off, 1), reference);
  EXPECT_GT(changed, size_t(kW * kH) / 5);
  EXPECT_LT(changed, size_t(kW * kH) * 19 / 20);
}

// DiscardingPair's rule in a shader that reads its varyings across the lanes only, whose large
// triangles' quads AVX-512 prepares four side by side (runs: their rows are written at once
// where no lane is discarded or hidden).
struct DiscardingRuns {
  using Uniforms = DiscardingPair::Uniforms;
  using Varyings = DiscardingPair::Varyings;
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    return DiscardingPair::vertex(u, in, gl);
  }
  static constexpr bool varyingsAcrossLanes = true;
  static vec4 color(vec4 texel) { return vec4(vec3(texel) * 0.8f, 1.0f); }
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const vec4 t = texture(*u.tex, u.sampler, f, &Varyings::uv);
    if (DiscardingPair::cut(u, t, f.fragCoord)) f.discard();
    return color(t);
  }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 c[4]) {
    texture(*u.tex, u.sampler, q, &Varyings::uv, c);
    q.forEachLane([&](int l) {
      if (DiscardingPair::cut(u, c[l], q.fragCoord(l))) q.discard(l);
      c[l] = color(c[l]);
    });
  }
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 c[8]) {
    texture(*u.tex, u.sampler, p, &Varyings::uv, c);
    p.forEachLane([&](int l) {
      if (DiscardingPair::cut(u, c[l], p.quad[l >> 2].fragCoord(l & 3))) p.discard(l);
      c[l] = color(c[l]);
    });
  }
  static void fragmentQuadPairs(const Uniforms& u, QuadPairs<Varyings>& p, vec4 c[16]) {
    texture(*u.tex, u.sampler, p, &Varyings::uv, c);
    p.forEachLane([&](int l) {
      if (DiscardingPair::cut(u, c[l], p.quad(l >> 2).fragCoord(l & 3))) p.discard(l);
      c[l] = color(c[l]);
    });
  }
};
static_assert(raster::HasQuadPairsForm<DiscardingRuns> && raster::ReadsVaryingsAcrossLanes<DiscardingRuns>);

// Large triangles (the forward pass's batches, and runs): a near quad drawn first, then a far
// one that it partly hides. Every form on every SIMD level writes the per-lane picture,
// discards and all.
TEST(QuadPairs, DiscardInTheRunsOfLargeTrianglesWritesWhatThePerLaneFormWrites) {
  LevelGuard guard;
  TriangleScene scene(0, 0);  // TriangleScene::draw's two draws: the near quad, then the far one
  scene.pos = {{-1.5f, -1.0f, -2.5f}, {0.3f, -1.2f, -2.0f}, {0.5f, 1.1f, -2.2f},
               {-1.5f, -1.0f, -2.5f}, {0.5f, 1.1f, -2.2f},  {-1.4f, 0.9f, -2.6f},
               {-4.0f, -3.0f, -5.0f}, {4.0f, -3.0f, -6.0f}, {4.0f, 3.0f, -6.0f},
               {-4.0f, -3.0f, -5.0f}, {4.0f, 3.0f, -6.0f},  {-4.0f, 3.0f, -5.0f}};
  scene.uv = {{0, 0}, {3, 0}, {3, 2}, {0, 0}, {3, 2}, {0, 2}, {0, 0}, {5, 0}, {5, 4}, {0, 0}, {5, 4}, {0, 4}};
  scene.shade.assign(scene.pos.size(), 0.8f);
  const Texture2D tex = noiseTexture(64, 32, 9);
  DiscardingRuns::Uniforms u{scene.mvp, &tex, SamplerState{}};
  const Picture perLane = scene.draw<PerLane<DiscardingRuns>>(u, HiddenSurfaces::Off, 1);
  for (simd::Level level : simdLevels()) {
    simd::setLevel(level);
    for (int threads : {1, 2}) {
      const std::string how = std::string(simd::name(level)) + ", " + std::to_string(threads) + " threads";
      EXPECT_EQ(differing(scene.draw<DiscardingRuns>(u, HiddenSurfaces::Off, threads), perLane), 0u)
          << how << ", two-pair form";
      EXPECT_EQ(differing(scene.draw<PairOnly<DiscardingRuns>>(u, HiddenSurfaces::Off, threads), perLane), 0u)
          << how << ", pair form";
      EXPECT_EQ(differing(scene.draw<QuadOnly<DiscardingRuns>>(u, HiddenSurfaces::Off, threads), perLane), 0u)
          << how << ", quad form";
    }
  }
  // The discards are there: without them, part of the picture differs (the pixels where the
  // near quad's discarded fragments let the far quad or the background show).
  u.discarding = false;
  const size_t changed = differing(scene.draw<DiscardingRuns>(u, HiddenSurfaces::Off, 1), perLane);
  EXPECT_GT(changed, size_t(kW * kH) / 10);
  EXPECT_LT(changed, size_t(kW * kH) * 19 / 20);
}

// --- 4. batches: textureQuads ------------------------------------------------------------
// textureQuads against textureQuad quad by quad, on one batch of `count` quads (c holds
// exactly 4 count coordinates): on each SIMD level, each running lane as textureQuad gives it
// there and as the scalar level gives it; lanes that do not run, and the elements past the
// batch, untouched. textureQuadsRed likewise: each running lane textureQuad's red channel, to
// the bit. Counts the lanes that differ in `failures`, reporting the first few.
void checkBatch(const Texture2D& tex, const NamedSampler& ns, const std::vector<vec2>& c, unsigned lanes,
                float bias, int& failures) {
  LevelGuard guard;
  const int count = int(c.size() / 4);
  auto quads = [&](vec4 out[16]) {
    for (int q = 0; q < count; ++q)
      textureQuad(tex, ns.s, c.data() + 4 * q, bias, out + 4 * q, lanes >> (4 * q) & 0xfu);
  };
  vec4 reference[16];
  std::fill(reference, reference + 16, kSentinel);
  simd::setLevel(simd::Level::Scalar);
  quads(reference);
  for (simd::Level level : simdLevels()) {
    simd::setLevel(level);
    vec4 quad[16], batch[20];  // batch: 4 past the sixteen, to see that nothing is written there
    std::fill(quad, quad + 16, kSentinel);
    std::fill(batch, batch + 20, kSentinel);
    quads(quad);
    textureQuads(tex, ns.s, c.data(), count, bias, batch, lanes);
    constexpr float kRedSentinel = -7.25f;
    float red[20];
    std::fill(red, red + 20, kRedSentinel);
    textureQuadsRed(tex, ns.s, c.data(), count, bias, red, lanes);
    for (int l = 0; l < 20; ++l) {
      const bool runs = l < 4 * count && (lanes >> l & 1u);
      const float want = runs ? quad[l].r : kRedSentinel;
      if (std::memcmp(&red[l], &want, sizeof want) != 0 && ++failures <= 8)
        ADD_FAILURE() << ns.name << ", texture " << tex.width() << "x" << tex.height() << " format "
                      << int(tex.format()) << ", " << simd::name(level) << ", " << count << " quads, lanes 0x"
                      << std::hex << lanes << std::dec << ", bias " << bias << ", lane " << l
                      << ": textureQuadsRed gave " << red[l] << ", want " << want;
    }
    for (int l = 0; l < 20; ++l) {
      const bool runs = l < 4 * count && (lanes >> l & 1u);
      const vec4& want = runs ? quad[l] : kSentinel;
      const bool agree = l >= 16 || sameBits(quad[l], reference[l]);  // the SIMD levels agree
      if ((!sameBits(batch[l], want) || !agree) && ++failures <= 8) {
        std::ostringstream at;
        at.precision(9);
        for (int k = 0; k < 4 * count; ++k) at << " (" << c[size_t(k)].x << ", " << c[size_t(k)].y << ")";
        ADD_FAILURE() << ns.name << ", texture " << tex.width() << "x" << tex.height() << " format "
                      << int(tex.format()) << ", " << simd::name(level) << ", " << count << " quads, lanes 0x"
                      << std::hex << lanes << std::dec << ", bias " << bias << ", lane " << l << ": want " << want.x
                      << " " << want.y << " " << want.z << " " << want.w << ", got " << batch[l].x << " "
                      << batch[l].y << " " << batch[l].z << " " << batch[l].w << (agree ? "" : " (levels disagree)")
                      << "; c =" << at.str();
      }
    }
  }
}

// checkBatch over `count` random batches of one to four quads: half of them a shader's
// several lookups of one quad (its coordinates and the same shifted by a texel or a fraction
// of one, as a height map's forward differences), the others quads of their own, of one kind
// (all magnified, say: the one-level kernel's case) or each of any.
void expectBatchesMatch(const Texture2D& tex, const NamedSampler& ns, int count, unsigned seed) {
  PairMaker make{std::mt19937(seed)};
  const int base = tex.baseLevel(), w = tex.width(base), h = tex.height(base), levels = tex.lastLevel() - base;
  const vec2 texel(1.0f / float(w), 1.0f / float(h));
  int failures = 0;
  for (int n = 0; n < count; ++n) {
    const int quads = make.integer(1, 4);
    std::vector<vec2> c(size_t(4 * quads));
    const int kind = make.pick({-1, 0, 0, 1, 2, 3, 5, 7});
    if (make.integer(0, 1) == 0) {  // one quad's lookups at several offsets
      make.quad(w, h, levels, c.data(), kind);
      for (int q = 1; q < quads; ++q) {
        const vec2 shift = make.pick({vec2(1, 0), vec2(0, 1), vec2(-1, 0), vec2(0.5f, -0.25f), vec2(3, 2)}) * texel;
        for (int k = 0; k < 4; ++k) c[size_t(4 * q + k)] = c[size_t(k)] + shift;
      }
    } else {
      for (int q = 0; q < quads; ++q) make.quad(w, h, levels, c.data() + 4 * q, kind);
    }
    unsigned lanes = 0;
    const unsigned shared = make.lanes() & 0xfu;  // every quad's lanes the same, or each its own
    const bool same = make.integer(0, 1) == 0;
    for (int q = 0; q < quads; ++q) lanes |= (same ? shared : make.lanes() & 0xfu) << (4 * q);
    if (make.integer(0, 7) == 0) lanes |= 0xffffu << (4 * quads);  // bits past the batch: ignored
    const float bias = make.pick({0.0f, 0.0f, 0.5f, -1.0f, 1.0f, 1.75f});
    for (int l = 0; l < 4 * quads; ++l)  // NaN in some lanes that do not run (lanes 0-2 still give derivatives)
      if (!(lanes >> l & 1u) && make.integer(0, 5) == 0) c[size_t(l)] = vec2(NAN, NAN);
    checkBatch(tex, ns, c, lanes, bias, failures);
  }
  EXPECT_EQ(failures, 0) << ns.name << ", texture " << tex.width() << "x" << tex.height();
}

TEST(QuadBatches, BatchesAreQuadsOnEverySimdLevel) {
  const SamplerTextures t;
  const NamedSampler trilinear = samplerNamed("trilinear, repeat");
  unsigned seed = 300;
  for (const Texture2D* tex : {&t.pow2, &t.npot, &t.pow2Base1, &t.red})
    expectBatchesMatch(*tex, trilinear, 5000, ++seed);
}

// The one-level kernel's other wrap modes (GL_CLAMP_TO_BORDER falls back), on RGBA8 and R8.
TEST(QuadBatches, EveryWrapModeOfTheKernelGivesQuads) {
  const SamplerTextures t;
  const Texture2D redNpot = noiseTexture(48, 20, 7, InternalFormat::R8);
  unsigned seed = 350;
  for (const char* name : {"trilinear, clamp to edge", "trilinear, mirrored repeat", "trilinear, mirror clamp to edge",
                           "trilinear, repeat s, clamp t", "trilinear, clamp to border"})
    for (const Texture2D* tex : {&t.pow2, &t.npot, &t.red, &redNpot})
      expectBatchesMatch(*tex, samplerNamed(name), 1500, ++seed);
}

TEST(QuadBatches, EverySamplerAndFormatGivesQuads) {
  const SamplerTextures t;
  unsigned seed = 400;
  for (const Texture2D* tex : {&t.pow2, &t.npot, &t.pow2Base1, &t.red, &t.srgb, &t.half})
    for (const NamedSampler& s : samplers()) expectBatchesMatch(*tex, s, 200, ++seed);
}

// One quad of a batch past the kernels' range (OneQuadPastTheKernelsRange's quad), magnified
// like the others: the whole batch falls back, and each quad is still textureQuad's.
TEST(QuadBatches, OneQuadPastTheKernelsRange) {
  const SamplerTextures t;
  const NamedSampler trilinear = samplerNamed("trilinear, repeat");
  const float far = 4194304.5f, dt = 0.25f / 128.0f;  // magnified: a quarter texel a pixel
  const vec2 past[4] = {{far, 0.3f}, {far, 0.3f + dt}, {far, 0.3f - dt}, {far, 0.3f + 0.4f * dt}};
  const vec2 inside[4] = {{0.61f, 0.2f}, {0.61f + dt, 0.2f}, {0.61f, 0.2f - dt}, {0.61f + dt, 0.2f - dt}};
  int failures = 0;
  for (int count = 2; count <= 4; ++count)
    for (int pastQuad = 0; pastQuad < count; ++pastQuad)
      for (const unsigned lanes : {0xffffu, 0x7777u, 0xf7f7u}) {
        std::vector<vec2> c;
        for (int q = 0; q < count; ++q) {
          const vec2* quad = q == pastQuad ? past : inside;
          c.insert(c.end(), quad, quad + 4);
        }
        checkBatch(t.pow2, trilinear, c, lanes, 0.0f, failures);
      }
  EXPECT_EQ(failures, 0);
}

// Four quads as the common case takes them, their levels chosen side by side: two quads that
// blend two levels, one of them with its lane 3 (which no derivative reads) far past the
// kernels' range, so that the pair kernel refuses their pair and each goes alone; a third that
// blends, and a fourth past the last level (of one value: the texture's 1x1 level). In either
// order of the pairs, with that lane running or not, each quad is still textureQuad's.
TEST(QuadBatches, ARefusedPairAndAQuadPastTheLastLevel) {
  const SamplerTextures t;  // t.pow2: 256 x 128, levels 0-8
  const NamedSampler trilinear = samplerNamed("trilinear, repeat");
  auto quad = [](vec2 at, float rho) {  // rho texels a pixel along s, half that along t
    const vec2 dx(rho / 256.0f, 0.0f), dy(0.0f, 0.5f * rho / 128.0f);
    return std::vector<vec2>{at, at + dx, at - dy, at + dx - dy};
  };
  std::vector<vec2> refused = quad({0.3f, 0.6f}, 5.5f);
  refused[3] = vec2(1e9f, 0.5f);
  const std::vector<vec2> pairs[2][2] = {{quad({0.7f, 0.2f}, 3.3f), refused},
                                         {quad({0.45f, 0.9f}, 2.7f), quad({0.1f, 0.35f}, 700.0f)}};
  int failures = 0;
  for (int first = 0; first < 2; ++first) {  // the refused pair as quads 0, 1 or as 2, 3
    std::vector<vec2> c;
    for (int p : {first, 1 - first})
      for (const std::vector<vec2>& q : pairs[p]) c.insert(c.end(), q.begin(), q.end());
    const unsigned farLane = first == 0 ? 7u : 15u;
    for (const unsigned idle : {0u, 1u << farLane, 0x1111u})
      checkBatch(t.pow2, trilinear, c, 0xffffu & ~idle, 0.0f, failures);
  }
  EXPECT_EQ(failures, 0);
}

TEST(QuadBatches, ACountOutsideOneToFourIsAnError) {
  const SamplerTextures t;
  vec2 c[20] = {};
  vec4 out[20];
  float red[20];
  for (int count : {0, -1, 5}) {
    try {
      textureQuads(t.pow2, SamplerState{}, c, count, 0.0f, out);
      ADD_FAILURE() << "count " << count << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("count " + std::to_string(count)), std::string::npos) << e.what();
    }
    try {
      textureQuadsRed(t.pow2, SamplerState{}, c, count, 0.0f, red);
      ADD_FAILURE() << "textureQuadsRed: count " << count << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("textureQuadsRed: count " + std::to_string(count)), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace texel
