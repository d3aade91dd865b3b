// The SIMD paths give the scalar path's pictures bit for bit (texel/pipeline/simd.hpp), and
// the quad-at-once texture lookups (textureQuad, used by texture() in a fragment shader) give
// exactly what each lane's textureGrad gives.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "simd_levels.hpp"
#include "texel/pipeline/simd.hpp"
#include "texel/scene/bench_scenes.hpp"
#include "texel/texture/sample.hpp"

namespace texel {
namespace {

using test::LevelGuard;

// Restores the level the test started with.

std::vector<uint32_t> renderScene(const std::string& name, int w, int h, int threads) {
  const auto scene = makeBenchScene(name);
  Context ctx(threads);
  Framebuffer fb(w, h);
  scene->frame(ctx, fb);
  std::vector<uint32_t> pixels;
  for (int y = 0; y < h; ++y) pixels.insert(pixels.end(), fb.colorRow(y), fb.colorRow(y) + w);
  return pixels;
}

TEST(SimdPaths, LevelsAreCappedByTheCpu) {
  LevelGuard guard;
  EXPECT_EQ(simd::setLevel(simd::Level::Scalar), simd::Level::Scalar);
  EXPECT_EQ(simd::active(), simd::Level::Scalar);
  EXPECT_LE(int(simd::setLevel(simd::Level::AVX512)), int(simd::supported()));
  EXPECT_STREQ(simd::name(simd::Level::AVX2), "avx2");
}

// Every CPU with AVX-512 (Intel's since Skylake-SP, AMD's since Zen 4) has PREFETCHW, so
// on one the CPUID bit must read as set; elsewhere the test says nothing.
TEST(SimdPaths, PrefetchWIsFoundWhereTheCpuMustHaveIt) {
  if (simd::supported() < simd::Level::AVX512) GTEST_SKIP() << "no AVX-512: PREFETCHW may be missing";
  EXPECT_TRUE(simd::prefetchW());
}

// The viewport transform's multiply-adds (draw.hpp) are rounded once, as std::fma's, whether
// the FMA3 instruction or libm computes them: the same bits for random operands, and one
// rounding where a multiply then an add would give another result.
TEST(SimdPaths, FusedMulAddIsStdFmaBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> any(-4096.0f, 4096.0f);
  int fusedDiffers = 0;
  for (int k = 0; k < 100000; ++k) {
    const float a = any(rng), b = any(rng) / 1024.0f, c = any(rng);
    const float got = simd::fusedMulAdd(a, b, c), want = std::fma(a, b, c);
    ASSERT_EQ(std::memcmp(&got, &want, sizeof got), 0) << a << " * " << b << " + " << c;
    volatile float product = a * b;  // rounded on its own
    if (got != product + c) ++fusedDiffers;
  }
  EXPECT_GT(fusedDiffers, 1000);  // one rounding, not two, in a good share of the cases
  // (1 + 2^-12)^2 - 1 = 2^-11 + 2^-24: the product rounded first loses the 2^-24.
  const float x = 1.0f + 0x1p-12f;
  EXPECT_EQ(simd::fusedMulAdd(x, x, -1.0f), 0x1p-11f + 0x1p-24f);
}

TEST(SimdPaths, BenchScenesAreBitIdenticalOnEveryLevel) {
  LevelGuard guard;
  for (const std::string& name : benchSceneNames()) {
    simd::setLevel(simd::Level::Scalar);
    const std::vector<uint32_t> reference = renderScene(name, 333, 187, 2);  // partial tiles
    for (simd::Level level : {simd::Level::AVX2, simd::Level::AVX512}) {
      if (int(level) > int(simd::supported())) continue;
      simd::setLevel(level);
      const std::vector<uint32_t> pixels = renderScene(name, 333, 187, 2);
      size_t differ = 0;
      for (size_t i = 0; i < pixels.size(); ++i) differ += pixels[i] != reference[i];
      EXPECT_EQ(differ, 0u) << name << " on " << simd::name(level);
    }
  }
}

bool sameBits(vec4 a, vec4 b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// What a lane that does not run must still hold after a quad lookup.
const vec4 kUnwritten(-7.0f, 3.5f, -0.0f, 1e30f);

// A small mipmapped texture with texels of every value, in the given format.
Texture2D randomTexture(std::mt19937& rng, int w, int h, InternalFormat format) {
  std::uniform_real_distribution<float> c(0.0f, 1.0f);
  std::vector<vec4> rgba(size_t(w) * size_t(h));
  for (vec4& v : rgba) v = vec4(c(rng), c(rng), c(rng), c(rng));
  Texture2D tex(format);
  tex.setLevel(0, w, h, rgba);
  tex.generateMipmaps();
  return tex;
}

TEST(SimdPaths, QuadLookupsEqualEachLanesTextureGrad) {
  LevelGuard guard;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-2.0f, 3.0f), spread(-0.2f, 0.2f), tiny(-0.002f, 0.002f);
  const Texture2D textures[] = {randomTexture(rng, 64, 64, InternalFormat::RGBA8),
                                randomTexture(rng, 32, 64, InternalFormat::R8),  // formats of fewer channels:
                                randomTexture(rng, 16, 32, InternalFormat::RG8),  // (0 and 1 in the others)
                                randomTexture(rng, 64, 16, InternalFormat::RGB8),
                                randomTexture(rng, 37, 20, InternalFormat::RGBA8),
                                randomTexture(rng, 32, 16, InternalFormat::SRGB8_ALPHA8),
                                randomTexture(rng, 16, 16, InternalFormat::RGBA16F)};
  std::vector<SamplerState> states;
  for (Wrap wrap : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirrorClampToEdge})
    for (MinFilter min : {MinFilter::Nearest, MinFilter::Linear, MinFilter::NearestMipmapNearest,
                          MinFilter::LinearMipmapNearest, MinFilter::NearestMipmapLinear, MinFilter::LinearMipmapLinear,
                          MinFilter::EWA}) {
      for (bool mixed : {false, true})  // and GL_REPEAT with GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER with GL_REPEAT
        for (MagFilter mag : {MagFilter::Nearest, MagFilter::Linear}) {  // one filter on both sides of lambda 0, or not
          if (mixed && wrap != Wrap::Repeat && wrap != Wrap::ClampToBorder) continue;
          SamplerState s;
          s.wrapS = wrap;
          s.wrapT = !mixed ? wrap : wrap == Wrap::Repeat ? Wrap::ClampToEdge : Wrap::Repeat;
          s.minFilter = min;
          s.magFilter = mag;
          s.borderColor = vec4(0.25f, 0.5f, 0.75f, 1.0f);
          states.push_back(s);
          s.maxAnisotropy = 4.0f;
          s.lodBias = 0.3f;
          states.push_back(s);
        }
    }
  for (simd::Level level : {simd::Level::Scalar, simd::Level::AVX2, simd::Level::AVX512}) {
    if (int(level) > int(simd::supported())) continue;
    simd::setLevel(level);
    for (const Texture2D& tex : textures)
      for (const SamplerState& s : states)
        for (int trial = 0; trial < 40; ++trial) {
          // Now and then far outside int's range, where the SIMD footprints step aside, or far
          // enough out that wrapping's remainder meets large quotients (up to and across the
          // kernels' 2^22 texels).
          const vec2 far(std::ldexp(coord(rng), 16), std::ldexp(coord(rng), 17));
          const vec2 at = trial % 13 == 5 ? vec2(3.0e9f, coord(rng)) : trial % 13 == 9 ? far : vec2(coord(rng), coord(rng));
          const bool magnify = trial % 4 == 0;
          const vec2 dx = magnify ? vec2(tiny(rng), tiny(rng)) : vec2(spread(rng), spread(rng));
          const vec2 dy = magnify ? vec2(tiny(rng), tiny(rng)) : vec2(spread(rng), spread(rng));
          // Lanes in reading order: 0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right.
          const vec2 c[4] = {at, at + dx, at - dy, at + dx - dy + vec2(tiny(rng), tiny(rng))};
          const float bias = trial % 3 == 0 ? 0.0f : spread(rng) * 5.0f;
          // All four lanes on even trials, each mask of running lanes in turn on odd ones.
          const unsigned lanes = trial % 2 == 0 ? 0xfu : 1u + unsigned(trial / 2) % 15u;
          vec4 out[4];
          for (vec4& o : out) o = kUnwritten;
          textureQuad(tex, s, c, bias, out, lanes);
          for (int k = 0; k < 4; ++k) {
            const vec4 expected = lanes & (1u << k) ? textureGrad(tex, s, c[k], c[1] - c[0], c[0] - c[2], bias)
                                                    : kUnwritten;  // only the running lanes are written
            ASSERT_TRUE(sameBits(out[k], expected))
                << simd::name(level) << " lane " << k << " of lanes " << lanes << " format "
                << formatInfo(tex.format()).name << " trial " << trial;
          }
        }
  }
}

// The quad lookups' common case (RGBA8, power-of-two levels, GL_REPEAT, trilinear) decided
// up front must still honour the level range and the LOD clamps and bias: each lane equals
// its textureGrad with a base and a max level, GL_TEXTURE_MIN/MAX_LOD, a bias and either log2.
TEST(SimdPaths, QuadLookupsHonourLevelRangeAndLodClamps) {
  LevelGuard guard;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coord(-2.0f, 3.0f), spread(-0.3f, 0.3f), bias(-2.0f, 2.0f);
  Texture2D tex = randomTexture(rng, 64, 32, InternalFormat::RGBA8);
  struct Limits {
    int base, max;
    float minLod, maxLod;
    LodLog2 log2;
  };
  const Limits limits[] = {{0, 1000, -1000.0f, 1000.0f, LodLog2::Llvmpipe}, {1, 4, -1000.0f, 1000.0f, LodLog2::Llvmpipe},
                           {2, 3, 0.5f, 2.25f, LodLog2::Exact}, {0, 1000, 1.5f, 1.5f, LodLog2::Llvmpipe},
                           {6, 1000, -1000.0f, 1000.0f, LodLog2::Exact}};
  for (simd::Level level : {simd::Level::Scalar, simd::Level::AVX2, simd::Level::AVX512}) {
    if (int(level) > int(simd::supported())) continue;
    simd::setLevel(level);
    for (const Limits& l : limits) {
      tex.setBaseLevel(l.base);
      tex.setMaxLevel(l.max);
      SamplerState s;  // GL_REPEAT, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR
      s.minLod = l.minLod;
      s.maxLod = l.maxLod;
      s.lodLog2 = l.log2;
      for (int trial = 0; trial < 200; ++trial) {
        const vec2 at(coord(rng), coord(rng)), dx(spread(rng), spread(rng)), dy(spread(rng), spread(rng));
        const vec2 c[4] = {at, at + dx, at - dy, at + dx - dy};
        const float b = trial % 4 == 0 ? 0.0f : bias(rng);
        vec4 out[4];
        textureQuad(tex, s, c, b, out);
        for (int k = 0; k < 4; ++k)
          ASSERT_TRUE(sameBits(out[k], textureGrad(tex, s, c[k], c[1] - c[0], c[0] - c[2], b)))
              << simd::name(level) << " base " << l.base << " max " << l.max << " lane " << k << " trial " << trial;
      }
    }
  }
}

TextureCube randomCube(std::mt19937& rng, int size, InternalFormat format) {
  std::uniform_real_distribution<float> c(0.0f, 1.0f);
  std::vector<vec4> rgba(size_t(6) * size_t(size) * size_t(size));
  for (vec4& v : rgba) v = vec4(c(rng), c(rng), c(rng), c(rng));
  TextureCube tex(format);
  tex.setLevel(0, size, rgba);
  tex.generateMipmaps();
  return tex;
}

// A cube map's quad lookups (textureQuad on a TextureCube, used by texture() in a quad form)
// give each lane exactly its own textureGrad: every filter, seamless or not, RGBA8 and the
// formats that go lane by lane, directions anywhere (face edges and corners included), both
// magnified and minified, with biases.
TEST(SimdPaths, CubeQuadLookupsEqualEachLanesTextureGrad) {
  LevelGuard guard;
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> dir(-1.0f, 1.0f), spread(-0.3f, 0.3f), tiny(-0.002f, 0.002f);
  const TextureCube cubes[] = {randomCube(rng, 16, InternalFormat::RGBA8), randomCube(rng, 8, InternalFormat::SRGB8_ALPHA8),
                               randomCube(rng, 4, InternalFormat::RGBA16F)};
  std::vector<SamplerState> states;
  for (MinFilter min : {MinFilter::Nearest, MinFilter::Linear, MinFilter::NearestMipmapNearest,
                        MinFilter::LinearMipmapNearest, MinFilter::NearestMipmapLinear, MinFilter::LinearMipmapLinear,
                        MinFilter::EWA})
    for (bool seamless : {true, false})
        for (MagFilter mag : {MagFilter::Nearest, MagFilter::Linear}) {  // lambda-free (GL_NEAREST, GL_LINEAR) or not
        SamplerState s;
        s.wrapS = s.wrapT = Wrap::ClampToEdge;
        s.minFilter = min;
        s.magFilter = mag;
        s.cubeMapSeamless = seamless;
        states.push_back(s);
        s.lodBias = -0.7f;
        states.push_back(s);
        // The level choice of the common case, decided four lanes at once, honours the LOD
        // clamps (a range, and one that pins lambda) and the sampler's log2.
        s.minLod = 0.5f;
        s.maxLod = 2.25f;
        states.push_back(s);
        s.minLod = s.maxLod = 1.5f;
        states.push_back(s);
        s.minLod = -1000.0f;
        s.maxLod = 1000.0f;
        s.lodLog2 = LodLog2::Exact;
        states.push_back(s);
        if (!seamless) {  // each face alone: the wrap modes decide at its edges
          s.lodLog2 = LodLog2::Llvmpipe;
          s.wrapS = Wrap::Repeat;
          s.wrapT = Wrap::ClampToBorder;
          states.push_back(s);
        }
      }
  for (simd::Level level : {simd::Level::Scalar, simd::Level::AVX2, simd::Level::AVX512}) {
    if (int(level) > int(simd::supported())) continue;
    simd::setLevel(level);
    for (const TextureCube& tex : cubes)
      for (const SamplerState& s : states)
        for (int trial = 0; trial < 60; ++trial) {
          vec3 at(dir(rng), dir(rng), dir(rng));
          if (trial % 5 == 1) at = vec3(1.0f, 0.999f, dir(rng));  // along an edge of two faces
          if (trial % 5 == 2) at = vec3(1.0f, 1.0f, 0.998f);      // at a corner of three
          const bool magnify = trial % 3 == 0;
          auto step = [&] { return magnify ? vec3(tiny(rng), tiny(rng), tiny(rng)) : vec3(spread(rng), spread(rng), spread(rng)); };
          const vec3 dx = step(), dy = step();
          const vec3 r[4] = {at, at + dx, at - dy, at + dx - dy + vec3(tiny(rng))};
          const float bias = trial % 4 == 0 ? 0.0f : spread(rng) * 4.0f;
          const unsigned lanes = trial % 2 == 0 ? 0xfu : 1u + unsigned(trial / 2) % 15u;
          vec4 out[4];
          for (vec4& o : out) o = kUnwritten;
          textureQuad(tex, s, r, bias, out, lanes);
          for (int k = 0; k < 4; ++k) {
            const vec4 expected =
                lanes & (1u << k) ? textureGrad(tex, s, r[k], r[1] - r[0], r[0] - r[2], bias) : kUnwritten;
            ASSERT_TRUE(sameBits(out[k], expected))
                << simd::name(level) << " lane " << k << " format " << formatInfo(tex.format()).name << " min filter "
                << int(s.minFilter) << " seamless " << s.cubeMapSeamless << " trial " << trial;
          }
        }
  }
}

// pow2Levels: every level sampling may use has power-of-two sides (the kernels' mask case).
TEST(SimdPaths, Pow2LevelsFollowsTheLevelsInUse) {
  std::mt19937 rng(3);
  Texture2D pow2 = randomTexture(rng, 64, 16, InternalFormat::RGBA8);
  EXPECT_TRUE(pow2.pow2Levels());
  Texture2D npot = randomTexture(rng, 48, 16, InternalFormat::RGBA8);  // 48, 24, 12, 6, 3, 1
  EXPECT_FALSE(npot.pow2Levels());
  npot.setBaseLevel(5);  // only the 1x1 level is left
  EXPECT_TRUE(npot.pow2Levels());
  npot.setBaseLevel(4);  // 3x1
  EXPECT_FALSE(npot.pow2Levels());
  Texture2D empty;
  EXPECT_FALSE(empty.pow2Levels());
}

}  // namespace
}  // namespace texel
