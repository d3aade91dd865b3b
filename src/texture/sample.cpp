#include "texel/texture/sample.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <string>
#include <type_traits>

#if defined(__x86_64__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"  // GCC 12's AVX-512 headers (_mm512_undefined_*)
#include <immintrin.h>
#pragma GCC diagnostic pop
#endif

#include "filter_rgba8.hpp"
#include "texel/error.hpp"
#include "texel/pipeline/quad_lanes.hpp"
#include "texel/texture/cube.hpp"
#include "texel/texture/wrap.hpp"

namespace texel {

namespace {

// --- texel decoding: a template parameter, chosen once per lookup, never per texel ---------
struct Unorm8 {
  vec4 operator()(const TextureLevel& l, size_t i) const {
    const uint32_t p = l.texels[i];
    return vec4(float(p & 0xff), float((p >> 8) & 0xff), float((p >> 16) & 0xff), float(p >> 24)) * (1.0f / 255.0f);
  }
};
struct Srgb8 {  // §8.24: the colour components are decoded to linear before filtering
  vec4 operator()(const TextureLevel& l, size_t i) const {
    const uint32_t p = l.texels[i];
    const float* t = srgbDecodeTable();
    return vec4(t[p & 0xff], t[(p >> 8) & 0xff], t[(p >> 16) & 0xff], float(p >> 24) * (1.0f / 255.0f));
  }
};
struct Float32 {
  vec4 operator()(const TextureLevel& l, size_t i) const { return l.texelsF[i]; }
};

template <class F>
auto withDecoder(const Texture& t, F&& fn) {
  if (t.isFloat()) return fn(Float32{});
  if (t.isSrgb()) return fn(Srgb8{});
  return fn(Unorm8{});
}

constexpr vec4 kIncomplete(0, 0, 0, 1);  // §8.17: sampling an incomplete texture

// Integer texel coordinates stay where int conversion is defined (precision is long gone
// beyond 2^30 texels anyway).
int floorToInt(float x) {
  if (!(x > -1073741824.0f)) return x != x ? 0 : -1073741824;  // NaN, or far below
  if (!(x < 1073741824.0f)) return 1073741824;
  const int i = int(x);  // truncates towards zero ...
  return i - (x < float(i));  // ... so step down for negative non-integers: floor
}

// x - floor(x) for the x that floorToInt took, in [0, 1).
float fracOf(float x, int floorX) {
  const float f = x - float(floorX);
  return f >= 0.0f && f < 1.0f ? f : 0.0f;  // beyond 2^30 (or NaN) precision is gone anyway
}

vec4 borderColor(const Texture& t, const SamplerState& s) {
  return t.isFloat() ? s.borderColor : clamp(s.borderColor, vec4(0), vec4(1));
}

// Whether the levels the min filter needs exist (§8.17): mipmapped filters need every level
// from the base down to 1x1 or to GL_TEXTURE_MAX_LEVEL.
inline bool complete(const Texture& t, const SamplerState& s) {
  return usesMipmaps(s.minFilter) ? t.mipmapComplete() : t.levelCount() > t.baseLevel();
}

// --- one level of a 1D / 2D / 3D / 2D-array texture (§8.14.2) ----------------------------
// dims: 1, 2 or 3 filtered axes; layer: the array layer (dims == 2) or 0.
template <class D>
vec4 filterLevel(const Texture& tex, const TextureLevel& l, const SamplerState& s, const D& decode, vec3 coord,
                 int dims, int layer, bool linear, ivec3 offset) {
  const Wrap wraps[3] = {s.wrapS, s.wrapT, s.wrapR};
  const int sizes[3] = {l.width, l.height, l.depth};
  float u[3] = {coord.x * float(l.width) + float(offset.x), coord.y * float(l.height) + float(offset.y),
                coord.z * float(l.depth) + float(offset.z)};
  auto at = [&](const int* ijk) -> vec4 {
    int c[3] = {0, 0, layer};
    for (int a = 0; a < dims; ++a) {
      c[a] = wrapTexel(wraps[a], ijk[a], sizes[a]);
      if (c[a] == kBorderTexel) return borderColor(tex, s);
    }
    return decode(l, l.index(c[0], c[1], c[2]));
  };
  if (!linear) {  // GL_NEAREST: the texel that contains (u, v, w)
    int ijk[3];
    for (int a = 0; a < dims; ++a) ijk[a] = floorToInt(u[a]);
    return at(ijk);
  }
  // GL_LINEAR (eq. 8.10, 8.11): the 2^dims texels around (u, v, w) - 1/2.
  int i0[3] = {0, 0, 0};
  float frac[3] = {0, 0, 0};
  for (int a = 0; a < dims; ++a) {
    const float x = u[a] - 0.5f;
    i0[a] = floorToInt(x);
    frac[a] = fracOf(x, i0[a]);
  }
  vec4 sum(0);
  for (int k = 0; k < (1 << dims); ++k) {
    float w = 1.0f;
    int ijk[3];
    for (int a = 0; a < dims; ++a) {
      const int bit = (k >> a) & 1;
      ijk[a] = i0[a] + bit;
      w *= bit ? frac[a] : 1.0f - frac[a];
    }
    if (w != 0.0f) sum += w * at(ijk);
  }
  return sum;
}

// GL_LINEAR on an 8-bit level in filter_rgba8.hpp's Q15 filter: the texels (is[x], js[y]) of
// the level's rows of `width` texels, a wrapped index of kBorderTexel reading the border
// colour (GL_CLAMP_TO_BORDER), as the kernels read it (filter::borderQ15).
vec4 linearUnorm8(const uint32_t* texels, size_t width, const int is[2], const int js[2], float a, float b,
                  vec4 border) {
  if (is[0] != kBorderTexel && is[1] != kBorderTexel && js[0] != kBorderTexel && js[1] != kBorderTexel) {
    const uint32_t* row0 = texels + size_t(js[0]) * width;
    const uint32_t* row1 = texels + size_t(js[1]) * width;
    const uint32_t t[4] = {row0[is[0]], row0[is[1]], row1[is[0]], row1[is[1]]};
    return filter::bilinearRgba8(t, a, b);  // the SIMD version where there is one
  }
  int q[4][4];
  for (int k = 0; k < 4; ++k) {
    const int i = is[k & 1], j = js[k >> 1];
    const bool outside = i == kBorderTexel || j == kBorderTexel;
    const uint32_t texel = outside ? 0 : texels[size_t(j) * width + size_t(i)];
    for (int c = 0; c < 4; ++c)
      q[k][c] = outside ? filter::borderQ15(border[c]) : int((texel >> (8 * c)) & 0xffu) << 7;
  }
  return filter::bilinearQ15(q, a, b);
}

// The 2D case of filterLevel, unrolled: the wrap of each axis computed once for both taps.
template <class D>
vec4 filterLevel2D(const Texture& tex, const TextureLevel& l, const SamplerState& s, const D& decode, vec2 st,
                   int layer, bool linear, ivec2 offset) {
  const float u = st.x * float(l.width) + float(offset.x), v = st.y * float(l.height) + float(offset.y);
  const size_t layerBase = size_t(layer) * size_t(l.height) * size_t(l.width);
  if (!linear) {
    const int i = wrapTexel(s.wrapS, floorToInt(u), l.width), j = wrapTexel(s.wrapT, floorToInt(v), l.height);
    if (i == kBorderTexel || j == kBorderTexel) return borderColor(tex, s);
    return decode(l, layerBase + size_t(j) * size_t(l.width) + size_t(i));
  }
  const float x = u - 0.5f, y = v - 0.5f;
  const int i0 = floorToInt(x), j0 = floorToInt(y);
  const float a = fracOf(x, i0), b = fracOf(y, j0);
  const int is[2] = {wrapTexel(s.wrapS, i0, l.width), wrapTexel(s.wrapS, i0 + 1, l.width)};
  const int js[2] = {wrapTexel(s.wrapT, j0, l.height), wrapTexel(s.wrapT, j0 + 1, l.height)};
  if constexpr (std::is_same_v<D, Unorm8>)  // the Q15 filter (filter_rgba8.hpp)
    return linearUnorm8(l.texels.data() + layerBase, size_t(l.width), is, js, a, b, s.borderColor);
  auto at = [&](int i, int j) {
    if (i == kBorderTexel || j == kBorderTexel) return borderColor(tex, s);
    return decode(l, layerBase + size_t(j) * size_t(l.width) + size_t(i));
  };
  return (1 - a) * (1 - b) * at(is[0], js[0]) + a * (1 - b) * at(is[1], js[0]) + (1 - a) * b * at(is[0], js[1]) +
         a * b * at(is[1], js[1]);
}

// --- one level of a cube map ---------------------------------------------------------------
template <class D>
vec4 cubeTexel(const TextureLevel& l, const SamplerState& s, const D& decode, int face, int i, int j) {
  const int n = l.width;
  if (i >= 0 && i < n && j >= 0 && j < n) return decode(l, l.index(i, j, face));
  if (!s.cubeMapSeamless) {  // each face alone, with the wrap modes (ARB_seamless_cube_map off)
    i = wrapTexel(s.wrapS, i, n);
    j = wrapTexel(s.wrapT, j, n);
    if (i == kBorderTexel || j == kBorderTexel) return clamp(s.borderColor, vec4(0), vec4(1));
    return decode(l, l.index(i, j, face));
  }
  // Seamless: the texel centre beyond the edge, on the neighbouring face.
  const cube::FaceCoord fc =
      cube::project(cube::direction(face, (float(i) + 0.5f) / float(n), (float(j) + 0.5f) / float(n)));
  const int x = std::clamp(int(std::floor(fc.s * float(n))), 0, n - 1);
  const int y = std::clamp(int(std::floor(fc.t * float(n))), 0, n - 1);
  return decode(l, l.index(x, y, fc.face));
}

template <class D>
vec4 filterCubeLevel(const TextureLevel& l, const SamplerState& s, const D& decode, const cube::FaceCoord& fc,
                     bool linear) {
  const int n = l.width;
  const float u = fc.s * float(n), v = fc.t * float(n);
  if (!linear) return cubeTexel(l, s, decode, fc.face, floorToInt(u), floorToInt(v));
  const float x = u - 0.5f, y = v - 0.5f;
  const int i0 = floorToInt(x), j0 = floorToInt(y);
  const float a = fracOf(x, i0), b = fracOf(y, j0);
  if constexpr (std::is_same_v<D, Unorm8>) {  // inside the face: the SIMD kernel, same sum
    if (i0 >= 0 && j0 >= 0 && i0 + 1 < n && j0 + 1 < n) {
      const uint32_t* row0 = l.texels.data() + l.index(i0, j0, fc.face);
      const uint32_t texels[4] = {row0[0], row0[1], row0[n], row0[n + 1]};
      return filter::bilinearRgba8(texels, a, b);
    }
  }
  vec4 t[4];
  bool corner[4];
  int corners = 0;
  for (int k = 0; k < 4; ++k) {
    const int i = i0 + (k & 1), j = j0 + (k >> 1);
    corner[k] = s.cubeMapSeamless && (i < 0 || i >= n) && (j < 0 || j >= n);
    corners += corner[k];
    if (!corner[k]) t[k] = cubeTexel(l, s, decode, fc.face, i, j);
  }
  if (corners == 1)  // the corner texel: the average of the three that exist
    for (int k = 0; k < 4; ++k)
      if (corner[k]) t[k] = (t[(k + 1) % 4] + t[(k + 2) % 4] + t[(k + 3) % 4]) * (1.0f / 3.0f);
  return (1 - a) * (1 - b) * t[0] + a * (1 - b) * t[1] + (1 - a) * b * t[2] + a * b * t[3];
}

// --- mipmap selection (§8.14.3) ------------------------------------------------------------
bool linearWithin(MinFilter f) {
  return f == MinFilter::Linear || f == MinFilter::LinearMipmapNearest || f == MinFilter::LinearMipmapLinear ||
         f == MinFilter::EWA;
}

// Which levels a lookup at lambda (biases included) reads, and how it weighs them.
struct MipChoice {
  int level = 0;        // the level read first
  int next = -1;        // the level blended in (eq. 8.13), or -1
  float weight = 0.0f;  // next's weight, frac(lambda)
  bool linear = false;  // GL_LINEAR within the level(s)
};

// The levels and filter at lambda, NaN taken as 0 and clamped already (chooseMip).
[[gnu::always_inline]] inline MipChoice mipAt(const Texture& tex, const SamplerState& s, float lambda) {
  const int base = tex.baseLevel(), last = tex.lastLevel();
  if (lambda <= 0.0f) return {base, -1, 0.0f, s.magFilter == MagFilter::Linear};
  const bool linear = linearWithin(s.minFilter);
  switch (s.minFilter) {
    case MinFilter::Nearest:
    case MinFilter::Linear: return {base, -1, 0.0f, linear};
    case MinFilter::NearestMipmapNearest:
    case MinFilter::LinearMipmapNearest: {
      // eq. 8.12: d = base for lambda <= 1/2, else base + ceil(lambda + 1/2) - 1, at most q.
      if (lambda <= 0.5f) return {base, -1, 0.0f, linear};
      const float x = lambda + 0.5f;
      if (!(x < float(last - base + 1))) return {last, -1, 0.0f, linear};  // ceil(x) - 1 >= q - base
      const int whole = int(x);  // 1 <= x < q - base + 1: truncation is floor, without a libm call
      return {base + (float(whole) == x ? whole - 1 : whole), -1, 0.0f, linear};  // ceil(x) - 1
    }
    default: {
      // eq. 8.13: blend levels floor(lambda) and floor(lambda) + 1 by frac(lambda).
      const float top = float(last - base);
      if (lambda >= top) return {last, -1, 0.0f, linear};
      const int whole = int(lambda);  // 0 < lambda < top: truncation is floor, without a libm call
      const int d1 = base + whole;
      const float f = lambda - float(whole);
      if (f == 0.0f) return {d1, -1, 0.0f, linear};
      return {d1, d1 + 1, f, linear};
    }
  }
}

// Whether every lambda gives one level choice (§8.14.1): the min filter reads no mipmap and
// filters within the level as the mag filter does, so that the quad's lambda need not be
// computed; mipAt then gives baseChoice for any lambda, NaN included.
[[gnu::always_inline]] inline bool lambdaFree(const SamplerState& s) {
  return !usesMipmaps(s.minFilter) && linearWithin(s.minFilter) == (s.magFilter == MagFilter::Linear);
}
[[gnu::always_inline]] inline MipChoice baseChoice(const Texture& tex, const SamplerState& s) {
  return {tex.baseLevel(), -1, 0.0f, s.magFilter == MagFilter::Linear};
}

[[gnu::always_inline]] inline MipChoice chooseMip(const Texture& tex, const SamplerState& s, float lambda) {
  if (std::isnan(lambda)) lambda = 0.0f;
  return mipAt(tex, s, std::clamp(lambda, s.minLod, s.maxLod));
}

// fn(level, linear) samples one level.
template <class LevelFn>
vec4 sampleChosen(const MipChoice& m, LevelFn&& fn) {
  const vec4 t1 = fn(m.level, m.linear);
  if (m.next < 0) return t1;
  return (1.0f - m.weight) * t1 + m.weight * fn(m.next, m.linear);
}

template <class LevelFn>
vec4 sampleMipmapped(const Texture& tex, const SamplerState& s, float lambda, LevelFn&& fn) {
  return sampleChosen(chooseMip(tex, s, lambda), fn);
}

// log2(rho) from rho^2 (-inf at 0), as the sampler's LodLog2 says.
[[gnu::always_inline]] inline float log2Rho(const SamplerState& s, float rho2) {
  if (s.lodLog2 == LodLog2::Exact || !(rho2 > 0.0f) || !std::isfinite(rho2)) return 0.5f * std::log2(rho2);
  // rho2 = (1 + f) 2^E with f the mantissa bits: fastlog2 = E + f (frexp's e - 1 and 2m - 1).
  const uint32_t bits = std::bit_cast<uint32_t>(rho2);
  const int biased = int(bits >> 23);
  if (biased == 0) {  // subnormal
    int e = 0;
    const float m = std::frexp(rho2, &e);  // rho2 = m * 2^e, 1/2 <= m < 1
    return 0.5f * (float(e - 1) + (2.0f * m - 1.0f));
  }
  const float f = std::bit_cast<float>((bits & 0x7fffffu) | 0x3f800000u) - 1.0f;
  return 0.5f * (float(biased - 127) + f);
}

// --- EWA on one level (Heckbert's elliptical Gaussian) --------------------------------------
template <class D>
vec4 ewaLevel(const Texture& tex, const TextureLevel& l, const SamplerState& s, const D& decode, vec2 st, vec2 a,
              vec2 b, int layer) {
  const vec2 size(float(l.width), float(l.height));
  const vec2 p = st * size - 0.5f;
  a *= size;
  b *= size;
  // The implicit ellipse A x^2 + B x y + C y^2 = F through the footprint's axes a, b,
  // widened by one texel so that it never falls between texels.
  float A = a.y * a.y + b.y * b.y + 1.0f;
  float B = -2.0f * (a.x * a.y + b.x * b.y);
  float C = a.x * a.x + b.x * b.x + 1.0f;
  const float F = A * C - 0.25f * B * B;
  A /= F;
  B /= F;
  C /= F;
  const float det = 4.0f * A * C - B * B;  // > 0 for an ellipse
  const float du = 2.0f * std::sqrt(C / det), dv = 2.0f * std::sqrt(A / det);
  const int u0 = floorToInt(p.x - du) + 1, u1 = floorToInt(p.x + du), v0 = floorToInt(p.y - dv) + 1,
            v1 = floorToInt(p.y + dv);
  constexpr float kAlpha = 2.0f;
  const float edge = std::exp(-kAlpha);
  vec4 sum(0);
  float weights = 0.0f;
  for (int y = v0; y <= v1; ++y) {
    const float ty = float(y) - p.y;
    for (int x = u0; x <= u1; ++x) {
      const float tx = float(x) - p.x;
      const float r2 = A * tx * tx + B * tx * ty + C * ty * ty;
      if (r2 >= 1.0f) continue;
      const float w = std::exp(-kAlpha * r2) - edge;  // Gaussian, zero at the ellipse's edge
      const int i = wrapTexel(s.wrapS, x, l.width), j = wrapTexel(s.wrapT, y, l.height);
      sum += w * (i == kBorderTexel || j == kBorderTexel ? borderColor(tex, s) : decode(l, l.index(i, j, layer)));
      weights += w;
    }
  }
  if (weights > 0.0f) return sum / weights;
  return filterLevel(tex, l, s, decode, vec3(st, 0), 2, layer, true, ivec3(0));  // a footprint between texels
}

// --- 2D and 2D-array lookups: isotropic, anisotropic, EWA -----------------------------------
// EXT_texture_filter_anisotropic: N probes along the major axis, at lambda = log2(Pmax / N).
// px2, py2: the squared lengths of the derivatives dPdx, dPdy scaled to the base level.
struct AnisotropicProbes {
  int probes;
  float lambda;
  vec2 axis;
  float offset(int i) const { return (float(i) + 1.0f) / float(probes + 1) - 0.5f; }  // along the axis
};
AnisotropicProbes anisotropicProbes(const SamplerState& s, float px2, float py2, vec2 dPdx, vec2 dPdy, float bias) {
  const float pmax = std::sqrt(std::max(px2, py2)), pmin = std::sqrt(std::min(px2, py2));
  const float n = std::min(std::ceil(pmin > 0.0f ? pmax / pmin : 1e30f), std::floor(std::min(s.maxAnisotropy, 16.0f)));
  const int probes = std::max(1, int(n));
  const float lambda = log2Rho(s, (pmax / float(probes)) * (pmax / float(probes))) + s.lodBias + bias;
  return {probes, lambda, px2 >= py2 ? dPdx : dPdy};
}

vec4 sample2D(const Texture& tex, const SamplerState& s, vec2 st, vec2 dPdx, vec2 dPdy, float bias, int layer,
              ivec2 offset, bool explicitLod, float lod) {
  if (!complete(tex, s)) return kIncomplete;
  return withDecoder(tex, [&](const auto& decode) {
    auto level = [&](vec2 at) {
      return [&, at](int lv, bool linear) {
        return filterLevel2D(tex, tex.level(lv), s, decode, at, layer, linear, offset);
      };
    };
    const vec2 size(float(tex.width(tex.baseLevel())), float(tex.height(tex.baseLevel())));
    if (explicitLod) return sampleMipmapped(tex, s, lod + s.lodBias, level(st));
    const vec2 dx = dPdx * size, dy = dPdy * size;
    const float px2 = dot(dx, dx), py2 = dot(dy, dy);
    const float lambdaIso = log2Rho(s, std::max(px2, py2)) + s.lodBias + bias;
    const bool minifying = std::clamp(lambdaIso, s.minLod, s.maxLod) > 0.0f;
    if (minifying && s.minFilter == MinFilter::EWA) {
      const float ratio = s.maxAnisotropy > 1.0f ? s.maxAnisotropy : 8.0f;
      vec2 major = px2 >= py2 ? dPdx : dPdy, minor = px2 >= py2 ? dPdy : dPdx;
      float majorLen = length(major), minorLen = length(minor);
      if (minorLen * ratio < majorLen && minorLen > 0.0f) {  // too eccentric: widen the minor axis
        minor *= majorLen / (minorLen * ratio);
        minorLen = majorLen / ratio;
      }
      if (!(minorLen > 0.0f)) minor = vec2(-major.y, major.x) / ratio, minorLen = majorLen / ratio;
      const float lambda = std::clamp(log2Rho(s, minorLen * minorLen * std::max(size.x, size.y) * std::max(size.x, size.y)) +
                                          s.lodBias + bias,
                                      std::max(0.0f, s.minLod), s.maxLod);
      const int base = tex.baseLevel(), last = tex.lastLevel();
      const float top = float(last - base);
      auto ewa = [&](int lv) { return ewaLevel(tex, tex.level(lv), s, decode, st + vec2(offset) / size, major, minor, layer); };
      if (lambda >= top) return ewa(last);
      const int d1 = base + int(std::floor(lambda));
      const float f = lambda - std::floor(lambda);
      return (1.0f - f) * ewa(d1) + f * ewa(d1 + 1);
    }
    if (minifying && s.maxAnisotropy > 1.0f && usesMipmaps(s.minFilter)) {
      const AnisotropicProbes a = anisotropicProbes(s, px2, py2, dPdx, dPdy, bias);
      vec4 sum(0);
      for (int i = 0; i < a.probes; ++i) sum += sampleMipmapped(tex, s, a.lambda, level(st + a.axis * a.offset(i)));
      return sum / float(a.probes);
    }
    return sampleMipmapped(tex, s, lambdaIso, level(st));
  });
}

// --- the four lanes of a quad at once ------------------------------------------------------
// One level of an RGBA8 texture, any wrap mode, for the lanes in `lanes`: exactly what
// filterLevel2D<Unorm8> gives each (layer 0, no offset), with the lanes' footprints filtered
// by one SIMD kernel.
// channels: those the format stores (bilinearQuad's shortcut for R8).
void filterQuadRgba8(const TextureLevel& l, const SamplerState& s, int channels, const vec2 c[4], unsigned lanes,
                     bool linear, vec4 out[4]) {
  const uint32_t* texels = l.texels.data();
  const size_t w = size_t(l.width);
  if (!linear) {
    for (int k = 0; k < 4; ++k) {
      if (!(lanes & (1u << k))) continue;
      const int i = wrapTexel(s.wrapS, floorToInt(c[k].x * float(l.width)), l.width);
      const int j = wrapTexel(s.wrapT, floorToInt(c[k].y * float(l.height)), l.height);
      out[k] = i == kBorderTexel || j == kBorderTexel ? clamp(s.borderColor, vec4(0), vec4(1))
                                                      : filter::decodeRgba8(texels[size_t(j) * w + size_t(i)]);
    }
    return;
  }
  uint32_t t[16];
  float a[4], b[4];
  const filter::QuadWrap wrap =
      filter::quadWrap(s.wrapS, s.wrapT, filter::isPow2(l.width) && filter::isPow2(l.height), s.borderColor);
  if (filter::bilinearQuad(texels, l.width, l.height, channels, wrap, c, lanes, out)) return;
  if (s.wrapS == Wrap::ClampToBorder || s.wrapT == Wrap::ClampToBorder) {  // filterLevel2D's footprints
    for (int k = 0; k < 4; ++k) {
      if (!(lanes & (1u << k))) continue;
      const float x = c[k].x * float(l.width) - 0.5f, y = c[k].y * float(l.height) - 0.5f;
      const int i0 = floorToInt(x), j0 = floorToInt(y);
      const int is[2] = {wrapTexel(s.wrapS, i0, l.width), wrapTexel(s.wrapS, i0 + 1, l.width)};
      const int js[2] = {wrapTexel(s.wrapT, j0, l.height), wrapTexel(s.wrapT, j0 + 1, l.height)};
      out[k] = linearUnorm8(texels, w, is, js, fracOf(x, i0), fracOf(y, j0), s.borderColor);
    }
    return;
  }
  // GL_REPEAT on sides that are powers of two is a mask (wrapTexel's own shortcut), taken
  // here without the switch for coordinates well inside int's range.
  const bool repeatPow2 = wrap.repeatPow2;
  const unsigned maskX = unsigned(l.width - 1), maskY = unsigned(l.height - 1);
  for (int k = 0; k < 4; ++k) {
    if (!(lanes & (1u << k))) continue;
    const float x = c[k].x * float(l.width) - 0.5f, y = c[k].y * float(l.height) - 0.5f;
    constexpr float kRange = 1073741824.0f;  // floorToInt's own range
    if (repeatPow2 && std::abs(x) < kRange && std::abs(y) < kRange) {
      const int ix = int(x), iy = int(y);  // floorToInt, within its range
      const int i0 = ix - (x < float(ix)), j0 = iy - (y < float(iy));
      a[k] = fracOf(x, i0);
      b[k] = fracOf(y, j0);
      const size_t i[2] = {unsigned(i0) & maskX, unsigned(i0 + 1) & maskX};
      const uint32_t* row0 = texels + size_t(unsigned(j0) & maskY) * w;
      const uint32_t* row1 = texels + size_t(unsigned(j0 + 1) & maskY) * w;
      t[4 * k + 0] = row0[i[0]];
      t[4 * k + 1] = row0[i[1]];
      t[4 * k + 2] = row1[i[0]];
      t[4 * k + 3] = row1[i[1]];
      continue;
    }
    const int i0 = floorToInt(x), j0 = floorToInt(y);
    a[k] = fracOf(x, i0);
    b[k] = fracOf(y, j0);
    const size_t i[2] = {size_t(wrapTexel(s.wrapS, i0, l.width)), size_t(wrapTexel(s.wrapS, i0 + 1, l.width))};
    const uint32_t* row0 = texels + size_t(wrapTexel(s.wrapT, j0, l.height)) * w;
    const uint32_t* row1 = texels + size_t(wrapTexel(s.wrapT, j0 + 1, l.height)) * w;
    t[4 * k + 0] = row0[i[0]];
    t[4 * k + 1] = row0[i[1]];
    t[4 * k + 2] = row1[i[0]];
    t[4 * k + 3] = row1[i[1]];
  }
  filter::bilinearQuadRgba8(t, a, b, lanes, out);
}

// GL_NEAREST within two levels blended (eq. 8.13: GL_NEAREST_MIPMAP_LINEAR; m[q].next >= 0,
// !m[q].linear) for `count` quads (1 or 2) of an RGBA8 texture: each quad's texels on both of
// its levels as two quads of one filter::nearestQuadBatch, then sampleChosen's blend, exactly
// what sampleChosenQuadRgba8 gives. Returns false (nothing written) where the kernel does not
// take them.
bool nearestBlendedQuads(const Texture& tex, const SamplerState& s, const MipChoice* m, const vec2* c, int count,
                         unsigned lanes, vec4* out) {
  filter::LevelRgba8 levels[4];
  vec2 at[16];
  unsigned batchLanes = 0;
  bool pow2 = true;
  for (int q = 0; q < count; ++q)
    for (int slot = 0; slot < 2; ++slot) {
      const TextureLevel& l = tex.level(slot == 0 ? m[q].level : m[q].next);
      levels[2 * q + slot] = {l.texels.data(), l.width, l.height};
      pow2 = pow2 && filter::isPow2(l.width) && filter::isPow2(l.height);
      std::memcpy(at + 8 * q + 4 * slot, c + 4 * q, 4 * sizeof(vec2));
      batchLanes |= ((lanes >> (4 * q)) & 0xfu) << (8 * q + 4 * slot);
    }
  vec4 texels[16];
  if (!filter::nearestQuadBatch(levels, filter::quadWrap(s.wrapS, s.wrapT, pow2, s.borderColor), at, 2 * count,
                                batchLanes, texels))
    return false;
  for (int q = 0; q < count; ++q)
    for (int k = 0; k < 4; ++k)
      if (lanes & (1u << (4 * q + k)))
        out[4 * q + k] = (1.0f - m[q].weight) * texels[8 * q + k] + m[q].weight * texels[8 * q + 4 + k];
  return true;
}

// The first level from which a quad's lookup is one value (Texture::uniformFrom), or past the
// last where none is or a wrap mode may bring in the border colour (GL_CLAMP_TO_BORDER).
[[gnu::always_inline]] inline int uniformLevels(const Texture& tex, const SamplerState& s) {
  const bool border = s.wrapS == Wrap::ClampToBorder || s.wrapT == Wrap::ClampToBorder;
  return border ? 1 << 30 : tex.uniformFrom();
}
// A quad's lookup on levels from uniformLevels on, blended or not by eq. 8.13 with `weight`:
// GL_NEAREST reads the one value, eq. 8.11's weights sum to one and the kernels' Q15 lerps of
// equal values are exact, so each level gives the texel's value wherever the coordinates fall;
// eq. 8.13 blends it with itself in float as the kernels do, for the same bits.
[[gnu::always_inline]] inline void sampleUniformLevels(const Texture& tex, bool blended, float weight,
                                                       unsigned lanes, vec4 out[4]) {
#if defined(__SSE2__)
  // decodeRgba8 and the blend on one register, the same operations (a vec4 returned by a call
  // comes back in two halves, joined through memory: a load that waited for two stores).
  const __m128i zero = _mm_setzero_si128();
  const __m128i bytes = _mm_cvtsi32_si128(int(tex.uniformTexel()));
  const __m128 v = _mm_mul_ps(_mm_cvtepi32_ps(_mm_unpacklo_epi16(_mm_unpacklo_epi8(bytes, zero), zero)),
                              _mm_set1_ps(1.0f / 255.0f));
  const __m128 value =
      blended ? _mm_add_ps(_mm_mul_ps(_mm_set1_ps(1.0f - weight), v), _mm_mul_ps(_mm_set1_ps(weight), v)) : v;
  for (unsigned running = lanes; running; running &= running - 1)
    _mm_storeu_ps(&out[std::countr_zero(running)].x, value);
#else
  const vec4 v = filter::decodeRgba8(tex.uniformTexel());
  const vec4 value = blended ? (1.0f - weight) * v + weight * v : v;
  for (unsigned running = lanes; running; running &= running - 1) out[std::countr_zero(running)] = value;
#endif
}

// sampleChosen for the lanes of a quad on an RGBA8 texture: both levels' footprints in one
// kernel where it can, else each level's four at a time, blended as sampleChosen blends.
void sampleChosenQuadRgba8(const Texture& tex, const SamplerState& s, const MipChoice& m, const vec2 c[4],
                           unsigned lanes, vec4 out[4]) {
  if (m.level >= uniformLevels(tex, s)) return sampleUniformLevels(tex, m.next >= 0, m.weight, lanes, out);
  const TextureLevel& lower = tex.level(m.level);
  if (m.next >= 0 && m.linear) {
    const TextureLevel& upper = tex.level(m.next);
    const bool pow2 = filter::isPow2(lower.width) && filter::isPow2(lower.height) && filter::isPow2(upper.width) &&
                      filter::isPow2(upper.height);
    if (filter::trilinearQuad({lower.texels.data(), lower.width, lower.height},
                              {upper.texels.data(), upper.width, upper.height},
                              filter::quadWrap(s.wrapS, s.wrapT, pow2, s.borderColor), m.weight, c, lanes, out))
      return;
  } else if (m.next >= 0 && nearestBlendedQuads(tex, s, &m, c, 1, lanes, out)) {
    return;
  }
  filterQuadRgba8(lower, s, tex.channels(), c, lanes, m.linear, out);
  if (m.next < 0) return;
  vec4 next[4];
  filterQuadRgba8(tex.level(m.next), s, tex.channels(), c, lanes, m.linear, next);
  for (int k = 0; k < 4; ++k)
    if (lanes & (1u << k)) out[k] = (1.0f - m.weight) * out[k] + m.weight * next[k];
}

// The common case of sampleQuad2D, decided with a handful of compares: an RGBA8 texture,
// complete, sampled with GL_LINEAR_MIPMAP_LINEAR and GL_LINEAR, in any wrap modes, without
// anisotropy.
[[gnu::always_inline]] inline bool commonTrilinear(const Texture& tex, const SamplerState& s) {
  return s.minFilter == MinFilter::LinearMipmapLinear && s.magFilter == MagFilter::Linear &&
         !(s.maxAnisotropy > 1.0f) && tex.mipmapComplete() && !tex.isFloat() && !tex.isSrgb();
}

// The levels a quad reads in the common case: GL_LINEAR on `level` alone, or eq. 8.13's
// blend of `level` and level + 1 by `weight` (blended). The very operations of the general
// path below (lambda as log2Rho, chooseMip's clamps and eq. 8.13's split), without its
// per-quad questions.
struct QuadLevels {
  int level;
  float weight;
  bool blended;
  // The level that rho^2's exponent alone gives, base + (e >> 1) for rho^2 = m 2^e (-1 where
  // quadLambdas made none): floor(lambda) where there is no bias and no clamp, and lambda
  // blends two levels (0.5 (e + m - 1) with 1 <= m < 2 lies in [e >> 1, (e >> 1) + 1)). Made
  // by three integer operations on rho^2's bits rather than lambda's dozen float operations
  // and the level's tests, it lets the level's texels be loaded while lambda is still being
  // made; the kernels take it only where it equals `level` (levelsGuessed), so the result is
  // the same.
  int guess = -1;
};
// Whether both quads of a pair blend two levels and each guessed its level right.
[[gnu::always_inline]] inline bool levelsGuessed(const QuadLevels& a, const QuadLevels& b) {
  return a.blended && b.blended && a.guess == a.level && b.guess == b.level;
}
// The guessed level to index with where levelsGuessed holds, taken before that test: through
// an empty volatile asm (which the compiler must run where it stands, and whose result it
// cannot see through), so that knowing guess == level after the test, it cannot index with
// `level` instead and so wait for lambda after all.
[[gnu::always_inline]] inline int guessedLevel(const QuadLevels& m) {
  int level = m.guess;
#if defined(__GNUC__)
  asm volatile("" : "+r"(level));
#endif
  return level;
}
// The levels at lambda, clamped already (chooseMip's split, eq. 8.13).
[[gnu::always_inline]] inline QuadLevels levelsAt(const Texture& tex, float lambda) {
  const int base = tex.baseLevel(), last = tex.lastLevel();
  if (!(lambda > 0.0f)) return {base, 0.0f, false};  // the magnification filter, GL_LINEAR on the base level
  if (lambda >= float(last - base)) return {last, 0.0f, false};
  // 0 < lambda < 2^31: truncation is floor (no libm call; chooseMip's std::floor gives the same).
  const int whole = int(lambda);
  const float f = lambda - float(whole);
  return {base + whole, f, f != 0.0f};
}

// A quad's lambda (eq. 8.7, with the biases), NaN taken as 0 and clamped as chooseMip does.
[[gnu::always_inline]] inline float quadLambda(const Texture& tex, const SamplerState& s, const vec2 c[4],
                                               float bias) {
  const TextureLevel& b = tex.levelInUse(tex.baseLevel());
  const vec2 size(float(b.width), float(b.height));
  const vec2 dx = (c[1] - c[0]) * size, dy = (c[0] - c[2]) * size;
  float lambda = log2Rho(s, std::max(dot(dx, dx), dot(dy, dy))) + s.lodBias + bias;
  if (std::isnan(lambda)) lambda = 0.0f;  // chooseMip
  return std::clamp(lambda, s.minLod, s.maxLod);
}
[[gnu::always_inline]] inline QuadLevels quadLevels(const Texture& tex, const SamplerState& s, const vec2 c[4],
                                                    float bias) {
  return levelsAt(tex, quadLambda(tex, s, c, bias));
}

#if defined(__SSE2__)
// quadLambdas' dot(dx, dx), dot(dy, dy) of quads q and r (c[4q ..] and c[4r ..]), the
// derivatives dPdx = c1 - c0 and dPdy = c0 - c2 scaled by the base level's size: lanes dx, dy
// of quad q, then of quad r.
[[gnu::always_inline]] inline __m128 quadLengths2(const vec2* c, int q, int r, __m128 width, __m128 height) {
  // One coordinate to a load: the shader has just stored them one by one, and a load that
  // spans two stores waits for both to reach the cache rather than taking their data.
  auto load2 = [c](int k) { return _mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(&c[k].x))); };
  const __m128 qa = _mm_movelh_ps(load2(4 * q), load2(4 * q + 1));
  const __m128 qb = _mm_movelh_ps(load2(4 * q + 2), load2(4 * q + 3));
  const __m128 ra = _mm_movelh_ps(load2(4 * r), load2(4 * r + 1));
  const __m128 rb = _mm_movelh_ps(load2(4 * r + 2), load2(4 * r + 3));
  const __m128 c02q = _mm_shuffle_ps(qa, qb, _MM_SHUFFLE(1, 0, 1, 0));  // c0 c2 of quad q
  const __m128 c02r = _mm_shuffle_ps(ra, rb, _MM_SHUFFLE(1, 0, 1, 0));  // of quad r
  const __m128 x = _mm_mul_ps(_mm_sub_ps(_mm_shuffle_ps(qa, ra, _MM_SHUFFLE(0, 2, 0, 2)),
                                         _mm_shuffle_ps(c02q, c02r, _MM_SHUFFLE(2, 0, 2, 0))),
                              width);
  const __m128 y = _mm_mul_ps(_mm_sub_ps(_mm_shuffle_ps(qa, ra, _MM_SHUFFLE(1, 3, 1, 3)),
                                         _mm_shuffle_ps(c02q, c02r, _MM_SHUFFLE(3, 1, 3, 1))),
                              height);
  return _mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y));
}
#endif

