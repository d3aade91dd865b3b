// Environment-map lookups and construction (shading/environment_map.hpp): GL_SPHERE_MAP's
// (s, t) (GL 2.1 §2.11.4), the lat-long panorama's (s, t) (texture/environment.hpp's
// layout), and cube-map lookups through texture/sample.hpp.
#include "texel/shading/environment_map.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include "texel/error.hpp"
#include "texel/image/io.hpp"
#include "texel/texture/environment.hpp"
#include "texel/texture/procedural_environment.hpp"
#include "texel/texture/sample.hpp"

namespace texel {

namespace {

constexpr float kPi = 3.14159265358979f;

vec3 unit(vec3 d) {
  const float len = length(d);
  return len > 0.0f ? d / len : vec3(0, 0, -1);
}

// The screen-space derivatives of a 2D map's (s, t) from those of the direction: central
// differences of the mapping at d -+ dd/2. `wrapS` folds the s difference into
// [-1/2, 1/2] (the lat-long seam).
template <class Map>
void mapGrad(Map&& map, vec3 d, vec3 dDx, vec3 dDy, bool wrapS, vec2& dx, vec2& dy) {
  dx = map(d + 0.5f * dDx) - map(d - 0.5f * dDx);
  dy = map(d + 0.5f * dDy) - map(d - 0.5f * dDy);
  if (wrapS) {
    dx.x -= std::round(dx.x);
    dy.x -= std::round(dy.x);
  }
}

SamplerState mapSampler(Wrap s, Wrap t) {
  SamplerState st;
  st.wrapS = s;
  st.wrapT = t;
  st.minFilter = MinFilter::LinearMipmapLinear;
  st.magFilter = MagFilter::Linear;
  return st;
}

EnvironmentMap mapEnvironment(EnvironmentKind kind, const Image& image) {
  if (image.empty()) throw Error(std::string(kind == EnvironmentKind::Sphere ? "sphere map" : "lat-long map") + ": the image is empty");
  auto tex = std::make_shared<Texture2D>(image, ImageOrigin::BottomLeft);  // t = 1 at the picture's top
  tex->generateMipmaps();
  EnvironmentMap env;
  env.kind = kind;
  env.map.texture = std::move(tex);
  env.map.sampler = kind == EnvironmentKind::LatLong ? mapSampler(Wrap::Repeat, Wrap::ClampToEdge)
                                                     : mapSampler(Wrap::ClampToEdge, Wrap::ClampToEdge);
  return env;
}

}  // namespace

vec2 sphereMapCoord(vec3 r) {
  r = unit(r);
  const float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
  if (m <= 0.0f) return vec2(0.5f, 1.0f);  // r = -Z: every point of the rim; pick the top
  return vec2(r.x / m + 0.5f, r.y / m + 0.5f);
}

vec2 latLongCoord(vec3 d) {
  d = unit(d);
  const float s = 0.5f + std::atan2(d.x, -d.z) / (2.0f * kPi);
  const float t = 0.5f + std::asin(std::clamp(d.y, -1.0f, 1.0f)) / kPi;
  return vec2(s >= 1.0f ? s - 1.0f : s, t);
}

vec3 sphereMapDirection(vec2 st) {
  // The mirror ball's normal n = (2s - 1, 2t - 1, nz) reflects the view ray (0, 0, -1):
  // r = (0, 0, -1) + 2 nz n.
  vec2 n2(2.0f * st.x - 1.0f, 2.0f * st.y - 1.0f);
  const float l2 = dot(n2, n2);
  if (l2 > 1.0f) n2 /= std::sqrt(l2);
  const float nz = std::sqrt(std::max(0.0f, 1.0f - dot(n2, n2)));
  return unit(vec3(2.0f * nz * n2.x, 2.0f * nz * n2.y, 2.0f * nz * nz - 1.0f));
}

vec3 latLongDirection(vec2 st) {
  const float phi = (st.x - 0.5f) * 2.0f * kPi, lat = (st.y - 0.5f) * kPi;
  return vec3(std::cos(lat) * std::sin(phi), std::sin(lat), -std::cos(lat) * std::cos(phi));
}

vec4 environmentGrad(const EnvironmentMap& env, const mat3& eyeToWorld, vec3 eyeDir, vec3 dEyeDx, vec3 dEyeDy) {
  switch (env.kind) {
    case EnvironmentKind::None: break;
    case EnvironmentKind::Cube:
      if (!env.cube) throw Error("environment: a cube map environment without its cube map");
      return textureGrad(*env.cube, env.sampler, eyeToWorld * eyeDir, eyeToWorld * dEyeDx, eyeToWorld * dEyeDy);
    case EnvironmentKind::Sphere: {
      if (!env.map) throw Error("environment: a sphere map environment without its texture");
      vec2 dx, dy;
      mapGrad(sphereMapCoord, eyeDir, dEyeDx, dEyeDy, false, dx, dy);
      return textureGrad(*env.map.texture, env.map.sampler, sphereMapCoord(eyeDir), dx, dy);
    }
    case EnvironmentKind::LatLong: {
      if (!env.map) throw Error("environment: a lat-long environment without its texture");
      const vec3 d = eyeToWorld * eyeDir;
      vec2 dx, dy;
      mapGrad(latLongCoord, d, eyeToWorld * dEyeDx, eyeToWorld * dEyeDy, true, dx, dy);
      // A row of the panorama at latitude phi is a circle of circumference cos(phi): the
      // s differences are scaled by it, so that the LOD follows the footprint's size on the
      // sphere. Unscaled, a footprint near a pole (or on it, where s takes every value)
      // would pick a level that blurs the rows far beyond the pole.
      const float cosLat = std::sqrt(std::max(0.0f, 1.0f - d.y * d.y / std::max(dot(d, d), 1e-30f)));
      dx.x *= cosLat;
      dy.x *= cosLat;
      return textureGrad(*env.map.texture, env.map.sampler, latLongCoord(d), dx, dy);
    }
  }
  return vec4(0, 0, 0, 1);
}

vec4 environmentLod0(const EnvironmentMap& env, const mat3& eyeToWorld, vec3 eyeDir) {
  return environmentGrad(env, eyeToWorld, eyeDir, vec3(0), vec3(0));
}

EnvironmentMap cubeEnvironment(TextureCube cube) {
  if (cube.levelCount() == 0) throw Error("cube map environment: the cube map has no levels");
  if (cube.levelCount() == 1 && cube.size(0) > 1) cube.generateMipmaps();
  EnvironmentMap env;
  env.kind = EnvironmentKind::Cube;
  env.cube = std::make_shared<TextureCube>(std::move(cube));
  env.sampler = mapSampler(Wrap::ClampToEdge, Wrap::ClampToEdge);
  env.sampler.wrapR = Wrap::ClampToEdge;
  env.sampler.cubeMapSeamless = true;
  return env;
}

EnvironmentMap sphereEnvironment(const Image& image) { return mapEnvironment(EnvironmentKind::Sphere, image); }
EnvironmentMap latLongEnvironment(const Image& image) { return mapEnvironment(EnvironmentKind::LatLong, image); }

EnvironmentMap loadCubeEnvironment(const std::string& path) { return cubeEnvironment(loadEnvironment(path)); }
EnvironmentMap loadCubeEnvironment(const std::array<std::string, 6>& facePaths) {
  return cubeEnvironment(loadEnvironment(facePaths));
}

EnvironmentMap loadSphereEnvironment(const std::string& path) {
  const Image im = loadImage(path);
  try {
    return sphereEnvironment(im);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

EnvironmentMap loadLatLongEnvironment(const std::string& path) {
  const Image im = loadImage(path);
  try {
    return latLongEnvironment(im);
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

EnvironmentMap loadEnvironmentMap(EnvironmentKind kind, const std::string& path) {
  switch (kind) {
    case EnvironmentKind::Cube: return loadCubeEnvironment(path);
    case EnvironmentKind::Sphere: return loadSphereEnvironment(path);
    case EnvironmentKind::LatLong: return loadLatLongEnvironment(path);
    case EnvironmentKind::None: break;
  }
  throw Error(path + ": an environment map needs a kind (cube, sphere or latlong)");
}

namespace {

EnvironmentMap bakeProcedural(const std::string& name, EnvironmentKind kind, int size) {
  switch (kind) {
    case EnvironmentKind::Cube: return cubeEnvironment(proceduralCube(name, size));
    case EnvironmentKind::Sphere: return sphereEnvironment(proceduralSphereMap(name, 2 * size));
    case EnvironmentKind::LatLong: return latLongEnvironment(proceduralLatLong(name, 4 * size, 2 * size));
    case EnvironmentKind::None: break;
  }
  throw Error("environment '" + name + "': a procedural environment needs a kind (cube, sphere or latlong)");
}

}  // namespace

EnvironmentMap proceduralEnvironment(const std::string& name, EnvironmentKind kind, int size) {
  // Baking takes a while (about a second for "sky" at 512): each (name, kind, size) is
  // baked once per process and shared (the textures are immutable).
  if (size < 1 || size > kMaxProceduralEnvironmentSize)
    throw Error("environment '" + name + "': size " + std::to_string(size) + " is out of range (1 to " +
                std::to_string(kMaxProceduralEnvironmentSize) + ")");
  static std::mutex mutex;
  static std::map<std::tuple<std::string, EnvironmentKind, int>, EnvironmentMap> baked;
  const auto key = std::make_tuple(name == "checker-room" ? std::string("room") : name, kind, size);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = baked.find(key); it != baked.end()) return it->second;
  }
  EnvironmentMap env = bakeProcedural(name, kind, size);
  const std::lock_guard<std::mutex> lock(mutex);
  return baked.emplace(key, std::move(env)).first->second;
}

}  // namespace texel
