// Procedural environments (texture/procedural_environment.hpp): the colour along a
// direction, and its baking into a cube map, a lat-long panorama and a sphere map.
#include "texel/texture/procedural_environment.hpp"

#include <algorithm>
#include <cmath>

#include "texel/error.hpp"
#include "texel/shading/environment_map.hpp"
#include "texel/texture/cube.hpp"

namespace texel {

namespace {

float smooth(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Value noise on the integer lattice, and its fractal sum (for the clouds).
float hash(int x, int y) {
  uint32_t h = uint32_t(x) * 374761393u + uint32_t(y) * 668265263u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return float((h ^ (h >> 16)) & 0xffffu) / 65535.0f;
}
float valueNoise(vec2 p) {
  const float fx = std::floor(p.x), fy = std::floor(p.y);
  const int x = int(fx), y = int(fy);
  const float a = smooth(0, 1, p.x - fx), b = smooth(0, 1, p.y - fy);
  return glm::mix(glm::mix(hash(x, y), hash(x + 1, y), a), glm::mix(hash(x, y + 1), hash(x + 1, y + 1), a), b);
}
float fbm(vec2 p) {
  float sum = 0.0f, amp = 0.5f;
  for (int i = 0; i < 5; ++i, amp *= 0.5f, p *= 2.03f) sum += amp * valueNoise(p);
  return sum;
}

bool checker(float a, float b) { return ((int(std::floor(a)) + int(std::floor(b))) & 1) != 0; }

}  // namespace

vec3 skyEnvironment(vec3 d) {
  d = normalize(d);
  const vec3 horizonHaze(0.82f, 0.88f, 0.95f);
  if (d.y < 0.0f) {
    // The lawn: the plane y = -1 seen from the origin, checkered in 1-unit squares.
    const float k = -1.0f / d.y;
    const float x = d.x * k, z = d.z * k;
    const vec3 grass = checker(x, z) ? vec3(0.20f, 0.55f, 0.18f) : vec3(0.42f, 0.75f, 0.28f);
    const float haze = smooth(0.0f, 1.0f, 1.0f - std::min(1.0f, -d.y * 6.0f));  // near the horizon
    return glm::mix(grass, horizonHaze * 0.9f, haze);
  }
  // Mountains: a ring around the horizon, height a sum of sines of the azimuth.
  const float az = std::atan2(d.x, -d.z);
  const float ridge = 0.045f + 0.035f * std::sin(3.0f * az + 0.5f) + 0.025f * std::sin(7.0f * az + 1.3f) +
                      0.012f * std::sin(17.0f * az);
  if (d.y < ridge) {
    const float shade = 0.75f + 0.25f * d.y / std::max(ridge, 1e-3f);
    const vec3 rock(0.42f, 0.36f, 0.58f);
    return glm::mix(rock * shade, horizonHaze, 0.25f);
  }
  // The sky: deep blue at the zenith, pale at the horizon.
  vec3 c = glm::mix(horizonHaze, vec3(0.12f, 0.32f, 0.78f), std::pow(d.y, 0.6f));
  // Clouds on the dome, thinning towards the horizon.
  const vec2 p = vec2(d.x, d.z) / (d.y + 0.25f) * 1.6f;
  const float cloud = smooth(0.52f, 0.72f, fbm(p + vec2(7.3f, 2.1f))) * smooth(0.05f, 0.3f, d.y);
  c = glm::mix(c, vec3(1.0f), 0.85f * cloud);
  // The sun: a disk and its glow.
  const vec3 sun = normalize(vec3(0.5f, 0.45f, -0.75f));
  const float cs = dot(d, sun);
  c += vec3(1.0f, 0.8f, 0.5f) * 0.5f * std::pow(std::max(cs, 0.0f), 64.0f);
  if (cs > 0.9985f) c = vec3(1.0f, 0.97f, 0.85f);
  return glm::clamp(c, 0.0f, 1.0f);
}

vec3 roomEnvironment(vec3 d) {
  const float ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
  const float ma = std::max(ax, std::max(ay, az));
  if (ma <= 0.0f) return vec3(0);
  const vec3 p = d / ma;  // on the cube [-1, 1]^3
  if (ay >= ax && ay >= az) {
    if (p.y < 0.0f) return checker(p.x * 4.0f, p.z * 4.0f) ? vec3(0.08f) : vec3(0.95f);  // floor, 8x8 squares
    // Ceiling: grey, with a square light panel.
    if (std::abs(p.x) < 0.35f && std::abs(p.z) < 0.35f) return vec3(1.0f, 0.98f, 0.9f);
    return vec3(0.62f);
  }
  // Walls: (u, v) across the wall, v = height from -1 (floor) to 1 (ceiling).
  vec3 wall;
  float u;
  const float v = p.y;
  if (ax >= az) {
    wall = p.x > 0.0f ? vec3(0.85f, 0.18f, 0.14f) : vec3(0.18f, 0.32f, 0.88f);
    u = p.x > 0.0f ? -p.z : p.z;
  } else {
    wall = p.z < 0.0f ? vec3(0.95f, 0.78f, 0.15f) : vec3(0.16f, 0.66f, 0.28f);
    u = p.z < 0.0f ? p.x : -p.x;
  }
  if (v < -0.85f) return vec3(0.25f, 0.16f, 0.1f);  // the skirting board
  if (p.z < 0.0f && az >= ax) {  // the window of the -Z wall
    if (std::abs(u) < 0.5f && v > -0.2f && v < 0.6f) {
      if (std::abs(u) < 0.02f || std::abs(v - 0.2f) < 0.02f) return vec3(0.95f);  // the cross bars
      return glm::mix(vec3(0.55f, 0.75f, 1.0f), vec3(0.2f, 0.45f, 0.9f), (v + 0.2f) / 0.8f);
    }
    if (std::abs(u) < 0.55f && v > -0.25f && v < 0.65f) return vec3(0.95f);  // the frame
  }
  if (p.z > 0.0f && az >= ax && std::abs(u - 0.35f) < 0.25f && v < 0.45f) {  // the door of the +Z wall
    if (std::abs(u - 0.48f) < 0.03f && std::abs(v + 0.25f) < 0.03f) return vec3(0.7f, 0.6f, 0.2f);  // its handle
    return vec3(0.96f, 0.96f, 0.93f);
  }
  // A faint tile grid so that the walls' distortion shows.
  const float gu = std::abs(u * 4.0f - std::round(u * 4.0f)), gv = std::abs(v * 4.0f - std::round(v * 4.0f));
  if (gu < 0.03f || gv < 0.03f) return wall * 0.7f;
  return wall;
}

vec3 facesEnvironment(vec3 d) {
  static const vec3 colours[6] = {{1, 0, 0}, {0, 1, 1}, {0, 1, 0}, {1, 0, 1}, {0, 0, 1}, {1, 1, 0}};
  return colours[cube::selectFace(d)];
}

const std::vector<std::string>& proceduralEnvironmentNames() {
  static const std::vector<std::string> names = {"sky", "room", "checker-room", "faces"};
  return names;
}

EnvironmentFunction proceduralEnvironmentFunction(const std::string& name) {
  if (name == "sky") return skyEnvironment;
  if (name == "room" || name == "checker-room") return roomEnvironment;
  if (name == "faces") return facesEnvironment;
  throw Error("environment '" + name + "': not a procedural environment (sky, room, checker-room, faces)");
}

TextureCube proceduralCube(const std::string& name, int n) {
  const EnvironmentFunction fn = proceduralEnvironmentFunction(name);
  if (n < 1 || n > Texture::kMaxSize) throw Error("environment '" + name + "': face size " + std::to_string(n) + " out of range");
  std::vector<vec4> rgba(size_t(n) * size_t(n) * 6);
  for (int f = 0; f < 6; ++f)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        vec3 c(0);
        for (int j = 0; j < 2; ++j)
          for (int i = 0; i < 2; ++i)
            c += fn(cube::direction(f, (float(x) + 0.25f + 0.5f * float(i)) / float(n),
                                    (float(y) + 0.25f + 0.5f * float(j)) / float(n)));
        rgba[(size_t(f) * size_t(n) + size_t(y)) * size_t(n) + size_t(x)] = vec4(c * 0.25f, 1.0f);
      }
  TextureCube cube(InternalFormat::RGBA8);
  cube.setLevel(0, n, rgba);
  return cube;
}

namespace {

// An RGB8 image whose pixel (x, y) (row 0 = top) is the average of fn over 2x2 samples
// at (s, t) = ((x + a) / w, 1 - (y + b) / h).
Image bake(EnvironmentFunction fn, int w, int h, vec3 (*direction)(vec2)) {
  Image im(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      vec3 c(0);
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
          c += fn(direction(vec2((float(x) + 0.25f + 0.5f * float(i)) / float(w),
                                 1.0f - (float(y) + 0.25f + 0.5f * float(j)) / float(h))));
      c *= 0.25f;
      uint8_t* px = im.pixel8(x, y);
      for (int k = 0; k < 3; ++k) px[k] = uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
    }
  return im;
}

}  // namespace

Image proceduralLatLong(const std::string& name, int width, int height) {
  const EnvironmentFunction fn = proceduralEnvironmentFunction(name);
  if (width < 1 || height < 1 || width > Texture::kMaxSize || height > Texture::kMaxSize)
    throw Error("environment '" + name + "': panorama size out of range");
  return bake(fn, width, height, latLongDirection);
}

Image proceduralSphereMap(const std::string& name, int size) {
  const EnvironmentFunction fn = proceduralEnvironmentFunction(name);
  if (size < 1 || size > Texture::kMaxSize) throw Error("environment '" + name + "': sphere map size out of range");
  return bake(fn, size, size, sphereMapDirection);
}

}  // namespace texel