#if defined(__SSE2__)
// quadLambda's lambda on four lanes, rho^2's bits in each (a positive normal float, m 2^e):
// log2Rho's fastlog2 0.5 (e + m - 1), the biases, NaN as 0 and std::clamp
// (std::min(std::max(v, lo), hi)), operation for operation.
[[gnu::always_inline]] inline __m128 lambdasOf(__m128i bits, const SamplerState& s, float bias) {
  const __m128 f = _mm_sub_ps(
      _mm_castsi128_ps(_mm_or_si128(_mm_and_si128(bits, _mm_set1_epi32(0x7fffff)), _mm_set1_epi32(0x3f800000))),
      _mm_set1_ps(1.0f));
  const __m128 e = _mm_cvtepi32_ps(_mm_sub_epi32(_mm_srli_epi32(bits, 23), _mm_set1_epi32(127)));
  __m128 lambda = _mm_mul_ps(_mm_set1_ps(0.5f), _mm_add_ps(e, f));
  lambda = _mm_add_ps(_mm_add_ps(lambda, _mm_set1_ps(s.lodBias)), _mm_set1_ps(bias));
  lambda = _mm_andnot_ps(_mm_cmpunord_ps(lambda, lambda), lambda);  // NaN -> 0
  return _mm_min_ps(_mm_set1_ps(s.maxLod), _mm_max_ps(_mm_set1_ps(s.minLod), lambda));
}
// The four rho^2's bits that are positive normal floats (lambdasOf's domain).
[[gnu::always_inline]] inline __m128i normalBits(__m128i bits) {
  return _mm_and_si128(_mm_cmpgt_epi32(bits, _mm_set1_epi32(0x007fffff)),
                       _mm_cmplt_epi32(bits, _mm_set1_epi32(0x7f800000)));
}

