// Named procedural images (texel/image/procedural.hpp): checkerboards, the slides' orange
// (peel colour and dimple height map), fBm noise, bricks, ramps, marble and wood.
#include "texel/image/procedural.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "texel/error.hpp"
#include "texel/hash.hpp"
#include "texel/image/checker.hpp"
#include "texel/scene/builtin.hpp"

namespace texel {

namespace {

constexpr float kPi = 3.14159265358979f;

// An integer hash of a lattice point and the seed (a murmur-style finaliser): the same bits
// everywhere, unlike std::uniform_*_distribution.
uint32_t hash3(uint32_t x, uint32_t y, uint32_t s) {
  return lowbias32(x * 0x8da6b343u ^ y * 0xd8163841u ^ s * 0xcb1ab31fu);
}
float unit(uint32_t h) { return hashToUnit(h); }  // [0, 1)

int wrapIndex(int i, int n) { return ((i % n) + n) % n; }
float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }  // Perlin's quintic
float smoothstep01(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Eight unit gradient directions: no sin/cos, so no libm differences between platforms.
constexpr float kS = 0.70710678f;
constexpr vec2 kGradients[8] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {kS, kS}, {-kS, kS}, {kS, -kS}, {-kS, -kS}};

vec3 rgb(const vec4& c) { return vec3(c); }

uint8_t to8(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

Image colorImage(int w, int h) { return Image(w, h, 4, ComponentType::UInt8); }
void put(Image& im, int x, int y, vec3 c) {
  uint8_t* p = im.pixel8(x, y);
  p[0] = to8(c.r);
  p[1] = to8(c.g);
  p[2] = to8(c.b);
  p[3] = 255;
}
void putHeight(Image& im, int x, int y, float d) {
  float* p = im.pixelF(x, y);
  p[0] = p[1] = p[2] = d;
  p[3] = 1.0f;
}

// Noise cells across the image: `scale` across the width, as many across the height as keep
// the cells square (at least one each), so the noise repeats exactly over the image.
ivec2 cellsFor(const ProceduralParams& p) {
  const int cx = std::max(1, int(std::lround(p.scale)));
  const int cy = std::max(1, int(std::lround(p.scale * float(p.height) / float(p.width))));
  return {cx, cy};
}

// (s, t) of texel (x, y) times the cells: the noise's coordinates.
vec2 noiseAt(int x, int y, const ProceduralParams& p, ivec2 cells) {
  return {(float(x) + 0.5f) / float(p.width) * float(cells.x), (float(y) + 0.5f) / float(p.height) * float(cells.y)};
}

vec4 colorOr(const ProceduralParams& p, size_t i, vec4 fallback) { return i < p.colors.size() ? p.colors[i] : fallback; }

Image checker(const ProceduralParams& p) {
  const vec4 a = colorOr(p, 0, vec4(1)), b = colorOr(p, 1, vec4(0, 0, 0, 1));
  const int square = std::max(1, p.width / p.squares);
  auto c8 = [](vec4 c) { return RGBA8{to8(c.r), to8(c.g), to8(c.b), to8(c.a)}; };
  return checkerImage(p.width, p.height, square, c8(a), c8(b));
}

// The orange's peel: its colour mixed towards a deeper orange by low-frequency fBm (the
// mottling), darkened a little by fine noise (the pores).
Image orange(const ProceduralParams& p) {
  const vec3 light = rgb(colorOr(p, 0, vec4(0.98f, 0.55f, 0.08f, 1))), deep = rgb(colorOr(p, 1, vec4(0.86f, 0.36f, 0.02f, 1)));
  Image im = colorImage(p.width, p.height);
  const ivec2 coarse = cellsFor(p), fine = coarse * 8;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const float m = 0.5f + 0.5f * periodicFbm(noiseAt(x, y, p, coarse), coarse, 4, 0.5f, p.seed);
      const float pores = 0.5f + 0.5f * periodicNoise(noiseAt(x, y, p, fine), fine, p.seed + 17u);
      const vec3 c = mix(light, deep, std::clamp(p.mottle * (2.0f * m - 0.3f), 0.0f, 1.0f));
      put(im, x, y, c * (1.0f - 0.15f * p.mottle * pores));
    }
  return im;
}

// Dimples: one per cell of a jittered grid (so they spread evenly, as an orange's pores do),
// each a smooth bowl d = 1 - depth (1 - (r/R)^2)^2 within its radius R; where bowls overlap
// the deeper one wins. Distances wrap around the image so the map tiles (u around a sphere).
Image dimples(const ProceduralParams& p) {
  const int w = p.width, h = p.height;
  const int nx = std::max(1, int(std::lround(std::sqrt(float(p.count) * float(w) / float(h)))));
  const int ny = std::max(1, int(std::lround(float(p.count) / float(nx))));
  const float cw = float(w) / float(nx), ch = float(h) / float(ny);
  struct Dimple {
    float x, y, r;
  };
  std::vector<Dimple> cells(size_t(nx) * size_t(ny));
  float rMax = 0.0f;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const uint32_t a = hash3(uint32_t(i), uint32_t(j), p.seed), b = hash3(uint32_t(i), uint32_t(j), p.seed + 1u),
                     c = hash3(uint32_t(i), uint32_t(j), p.seed + 2u);
      Dimple& d = cells[size_t(j) * size_t(nx) + size_t(i)];
      d.x = (float(i) + 0.5f + 0.8f * (unit(a) - 0.5f)) * cw;
      d.y = (float(j) + 0.5f + 0.8f * (unit(b) - 0.5f)) * ch;
      d.r = p.radius * float(h) * (0.7f + 0.6f * unit(c));
      rMax = std::max(rMax, d.r);
    }
  const int kx = int(std::ceil(rMax / cw)) + 1, ky = int(std::ceil(rMax / ch)) + 1;
  Image im(w, h, 4, ComponentType::Float32);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float px = float(x) + 0.5f, py = float(y) + 0.5f;
      const int ci = int(px / cw), cj = int(py / ch);
      float bowl = 0.0f;
      for (int dj = -ky; dj <= ky; ++dj)
        for (int di = -kx; di <= kx; ++di) {
          const Dimple& d = cells[size_t(wrapIndex(cj + dj, ny)) * size_t(nx) + size_t(wrapIndex(ci + di, nx))];
          float dx = std::abs(px - d.x), dy = std::abs(py - d.y);
          dx = std::min(dx, float(w) - dx);  // the nearest copy on the torus
          dy = std::min(dy, float(h) - dy);
          const float q2 = (dx * dx + dy * dy) / (d.r * d.r);
          if (q2 < 1.0f) bowl = std::max(bowl, (1.0f - q2) * (1.0f - q2));
        }
      putHeight(im, x, y, 1.0f - p.depth * bowl);
    }
  return im;
}

