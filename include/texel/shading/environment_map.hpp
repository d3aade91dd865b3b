// texel/shading/environment_map.hpp — the surroundings that environment-mapped shaders
// reflect and refract, in world space: a cube map looked up along the direction, or a
// sphere map (OpenGL's GL_SPHERE_MAP layout) or a latitude-longitude panorama looked up at
// the direction's (s, t).
//
// The three kinds and where their directions live:
//   Cube     world space: GL's face selection (OpenGL 4.6 §8.13) through texture() on the
//            TextureCube, so LOD and seamless filtering work as for any cube map.
//   LatLong  world space, the layout cubeFromEquirect reads (texture/environment.hpp): the
//            panorama's centre column looks along -Z, its top row straight up (+Y):
//              s = 1/2 + atan2(x, -z) / 2pi,   t = 1/2 + asin(y) / pi   (= 1 - acos(y) / pi)
//            t = 1 being the picture's top row, as a Texture2D made from the image file
//            with the default ImageOrigin::BottomLeft has it.
//   Sphere   EYE space, as OpenGL defines GL_SPHERE_MAP (GL 2.1 §2.11.4): for the eye-space
//            reflection vector r,
//              m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2),   s = rx / m + 1/2,   t = ry / m + 1/2
//            — the picture of a mirror ball seen by the viewer, so the map turns with the
//            camera (GL's known view dependence). With the camera looking down world -Z
//            with +Y up (view rotation = identity) it agrees with the other two kinds.
//
// Level of detail: the lookups take the direction and its screen-space derivatives (the
// quad's lane differences, as GLSL's implicit derivatives). A cube map gets them as they
// are (textureGrad on the cube). For the sphere and lat-long maps the directions
// d -+ dPdx/2 (and dPdy) are mapped to (s, t) and differenced — central differences of
// the mapping. For lat-long the s difference is wrapped into [-1/2, 1/2], so the seam
// where atan2 jumps from +pi to -pi (the direction +Z) does not pick a huge LOD, and
// scaled by cos(latitude), the length of the row's circle on the sphere, so that the LOD
// follows the footprint's true angular size and the poles (where s takes every value in
// one pixel) do not blur into a blot.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "texel/pipeline/fragment.hpp"
#include "texel/shading/material.hpp"
#include "texel/texture/texture.hpp"

namespace texel {

enum class EnvironmentKind { None, Cube, Sphere, LatLong };

struct EnvironmentMap {
  EnvironmentKind kind = EnvironmentKind::None;
  std::shared_ptr<const TextureCube> cube;  // kind Cube
  TextureBinding map;                       // kind Sphere or LatLong
  SamplerState sampler;                     // for the cube map
};

// --- the maps' (s, t) ------------------------------------------------------------------------
// GL_SPHERE_MAP's (s, t) for an eye-space direction r (normalised here). r = (0, 0, 1),
// back towards the viewer, is the map's centre; r = (0, 0, -1) is its whole rim.
vec2 sphereMapCoord(vec3 r);
// The lat-long panorama's (s, t) for a world-space direction d (normalised here); s in
// [0, 1), t in [0, 1].
vec2 latLongCoord(vec3 d);
// The inverses: the direction through (s, t) (unit). sphereMapDirection is defined inside
// the disk (s - 1/2)^2 + (t - 1/2)^2 <= 1/4; outside it, the point is pulled onto the rim.
vec3 sphereMapDirection(vec2 st);
vec3 latLongDirection(vec2 st);

// --- lookups ---------------------------------------------------------------------------------
// The environment's colour along the eye-space direction `eyeDir`, with its screen-space
// derivatives dEyeDx / dEyeDy; eyeToWorld brings eye-space directions to world space for
// the cube and lat-long maps (SceneUniforms::eyeToWorld). Kind None gives black (0,0,0,1).
vec4 environmentGrad(const EnvironmentMap& env, const mat3& eyeToWorld, vec3 eyeDir, vec3 dEyeDx, vec3 dEyeDy);
// As environmentGrad with no derivatives: the base level (textureLod 0).
vec4 environmentLod0(const EnvironmentMap& env, const mat3& eyeToWorld, vec3 eyeDir);

// In a fragment shader: the direction is any expression of the varyings, evaluated on the
// quad's lanes (dFdx = lane 1 - lane 0, dFdy = lane 0 - lane 2, as texture() does).
//   environment(*u.environment, u.eyeToWorld, f, [&](const Varyings& v) { return R(v); })
template <class V, class Fn>
  requires std::is_invocable_r_v<vec3, Fn, const V&>
vec4 environment(const EnvironmentMap& env, const mat3& eyeToWorld, const Fragment<V>& f, Fn&& eyeDirection) {
  const vec3 d = eyeDirection(f.in()), d0 = eyeDirection(f.laneIn(0));
  return environmentGrad(env, eyeToWorld, d, eyeDirection(f.laneIn(1)) - d0, d0 - eyeDirection(f.laneIn(2)));
}

// --- making one ------------------------------------------------------------------------------
// A cube-map environment (mipmaps generated when the cube has only its base level);
// sampler: trilinear, seamless.
EnvironmentMap cubeEnvironment(TextureCube cube);
// A sphere map or lat-long panorama from an image (row 0 = the picture's top, as image
// files are read); mipmapped, trilinear; the panorama repeats in s and clamps in t, the
// sphere map clamps.
EnvironmentMap sphereEnvironment(const Image& image);
EnvironmentMap latLongEnvironment(const Image& image);

// From files (.png, .jpg, .hdr, ...; every error names the file):
//   Cube: one file (a 4:3 / 3:4 cross, or a panorama resampled onto a cube) or six faces
//   in the order +X, -X, +Y, -Y, +Z, -Z (texture/environment.hpp's loadEnvironment).
EnvironmentMap loadCubeEnvironment(const std::string& path);
EnvironmentMap loadCubeEnvironment(const std::array<std::string, 6>& facePaths);
EnvironmentMap loadSphereEnvironment(const std::string& path);
EnvironmentMap loadLatLongEnvironment(const std::string& path);
// kind Cube, Sphere or LatLong from one file.
EnvironmentMap loadEnvironmentMap(EnvironmentKind kind, const std::string& path);

// A procedural environment by name (texture/procedural_environment.hpp lists them: "sky",
// "room" or "checker-room", "faces") as a map of the given kind, mipmapped. size: the
// cube's face size; the sphere map is 2 size x 2 size, the panorama 4 size x 2 size. Baked
// once per (name, kind, size) and process, then shared (baking "sky" at 512 takes about
// a second). texel::Error for an unknown name or a size outside 1..2048.
inline constexpr int kMaxProceduralEnvironmentSize = 2048;
EnvironmentMap proceduralEnvironment(const std::string& name, EnvironmentKind kind = EnvironmentKind::Cube,
                                     int size = 512);

}  // namespace texel