// quadLambda's rho^2 = std::max(dot(dx, dx), dot(dy, dy)) of Count quads (2 to 4), quad q's in
// lane q (dy > dx ? dy : dx), the derivatives scaled by the base level's size.
template <int Count>
[[gnu::always_inline]] inline __m128 quadRho2s(const Texture& tex, const vec2* c) {
  const TextureLevel& b = tex.levelInUse(tex.baseLevel());
  const __m128 width = _mm_set1_ps(float(b.width)), height = _mm_set1_ps(float(b.height));
  const __m128 l01 = quadLengths2(c, 0, 1, width, height);
  const __m128 l23 = Count == 2 ? l01 : quadLengths2(c, 2, Count == 4 ? 3 : 2, width, height);
  return _mm_max_ps(_mm_shuffle_ps(l01, l23, _MM_SHUFFLE(3, 1, 3, 1)),
                    _mm_shuffle_ps(l01, l23, _MM_SHUFFLE(2, 0, 2, 0)));
}
#endif

// quadLambda of Count quads (2 to 4; quad q's coordinates c[4q .. 4q + 3]), computed side by
// side on SSE lanes, operation for operation as quadLambda computes each (the same bits): the
// derivatives' x in one register and y in another, two quads to a register, rho^2 as std::max
// picks it, log2Rho's fastlog2, the bias, the NaN and std::clamp (std::min(std::max(v, lo),
// hi)). Where a rho^2 is not a positive normal float, or the sampler asks for the exact log2,
// quadLambda. Each quad's lambda goes to sink(q, lambda, guess) as it is made (through an
// array, the pair's levels were measured 2 % slower on plane), with QuadLevels::guess's level
// where Guess is set (-1 where not, or from quadLambda).
template <int Count, bool Guess, class Sink>
[[gnu::always_inline]] inline void quadLambdas(const Texture& tex, const SamplerState& s, const vec2* c, float bias,
                                               Sink&& sink) {
  static_assert(Count >= 2 && Count <= 4);
#if defined(__SSE2__)
  if (s.lodLog2 != LodLog2::Exact) {
    const __m128 rho2 = quadRho2s<Count>(tex, c);
    const __m128i bits = _mm_castps_si128(rho2);
    const __m128i normal = normalBits(bits);
    constexpr int kAll = (1 << Count) - 1;
    if ((_mm_movemask_ps(_mm_castsi128_ps(normal)) & kAll) == kAll) {
      alignas(16) float l[4];
      _mm_store_ps(l, lambdasOf(bits, s, bias));
      if constexpr (Guess) {
        // QuadLevels::guess: base + (e >> 1), e the exponent's arithmetic shift (floor(e / 2)).
        const __m128i guess = _mm_add_epi32(
            _mm_srai_epi32(_mm_sub_epi32(_mm_srli_epi32(bits, 23), _mm_set1_epi32(127)), 1),
            _mm_set1_epi32(tex.baseLevel()));
        alignas(16) int g[4];
        _mm_store_si128(reinterpret_cast<__m128i*>(g), guess);
        for (int q = 0; q < Count; ++q) sink(q, l[q], g[q]);
      } else {
        for (int q = 0; q < Count; ++q) sink(q, l[q], -1);
      }
      return;
    }
  }
#endif
  for (int q = 0; q < Count; ++q) sink(q, quadLambda(tex, s, c + 4 * q, bias), -1);
}
// quadLevels of Count quads, their lambdas side by side (quadLambdas).
template <int Count, bool Guess = true>
[[gnu::always_inline]] inline void quadLevelsBatch(const Texture& tex, const SamplerState& s, const vec2* c,
                                                   float bias, QuadLevels m[Count]) {
  quadLambdas<Count, Guess>(tex, s, c, bias, [&](int q, float lambda, int guess) {
    m[q] = levelsAt(tex, lambda);
    m[q].guess = guess;
  });
}

// sampleQuad2D in the common case (commonTrilinear) at the levels m: both levels' footprints
// in one kernel, or one level's. Returns false, having written nothing, where the kernels
// cannot take a coordinate.
[[gnu::always_inline]] inline bool sampleQuadLevels(const Texture& tex, const SamplerState& s, const QuadLevels& m,
                                                    const vec2 c[4], unsigned lanes, vec4 out[4]) {
  if (m.level >= uniformLevels(tex, s)) {
    sampleUniformLevels(tex, m.blended, m.weight, lanes, out);
    return true;
  }
  const filter::QuadWrap wrap = filter::quadWrap(s.wrapS, s.wrapT, tex.pow2Levels(), s.borderColor);
  const TextureLevel& lower = tex.levelInUse(m.level);
  if (m.blended) {  // eq. 8.13: both levels' footprints in one kernel
    const TextureLevel& upper = tex.levelInUse(m.level + 1);
    return filter::trilinearQuad({lower.texels.data(), lower.width, lower.height},
                                 {upper.texels.data(), upper.width, upper.height}, wrap, m.weight, c, lanes,
                                 out);  // false: a coordinate beyond the kernel's range
  }
  // GL_LINEAR on one level: filterQuadRgba8's kernel
  if (!filter::bilinearQuad(lower.texels.data(), lower.width, lower.height, tex.channels(), wrap, c, lanes, out))
    filterQuadRgba8(lower, s, tex.channels(), c, lanes, true, out);
  return true;
}

// The common case of sampleQuad2D: returns false, having written nothing, for any other
// texture or sampler, or where the kernels cannot take a coordinate.
[[gnu::always_inline]] inline bool sampleQuadTrilinear(const Texture& tex, const SamplerState& s, const vec2 c[4],
                                                       float bias, unsigned lanes, vec4 out[4]) {
  if (!commonTrilinear(tex, s)) return false;
  return sampleQuadLevels(tex, s, quadLevels(tex, s, c, bias), c, lanes, out);
}

// sampleChosen for the lanes of a quad on any 2D texture: an RGBA8 one's (rgba8) by
// sampleChosenQuadRgba8, another's lane by lane.
void sampleChosenQuad(const Texture& tex, const SamplerState& s, bool rgba8, const MipChoice& m, const vec2 c[4],
                      unsigned lanes, vec4 out[4]) {
  if (rgba8) return sampleChosenQuadRgba8(tex, s, m, c, lanes, out);
  withDecoder(tex, [&](const auto& decode) {
    for (int k = 0; k < 4; ++k)
      if (lanes & (1u << k))
        out[k] = sampleChosen(m, [&](int lv, bool linear) {
          return filterLevel2D(tex, tex.level(lv), s, decode, c[k], 0, linear, ivec2(0));
        });
  });
}