Image fbm(const ProceduralParams& p) {
  Image im(p.width, p.height, 4, ComponentType::Float32);
  const ivec2 cells = cellsFor(p);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      putHeight(im, x, y,
                std::clamp(0.5f + 0.5f * periodicFbm(noiseAt(x, y, p, cells), cells, p.octaves, p.gain, p.seed), 0.0f, 1.0f));
  return im;
}

// Running bond: rows of `bricks.x` bricks, every other row shifted by half a brick. Returns
// the distance (pixels) from texel (x, y) to its brick's edge and the brick's (column, row).
struct BrickHit {
  float edge;
  int column, row;
};
BrickHit brickAt(const ProceduralParams& p, int x, int y) {
  const float bw = float(p.width) / float(p.bricks.x), bh = float(p.height) / float(p.bricks.y);
  const float py = float(y) + 0.5f;
  const int row = std::min(p.bricks.y - 1, int(py / bh));
  const float px = float(x) + 0.5f + ((row & 1) ? 0.5f * bw : 0.0f);
  const int col = int(px / bw);
  const float lx = px - float(col) * bw, ly = py - float(row) * bh;
  return {std::min(std::min(lx, bw - lx), std::min(ly, bh - ly)), wrapIndex(col, p.bricks.x), row};
}

Image bricks(const ProceduralParams& p) {
  const vec3 brick = rgb(colorOr(p, 0, vec4(0.62f, 0.25f, 0.16f, 1))), mortar = rgb(colorOr(p, 1, vec4(0.78f, 0.76f, 0.7f, 1)));
  const float m = 0.5f * p.mortar * float(p.height) / float(p.bricks.y);
  const ivec2 cells = cellsFor(p) * 4;
  Image im = colorImage(p.width, p.height);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const BrickHit b = brickAt(p, x, y);
      const float grain = 0.06f * periodicNoise(noiseAt(x, y, p, cells), cells, p.seed + 5u);
      if (b.edge < m) {
        put(im, x, y, mortar * (1.0f + grain));
      } else {
        const float shade = 0.85f + 0.3f * unit(hash3(uint32_t(b.column), uint32_t(b.row), p.seed));
        put(im, x, y, brick * (shade + grain));
      }
    }
  return im;
}

Image brickHeight(const ProceduralParams& p) {
  const float m = 0.5f * p.mortar * float(p.height) / float(p.bricks.y);
  Image im(p.width, p.height, 4, ComponentType::Float32);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) putHeight(im, x, y, smoothstep01(m, 2.0f * m + 0.5f, brickAt(p, x, y).edge));
  return im;
}

