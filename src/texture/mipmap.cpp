// glGenerateMipmap (§8.14.4) for every target.
#include <algorithm>
#include <cmath>

#include "texel/error.hpp"
#include "texel/texture/texture.hpp"

namespace texel {

namespace {

unsigned channel(uint32_t p, int c) { return (p >> (8 * c)) & 0xffu; }

// Reads a texel of an 8-bit level as linear RGBA (sRGB decoded), or of a float level.
struct LinearReader {
  const TextureLevel& l;
  bool srgb;
  vec4 operator()(int x, int y, int z) const {
    if (!l.texelsF.empty()) return l.texelsF[l.index(x, y, z)];
    const uint32_t p = l.texels[l.index(x, y, z)];
    const float* table = srgbDecodeTable();
    vec4 c(float(channel(p, 0)), float(channel(p, 1)), float(channel(p, 2)), float(channel(p, 3)));
    c *= 1.0f / 255.0f;
    if (srgb) c = vec4(table[channel(p, 0)], table[channel(p, 1)], table[channel(p, 2)], c.a);
    return c;
  }
};

// One axis of the reduction: which parent texels, with which weights, make child texel i.
// Even parent (or size 1): the box of 2i and 2i+1. Odd parent > 1: the linear sample at the
// child's centre, (i + 1/2) * parent / child - 1/2, clamped to the edge.
struct Taps {
  int i0, i1;
  float w1;  // weight of i1; i0 gets 1 - w1
};
Taps taps(int i, int parent, int child) {
  if (parent == 1) return {0, 0, 0.0f};
  if (parent % 2 == 0) return {2 * i, 2 * i + 1, 0.5f};
  const float u = (float(i) + 0.5f) * float(parent) / float(child) - 0.5f;
  const int f = int(std::floor(u));
  return {std::clamp(f, 0, parent - 1), std::clamp(f + 1, 0, parent - 1), u - float(f)};
}

// (a + b + 1) >> 1 in each of the four bytes at once.
uint32_t averageBytes(uint32_t a, uint32_t b) { return (a | b) - (((a ^ b) & 0xfefefefeu) >> 1); }

// The 8-bit rule below for a parent of even width and height, each layer on its own: every
// weight is 1/2, so the child texel is avg(avg(t00, t10), avg(t01, t11)) per channel, with
// avg(a, b) = a + (((b - a) 128 + 128) >> 8) = (a + b + 1) >> 1.
void boxEven8(const TextureLevel& p, TextureLevel& c) {
  for (int z = 0; z < c.depth; ++z)
    for (int y = 0; y < c.height; ++y) {
      const uint32_t* r0 = p.texels.data() + p.index(0, 2 * y, z);
      const uint32_t* r1 = r0 + p.width;
      uint32_t* out = c.texels.data() + c.index(0, y, z);
      for (int x = 0; x < c.width; ++x)
        out[x] = averageBytes(averageBytes(r0[2 * x], r0[2 * x + 1]), averageBytes(r1[2 * x], r1[2 * x + 1]));
    }
}

}  // namespace

void Texture::generateMipmaps() {
  if (levels_.empty()) throw Error("glGenerateMipmap: the texture has no level 0");
  const int base = std::min(baseLevel_, levelCount() - 1);
  levels_.resize(size_t(base) + 1);
  levelsChanged();
  const bool is3D = target_ == TextureTarget::Texture3D;
  const FormatInfo& f = formatInfo(format_);
  for (;;) {
    const TextureLevel& p = levels_.back();
    if (p.width == 1 && p.height == 1 && (!is3D || p.depth == 1)) break;
    const int w = std::max(1, p.width / 2), h = std::max(1, p.height / 2), d = is3D ? std::max(1, p.depth / 2) : p.depth;
    TextureLevel c{w, h, d, {}, {}};
    const size_t count = c.texelCount();
    const LinearReader read{p, f.isSrgb};
    if (!f.isFloat && !f.isSrgb) {
      // 8-bit UNORM, as Mesa's glGenerateMipmap computes it (a linear blit in 8-bit fixed
      // point): lerp(a, b, w) = a + (((b - a) w + 128) >> 8) with 8-bit weights, along x, then
      // y (then z). For an even parent every weight is 1/2 (128), which makes the box
      // ((a + b + 1) >> 1 + (c + d + 1) >> 1 + 1) >> 1, within 1 of (a + b + c + d + 2) >> 2.
      c.texels.resize(count);
      if (!is3D && p.width % 2 == 0 && p.height % 2 == 0) {
        boxEven8(p, c);
        specify8(levelCount(), w, h, d, std::move(c.texels));
        continue;
      }
      auto weight = [](const Taps& t) { return t.i0 == t.i1 ? 0 : int(std::lrint(t.w1 * 256.0f)); };
      auto lerp = [](int a, int b, int weight8) { return a + (((b - a) * weight8 + 128) >> 8); };
      for (int z = 0; z < d; ++z)
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const Taps tx = taps(x, p.width, w), ty = taps(y, p.height, h);
            const Taps tz = is3D ? taps(z, p.depth, d) : Taps{z, z, 0.0f};
            const int wx = weight(tx), wy = weight(ty), wz = is3D ? weight(tz) : 0;
            uint32_t out = 0;
            for (int ch = 0; ch < 4; ++ch) {
              int slice[2];
              for (int k = 0; k < 2; ++k) {
                const int zz = k ? tz.i1 : tz.i0;
                auto row = [&](int yy) {
                  return lerp(int(channel(p.texel(tx.i0, yy, zz), ch)), int(channel(p.texel(tx.i1, yy, zz), ch)), wx);
                };
                slice[k] = lerp(row(ty.i0), row(ty.i1), wy);
              }
              out |= unsigned(lerp(slice[0], slice[1], wz)) << (8 * ch);
            }
            c.texels[c.index(x, y, z)] = out;
          }
      specify8(levelCount(), w, h, d, std::move(c.texels));  // checks the memory budget as an upload does
      continue;
    }
    {  // sRGB (in linear space) and float formats: in float
      std::vector<vec4> rgba(count);
      for (int z = 0; z < d; ++z)
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const Taps tx = taps(x, p.width, w), ty = taps(y, p.height, h);
            const Taps tz = is3D ? taps(z, p.depth, d) : Taps{z, z, 0.0f};
            vec4 sum(0);
            for (int k = 0; k < 8; ++k) {
              const float wx = (k & 1) ? tx.w1 : 1 - tx.w1, wy = (k & 2) ? ty.w1 : 1 - ty.w1,
                          wz = (k & 4) ? tz.w1 : 1 - tz.w1;
              const float weight = wx * wy * wz;
              if (weight == 0.0f) continue;
              sum += weight * read((k & 1) ? tx.i1 : tx.i0, (k & 2) ? ty.i1 : ty.i0, (k & 4) ? tz.i1 : tz.i0);
            }
            // sRGB: averaged in linear space, stored encoded again.
            rgba[c.index(x, y, z)] =
                f.isSrgb ? vec4(linearToSrgb(sum.r), linearToSrgb(sum.g), linearToSrgb(sum.b), sum.a) : sum;
          }
      specify(levelCount(), w, h, d, rgba);  // rounds (8-bit, half) as an upload would
    }
  }
  levelsChanged();
}

}  // namespace texel