// The lanes of a quad: the isotropic lookups share lambda and the levels. Every case but
// sampleQuadTrilinear's, out of line so that the common case's caller stays small.
[[gnu::noinline]] void sampleQuad2DGeneral(const Texture& tex, const SamplerState& s, const vec2 c[4], float bias,
                                           unsigned lanes, vec4 out[4]) {
  const vec2 dPdx = c[1] - c[0], dPdy = c[0] - c[2];
  if (!complete(tex, s)) {
    for (int k = 0; k < 4; ++k) out[k] = kIncomplete;
    return;
  }
  const bool rgba8 = !tex.isFloat() && !tex.isSrgb();
  if (lambdaFree(s)) return sampleChosenQuad(tex, s, rgba8, baseChoice(tex, s), c, lanes, out);
  // As sample2D: lambda from the quad's derivatives.
  const TextureLevel& base = tex.level(tex.baseLevel());
  const vec2 size(float(base.width), float(base.height));
  const vec2 dx = dPdx * size, dy = dPdy * size;
  const float px2 = dot(dx, dx), py2 = dot(dy, dy);
  const float lambdaIso = log2Rho(s, std::max(px2, py2)) + s.lodBias + bias;
  const bool minifying = std::clamp(lambdaIso, s.minLod, s.maxLod) > 0.0f;
  const bool anisotropic = minifying && s.minFilter != MinFilter::EWA && s.maxAnisotropy > 1.0f && usesMipmaps(s.minFilter);
  if (anisotropic && rgba8) {
    // sample2D's probes: the lanes share the derivatives, so the probes' count, lambda and
    // axis, and each probe is a quad lookup; summed and divided as sample2D does.
    const AnisotropicProbes a = anisotropicProbes(s, px2, py2, dPdx, dPdy, bias);
    const MipChoice m = chooseMip(tex, s, a.lambda);
    vec4 sum[4] = {vec4(0), vec4(0), vec4(0), vec4(0)};
    for (int i = 0; i < a.probes; ++i) {
      const vec2 shift = a.axis * a.offset(i);
      const vec2 at[4] = {c[0] + shift, c[1] + shift, c[2] + shift, c[3] + shift};
      vec4 probe[4];
      sampleChosenQuadRgba8(tex, s, m, at, lanes, probe);
      for (int k = 0; k < 4; ++k)
        if (lanes & (1u << k)) sum[k] += probe[k];
    }
    for (int k = 0; k < 4; ++k)
      if (lanes & (1u << k)) out[k] = sum[k] / float(a.probes);
    return;
  }
  if (minifying && (s.minFilter == MinFilter::EWA || anisotropic)) {
    for (int k = 0; k < 4; ++k)  // footprints of their own: lane by lane
      if (lanes & (1u << k)) out[k] = sample2D(tex, s, c[k], dPdx, dPdy, bias, 0, ivec2(0), false, 0.0f);
    return;
  }
  sampleChosenQuad(tex, s, rgba8, chooseMip(tex, s, lambdaIso), c, lanes, out);
}

void sampleQuad2D(const Texture& tex, const SamplerState& s, const vec2 c[4], float bias, unsigned lanes,
                  vec4 out[4]) {
  if (!sampleQuadTrilinear(tex, s, c, bias, lanes, out)) sampleQuad2DGeneral(tex, s, c, bias, lanes, out);
}

// What sampleQuad2DGeneral takes straight to sampleChosenQuadRgba8, beyond commonTrilinear: any
// min and mag filter but EWA, without anisotropy, lambda's clamps in order, on an 8-bit UNORM
// texture complete for the sampler.
[[gnu::always_inline]] inline bool commonIsotropic(const Texture& tex, const SamplerState& s) {
  return s.minFilter != MinFilter::EWA && !(s.maxAnisotropy > 1.0f) && s.minLod <= s.maxLod && !tex.isFloat() &&
         !tex.isSrgb() && complete(tex, s);
}

// Count quads (2 to 4) in the isotropic case (commonIsotropic), each exactly as
// sampleQuad2DGeneral: each quad's level choice (mipAt, its lambda from quadLambdas; the
// base level's without a lambda where lambdaFree). Where every quad reads one level alone
// with GL_NEAREST (each its own level), all in one kernel (filter::nearestQuadBatch); three or
// four quads with GL_LINEAR on one and the same level likewise (filter::bilinearQuadBatch), two
// with GL_LINEAR on a level each in filter::bilinearQuadPair (eight lanes: the batch of
// sixteen with eight idle was slower than two quad kernels); two quads that blend two levels
// with GL_NEAREST in one batch of four (nearestBlendedQuads); any other quad as
// sampleChosenQuadRgba8.
template <int Count>
[[gnu::noinline]] void sampleQuadsIsotropic(const Texture& tex, const SamplerState& s, const vec2* c, float bias,
                                            unsigned lanes, vec4* out) {
  MipChoice m[Count];
  if (lambdaFree(s)) {
    // The base level for every quad (baseChoice): straight to its kernel, without a level
    // choice per quad (plane with GL_LINEAR 3 % faster, with GL_NEAREST 2 %).
    const int base = tex.baseLevel();
    if (base < uniformLevels(tex, s)) {
      const TextureLevel& l = tex.levelInUse(base);
      const filter::QuadWrap wrap =
          filter::quadWrap(s.wrapS, s.wrapT, filter::isPow2(l.width) && filter::isPow2(l.height), s.borderColor);
      const filter::LevelRgba8 level{l.texels.data(), l.width, l.height};
      if (s.magFilter == MagFilter::Nearest) {
        filter::LevelRgba8 levels[Count];  // every quad on the base level
        for (int q = 0; q < Count; ++q) levels[q] = level;
        if (filter::nearestQuadBatch(levels, wrap, c, Count, lanes, out)) return;
      } else if (Count == 2 ? filter::bilinearQuadPair(&l, &l, wrap, c, lanes, out)
                            : filter::bilinearQuadBatch(level, wrap, c, Count, lanes, out)) {
        return;
      }
    }
    for (int q = 0; q < Count; ++q) m[q] = baseChoice(tex, s);
  } else {
    quadLambdas<Count, false>(tex, s, c, bias, [&](int q, float l, int) { m[q] = mipAt(tex, s, l); });
  }
  const int uniformFrom = uniformLevels(tex, s);
  bool anyUniform = false;
  for (int q = 0; q < Count; ++q) anyUniform = anyUniform || m[q].level >= uniformFrom;
  if (anyUniform) {  // quad by quad: those on levels of one value are not filtered
    for (int q = 0; q < Count; ++q) sampleChosenQuadRgba8(tex, s, m[q], c + 4 * q, (lanes >> (4 * q)) & 0xfu, out + 4 * q);
    return;
  }
  filter::LevelRgba8 levels[Count];
  bool single = true, sameLevel = true, pow2 = true;
  for (int q = 0; q < Count; ++q) {
    const TextureLevel& l = tex.level(m[q].level);
    levels[q] = {l.texels.data(), l.width, l.height};
    single = single && m[q].next < 0 && m[q].linear == m[0].linear;
    sameLevel = sameLevel && m[q].level == m[0].level;
    pow2 = pow2 && filter::isPow2(l.width) && filter::isPow2(l.height);
  }
  const filter::QuadWrap wrap = filter::quadWrap(s.wrapS, s.wrapT, pow2, s.borderColor);
  if (single && !m[0].linear && filter::nearestQuadBatch(levels, wrap, c, Count, lanes, out)) return;
  if (single && m[0].linear && Count > 2 && sameLevel &&
      filter::bilinearQuadBatch(levels[0], wrap, c, Count, lanes, out))
    return;
  if (single && m[0].linear && Count == 2 &&
      filter::bilinearQuadPair(&tex.levelInUse(m[0].level), &tex.levelInUse(m[1].level), wrap, c, lanes, out))
    return;
  for (int q = 0; q < Count; ++q) {
    // two quads that both blend two levels with GL_NEAREST in one batch
    auto nearestBlended = [&](int r) { return r < Count && m[r].next >= 0 && !m[r].linear; };
    if (nearestBlended(q) && nearestBlended(q + 1) &&
        nearestBlendedQuads(tex, s, m + q, c + 4 * q, 2, (lanes >> (4 * q)) & 0xffu, out + 4 * q)) {
      ++q;
      continue;
    }
    sampleChosenQuadRgba8(tex, s, m[q], c + 4 * q, (lanes >> (4 * q)) & 0xfu, out + 4 * q);
  }
}

template <int Count>
[[gnu::always_inline]] inline void sampleQuadBatchAt(const Texture& tex, const SamplerState& s, const vec2* c,
                                                     float bias, unsigned lanes, const QuadLevels m[Count],
                                                     vec4* out);

[[gnu::always_inline]] inline bool trilinearPairAt(const Texture& tex, const filter::QuadWrap& wrap, int la, int lb,
                                                   const float weight[2], const vec2* c, unsigned lanes, vec4* out);

#if defined(__SSE2__)
// The levels of four quads, chosen on the four SSE lanes of quadLambdas' lambda
// rather than quad by quad: levelsAt's tests and split side by side (the same bits). Bit q of
// `kernel`: quad q blends two levels below uniformLevels and guessed its level
// (QuadLevels::guess), level[q]; of `uniform`: quad q reads levels of one value
// (sampleUniformLevels: the horizon of a minified checkerboard), blended or not.
struct LaneLevels {
  alignas(16) int level[4];
  alignas(16) float weight[4];
  int kernel, uniform, blended;
  // Quad q's levels as sampleQuadLevels takes them, where it is a kernel's or uniform quad.
  QuadLevels quad(int q) const { return {level[q], weight[q], ((blended >> q) & 1) != 0, level[q]}; }
};
// Returns false where a rho^2 is not a positive normal float or the sampler asks for the exact
// log2 (quadLambdas' other case).
[[gnu::always_inline]] inline bool laneLevels(const Texture& tex, const SamplerState& s, const vec2* c, float bias,
                                              LaneLevels& out) {
  if (s.lodLog2 == LodLog2::Exact) return false;
  const __m128i bits = _mm_castps_si128(quadRho2s<4>(tex, c));
  if (_mm_movemask_ps(_mm_castsi128_ps(normalBits(bits))) != 0xf) return false;
  const __m128 lambda = lambdasOf(bits, s, bias);
  // levelsAt: base where !(lambda > 0), last where lambda >= last - base, else base +
  // floor(lambda) (truncation), blended where the fraction lambda - floor(lambda) is not 0.
  const int base = tex.baseLevel(), last = tex.lastLevel(), uniformFrom = uniformLevels(tex, s);
  const __m128i whole = _mm_cvttps_epi32(lambda);
  const __m128 weight = _mm_sub_ps(lambda, _mm_cvtepi32_ps(whole));
  const int minified = _mm_movemask_ps(_mm_cmpgt_ps(lambda, _mm_setzero_ps()));
  const int belowLast = _mm_movemask_ps(_mm_cmplt_ps(lambda, _mm_set1_ps(float(last - base))));
  out.blended = minified & belowLast & _mm_movemask_ps(_mm_cmpneq_ps(weight, _mm_setzero_ps()));
  // The guess, base + (e >> 1), where it is floor(lambda) and below uniformLevels.
  const __m128i exponent = _mm_sub_epi32(_mm_srli_epi32(bits, 23), _mm_set1_epi32(127));
  const __m128i guess = _mm_add_epi32(_mm_srai_epi32(exponent, 1), _mm_set1_epi32(base));
  const __m128i split = _mm_add_epi32(whole, _mm_set1_epi32(base));
  const int guessed = _mm_movemask_ps(_mm_castsi128_ps(
      _mm_and_si128(_mm_cmpeq_epi32(split, guess), _mm_cmplt_epi32(guess, _mm_set1_epi32(uniformFrom)))));
  out.kernel = out.blended & guessed;
  out.uniform = (minified & belowLast &
                 _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(split, _mm_set1_epi32(uniformFrom - 1))))) |
                (minified & ~belowLast & (last >= uniformFrom ? 0xf : 0)) |
                (~minified & (base >= uniformFrom ? 0xf : 0));
  _mm_store_si128(reinterpret_cast<__m128i*>(out.level), guess);
  _mm_store_ps(out.weight, weight);
  return true;
}

// A quad as laneLevels chose its levels m: its uniform value, or sampleQuadLevels
// (sampleQuad2DGeneral where the kernel cannot take a coordinate).
[[gnu::always_inline]] inline void sampleLaneLevels(const Texture& tex, const SamplerState& s, const QuadLevels& m,
                                                    bool uniform, const vec2 c[4], float bias, unsigned lanes,
                                                    vec4 out[4]) {
  if (uniform) return sampleUniformLevels(tex, m.blended, m.weight, lanes, out);
  if (!sampleQuadLevels(tex, s, m, c, lanes, out)) sampleQuad2DGeneral(tex, s, c, bias, lanes, out);
}

// Quads q and q + 1 as laneLevels chose them: both blending and guessed in the pair kernel,
// else each by sampleLaneLevels.
[[gnu::always_inline]] inline void samplePairOfLaneLevels(const Texture& tex, const SamplerState& s,
                                                          const filter::QuadWrap& wrap, const LaneLevels& l, int q,
                                                          const vec2* c, float bias, unsigned lanes, vec4* out) {
  if (((l.kernel >> q) & 3) == 3 && trilinearPairAt(tex, wrap, l.level[q], l.level[q + 1], l.weight + q, c + 4 * q,
                                                    (lanes >> (4 * q)) & 0xffu, out + 4 * q))
    return;
  for (int r = q; r < q + 2; ++r)
    sampleLaneLevels(tex, s, l.quad(r), (l.uniform >> r) & 1, c + 4 * r, bias, (lanes >> (4 * r)) & 0xfu, out + 4 * r);
}
#endif

// The most common cases of sampleQuadBatch2D's four quads (the same for sampleQuadPair2D's
// two took no less time on `cubes` and `bump`): each quad blending two levels that it
// guessed, or on levels of one value (laneLevels). Two neighbours that blend go to the pair
// kernel, any other quad by sampleLaneLevels. Returns false, having written nothing, where a
// quad is neither case (sampleQuadBatchAt takes them).
[[gnu::always_inline]] inline bool sampleFourByLaneLevels(const Texture& tex, const SamplerState& s, const vec2* c,
                                                          float bias, unsigned lanes, vec4* out) {
#if defined(__SSE2__)
  LaneLevels l;
  if (!laneLevels(tex, s, c, bias, l) || ((l.kernel | l.uniform) & 0xf) != 0xf) return false;
  const filter::QuadWrap wrap = filter::quadWrap(s.wrapS, s.wrapT, tex.pow2Levels(), s.borderColor);
  for (int q = 0; q < 4; q += 2) samplePairOfLaneLevels(tex, s, wrap, l, q, c, bias, lanes, out);
  return true;
#else
  return false;
#endif
}

// Count quads (3 or 4; two are sampleQuadPair2D's) on one texture and sampler, quad q's lanes
// c[4q .. 4q + 3] and bits 4q .. 4q + 3 of `lanes`, each exactly as sampleQuad2D. In the
// common case (commonTrilinear): quads 2 p and 2 p + 1 that both blend two levels in the pair
// kernel (filter::trilinearQuadPair); where none does and every quad reads one and the same
// level alone (GL_LINEAR: magnified, or past the last level), all in one kernel
// (filter::bilinearQuadBatch); any other quad as sampleQuad2D.
template <int Count>
void sampleQuadBatch2D(const Texture& tex, const SamplerState& s, const vec2* c, float bias, unsigned lanes,
                       vec4* out) {
  auto quadLanes = [lanes](int q) { return (lanes >> (4 * q)) & 0xfu; };
  if (!commonTrilinear(tex, s)) {
    if (commonIsotropic(tex, s)) return sampleQuadsIsotropic<Count>(tex, s, c, bias, lanes, out);
    for (int q = 0; q < Count; ++q) sampleQuad2DGeneral(tex, s, c + 4 * q, bias, quadLanes(q), out + 4 * q);
    return;
  }
  if constexpr (Count == 4) {
    if (sampleFourByLaneLevels(tex, s, c, bias, lanes, out)) return;
  }
  QuadLevels m[Count];
  quadLevelsBatch<Count>(tex, s, c, bias, m);
  sampleQuadBatchAt<Count>(tex, s, c, bias, lanes, m, out);
}

// Quads a and b (c[0 .. 7], lanes' bits 0-7) blended between levels la and la + 1, lb and
// lb + 1, in the pair kernel; false where it cannot take a coordinate.
[[gnu::always_inline]] inline bool trilinearPairAt(const Texture& tex, const filter::QuadWrap& wrap, int la, int lb,
                                                   const float weight[2], const vec2* c, unsigned lanes, vec4* out) {
  return filter::trilinearQuadPair(&tex.levelInUse(la), &tex.levelInUse(lb), wrap, weight, c, lanes, out);
}