Image ramp(const ProceduralParams& p) {
  Image im(p.width, p.height, 4, ComponentType::Float32);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const float s = p.axis == 0 ? (float(x) + 0.5f) / float(p.width) : (float(y) + 0.5f) / float(p.height);
      putHeight(im, x, y, p.from + (p.to - p.from) * s);
    }
  return im;
}

// Marble: k dark veins where sin(pi (k s + turbulence fbm / 4)) crosses zero (k = scale, so it tiles).
Image marble(const ProceduralParams& p) {
  const vec3 stone = rgb(colorOr(p, 0, vec4(0.93f, 0.92f, 0.89f, 1))), vein = rgb(colorOr(p, 1, vec4(0.32f, 0.34f, 0.42f, 1)));
  const ivec2 cells = cellsFor(p);
  Image im = colorImage(p.width, p.height);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const float n = periodicFbm(noiseAt(x, y, p, cells), cells, 4, 0.5f, p.seed);
      const float s = (float(x) + 0.5f) / float(p.width);
      const float v = 1.0f - std::abs(std::sin(kPi * (float(cells.x) * s + 0.25f * p.turbulence * n)));
      put(im, x, y, mix(stone * (0.94f + 0.06f * n), vein, 0.85f * std::pow(v, 5.0f)));
    }
  return im;
}

// Wood: rings fract(rings * 2r + turbulence fbm / 8) about the centre, dark late wood at the
// ring's end.
Image wood(const ProceduralParams& p) {
  const vec3 early = rgb(colorOr(p, 0, vec4(0.8f, 0.58f, 0.34f, 1))), late = rgb(colorOr(p, 1, vec4(0.5f, 0.3f, 0.14f, 1)));
  const ivec2 cells = cellsFor(p);
  Image im = colorImage(p.width, p.height);
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const float s = (float(x) + 0.5f) / float(p.width) - 0.5f, t = (float(y) + 0.5f) / float(p.height) - 0.5f;
      const float n = periodicFbm(noiseAt(x, y, p, cells), cells, 4, 0.5f, p.seed);
      const float r = 2.0f * std::sqrt(s * s + t * t) * p.rings + 0.125f * p.turbulence * n;
      const float ring = r - std::floor(r);
      put(im, x, y, mix(early, late, smoothstep01(0.55f, 0.95f, ring)));
    }
  return im;
}

}  // namespace

float periodicNoise(vec2 p, ivec2 period, unsigned seed) {
  const float fx = std::floor(p.x), fy = std::floor(p.y);
  const int ix = int(fx), iy = int(fy);
  const float x = p.x - fx, y = p.y - fy;
  auto corner = [&](int dx, int dy) {
    const uint32_t h = hash3(uint32_t(wrapIndex(ix + dx, period.x)), uint32_t(wrapIndex(iy + dy, period.y)), seed);
    const vec2 g = kGradients[h & 7u];
    return g.x * (x - float(dx)) + g.y * (y - float(dy));
  };
  const float u = fade(x), v = fade(y);
  const float a = corner(0, 0) + u * (corner(1, 0) - corner(0, 0));
  const float b = corner(0, 1) + u * (corner(1, 1) - corner(0, 1));
  return 1.41421356f * (a + v * (b - a));  // unit gradients reach +-1/sqrt(2)
}

float periodicFbm(vec2 p, ivec2 period, int octaves, float gain, unsigned seed) {
  float sum = 0.0f, norm = 0.0f, amplitude = 1.0f;
  for (int i = 0; i < octaves; ++i) {
    sum += amplitude * periodicNoise(p * float(1 << i), period * (1 << i), seed + unsigned(i) * 101u);
    norm += amplitude;
    amplitude *= gain;
  }
  return norm > 0.0f ? sum / norm : 0.0f;
}

// A tangent-space normal map of hemispherical domes, one per grid cell: within radius R of
// a cell's centre the unit sphere's normal (dx / R, dy / R, sqrt(1 - (r / R)^2)), elsewhere
// (0, 0, 1); stored as (n + 1) / 2 with +y along +t (the generator's rows), the OpenGL/glTF
// convention the normal-map shader reads.
Image domes(const ProceduralParams& p) {
  Image image(p.width, p.height, 4);
  const float cell = float(p.width) / float(p.squares), R = 0.42f;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const float cx = (float(x) + 0.5f) / cell, cy = (float(y) + 0.5f) / cell;
      const vec2 d(cx - std::floor(cx) - 0.5f, cy - std::floor(cy) - 0.5f);
      const float r = length(d);
      vec3 n(0, 0, 1);
      if (r < R) n = vec3(d / R, std::sqrt(std::max(0.0f, 1.0f - (r / R) * (r / R))));
      uint8_t* px = image.pixel8(x, y);
      for (int c = 0; c < 3; ++c) px[c] = to8(0.5f * n[c] + 0.5f);
      px[3] = 255;
    }
  return image;
}

