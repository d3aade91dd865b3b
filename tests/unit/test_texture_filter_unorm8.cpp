// GL_LINEAR on 8-bit UNORM textures runs in Q15 fixed point (src/texture/filter_rgba8.hpp,
// docs/textures.md): texel byte c as c << 7, fraction a as floor(a 2^15), and
//   tau = lerp(lerp(t00, t10, a), lerp(t01, t11, a), b),  lerp(x, y, w) = x + (((y - x) w + 2^14) >> 15),
// the result v read as v / 32640. These tests hold it to what that promises, on every SIMD
// level the CPU has and through both the per-fragment lookup (textureLod) and the quad
// lookup (textureQuad): the float sum of eq. 8.11 within the stated bound, four equal texels
// exactly back, a format's missing channels exactly 0 and 1, and GL_CLAMP_TO_BORDER's texels
// outside the level the border colour's Q15 value.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "simd_levels.hpp"
#include "texel/pipeline/simd.hpp"
#include "texel/texture/sample.hpp"

using namespace texel;

namespace {

using test::LevelGuard;


std::vector<simd::Level> levels() {
  std::vector<simd::Level> all;
  for (simd::Level l : {simd::Level::Scalar, simd::Level::AVX2, simd::Level::AVX512})
    if (int(l) <= int(simd::supported())) all.push_back(l);
  return all;
}

uint32_t pack(int r, int g, int b, int a) {
  return uint32_t(r) | uint32_t(g) << 8 | uint32_t(b) << 16 | uint32_t(a) << 24;
}
float channel(uint32_t p, int c) { return float((p >> (8 * c)) & 0xffu) / 255.0f; }

// The bound on |fixed - float|: each lerp's weight is floor(w 2^15) / 2^15, short of w by
// less than 2^-15, and its product is rounded to within half a Q15 step (1/65280); a lerp of
// values within [0, 1] is thus off by less than 2^-15 + 1/65280 = 4.6e-5. The column lerp
// carries the rows' error (its weights sum to 1) and adds its own: < 9.2e-5. The float sum
// itself is exact to 1e-6, so 1e-4 bounds the difference.
constexpr float kBound = 1e-4f;

// The float sum of eq. 8.11 for the 2x2 texture t (row 0 first) at texel-space fractions a, b.
float floatSum(const std::vector<uint32_t>& t, int c, float a, float b) {
  return (1 - a) * (1 - b) * channel(t[0], c) + a * (1 - b) * channel(t[1], c) + (1 - a) * b * channel(t[2], c) +
         a * b * channel(t[3], c);
}

// A coordinate of the 2x2 texture's one footprint of all four texels: u - 1/2 = about a.
vec2 coordOf(float a, float b) { return vec2((0.5f + a) / 2.0f, (0.5f + b) / 2.0f); }

TEST(TextureFilterUnorm8, LinearIsWithinTheBoundOfTheFloatSum) {
  LevelGuard guard;
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_real_distribution<float> frac(0.0f, 0.999f);  // u - 1/2 stays below 1
  const SamplerState s = SamplerState::linear(Wrap::ClampToEdge);
  float worst = 0.0f;
  for (int n = 0; n < 300; ++n) {
    std::vector<uint32_t> t(4);
    for (uint32_t& p : t) p = pack(byte(rng), byte(rng), byte(rng), byte(rng));
    const Texture2D tex(2, 2, t);
    const float a = frac(rng), b = frac(rng);
    const vec2 st = coordOf(a, b);
    // the fractions the sampler computes: u - 1/2 at u = 2 s, whose floor is 0
    const float fa = st.x * 2.0f - 0.5f, fb = st.y * 2.0f - 0.5f;
    for (simd::Level level : levels()) {
      simd::setLevel(level);
      const vec4 got = textureLod(tex, s, st, 0.0f);
      for (int c = 0; c < 4; ++c) {
        const float want = floatSum(t, c, fa, fb);
        EXPECT_NEAR(got[c], want, kBound) << "channel " << c << " on " << simd::name(level);
        worst = std::max(worst, std::abs(got[c] - want));
      }
    }
  }
  // The fixed-point filter is what runs: a float filter would be within 1e-6 everywhere.
  EXPECT_GT(worst, 1e-6f);
}

TEST(TextureFilterUnorm8, EqualTexelsFilterToExactlyThatTexel) {
  LevelGuard guard;
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_real_distribution<float> frac(0.0f, 1.0f);
  const SamplerState s = SamplerState::linear(Wrap::Repeat);
  for (int n = 0; n < 100; ++n) {
    const uint32_t p = pack(byte(rng), byte(rng), byte(rng), byte(rng));
    const Texture2D tex(2, 2, std::vector<uint32_t>(4, p));
    const vec4 nearest = texelFetch(tex, ivec2(0), 0);
    const vec2 c[4] = {coordOf(frac(rng), frac(rng)), coordOf(frac(rng), frac(rng)), coordOf(frac(rng), frac(rng)),
                       coordOf(frac(rng), frac(rng))};
    for (simd::Level level : levels()) {
      simd::setLevel(level);
      vec4 quad[4];
      textureQuad(tex, s, c, 0.0f, quad, 0xfu);
      for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(textureLod(tex, s, c[k], 0.0f), nearest) << "lane " << k << " on " << simd::name(level);
        EXPECT_EQ(quad[k], nearest) << "quad lane " << k << " on " << simd::name(level);
      }
    }
  }
}