// sampleQuadBatch2D in the common case once its levels m are chosen (inlined: a call between
// the level choice and the kernels made `plane` 3.5 % slower).
template <int Count>
[[gnu::always_inline]] inline void sampleQuadBatchAt(const Texture& tex, const SamplerState& s, const vec2* c,
                                                     float bias, unsigned lanes, const QuadLevels m[Count],
                                                     vec4* out) {
  auto quadLanes = [lanes](int q) { return (lanes >> (4 * q)) & 0xfu; };
  const filter::QuadWrap wrap = filter::quadWrap(s.wrapS, s.wrapT, tex.pow2Levels(), s.borderColor);
  unsigned done = 0;  // bit q: quad q written
  const int uniformFrom = uniformLevels(tex, s);
  for (int q = 0; q + 1 < Count; q += 2) {
    if (!m[q].blended || !m[q + 1].blended) continue;
    if (m[q].level >= uniformFrom || m[q + 1].level >= uniformFrom) continue;  // sampleQuadLevels' one value
    const float weight[2] = {m[q].weight, m[q + 1].weight};
    const unsigned pairLanes = (lanes >> (4 * q)) & 0xffu;
    // The guessed levels where they hold (QuadLevels::guess), the same levels by a shorter chain.
    const int guess[2] = {guessedLevel(m[q]), guessedLevel(m[q + 1])};
    if (levelsGuessed(m[q], m[q + 1])
            ? trilinearPairAt(tex, wrap, guess[0], guess[1], weight, c + 4 * q, pairLanes, out + 4 * q)
            : trilinearPairAt(tex, wrap, m[q].level, m[q + 1].level, weight, c + 4 * q, pairLanes, out + 4 * q))
      done |= 3u << q;
  }
  if (done == 0) {
    bool oneLevel = true;
    for (int q = 0; q < Count; ++q) oneLevel = oneLevel && !m[q].blended && m[q].level == m[0].level;
    if (oneLevel && m[0].level < uniformFrom) {
      const TextureLevel& l = tex.levelInUse(m[0].level);
      if (filter::bilinearQuadBatch({l.texels.data(), l.width, l.height}, wrap, c, Count, lanes, out)) return;
    }
  }
  for (int q = 0; q < Count; ++q) {
    if (done & (1u << q)) continue;
    if (!sampleQuadLevels(tex, s, m[q], c + 4 * q, quadLanes(q), out + 4 * q))
      sampleQuad2DGeneral(tex, s, c + 4 * q, bias, quadLanes(q), out + 4 * q);
  }
}

[[gnu::always_inline]] inline void sampleQuadPairAt(const Texture& tex, const SamplerState& s, const vec2 c[8],
                                                    float bias, unsigned lanes, const QuadLevels m[2], vec4 out[8]);

// Two quads (lanes 0-3 and 4-7), as sampleQuadBatch2D<2> but written out: the pair kernel's
// case first, in the fewest instructions (plane's common case; the loops of the general batch
// were measured 1.6 % slower there), then two quads on one level each (filter::bilinearQuadPair,
// an R8 texture's too: bump's height map 2.6 % faster so than in two quad kernels that filter
// its red channel alone).
void sampleQuadPair2D(const Texture& tex, const SamplerState& s, const vec2 c[8], float bias, unsigned lanes,
                      vec4 out[8]) {
  if (!commonTrilinear(tex, s)) {
    if (commonIsotropic(tex, s)) return sampleQuadsIsotropic<2>(tex, s, c, bias, lanes, out);
    sampleQuad2DGeneral(tex, s, c, bias, lanes & 0xfu, out);
    sampleQuad2DGeneral(tex, s, c + 4, bias, (lanes >> 4) & 0xfu, out + 4);
    return;
  }
  QuadLevels m[2];
  quadLevelsBatch<2>(tex, s, c, bias, m);
  sampleQuadPairAt(tex, s, c, bias, lanes, m, out);
}

// sampleQuadPair2D in the common case once its levels m are chosen (inlined, as
// sampleQuadBatchAt).
[[gnu::always_inline]] inline void sampleQuadPairAt(const Texture& tex, const SamplerState& s, const vec2 c[8],
                                                    float bias, unsigned lanes, const QuadLevels m[2],
                                                    vec4 out[8]) {
  const filter::QuadWrap wrap = filter::quadWrap(s.wrapS, s.wrapT, tex.pow2Levels(), s.borderColor);
  const int uniformFrom = uniformLevels(tex, s);
  const bool oneValue = m[0].level >= uniformFrom || m[1].level >= uniformFrom;  // sampleQuadLevels' for either
  const float weight[2] = {m[0].weight, m[1].weight};
  const int guess[2] = {guessedLevel(m[0]), guessedLevel(m[1])};
  if (!oneValue && levelsGuessed(m[0], m[1])) {  // QuadLevels::guess: the same levels by a shorter chain
    if (trilinearPairAt(tex, wrap, guess[0], guess[1], weight, c, lanes, out)) return;
  } else if (!oneValue && m[0].blended && m[1].blended) {
    if (trilinearPairAt(tex, wrap, m[0].level, m[1].level, weight, c, lanes, out)) return;
  } else if (!oneValue && !m[0].blended && !m[1].blended) {  // a level each: magnified, or past the last
    if (filter::bilinearQuadPair(&tex.levelInUse(m[0].level), &tex.levelInUse(m[1].level), wrap, c, lanes, out))
      return;
  }
  for (int q = 0; q < 2; ++q) {
    const unsigned quadLanes = (lanes >> (4 * q)) & 0xfu;
    if (!sampleQuadLevels(tex, s, m[q], c + 4 * q, quadLanes, out + 4 * q))
      sampleQuad2DGeneral(tex, s, c + 4 * q, bias, quadLanes, out + 4 * q);
  }
}

// Scales a derivative by the base level's size in each filtered dimension.
template <int Dims>
float lambdaOf(const Texture& tex, const SamplerState& s, vec3 dPdx, vec3 dPdy) {
  const vec3 size(float(tex.width(tex.baseLevel())), float(tex.height(tex.baseLevel())),
                  float(tex.depth(tex.baseLevel())));
  vec3 dx = dPdx * size, dy = dPdy * size;
  if (Dims < 3) dx.z = dy.z = 0.0f;
  if (Dims < 2) dx.y = dy.y = 0.0f;
  return log2Rho(s, std::max(dot(dx, dx), dot(dy, dy)));
}

vec4 sampleGeneric(const Texture& tex, const SamplerState& s, vec3 coord, int dims, float lambda) {
  if (!complete(tex, s)) return kIncomplete;
  return withDecoder(tex, [&](const auto& decode) {
    return sampleMipmapped(tex, s, lambda, [&](int lv, bool linear) {
      return filterLevel(tex, tex.level(lv), s, decode, coord, dims, 0, linear, ivec3(0));
    });
  });
}

int arrayLayer(const Texture2DArray& tex, float r) {  // §8.14.2: max(0, min(d - 1, floor(r + 1/2)))
  if (tex.levelCount() == 0) return 0;
  return std::clamp(floorToInt(r + 0.5f), 0, tex.layers() - 1);
}

// --- cube maps --------------------------------------------------------------------------------
// lambda from the face coordinates' derivatives: s = (sc / |ma| + 1) / 2, so
// ds = (dsc |ma| - sc d|ma|) / (2 ma^2), and likewise for t; in texels of the base level (n a
// side), each difference times n / (2 ma^2), which is computed as (1/|ma|)^2 (n/2) from the
// projection's reciprocal: no division of its own (the quad forms below compute it so too).
float cubeLambda(const TextureCube& tex, const SamplerState& s, vec3 r, vec3 dx, vec3 dy) {
  const int f = cube::selectFace(r);
  const cube::FaceAxes& a = cube::kFaces[f];
  const float ma = std::abs(r[a.ma]);
  if (!(ma > 0.0f)) return 0.0f;
  const float sc = a.scSign * r[a.sc], tc = a.tcSign * r[a.tc];
  const float inv = 1.0f / ma, scale = inv * inv * (0.5f * float(tex.size(tex.baseLevel())));
  auto d = [&](vec3 dr) {
    const float dma = a.maSign * dr[a.ma], dsc = a.scSign * dr[a.sc], dtc = a.tcSign * dr[a.tc];
    return vec2(dsc * ma - sc * dma, dtc * ma - tc * dma) * scale;
  };
  const vec2 sx = d(dx), sy = d(dy);
  return log2Rho(s, std::max(dot(sx, sx), dot(sy, sy)));
}

vec4 sampleCube(const TextureCube& tex, const SamplerState& s, vec3 r, float lambda) {
  if (!complete(tex, s)) return kIncomplete;
  const cube::FaceCoord fc = cube::project(r);
  return withDecoder(tex, [&](const auto& decode) {
    return sampleMipmapped(tex, s, lambda,
                           [&](int lv, bool linear) { return filterCubeLevel(tex.level(lv), s, decode, fc, linear); });
  });
}

// cube::project and cubeLambda of four directions at once, with the quad's derivatives: the
// face of each lane, its face coordinates and lambda, bit for bit what the one-lane functions
// compute (the signs of table 8.19 are multiplications by +-1, as there).
struct CubeQuadFaces {
  int face[4];
  float s[4], t[4];
  float rho2[4];      // cubeLambda's rho^2; lambda is log2Rho of it where |ma| > 0, else 0
  unsigned positive;  // bit k: lane k's |ma| > 0
  float lambda(const SamplerState& state, int k) const {
    return positive & (1u << k) ? log2Rho(state, rho2[k]) : 0.0f;
  }
};
// A quad's four directions across the lanes.
Vec3x4 lanesOf(const vec3 r[4]) {
  using raster::Lanes4;
  return {Lanes4::load(std::array<float, 4>{r[0].x, r[1].x, r[2].x, r[3].x}.data()),
          Lanes4::load(std::array<float, 4>{r[0].y, r[1].y, r[2].y, r[3].y}.data()),
          Lanes4::load(std::array<float, 4>{r[0].z, r[1].z, r[2].z, r[3].z}.data())};
}

// The quad's derivatives (fragment.hpp's lanes: dPdx = r1 - r0, dPdy = r0 - r2), each in all four lanes.
struct CubeQuadDerivatives {
  Vec3x4 dx, dy;
  static CubeQuadDerivatives of(const Vec3x4& r) {
    auto d = [](raster::Lanes4 v) {
      return std::pair{v.broadcast<1>() - v.broadcast<0>(), v.broadcast<0>() - v.broadcast<2>()};
    };
    const auto [xx, yx] = d(r.x);
    const auto [xy, yy] = d(r.y);
    const auto [xz, yz] = d(r.z);
    return {{xx, xy, xz}, {yx, yy, yz}};
  }
};

// withLambda false (a lambdaFree sampler): rho^2 is left 0, its divisions not made.
CubeQuadFaces cubeQuadFaces(const TextureCube& tex, const Vec3x4& r, bool withLambda) {
  using raster::Lanes4;
  using raster::Mask4;
  using raster::select;
  const Lanes4 rx = r.x, ry = r.y, rz = r.z;
  const Lanes4 zero = Lanes4::splat(0.0f), one = Lanes4::splat(1.0f), minusOne = Lanes4::splat(-1.0f);
  const Lanes4 ax = abs(rx), ay = abs(ry), az = abs(rz);
  // selectFace: z major, else y, else x; the face's sign from that component (>= 0: positive).
  const Mask4 zMajor = (az >= ax) & (az >= ay);
  const Mask4 yMajor = (ay >= ax) & !zMajor;  // y unless z
  const Mask4 xPos = rx >= zero, yPos = ry >= zero, zPos = rz >= zero;
  auto sign = [&](Mask4 m) { return select(m, one, minusOne); };  // +1 where m holds
  // The major axis' component and its sign, then sc and tc (table 8.19) as sign * component.
  const Lanes4 maSign = select(zMajor, sign(zPos), select(yMajor, sign(yPos), sign(xPos)));
  // sc: +-X: -+rz; +-Y: +rx; +-Z: +-rx.  tc: +-X: -ry; +-Y: +-rz; +-Z: -ry.
  const Lanes4 scSign = select(zMajor, sign(zPos), select(yMajor, one, -sign(xPos)));
  const Lanes4 tcSign = select(zMajor, minusOne, select(yMajor, sign(yPos), minusOne));
  auto pick = [&](Lanes4 x, Lanes4 y, Lanes4 z, int which) {  // which: 0 ma, 1 sc, 2 tc
    // ma is z, y or x; sc is x for y and z majors, z for x major; tc is y, except z for y major.
    if (which == 0) return select(zMajor, z, select(yMajor, y, x));
    if (which == 1) return select(zMajor | yMajor, x, z);
    return select(yMajor, z, y);
  };
  const Lanes4 ma = abs(pick(rx, ry, rz, 0));
  const Lanes4 sc = scSign * pick(rx, ry, rz, 1), tc = tcSign * pick(rx, ry, rz, 2);
  // project: s = (sc / |ma| + 1) / 2 with 1 / |ma| (0 where |ma| is 0).
  const Mask4 positive = ma > zero;
  const Lanes4 inv = select(positive, one / ma, zero), half = Lanes4::splat(0.5f);
  CubeQuadFaces f;
  (half * (sc * inv + one)).store(f.s);
  (half * (tc * inv + one)).store(f.t);
  f.positive = positive.bits();
  auto face = [&](Mask4 major, Mask4 positiveSide, float first) {
    return select(major, select(positiveSide, Lanes4::splat(first), Lanes4::splat(first + 1.0f)), Lanes4::splat(0.0f));
  };
  // The face (table 8.19's order: +X -X +Y -Y +Z -Z), in one store: the kernels load the four
  // at once, which a store of each would keep waiting.
  const Lanes4 xFace = select(xPos, zero, one);
  (face(zMajor, zPos, 4.0f) + face(yMajor, yPos, 2.0f) + select(zMajor | yMajor, zero, xFace)).storeTruncated(f.face);
  if (!withLambda) {
    zero.store(f.rho2);
    return f;
  }
  // cubeLambda: ds = (dsc |ma| - sc d|ma|) n / (2 ma^2), likewise dt, n / (2 ma^2) as (1/|ma|)^2 (n/2).
  const Lanes4 scale = inv * inv * Lanes4::splat(0.5f * float(tex.size(tex.baseLevel())));
  auto squaredLength = [&](const Vec3x4& d) {
    const Lanes4 x = d.x, y = d.y, z = d.z;
    const Lanes4 dma = maSign * pick(x, y, z, 0), dsc = scSign * pick(x, y, z, 1), dtc = tcSign * pick(x, y, z, 2);
    const Lanes4 u = (dsc * ma - sc * dma) * scale, v = (dtc * ma - tc * dma) * scale;
    return u * u + v * v;
  };
  const CubeQuadDerivatives d = CubeQuadDerivatives::of(r);
  raster::maxOf(squaredLength(d.dx), squaredLength(d.dy)).store(f.rho2);
  return f;
}

#if defined(__x86_64__)
#define TEXEL_AVX2 __attribute__((target("avx2")))
// cubePairFacesAvx2's lane operations, as Lanes4's (quad_lanes.hpp) on eight lanes.
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 select8(__m256 m, __m256 a, __m256 b) {
  return _mm256_blendv_ps(b, a, m);  // m's lanes all ones or all zeros (comparisons): and/andnot/or's bits
}
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 abs8(__m256 v) { return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), v); }
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 ge8(__m256 a, __m256 b) { return _mm256_cmp_ps(a, b, _CMP_GE_OQ); }
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 sign8(__m256 m) {
  return select8(m, _mm256_set1_ps(1.0f), _mm256_set1_ps(-1.0f));  // +1 where m holds
}
[[gnu::always_inline]] TEXEL_AVX2 inline void storeHalves(__m256 v, float* low, float* high) {
  _mm_storeu_ps(low, _mm256_castps256_ps128(v));
  _mm_storeu_ps(high, _mm256_extractf128_ps(v, 1));
}
// Lane L of each quad (128-bit half) in its four lanes.
template <int L>
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 quadLane8(__m256 v) {
  return _mm256_permute_ps(v, _MM_SHUFFLE(L, L, L, L));
}
// Table 8.19 on eight lanes: the major axis and the signs of ma, sc, tc (cubeQuadFaces').
struct CubeAxes8 {
  __m256 zMajor, yMajor, zyMajor, maSign, scSign, tcSign;
  TEXEL_AVX2 CubeAxes8(__m256 rx, __m256 ry, __m256 rz) {
    const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f), minusOne = _mm256_set1_ps(-1.0f);
    const __m256 ax = abs8(rx), ay = abs8(ry), az = abs8(rz);
    zMajor = _mm256_and_ps(ge8(az, ax), ge8(az, ay));
    yMajor = _mm256_andnot_ps(zMajor, ge8(ay, ax));  // y unless z
    zyMajor = _mm256_or_ps(zMajor, yMajor);
    const __m256 xPos = ge8(rx, zero), yPos = ge8(ry, zero), zPos = ge8(rz, zero);
    maSign = select8(zMajor, sign8(zPos), select8(yMajor, sign8(yPos), sign8(xPos)));
    scSign = select8(zMajor, sign8(zPos), select8(yMajor, one, _mm256_xor_ps(sign8(xPos), _mm256_set1_ps(-0.0f))));
    tcSign = select8(zMajor, minusOne, select8(yMajor, sign8(yPos), minusOne));
  }
  // ma is z, y or x; sc is x for y and z majors, z for x major; tc is y, except z for y major.
  [[gnu::always_inline]] TEXEL_AVX2 __m256 ma(__m256 x, __m256 y, __m256 z) const {
    return select8(zMajor, z, select8(yMajor, y, x));
  }
  [[gnu::always_inline]] TEXEL_AVX2 __m256 sc(__m256 x, __m256 z) const { return select8(zyMajor, x, z); }
  [[gnu::always_inline]] TEXEL_AVX2 __m256 tc(__m256 y, __m256 z) const { return select8(yMajor, z, y); }
};