const std::vector<ProceduralInfo>& proceduralImages() {
  static const std::vector<ProceduralInfo> infos = {
      {"checker", "two-colour checkerboard", false, {"size", "squares", "colors"}, {256, 256}, 2},
      {"slides-checker", "the slides' 64x64 checkerboard, 8-texel squares (\"Creating a Texture Image\")", false,
       {"magenta"}, {64, 64}, 0},
      {"orange", "an orange's peel colour with a subtle mottling", false, {"size", "seed", "colors", "scale", "mottle"},
       {512, 256}, 2},
      {"dimples", "height map of many small round dimples (the orange's bump map)", true,
       {"size", "seed", "count", "radius", "depth"}, {1024, 512}, 0},
      {"fbm", "fractal Brownian motion (gradient noise), grey 0..1", true, {"size", "seed", "scale", "octaves", "gain"},
       {256, 256}, 0},
      {"bricks", "a running-bond brick wall's colour", false, {"size", "seed", "colors", "bricks", "mortar", "scale"},
       {256, 256}, 2},
      {"brick-height", "the brick wall as a height map: bricks 1, mortar 0", true, {"size", "bricks", "mortar"},
       {256, 256}, 0},
      {"domes", "a tangent-space normal map of a grid of hemispherical domes (for the normal-map shader)", false,
       {"size", "squares"}, {256, 256}, 0},
      {"ramp", "a linear ramp from `from` to `to` along u or v", true, {"size", "axis", "from", "to"}, {256, 256}, 0},
      {"marble", "veined marble", false, {"size", "seed", "colors", "scale", "turbulence"}, {256, 256}, 2},
      {"wood", "wood rings about the image centre", false, {"size", "seed", "colors", "rings", "turbulence", "scale"},
       {256, 256}, 2},
  };
  return infos;
}

const ProceduralInfo* findProcedural(const std::string& name) {
  for (const ProceduralInfo& i : proceduralImages())
    if (i.name == name) return &i;
  return nullptr;
}

Image makeProcedural(const std::string& name, const ProceduralParams& given) {
  ProceduralParams p = given;
  const ProceduralInfo* info = findProcedural(name);
  if (!info) {
    std::string names;
    for (const ProceduralInfo& i : proceduralImages()) names += (names.empty() ? "" : ", ") + i.name;
    throw Error("unknown procedural image '" + name + "' (expected one of: " + names + ")");
  }
  if (p.width == 0 && p.height == 0) {
    p.width = info->defaultSize.x;
    p.height = info->defaultSize.y;
  }
  if (p.width < 1 || p.height < 1 || p.width > 8192 || p.height > 8192)
    throw Error(name + ": size must be 1..8192 on each side");
  if (!p.colors.empty() && int(p.colors.size()) != info->colorCount)
    throw Error(name + ": takes " + std::to_string(info->colorCount) + " colors");
  if (p.squares < 1) throw Error(name + ": squares must be at least 1");
  if (p.octaves < 1 || p.octaves > 12) throw Error(name + ": octaves must be 1..12");
  if (p.count < 1 || p.count > 1000000) throw Error(name + ": count must be 1..1000000");
  if (!(p.radius > 0.0f) || p.radius > 0.5f) throw Error(name + ": radius must be in (0, 0.5]");
  if (p.bricks.x < 1 || p.bricks.y < 1) throw Error(name + ": bricks must be at least [1, 1]");
  if (!(p.mortar >= 0.0f && p.mortar < 1.0f)) throw Error(name + ": mortar must be in [0, 1)");
  if (!(p.scale > 0.0f)) throw Error(name + ": scale must be positive");
  if (p.axis != 0 && p.axis != 1) throw Error(name + ": axis must be u or v");
  if (name == "checker") return checker(p);
  if (name == "slides-checker") return slidesCheckerboard(p.magenta);
  if (name == "orange") return orange(p);
  if (name == "dimples") return dimples(p);
  if (name == "fbm") return fbm(p);
  if (name == "bricks") return bricks(p);
  if (name == "brick-height") return brickHeight(p);
  if (name == "ramp") return ramp(p);
  if (name == "domes") return domes(p);
  if (name == "marble") return marble(p);
  return wood(p);
}

}  // namespace texel
