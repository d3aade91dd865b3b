// Levels of one texel value (Texture::uniformFrom): which levels a texture counts as such, and
// that the quad lookups, which return that value without filtering, give exactly what each
// lane's textureGrad gives, on every SIMD level, from magnified to past the last level, and
// with GL_CLAMP_TO_BORDER, whose border colour enters the footprints.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "simd_levels.hpp"
#include "texel/pipeline/simd.hpp"
#include "texel/texture/sample.hpp"

namespace texel {
namespace {

using test::LevelGuard;


uint32_t rgba8(unsigned r, unsigned g, unsigned b, unsigned a) { return r | g << 8 | b << 16 | a << 24; }

// SCENES.md's checker(size, sq, A, B), mipmapped: levels are checkers down to squares of one
// texel, the levels after them the flat average.
Texture2D checker(int size, int sq, uint32_t a, uint32_t b) {
  std::vector<uint32_t> texels(size_t(size) * size_t(size));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) texels[size_t(y) * size_t(size) + size_t(x)] = ((x / sq + y / sq) % 2) ? b : a;
  Texture2D tex(size, size, std::move(texels));
  tex.generateMipmaps();
  return tex;
}

const uint32_t kWhite = rgba8(255, 255, 255, 255), kRed = rgba8(220, 40, 40, 255);

TEST(TextureUniformLevels, ThePlaneCheckersFlatLevelsAreFound) {
  const Texture2D tex = checker(1024, 8, kWhite, kRed);  // SCENES.md: levels 4-10 are flat
  ASSERT_EQ(tex.lastLevel(), 10);
  EXPECT_EQ(tex.uniformFrom(), 4);
  EXPECT_EQ(tex.uniformTexel(), rgba8(238, 148, 148, 255));
}

TEST(TextureUniformLevels, ARandomTexturesOnlyTheOneByOneLevel) {
  std::mt19937 rng(3);
  std::vector<uint32_t> texels(64 * 32);
  for (uint32_t& t : texels) t = uint32_t(rng());
  Texture2D tex(64, 32, texels);
  EXPECT_GT(tex.uniformFrom(), tex.lastLevel());  // level 0 alone, and not uniform
  tex.generateMipmaps();
  EXPECT_EQ(tex.uniformFrom(), 6);  // 1x1
  EXPECT_EQ(tex.uniformTexel(), tex.level(6).texel(0, 0));
}

// Levels given one by one: only the run of the last level's value counts, within the base
// and max level; a level given again is counted anew.
TEST(TextureUniformLevels, TheRunOfTheLastLevelsValueWithinTheLevelsInUse) {
  const uint32_t a = rgba8(10, 20, 30, 255), b = rgba8(200, 100, 50, 40);
  std::vector<uint32_t> base(16 * 16);
  for (size_t i = 0; i < base.size(); ++i) base[i] = i % 3 ? a : b;
  Texture2D tex(16, 16, base);
  tex.setLevel(1, std::vector<uint32_t>(8 * 8, a));
  tex.setLevel(2, std::vector<uint32_t>(4 * 4, b));
  tex.setLevel(3, std::vector<uint32_t>(2 * 2, b));
  tex.setLevel(4, std::vector<uint32_t>(1, b));
  EXPECT_EQ(tex.uniformFrom(), 2);  // level 1 is uniform too, but of another value
  EXPECT_EQ(tex.uniformTexel(), b);
  tex.setMaxLevel(1);  // the last level in use is 1, of value a
  EXPECT_EQ(tex.uniformFrom(), 1);
  EXPECT_EQ(tex.uniformTexel(), a);
  tex.setMaxLevel(1000);
  tex.setBaseLevel(3);  // levels 3 and 4 in use
  EXPECT_EQ(tex.uniformFrom(), 3);
  tex.setBaseLevel(0);
  std::vector<uint32_t> mixed(2 * 2, b);
  mixed[3] = a;
  tex.setLevel(3, mixed);  // drops level 4: level 3 is the last and not uniform
  EXPECT_EQ(tex.lastLevel(), 3);
  EXPECT_GT(tex.uniformFrom(), tex.lastLevel());
  Texture2D floats(InternalFormat::RGBA16F);  // float formats are not counted
  floats.setLevel(0, 1, 1, std::vector<vec4>{vec4(0.5f)});
  EXPECT_GT(floats.uniformFrom(), floats.lastLevel());
}

bool sameBits(vec4 a, vec4 b) { return std::memcmp(&a, &b, sizeof a) == 0; }
const vec4 kUnwritten(-7.0f, 3.5f, -0.0f, 1e30f);

// Quads whose lambda runs from magnified to past the last level, more of them on the uniform
// levels, on a checker whose levels 3 to 6 are flat: textureQuad, textureQuadPair and
// textureQuads of 3 and 4 quads, each lane as its textureGrad, for every mipmapped filter.
TEST(TextureUniformLevels, QuadLookupsOnUniformLevelsEqualEachLanesTextureGrad) {
  LevelGuard guard;
  Texture2D tex = checker(64, 4, kWhite, rgba8(40, 60, 200, 255));
  ASSERT_EQ(tex.uniformFrom(), 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> coord(-2.0f, 3.0f), log2Size(-1.0f, 8.0f), angle(0.0f, 6.2831853f),
      ratio(0.2f, 1.0f), unit(0.0f, 1.0f);
  // Trilinear with GL_REPEAT and other wraps and a bias, then the other mipmapped filters and
  // anisotropy (each probe a quad lookup).
  std::vector<SamplerState> states(10);
  states[1].wrapS = states[1].wrapT = Wrap::ClampToEdge;
  states[2].wrapS = states[2].wrapT = Wrap::MirroredRepeat;
  states[3].wrapS = Wrap::ClampToBorder;  // the border colour enters: not one value
  states[3].borderColor = vec4(0.25f, 0.5f, 0.75f, 1.0f);
  states[4].lodBias = 1.5f;
  states[5].minFilter = MinFilter::NearestMipmapNearest;
  states[6].minFilter = MinFilter::LinearMipmapNearest;
  states[7].minFilter = MinFilter::NearestMipmapLinear;
  states[7].magFilter = MagFilter::Nearest;
  states[8].maxAnisotropy = 4.0f;
  states[9].minFilter = MinFilter::NearestMipmapLinear;
  states[9].wrapT = Wrap::ClampToBorder;
  int onUniform = 0, total = 0;
  for (int round = 0; round < 2; ++round) {
    if (round == 1) tex.setMaxLevel(4);  // the last level in use is flat, past it nothing
    for (simd::Level level : {simd::Level::Scalar, simd::Level::AVX2, simd::Level::AVX512}) {
      if (int(level) > int(simd::supported())) continue;
      simd::setLevel(level);
      for (const SamplerState& s : states)
        for (int trial = 0; trial < 300; ++trial) {
          const int count = 1 + trial % 4;
          std::vector<vec2> c(size_t(4 * count));
          for (int q = 0; q < count; ++q) {
            const vec2 at(coord(rng), coord(rng));
            const float size = std::exp2(log2Size(rng)) / 64.0f, a = angle(rng);
            const vec2 dx = vec2(std::cos(a), std::sin(a)) * size, dy = vec2(-dx.y, dx.x) * ratio(rng);
            c[size_t(4 * q)] = at, c[size_t(4 * q + 1)] = at + dx, c[size_t(4 * q + 2)] = at - dy;
            c[size_t(4 * q + 3)] = at + dx - dy;
          }
          const unsigned all = count == 4 ? 0xffffu : (1u << (4 * count)) - 1u;
          const unsigned lanes = unit(rng) < 0.5f ? all : unsigned(rng()) & all;
          std::vector<vec4> out(c.size(), kUnwritten);
          if (count == 1) textureQuad(tex, s, c.data(), 0.0f, out.data(), lanes);
          else if (count == 2) textureQuadPair(tex, s, c.data(), 0.0f, out.data(), lanes);
          else textureQuads(tex, s, c.data(), count, 0.0f, out.data(), lanes);
          for (int q = 0; q < count; ++q) {
            const vec2* quad = &c[size_t(4 * q)];
            const vec2 dPdx = quad[1] - quad[0], dPdy = quad[0] - quad[2];
            const vec2 rho = vec2(std::sqrt(dot(dPdx * 64.0f, dPdx * 64.0f)), std::sqrt(dot(dPdy * 64.0f, dPdy * 64.0f)));
            const bool uniform = std::log2(std::max(rho.x, rho.y)) + s.lodBias >= 3.55f;
            for (int k = 4 * q; k < 4 * q + 4; ++k) {
              const vec4 want = lanes & (1u << k) ? textureGrad(tex, s, c[size_t(k)], dPdx, dPdy, 0.0f) : kUnwritten;
              ASSERT_TRUE(sameBits(out[size_t(k)], want))
                  << simd::name(level) << " count " << count << " lane " << k << " lanes " << lanes << " trial "
                  << trial << " wrap s " << int(s.wrapS) << " max level " << tex.maxLevel();
              total += lanes >> k & 1u;
              onUniform += uniform && (lanes >> k & 1u);
            }
          }
        }
    }
  }
  EXPECT_GT(onUniform, total / 3);  // the case under test is a good share of the lanes
}

}  // namespace
}  // namespace texel