// cubeQuadFaces of two quads at once, quad q in the 128-bit half q of each 256-bit register:
// operation for operation the same (AVX2 has no multiply-add, so the same bits), half the
// instructions. f[q] is what cubeQuadFaces(tex, r[q], withLambda) gives.
// Returns rho^2 of the eight lanes as it stores them in f, for pairBlendedLevelsAvx2.
[[gnu::always_inline]] TEXEL_AVX2 inline __m256 cubePairFacesAvx2Inline(const TextureCube& tex, const Vec3x4 r[2],
                                                                        bool withLambda, CubeQuadFaces f[2]) {
  const __m256 rx = _mm256_set_m128(r[1].x.v, r[0].x.v), ry = _mm256_set_m128(r[1].y.v, r[0].y.v),
               rz = _mm256_set_m128(r[1].z.v, r[0].z.v);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f), half = _mm256_set1_ps(0.5f);
  const CubeAxes8 axes(rx, ry, rz);
  const __m256 ma = abs8(axes.ma(rx, ry, rz));
  const __m256 sc = _mm256_mul_ps(axes.scSign, axes.sc(rx, rz)), tc = _mm256_mul_ps(axes.tcSign, axes.tc(ry, rz));
  const __m256 positive = _mm256_cmp_ps(ma, zero, _CMP_GT_OQ);
  const __m256 inv = select8(positive, _mm256_div_ps(one, ma), zero);
  storeHalves(_mm256_mul_ps(half, _mm256_add_ps(_mm256_mul_ps(sc, inv), one)), f[0].s, f[1].s);
  storeHalves(_mm256_mul_ps(half, _mm256_add_ps(_mm256_mul_ps(tc, inv), one)), f[0].t, f[1].t);
  const unsigned bits = unsigned(_mm256_movemask_ps(positive));
  f[0].positive = bits & 0xfu;
  f[1].positive = bits >> 4;
  // The face (+X -X +Y -Y +Z -Z): 4 or 5 for z major, 2 or 3 for y, else 0 or 1.
  const __m256 xPos = ge8(rx, zero), yPos = ge8(ry, zero), zPos = ge8(rz, zero);
  const __m256 zFace = select8(axes.zMajor, select8(zPos, _mm256_set1_ps(4.0f), _mm256_set1_ps(5.0f)), zero);
  const __m256 yFace = select8(axes.yMajor, select8(yPos, _mm256_set1_ps(2.0f), _mm256_set1_ps(3.0f)), zero);
  const __m256 xFace = select8(axes.zyMajor, zero, select8(xPos, zero, one));
  const __m256i faces = _mm256_cvttps_epi32(_mm256_add_ps(_mm256_add_ps(zFace, yFace), xFace));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(f[0].face), _mm256_castsi256_si128(faces));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(f[1].face), _mm256_extracti128_si256(faces, 1));
  if (!withLambda) {
    storeHalves(zero, f[0].rho2, f[1].rho2);
    return zero;
  }
  // cubeLambda's rho^2 from each quad's derivatives dPdx = r1 - r0, dPdy = r0 - r2
  const __m256 scale = _mm256_mul_ps(_mm256_mul_ps(inv, inv), _mm256_set1_ps(0.5f * float(tex.size(tex.baseLevel()))));
  __m256 length[2];
  for (int k = 0; k < 2; ++k) {
    auto d = [k](__m256 v) TEXEL_AVX2 {
      return k == 0 ? _mm256_sub_ps(quadLane8<1>(v), quadLane8<0>(v)) : _mm256_sub_ps(quadLane8<0>(v), quadLane8<2>(v));
    };
    const __m256 x = d(rx), y = d(ry), z = d(rz);
    const __m256 dma = _mm256_mul_ps(axes.maSign, axes.ma(x, y, z)), dsc = _mm256_mul_ps(axes.scSign, axes.sc(x, z)),
                 dtc = _mm256_mul_ps(axes.tcSign, axes.tc(y, z));
    const __m256 du = _mm256_sub_ps(_mm256_mul_ps(dsc, ma), _mm256_mul_ps(sc, dma));
    const __m256 dv = _mm256_sub_ps(_mm256_mul_ps(dtc, ma), _mm256_mul_ps(tc, dma));
    const __m256 u = _mm256_mul_ps(du, scale), v = _mm256_mul_ps(dv, scale);
    length[k] = _mm256_add_ps(_mm256_mul_ps(u, u), _mm256_mul_ps(v, v));
  }
  // maxOf(dx's, dy's): select(a < b, b, a)
  const __m256 rho2 = select8(_mm256_cmp_ps(length[0], length[1], _CMP_LT_OQ), length[1], length[0]);
  storeHalves(rho2, f[0].rho2, f[1].rho2);
  return rho2;
}
TEXEL_AVX2 void cubePairFacesAvx2(const TextureCube& tex, const Vec3x4 r[2], bool withLambda, CubeQuadFaces f[2]) {
  cubePairFacesAvx2Inline(tex, r, withLambda, f);
}
#undef TEXEL_AVX2
#endif

// cubeQuadFaces of two quads (f[q] of r[q]), side by side where the CPU has AVX2.
void cubePairFaces(const TextureCube& tex, const Vec3x4 r[2], bool withLambda, CubeQuadFaces f[2]) {
#if defined(__x86_64__)
  if (simd::active() != simd::Level::Scalar) return cubePairFacesAvx2(tex, r, withLambda, f);
#endif
  f[0] = cubeQuadFaces(tex, r[0], withLambda);
  f[1] = cubeQuadFaces(tex, r[1], withLambda);
}

#if defined(__SSE2__)
// The lanes' lambda (with the biases, clamped) four at once, as chooseMip receives it from
// faces.lambda: log2Rho's fastlog2, every running lane's rho^2 normal and positive and its
// lambda not NaN (chooseMip's), and std::clamp(lambda, minLod, maxLod) with minLod <= maxLod.
// Returns false otherwise.
bool cubeLambdas(const SamplerState& s, const CubeQuadFaces& f, float bias, unsigned lanes, __m128& out) {
  if (lanes == 0 || s.lodLog2 != LodLog2::Llvmpipe || (f.positive & lanes) != lanes || !(s.minLod <= s.maxLod))
    return false;
  const __m128i bits = _mm_castps_si128(_mm_loadu_ps(f.rho2));
  const __m128i biased = _mm_srli_epi32(bits, 23);  // the sign bit too: negative rho^2 is >= 256
  const __m128i normal = _mm_and_si128(_mm_cmpgt_epi32(biased, _mm_setzero_si128()),
                                       _mm_cmplt_epi32(biased, _mm_set1_epi32(255)));
  if ((unsigned(_mm_movemask_ps(_mm_castsi128_ps(normal))) & lanes) != lanes) return false;
  // log2Rho: 0.5 (E + f)
  const __m128 mantissa = _mm_castsi128_ps(
      _mm_or_si128(_mm_and_si128(bits, _mm_set1_epi32(0x7fffff)), _mm_set1_epi32(0x3f800000)));
  const __m128 fraction = _mm_sub_ps(mantissa, _mm_set1_ps(1.0f));
  __m128 lambda = _mm_mul_ps(_mm_set1_ps(0.5f),
                             _mm_add_ps(_mm_cvtepi32_ps(_mm_sub_epi32(biased, _mm_set1_epi32(127))), fraction));
  lambda = _mm_add_ps(_mm_add_ps(lambda, _mm_set1_ps(s.lodBias)), _mm_set1_ps(bias));
  if (unsigned(_mm_movemask_ps(_mm_cmpunord_ps(lambda, lambda))) & lanes) return false;
  out = _mm_min_ps(_mm_max_ps(lambda, _mm_set1_ps(s.minLod)), _mm_set1_ps(s.maxLod));
  return true;
}
#endif

// The level choice of the common case four lanes at once: GL_LINEAR_MIPMAP_LINEAR (or
// GL_NEAREST_MIPMAP_LINEAR) with log2Rho's fastlog2, every running lane's rho^2 normal and
// positive, and every lane's lambda (with the biases, clamped) strictly between 0 and the last
// level with one whole part and a fraction: then each lane blends levels `level` and
// `level + 1` by weight[k], what chooseMip gives it, by the same operations. Returns false,
// having written nothing, otherwise.
bool sameBlendedLevels(const TextureCube& tex, const SamplerState& s, const CubeQuadFaces& f, float bias,
                         unsigned lanes, int& level, float weight[4]) {
#if defined(__SSE2__)
  __m128 lambda;
  if ((s.minFilter != MinFilter::LinearMipmapLinear && s.minFilter != MinFilter::NearestMipmapLinear) ||
      !cubeLambdas(s, f, bias, lanes, lambda))
    return false;
  const float top = float(tex.lastLevel() - tex.baseLevel());
  const __m128i whole = _mm_cvttps_epi32(lambda);
  const __m128 frac = _mm_sub_ps(lambda, _mm_cvtepi32_ps(whole));
  const __m128 between = _mm_and_ps(_mm_and_ps(_mm_cmpgt_ps(lambda, _mm_setzero_ps()), _mm_cmplt_ps(lambda, _mm_set1_ps(top))),
                                    _mm_cmpneq_ps(frac, _mm_setzero_ps()));
  if ((unsigned(_mm_movemask_ps(between)) & lanes) != lanes) return false;
  alignas(16) int wholes[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(wholes), whole);
  const int first = wholes[std::countr_zero(lanes)];
  const __m128i same = _mm_cmpeq_epi32(whole, _mm_set1_epi32(first));
  if ((unsigned(_mm_movemask_ps(_mm_castsi128_ps(same))) & lanes) != lanes) return false;
  level = tex.baseLevel() + first;
  _mm_storeu_ps(weight, frac);
  return true;
#else
  (void)tex, (void)s, (void)f, (void)bias, (void)lanes, (void)level, (void)weight;
  return false;
#endif
}

// The level choice that every running lane of a quad shares where each reads one level alone
// (GL_NEAREST or GL_LINEAR within it, no blend): the base level's for a lambdaFree sampler,
// else each lane's chooseMip, as sampleQuadCubeLaneByLane makes it. Returns false where the
// lanes' levels or filters differ, a lane blends two levels, or the filter is EWA.
bool sameSingleLevel(const TextureCube& tex, const SamplerState& s, const CubeQuadFaces& f, float bias,
                     unsigned lanes, MipChoice& m) {
  if (lanes == 0 || s.minFilter == MinFilter::EWA) return false;
  if (lambdaFree(s)) {
    m = baseChoice(tex, s);
    return true;
  }
#if defined(__SSE2__)
  // GL_*_MIPMAP_NEAREST with every running lane minified, four lanes at once: eq. 8.12's
  // d = 0 for lambda <= 1/2, else ceil(lambda + 1/2) - 1, the level min(base + d, last) (mipAt).
  __m128 lambda;
  if ((s.minFilter == MinFilter::NearestMipmapNearest || s.minFilter == MinFilter::LinearMipmapNearest) &&
      cubeLambdas(s, f, bias, lanes, lambda)) {
    const __m128 minified =
        _mm_and_ps(_mm_cmpgt_ps(lambda, _mm_setzero_ps()), _mm_cmplt_ps(lambda, _mm_set1_ps(8388608.0f)));
    if ((unsigned(_mm_movemask_ps(minified)) & lanes) == lanes) {
      const __m128 up = _mm_add_ps(lambda, _mm_set1_ps(0.5f));  // in (1/2, 2^23]: truncation is exact
      const __m128 whole = _mm_cvtepi32_ps(_mm_cvttps_epi32(up));
      const __m128 ceil = _mm_add_ps(whole, _mm_and_ps(_mm_cmplt_ps(whole, up), _mm_set1_ps(1.0f)));
      const __m128 d = _mm_andnot_ps(_mm_cmple_ps(lambda, _mm_set1_ps(0.5f)), _mm_sub_ps(ceil, _mm_set1_ps(1.0f)));
      alignas(16) int levels[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(levels),
                      _mm_cvttps_epi32(_mm_min_ps(_mm_add_ps(_mm_set1_ps(float(tex.baseLevel())), d),
                                                  _mm_set1_ps(float(tex.lastLevel())))));
      const int level = levels[std::countr_zero(lanes)];
      for (int k = 0; k < 4; ++k)
        if ((lanes & (1u << k)) && levels[k] != level) return false;
      m = {level, -1, 0.0f, s.minFilter == MinFilter::LinearMipmapNearest};
      return true;
    }
  }
#endif
  bool first = true;
  for (int k = 0; k < 4; ++k) {
    if (!(lanes & (1u << k))) continue;
    const MipChoice c = chooseMip(tex, s, f.lambda(s, k) + s.lodBias + bias);
    if (c.next >= 0 || (!first && (c.level != m.level || c.linear != m.linear))) return false;
    m = c;
    first = false;
  }
  return true;
}

// Whether sameSingleLevel decides a quad without a chooseMip per lane: for a lambdaFree sampler
// or a mipmap-nearest filter. (For a quad of the other filters that reads one level — magnified,
// say — the lanes' chooseMip and the kernel's idle half cost more than the lane-by-lane path:
// BM_SampleCubeQuad 108 -> 125 us; a pair's two quads fill the kernel and gain.)
bool singleLevelAtOnce(const SamplerState& s) {
  return lambdaFree(s) || s.minFilter == MinFilter::NearestMipmapNearest || s.minFilter == MinFilter::LinearMipmapNearest;
}

// GL_NEAREST (eq. 8.9) on one level of an RGBA8 cube map for the running lanes of a quad,
// exactly filterCubeLevel's: each lane's texel (floorToInt(s n), floorToInt(t n)) on its
// face, decoded. Returns false (nothing written) where a lane's texel lies outside its face
// (s or t of 1: cubeTexel's seam rule).
bool nearestQuadCube(const TextureLevel& l, const CubeQuadFaces& f, unsigned lanes, vec4 out[4]) {
  const int n = l.width;
  size_t index[4] = {0, 0, 0, 0};
  for (int k = 0; k < 4; ++k) {
    if (!(lanes & (1u << k))) continue;
    const int i = floorToInt(f.s[k] * float(n)), j = floorToInt(f.t[k] * float(n));
    if (unsigned(i) >= unsigned(n) || unsigned(j) >= unsigned(n)) return false;
    index[k] = l.index(i, j, f.face[k]);
  }
  for (int k = 0; k < 4; ++k)
    if (lanes & (1u << k)) out[k] = filter::decodeRgba8(l.texels[index[k]]);
  return true;
}