TEST(TextureFilterUnorm8, MissingChannelsFilterToExactlyZeroAndOne) {
  LevelGuard guard;
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> value(0.0f, 1.0f), frac(0.0f, 1.0f);
  std::vector<vec4> rgba(16 * 16);
  for (vec4& v : rgba) v = vec4(value(rng), value(rng), value(rng), value(rng));
  Texture2D tex(InternalFormat::R8);
  tex.setLevel(0, 16, 16, rgba);
  tex.generateMipmaps();
  const SamplerState s;  // GL_LINEAR_MIPMAP_LINEAR: both the bilinear and the trilinear kernel
  for (simd::Level level : levels()) {
    simd::setLevel(level);
    for (float scale : {0.25f, 1.0f, 3.0f}) {  // magnified, at the base level, between levels
      const vec2 o(frac(rng), frac(rng));
      const float d = scale / 16.0f;
      const vec2 c[4] = {o + vec2(0, d), o + vec2(d, d), o, o + vec2(d, 0)};
      vec4 quad[4];
      textureQuad(tex, s, c, 0.0f, quad, 0xfu);
      for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(quad[k].g, 0.0f);
        EXPECT_EQ(quad[k].b, 0.0f);
        EXPECT_EQ(quad[k].a, 1.0f) << "scale " << scale << " on " << simd::name(level);
      }
    }
  }
}

TEST(TextureFilterUnorm8, BorderTexelsAreTheBorderColoursQ15Value) {
  LevelGuard guard;
  std::mt19937 rng(14);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_real_distribution<float> colour(-0.2f, 1.2f), coord(-0.3f, 1.3f);  // beyond [0, 1]: clamped
  for (int n = 0; n < 200; ++n) {
    std::vector<uint32_t> t(4);
    for (uint32_t& p : t) p = pack(byte(rng), byte(rng), byte(rng), byte(rng));
    const Texture2D tex(2, 2, t);
    SamplerState s = SamplerState::linear(Wrap::ClampToBorder);
    s.borderColor = vec4(colour(rng), colour(rng), colour(rng), colour(rng));
    const vec4 border = clamp(s.borderColor, vec4(0), vec4(1));
    const vec2 st(coord(rng), coord(rng));
    // eq. 8.11 in float, a texel outside [0, 2) reading the clamped border colour
    const float x = st.x * 2.0f - 0.5f, y = st.y * 2.0f - 0.5f;
    const int i0 = int(std::floor(x)), j0 = int(std::floor(y));
    const float a = x - float(i0), b = y - float(j0);
    auto texel = [&](int i, int j, int c) {
      return i < 0 || i > 1 || j < 0 || j > 1 ? border[c] : channel(t[size_t(j * 2 + i)], c);
    };
    for (simd::Level level : levels()) {
      simd::setLevel(level);
      const vec4 got = textureLod(tex, s, st, 0.0f);
      for (int c = 0; c < 4; ++c) {
        const float want = (1 - a) * (1 - b) * texel(i0, j0, c) + a * (1 - b) * texel(i0 + 1, j0, c) +
                           (1 - a) * b * texel(i0, j0 + 1, c) + a * b * texel(i0 + 1, j0 + 1, c);
        // kBound, and the border colour's own rounding to Q15: half a step, 1/65280
        EXPECT_NEAR(got[c], want, kBound + 1.6e-5f) << "channel " << c << " on " << simd::name(level);
      }
    }
  }
  // Far outside, all four texels are the border colour: its Q15 value, as a float.
  SamplerState s = SamplerState::linear(Wrap::ClampToBorder);
  s.borderColor = vec4(0.3f, 1.7f, -1.0f, 0.5f);
  const Texture2D tex(2, 2, std::vector<uint32_t>(4, pack(9, 99, 199, 255)));
  const float unit = (1.0f / 255.0f) / 128.0f;
  const vec4 want(float(int(0.3f * 32640.0f + 0.5f)) * unit, 1.0f, 0.0f, 0.5f);
  for (simd::Level level : levels()) {
    simd::setLevel(level);
    EXPECT_EQ(textureLod(tex, s, vec2(5.0f, -3.0f), 0.0f), want) << simd::name(level);
  }
}

TEST(TextureFilterUnorm8, TheQ15LerpOfBlackAndWhite) {
  LevelGuard guard;
  // Black at i = 0, white at i = 1: channel r at fraction a is (32640 floor(a 2^15) + 2^14) >> 15
  // Q15 steps, each 1/32640.
  const Texture2D tex(2, 1, std::vector<uint32_t>{pack(0, 0, 0, 255), pack(255, 255, 255, 255)});
  const SamplerState s = SamplerState::linear(Wrap::ClampToEdge);
  for (simd::Level level : levels()) {
    simd::setLevel(level);
    for (float a : {0.0f, 0.25f, 0.5f, 1.0f / 3.0f, 0.999f}) {
      const float st = (0.5f + a) / 2.0f, x = st * 2.0f - 0.5f;  // x: the fraction the sampler computes
      const int w = int(x * 32768.0f), steps = (32640 * w + 16384) >> 15;
      const float want = float(steps) * ((1.0f / 255.0f) / 128.0f);
      const vec4 got = textureLod(tex, s, vec2(st, 0.5f), 0.0f);
      EXPECT_EQ(got.r, want) << "a = " << a << " on " << simd::name(level);
    }
  }
}

}  // namespace