// A quad's running lanes on one level, m (sameSingleLevel), by the kernels: GL_LINEAR's
// footprints inside their faces in filter::bilinearQuadCube, GL_NEAREST's texels in
// filter::nearestQuadCube (else, as on the scalar level, by nearestQuadCube). Returns false
// (nothing written) where they cannot take a lane.
bool sampleQuadCubeLevel(const TextureCube& tex, const MipChoice& m, const CubeQuadFaces& f, unsigned lanes,
                         vec4 out[4]) {
  const TextureLevel& l = tex.levelInUse(m.level);
  const filter::CubeQuadLanes quad{f.face, f.s, f.t, nullptr};
  if (!m.linear)
    return filter::nearestQuadCube({l.texels.data(), l.width}, quad, lanes, out) || nearestQuadCube(l, f, lanes, out);
  return filter::bilinearQuadCube({l.texels.data(), l.width}, quad, lanes, out);
}

#if defined(__x86_64__)
// pairBlendedLevelsAvx2 where a guess failed: whether every lane of each quad has the floor of
// lambda (wholes[k], lanes' bits) of the quad's first lane, and so the quad's level. Out of
// line, so that the levels the guesses give are stored without waiting for this test.
[[gnu::noinline]] bool sameWholes(const TextureCube& tex, const int wholes[8], unsigned lanes, int level[2]) {
  for (int q = 0; q < 2; ++q) {
    const unsigned quad = (lanes >> (4 * q)) & 0xfu;
    const int first = wholes[4 * q + std::countr_zero(quad)];
    for (unsigned running = quad; running; running &= running - 1)
      if (wholes[4 * q + std::countr_zero(running)] != first) return false;
    level[q] = tex.baseLevel() + first;
  }
  return true;
}

// sameBlendedLevels of a pair's two quads at once (f[q], bits 4q .. 4q + 3 of `lanes`), quad q
// in the 128-bit half q of each register: true where it is true for both, with the same
// level[q] and weight[4q .. 4q + 3], by the same operations (cubeLambdas' too) on eight lanes.
// rho2: f's rho^2 of the eight lanes (quad q's in half q), as cubePairFacesAvx2 stored them.
[[gnu::always_inline]] __attribute__((target("avx2"))) inline bool pairBlendedLevelsAvx2(
    const TextureCube& tex, const SamplerState& s, const CubeQuadFaces f[2], __m256 rho2, float bias, unsigned lanes,
    int level[2], float weight[8]) {
  const unsigned quad0 = lanes & 0xfu, quad1 = (lanes >> 4) & 0xfu;
  if (quad0 == 0 || quad1 == 0 || (f[0].positive & quad0) != quad0 || (f[1].positive & quad1) != quad1) return false;
  const __m256i bits = _mm256_castps_si256(rho2);
  const __m256i biased = _mm256_srli_epi32(bits, 23);  // the sign bit too: negative rho^2 is >= 256
  const __m256i normal = _mm256_and_si256(_mm256_cmpgt_epi32(biased, _mm256_setzero_si256()),
                                          _mm256_cmpgt_epi32(_mm256_set1_epi32(255), biased));
  if ((unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(normal))) & lanes) != lanes) return false;
  const __m256 mantissa = _mm256_castsi256_ps(
      _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x7fffff)), _mm256_set1_epi32(0x3f800000)));
  const __m256 fraction = _mm256_sub_ps(mantissa, _mm256_set1_ps(1.0f));
  const __m256 exponent = _mm256_cvtepi32_ps(_mm256_sub_epi32(biased, _mm256_set1_epi32(127)));
  __m256 lambda = _mm256_mul_ps(_mm256_set1_ps(0.5f), _mm256_add_ps(exponent, fraction));  // log2Rho: 0.5 (E + f)
  lambda = _mm256_add_ps(_mm256_add_ps(lambda, _mm256_set1_ps(s.lodBias)), _mm256_set1_ps(bias));
  if (unsigned(_mm256_movemask_ps(_mm256_cmp_ps(lambda, lambda, _CMP_UNORD_Q))) & lanes) return false;
  lambda = _mm256_min_ps(_mm256_max_ps(lambda, _mm256_set1_ps(s.minLod)), _mm256_set1_ps(s.maxLod));
  const float top = float(tex.lastLevel() - tex.baseLevel());
  const __m256i whole = _mm256_cvttps_epi32(lambda);
  const __m256 frac = _mm256_sub_ps(lambda, _mm256_cvtepi32_ps(whole));
  const __m256 between = _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(lambda, _mm256_setzero_ps(), _CMP_GT_OQ),
                                                     _mm256_cmp_ps(lambda, _mm256_set1_ps(top), _CMP_LT_OQ)),
                                       _mm256_cmp_ps(frac, _mm256_setzero_ps(), _CMP_NEQ_UQ));
  if ((unsigned(_mm256_movemask_ps(between)) & lanes) != lanes) return false;
  _mm256_storeu_ps(weight, frac);
  // Each quad's level guessed from its first lane's exponent alone, as QuadLevels::guess
  // (floor((E - 127) / 2) for the biased exponent E): mostly floor(lambda), and ready long
  // before lambda is, so the caller can load the levels' texels while lambda is checked.
  const int guess0 = (int(std::bit_cast<uint32_t>(f[0].rho2[std::countr_zero(quad0)]) >> 23) - 127) >> 1;
  const int guess1 = (int(std::bit_cast<uint32_t>(f[1].rho2[std::countr_zero(quad1)]) >> 23) - 127) >> 1;
  const __m256i guessed = _mm256_cmpeq_epi32(whole, _mm256_setr_epi32(guess0, guess0, guess0, guess0, guess1, guess1,
                                                                       guess1, guess1));
  if ((unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(guessed))) & lanes) != lanes) {
    alignas(32) int wholes[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(wholes), whole);
    return sameWholes(tex, wholes, lanes, level);
  }
  level[0] = tex.baseLevel() + guess0;
  level[1] = tex.baseLevel() + guess1;
  return true;
}
// cubePairFacesAvx2 and then pairBlendedLevelsAvx2 in one function, rho^2 kept in its register
// (as two calls, rho^2 stored by the one and reloaded by the other, `envmap` took 1.3 % longer).
__attribute__((target("avx2"))) bool cubePairBlendedAvx2(const TextureCube& tex, const SamplerState& s,
                                                          const Vec3x4 r[2], float bias, unsigned lanes,
                                                          CubeQuadFaces f[2], int level[2], float weight[8]) {
  const __m256 rho2 = cubePairFacesAvx2Inline(tex, r, true, f);
  return pairBlendedLevelsAvx2(tex, s, f, rho2, bias, lanes, level, weight);
}
#endif

// A pair's faces with rho^2 (cubePairFaces) into f, then sameBlendedLevels of both quads
// (lanes: bits 4q .. 4q + 3 for quad q): true where it holds for both, with their level[q]
// and weight[4q .. 4q + 3]. On eight lanes in one function where the CPU has AVX2.
bool cubePairBlended(const TextureCube& tex, const SamplerState& s, const Vec3x4 r[2], float bias, unsigned lanes,
                     CubeQuadFaces f[2], int level[2], float weight[8]) {
  const bool blends = (s.minFilter == MinFilter::LinearMipmapLinear || s.minFilter == MinFilter::NearestMipmapLinear) &&
                      s.lodLog2 == LodLog2::Llvmpipe && s.minLod <= s.maxLod;
#if defined(__x86_64__)
  if (blends && simd::active() != simd::Level::Scalar)
    return cubePairBlendedAvx2(tex, s, r, bias, lanes, f, level, weight);
#endif
  cubePairFaces(tex, r, true, f);
  return blends && sameBlendedLevels(tex, s, f[0], bias, lanes & 0xfu, level[0], weight) &&
         sameBlendedLevels(tex, s, f[1], bias, (lanes >> 4) & 0xfu, level[1], weight + 4);
}

// GL_NEAREST_MIPMAP_LINEAR for a quad's lanes that all blend levels[0] and levels[1]
// (sameBlendedLevels' weights): each lane's texel on both in one filter::nearestQuadPairCube,
// then sampleQuadCubeLaneByLane's blend. Returns false (nothing written) where the kernel
// does not take a lane.
bool nearestBlendedCube(const filter::CubeLevelRgba8 levels[2], const CubeQuadFaces& f, const float weight[4],
                        unsigned lanes, vec4 out[4]) {
  const filter::CubeQuadLanes quad{f.face, f.s, f.t, nullptr}, quads[2] = {quad, quad};
  vec4 texels[8];
  if (!filter::nearestQuadPairCube(levels, quads, lanes | lanes << 4, texels)) return false;
  for (int k = 0; k < 4; ++k)
    if (lanes & (1u << k)) out[k] = (1.0f - weight[k]) * texels[k] + weight[k] * texels[4 + k];
  return true;
}

// sampleQuadCube's lanes one at a time: each lane's own level choice, the footprints inside
// their faces still filtered four at a time.
[[gnu::noinline]] void sampleQuadCubeLaneByLane(const TextureCube& tex, const SamplerState& s, const CubeQuadFaces& faces,
                                                float bias, unsigned lanes, vec4 out[4]) {
  SamplerState ewaAsTrilinear;  // textureGrad's isotropic stand-in for EWA
  const SamplerState* iso = &s;
  if (s.minFilter == MinFilter::EWA) {
    ewaAsTrilinear = s;
    ewaAsTrilinear.minFilter = MinFilter::LinearMipmapLinear;
    iso = &ewaAsTrilinear;
  }
  // Up to two footprints per lane (its level and the one blended in): slot 0 and slot 1.
  uint32_t texels[2][16];
  float a[2][4], b[2][4];
  unsigned inside[2] = {0, 0};
  vec4 level[2][4];
  MipChoice m[4];
  float weight[4] = {0, 0, 0, 0};
  unsigned blending = 0;  // the lanes that blend two levels, GL_LINEAR within them
  for (int k = 0; k < 4; ++k) {
    if (!(lanes & (1u << k))) continue;
    m[k] = chooseMip(tex, *iso, faces.lambda(s, k) + s.lodBias + bias);
    weight[k] = m[k].weight;
    if (m[k].next >= 0 && m[k].linear) blending |= 1u << k;
  }
  // The lanes that blend the same two levels go to the kernel together, a group for each
  // pair (near a sphere's rim the lanes of a quad straddle a level); a group that it does not
  // take (a footprint across a face edge) and the other lanes follow one at a time.
  unsigned rest = lanes;
  while (blending) {
    const int first = m[std::countr_zero(blending)].level;
    unsigned group = 0;
    for (int k = 0; k < 4; ++k)
      if ((blending & (1u << k)) && m[k].level == first) group |= 1u << k;
    blending &= ~group;
    const TextureLevel &lower = tex.levelInUse(first), &upper = tex.levelInUse(first + 1);
    if (filter::trilinearQuadCube({lower.texels.data(), lower.width}, {upper.texels.data(), upper.width},
                                  faces.face, faces.s, faces.t, weight, group, out))
      rest &= ~group;
  }
  if (!rest) return;
  for (int k = 0; k < 4; ++k) {
    if (!(rest & (1u << k))) continue;
    const cube::FaceCoord fc{faces.face[k], faces.s[k], faces.t[k]};
    for (int slot = 0; slot < 2; ++slot) {
      const int lv = slot == 0 ? m[k].level : m[k].next;
      if (lv < 0) break;
      const TextureLevel& l = tex.levelInUse(lv);
      const int n = l.width;
      if (m[k].linear) {  // filterCubeLevel's interior case, kept for the kernel
        const float x = fc.s * float(n) - 0.5f, y = fc.t * float(n) - 0.5f;
        const int i0 = floorToInt(x), j0 = floorToInt(y);
        if (i0 >= 0 && j0 >= 0 && i0 + 1 < n && j0 + 1 < n) {
          const uint32_t* row0 = l.texels.data() + l.index(i0, j0, fc.face);
          uint32_t* t = texels[slot] + 4 * k;
          t[0] = row0[0];
          t[1] = row0[1];
          t[2] = row0[n];
          t[3] = row0[n + 1];
          a[slot][k] = fracOf(x, i0);
          b[slot][k] = fracOf(y, j0);
          inside[slot] |= 1u << k;
          continue;
        }
      }
      level[slot][k] = filterCubeLevel(l, *iso, Unorm8{}, fc, m[k].linear);  // a seam, a corner, or GL_NEAREST
    }
  }
  for (int slot = 0; slot < 2; ++slot)
    if (inside[slot]) filter::bilinearQuadRgba8(texels[slot], a[slot], b[slot], inside[slot], level[slot]);
  for (int k = 0; k < 4; ++k) {  // sampleChosen's blend
    if (!(rest & (1u << k))) continue;
    out[k] = m[k].next < 0 ? level[0][k] : (1.0f - m[k].weight) * level[0][k] + m[k].weight * level[1][k];
  }
}

// The lanes of a quad on an RGBA8 cube map, each exactly textureGrad(tex, s, r[k], r[1] - r[0],
// r[0] - r[2], bias): every lane keeps its own lambda (the quotient rule at its direction) and
// face, but the footprints that lie inside their face — nearly all of them — are filtered four
// at a time, and what the lanes share (completeness, the decoder, the sampler) is settled once.
// Inside a face, GL_TEXTURE_CUBE_MAP_SEAMLESS changes nothing; at its edges filterCubeLevel
// follows it.
// sampleQuadCube once the lanes' faces are known: the common case's lanes in one kernel,
// else lane by lane.
void sampleQuadCubeFaces(const TextureCube& tex, const SamplerState& s, const CubeQuadFaces& faces, float bias,
                         unsigned lanes, vec4 out[4]) {
  int level = 0;
  float weight[4];
  if (sameBlendedLevels(tex, s, faces, bias, lanes, level, weight)) {
    const TextureLevel &lower = tex.levelInUse(level), &upper = tex.levelInUse(level + 1);
    const filter::CubeLevelRgba8 levels[2] = {{lower.texels.data(), lower.width}, {upper.texels.data(), upper.width}};
    if (s.minFilter == MinFilter::LinearMipmapLinear
            ? filter::trilinearQuadCube(levels[0], levels[1], faces.face, faces.s, faces.t, weight, lanes, out)
            : nearestBlendedCube(levels, faces, weight, lanes, out))
      return;
  } else if (MipChoice m; singleLevelAtOnce(s) && sameSingleLevel(tex, s, faces, bias, lanes, m) &&
                           sampleQuadCubeLevel(tex, m, faces, lanes, out)) {
    return;
  }
  sampleQuadCubeLaneByLane(tex, s, faces, bias, lanes, out);
}

// Whether a cube map's quads go to the kernels: RGBA8 and complete. Otherwise each lane is
// textureGrad's.
bool cubeByKernels(const TextureCube& tex, const SamplerState& s) {
  return !tex.isFloat() && !tex.isSrgb() && complete(tex, s);
}

// The lanes of a quad on an RGBA8 cube map, each exactly textureGrad(tex, s, r[k], r[1] - r[0],
// r[0] - r[2], bias): every lane keeps its own lambda (the quotient rule at its direction) and
// face, but the footprints that lie inside their face — nearly all of them — are filtered four
// at a time, and what the lanes share (completeness, the decoder, the sampler) is settled once.
// Inside a face, GL_TEXTURE_CUBE_MAP_SEAMLESS changes nothing; at its edges filterCubeLevel
// follows it.
void sampleQuadCube(const TextureCube& tex, const SamplerState& s, const Vec3x4& r, float bias,
                    unsigned lanes, vec4 out[4]) {
  if (!cubeByKernels(tex, s)) {
    const vec3 dx = r.lane(1) - r.lane(0), dy = r.lane(0) - r.lane(2);
    for (int k = 0; k < 4; ++k)
      if (lanes & (1u << k)) out[k] = textureGrad(tex, s, r.lane(k), dx, dy, bias);
    return;
  }
  sampleQuadCubeFaces(tex, s, cubeQuadFaces(tex, r, !lambdaFree(s)), bias, lanes, out);
}

// Two quads (lanes 0-3 and 4-7): where both are the common case, each quad's lanes blending
// one pair of levels, all sixteen footprints in one kernel (filter::trilinearQuadPairCube);
// where each reads one level with GL_LINEAR or GL_NEAREST, both quads' eight in
// filter::bilinearQuadPairCube or filter::nearestQuadPairCube;
// otherwise each quad as sampleQuadCube.
void sampleQuadPairCube(const TextureCube& tex, const SamplerState& s, const Vec3x4 r[2], float bias,
                        unsigned lanes, vec4 out[8]) {
  if (!cubeByKernels(tex, s)) {
    sampleQuadCube(tex, s, r[0], bias, lanes & 0xfu, out);
    sampleQuadCube(tex, s, r[1], bias, (lanes >> 4) & 0xfu, out + 4);
    return;
  }
  CubeQuadFaces faces[2];
  const unsigned quadLanes[2] = {lanes & 0xfu, (lanes >> 4) & 0xfu};
  int level[2];
  float weight[8];
  const bool trilinear = s.minFilter == MinFilter::LinearMipmapLinear;  // never lambda-free
  if (!trilinear) cubePairFaces(tex, r, !lambdaFree(s), faces);
  if (trilinear && cubePairBlended(tex, s, r, bias, lanes, faces, level, weight)) {
    const filter::CubeQuadLanes quads[2] = {{faces[0].face, faces[0].s, faces[0].t, weight},
                                            {faces[1].face, faces[1].s, faces[1].t, weight + 4}};
    const unsigned written =
        filter::trilinearQuadPairCube(&tex.levelInUse(level[0]), &tex.levelInUse(level[1]), quads, lanes, out);
    for (int q = 0; q < 2; ++q) {
      if (!quadLanes[q] || (written & (1u << q))) continue;
      // A quad the kernel refused (across a face's edge) is one trilinearQuadCube refuses
      // too: lane by lane at once, as sampleQuadCubeFaces would after it.
      if (written & filter::kCubePairKernelRan)
        sampleQuadCubeLaneByLane(tex, s, faces[q], bias, quadLanes[q], out + 4 * q);
      else
        sampleQuadCubeFaces(tex, s, faces[q], bias, quadLanes[q], out + 4 * q);
    }
    return;
  }
  // Each quad on one level alone (sameSingleLevel): both quads' GL_LINEAR footprints, or both
  // quads' GL_NEAREST texels, in one kernel, else each quad's by sampleQuadCubeLevel; any
  // other quad as sampleQuadCubeFaces.
  MipChoice m[2];
  const bool single[2] = {sameSingleLevel(tex, s, faces[0], bias, quadLanes[0], m[0]),
                          sameSingleLevel(tex, s, faces[1], bias, quadLanes[1], m[1])};
  if (single[0] && single[1] && m[0].linear == m[1].linear) {
    const TextureLevel &l0 = tex.levelInUse(m[0].level), &l1 = tex.levelInUse(m[1].level);
    const filter::CubeLevelRgba8 levels[2] = {{l0.texels.data(), l0.width}, {l1.texels.data(), l1.width}};
    const filter::CubeQuadLanes quads[2] = {{faces[0].face, faces[0].s, faces[0].t, nullptr},
                                            {faces[1].face, faces[1].s, faces[1].t, nullptr}};
    if (m[0].linear ? filter::bilinearQuadPairCube(levels, quads, lanes, out)
                    : filter::nearestQuadPairCube(levels, quads, lanes, out))
      return;
  }
  for (int q = 0; q < 2; ++q) {
    if (!quadLanes[q]) continue;
    if (!single[q]) {  // the quad may still blend one pair of levels
      sampleQuadCubeFaces(tex, s, faces[q], bias, quadLanes[q], out + 4 * q);
    } else if (!sampleQuadCubeLevel(tex, m[q], faces[q], quadLanes[q], out + 4 * q)) {
      sampleQuadCubeLaneByLane(tex, s, faces[q], bias, quadLanes[q], out + 4 * q);
    }
  }
}

template <class T>
vec4 fetch(const T& tex, ivec3 c, int level) {
  const int lv = tex.baseLevel() + level;
  if (level < 0 || lv >= tex.levelCount() || lv > tex.lastLevel()) return vec4(0);
  const TextureLevel& l = tex.level(lv);
  if (c.x < 0 || c.y < 0 || c.z < 0 || c.x >= l.width || c.y >= l.height || c.z >= l.depth) return vec4(0);
  return withDecoder(tex, [&](const auto& decode) { return decode(l, l.index(c.x, c.y, c.z)); });
}

ivec3 sizeOf(const Texture& tex, int lod) {
  const int lv = tex.baseLevel() + lod;
  if (lod < 0 || lv >= tex.levelCount()) return ivec3(0);
  return ivec3(tex.width(lv), tex.height(lv), tex.depth(lv));
}

vec2 queryLod(const Texture& tex, const SamplerState& s, float lambdaBase) {
  const float computed = lambdaBase + s.lodBias;
  float lod = std::clamp(std::isnan(computed) ? 0.0f : computed, s.minLod, s.maxLod);
  lod = std::clamp(lod, 0.0f, float(tex.lastLevel() - tex.baseLevel()));
  float accessed = lod;
  if (!usesMipmaps(s.minFilter)) accessed = 0.0f;
  else if (s.minFilter == MinFilter::NearestMipmapNearest || s.minFilter == MinFilter::LinearMipmapNearest)
    accessed = std::max(0.0f, std::ceil(lod + 0.5f) - 1.0f);
  return vec2(accessed, computed);
}

}  // namespace

// --- the API -------------------------------------------------------------------------------

vec4 textureGrad(const Texture1D& tex, const SamplerState& s, float c, float dx, float dy, float bias) {
  if (!complete(tex, s)) return kIncomplete;  // before lambda, which reads the base level
  return sampleGeneric(tex, s, vec3(c, 0, 0), 1, lambdaOf<1>(tex, s, vec3(dx, 0, 0), vec3(dy, 0, 0)) + s.lodBias + bias);
}
vec4 textureGrad(const Texture2D& tex, const SamplerState& s, vec2 c, vec2 dx, vec2 dy, float bias) {
  return sample2D(tex, s, c, dx, dy, bias, 0, ivec2(0), false, 0.0f);
}
void textureQuad(const Texture2D& tex, const SamplerState& s, const vec2 c[4], float bias, vec4 out[4],
                 unsigned lanes) {
  sampleQuad2D(tex, s, c, bias, lanes & 0xfu, out);
}
void textureQuadPair(const Texture2D& tex, const SamplerState& s, const vec2 c[8], float bias, vec4 out[8],
                     unsigned lanes) {
  sampleQuadPair2D(tex, s, c, bias, lanes & 0xffu, out);
}
void textureQuads(const Texture2D& tex, const SamplerState& s, const vec2* c, int count, float bias, vec4* out,
                  unsigned lanes) {
  switch (count) {
    case 1: return sampleQuad2D(tex, s, c, bias, lanes & 0xfu, out);
    case 2: return sampleQuadPair2D(tex, s, c, bias, lanes & 0xffu, out);
    case 3: return sampleQuadBatch2D<3>(tex, s, c, bias, lanes & 0xfffu, out);
    case 4: return sampleQuadBatch2D<4>(tex, s, c, bias, lanes & 0xffffu, out);
    default: throw Error("textureQuads: count " + std::to_string(count) + " is not 1 to 4");
  }
}
// The red channels of the running lanes of out.
void redOf(const vec4* out, unsigned lanes, float* red) {
  for (unsigned running = lanes; running; running &= running - 1) {
    const int k = std::countr_zero(running);
    red[k] = out[k].r;
  }
}

// textureQuadsRed of Count quads (2 to 4) in the common case (commonTrilinear), their levels
// chosen as sampleQuadBatch2D and sampleQuadPair2D choose them (quadLevelsBatch): where all
// read one and the same level alone, in bilinearQuadBatchRed; else, or where that kernel
// cannot take a coordinate, as those two sample them at those levels, and their red channels.
template <int Count>
void quadsRedCommon(const Texture& tex, const SamplerState& s, const vec2* c, float bias, unsigned lanes,
                    float* red) {
  const filter::QuadWrap wrap = filter::quadWrap(s.wrapS, s.wrapT, tex.pow2Levels(), s.borderColor);
#if defined(__SSE2__)
  // Every quad magnified, without lambda: with no bias and minLod <= 0, lambda <= 0 exactly
  // where rho^2 <= 1 (fastlog2 and log2 are 0 at 1 and below it below), and levelsAt gives
  // the base level alone (NaN fails the test and takes the general path).
  if (s.lodBias == 0.0f && bias == 0.0f && s.minLod <= 0.0f) {
    constexpr int kAll = (1 << Count) - 1;
    if ((_mm_movemask_ps(_mm_cmple_ps(quadRho2s<Count>(tex, c), _mm_set1_ps(1.0f))) & kAll) == kAll) {
      const TextureLevel& l = tex.levelInUse(tex.baseLevel());
      if (filter::bilinearQuadBatchRed({l.texels.data(), l.width, l.height}, wrap, c, Count, lanes, red)) return;
    }
  }
#endif
  QuadLevels m[Count];
  quadLevelsBatch<Count, false>(tex, s, c, bias, m);  // mostly one level: no guesses (bump was 1.3 % slower)
  bool oneLevel = true;
  for (int q = 0; q < Count; ++q) oneLevel = oneLevel && !m[q].blended && m[q].level == m[0].level;
  if (oneLevel) {
    const TextureLevel& l = tex.levelInUse(m[0].level);
    if (filter::bilinearQuadBatchRed({l.texels.data(), l.width, l.height}, wrap, c, Count, lanes, red)) return;
  }
  vec4 out[4 * Count];
  if constexpr (Count == 2)
    sampleQuadPairAt(tex, s, c, bias, lanes, m, out);
  else
    sampleQuadBatchAt<Count>(tex, s, c, bias, lanes, m, out);
  redOf(out, lanes, red);
}

void textureQuadsRed(const Texture2D& tex, const SamplerState& s, const vec2* c, int count, float bias, float* red,
                     unsigned lanes) {
  if (count < 1 || count > 4) throw Error("textureQuadsRed: count " + std::to_string(count) + " is not 1 to 4");
  lanes &= count == 4 ? 0xffffu : (1u << (4 * count)) - 1u;
  if (count >= 2 && commonTrilinear(tex, s)) {
    if (count == 2) return quadsRedCommon<2>(tex, s, c, bias, lanes, red);
    if (count == 3) return quadsRedCommon<3>(tex, s, c, bias, lanes, red);
    return quadsRedCommon<4>(tex, s, c, bias, lanes, red);
  }
  vec4 out[16];
  textureQuads(tex, s, c, count, bias, out, lanes);
  redOf(out, lanes, red);
}
void textureQuad(const TextureCube& tex, const SamplerState& s, const vec3 r[4], float bias, vec4 out[4],
                 unsigned lanes) {
  sampleQuadCube(tex, s, lanesOf(r), bias, lanes & 0xfu, out);
}
void textureQuadPair(const TextureCube& tex, const SamplerState& s, const vec3 r[8], float bias, vec4 out[8],
                     unsigned lanes) {
  const Vec3x4 quads[2] = {lanesOf(r), lanesOf(r + 4)};
  sampleQuadPairCube(tex, s, quads, bias, lanes & 0xffu, out);
}
void textureQuad(const TextureCube& tex, const SamplerState& s, const Vec3x4& r, float bias, vec4 out[4],
                 unsigned lanes) {
  sampleQuadCube(tex, s, r, bias, lanes & 0xfu, out);
}
void textureQuadPair(const TextureCube& tex, const SamplerState& s, const Vec3x4 r[2], float bias,
                     vec4 out[8], unsigned lanes) {
  sampleQuadPairCube(tex, s, r, bias, lanes & 0xffu, out);
}
vec4 textureGrad(const Texture3D& tex, const SamplerState& s, vec3 c, vec3 dx, vec3 dy, float bias) {
  if (!complete(tex, s)) return kIncomplete;
  SamplerState iso = s;
  if (iso.minFilter == MinFilter::EWA) iso.minFilter = MinFilter::LinearMipmapLinear;
  return sampleGeneric(tex, iso, c, 3, lambdaOf<3>(tex, s, dx, dy) + s.lodBias + bias);
}
vec4 textureGrad(const Texture2DArray& tex, const SamplerState& s, vec3 c, vec2 dx, vec2 dy, float bias) {
  return sample2D(tex, s, vec2(c), dx, dy, bias, arrayLayer(tex, c.z), ivec2(0), false, 0.0f);
}
vec4 textureGrad(const TextureCube& tex, const SamplerState& s, vec3 r, vec3 dx, vec3 dy, float bias) {
  if (!complete(tex, s)) return kIncomplete;
  SamplerState iso = s;
  if (iso.minFilter == MinFilter::EWA) iso.minFilter = MinFilter::LinearMipmapLinear;
  return sampleCube(tex, iso, r, cubeLambda(tex, s, r, dx, dy) + s.lodBias + bias);
}

vec4 textureLod(const Texture1D& tex, const SamplerState& s, float c, float lod) {
  return sampleGeneric(tex, s, vec3(c, 0, 0), 1, lod + s.lodBias);
}
vec4 textureLod(const Texture2D& tex, const SamplerState& s, vec2 c, float lod) {
  return sample2D(tex, s, c, vec2(0), vec2(0), 0.0f, 0, ivec2(0), true, lod);
}
vec4 textureLod(const Texture3D& tex, const SamplerState& s, vec3 c, float lod) {
  return sampleGeneric(tex, s, c, 3, lod + s.lodBias);
}
vec4 textureLod(const Texture2DArray& tex, const SamplerState& s, vec3 c, float lod) {
  return sample2D(tex, s, vec2(c), vec2(0), vec2(0), 0.0f, arrayLayer(tex, c.z), ivec2(0), true, lod);
}
vec4 textureLod(const TextureCube& tex, const SamplerState& s, vec3 r, float lod) {
  SamplerState iso = s;
  if (iso.minFilter == MinFilter::EWA) iso.minFilter = MinFilter::LinearMipmapLinear;
  return sampleCube(tex, iso, r, lod + s.lodBias);
}

vec4 textureGradOffset(const Texture2D& tex, const SamplerState& s, vec2 c, vec2 dx, vec2 dy, ivec2 offset,
                       float bias) {
  return sample2D(tex, s, c, dx, dy, bias, 0, offset, false, 0.0f);
}
vec4 textureLodOffset(const Texture2D& tex, const SamplerState& s, vec2 c, float lod, ivec2 offset) {
  return sample2D(tex, s, c, vec2(0), vec2(0), 0.0f, 0, offset, true, lod);
}

vec4 texelFetch(const Texture1D& tex, int c, int level) { return fetch(tex, ivec3(c, 0, 0), level); }
vec4 texelFetch(const Texture2D& tex, ivec2 c, int level) { return fetch(tex, ivec3(c, 0), level); }
vec4 texelFetch(const Texture3D& tex, ivec3 c, int level) { return fetch(tex, c, level); }
vec4 texelFetch(const Texture2DArray& tex, ivec3 c, int level) { return fetch(tex, c, level); }

int textureSize(const Texture1D& tex, int lod) { return sizeOf(tex, lod).x; }
ivec2 textureSize(const Texture2D& tex, int lod) { return ivec2(sizeOf(tex, lod)); }
ivec3 textureSize(const Texture3D& tex, int lod) { return sizeOf(tex, lod); }
ivec3 textureSize(const Texture2DArray& tex, int lod) { return sizeOf(tex, lod); }
ivec2 textureSize(const TextureCube& tex, int lod) { return ivec2(sizeOf(tex, lod)); }

vec2 textureQueryLod(const Texture2D& tex, const SamplerState& s, vec2 dx, vec2 dy) {
  if (tex.baseLevel() >= tex.levelCount()) return vec2(0);
  return queryLod(tex, s, lambdaOf<2>(tex, s, vec3(dx, 0), vec3(dy, 0)));
}
vec2 textureQueryLod(const TextureCube& tex, const SamplerState& s, vec3 r, vec3 dx, vec3 dy) {
  if (tex.baseLevel() >= tex.levelCount()) return vec2(0);
  return queryLod(tex, s, cubeLambda(tex, s, r, dx, dy));
}

}  // namespace texel
