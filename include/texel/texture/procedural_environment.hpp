// texel/texture/procedural_environment.hpp — environments computed from the direction
// alone, so that scenes can reflect and refract something recognisable without image
// files. Each is a function of the world-space direction d (y up; the default camera looks
// down -Z), and can be baked into any of the three environment-map layouts:
//
//   "sky"    a blue sky brightening towards the horizon, a sun high in front-right
//            (towards +X, -Z), white clouds, a ring of purple mountains, and a green
//            checkerboard lawn (1-unit squares on the plane y = -1) fading into haze.
//   "room"   (also "checker-room") the inside of a cube room: a black-and-white checker
//            floor (-Y), a grey ceiling with a bright light panel (+Y), a red wall (+X), a
//            blue wall (-X), a yellow wall with a window onto the sky (-Z, in front of
//            the default camera) and a green wall with a white door (+Z, behind it).
//   "faces"  one solid colour per cube face, chosen as GL's face selection picks the face:
//            +X red, -X cyan, +Y green, -Y magenta, +Z blue, -Z yellow (bytes 0 or 255;
//            the tests' environment: every texel of a face, and every mip level, is that
//            colour exactly).
#pragma once

#include <string>
#include <vector>

#include "texel/image/image.hpp"
#include "texel/math.hpp"
#include "texel/texture/texture.hpp"

namespace texel {

using EnvironmentFunction = vec3 (*)(vec3 direction);

vec3 skyEnvironment(vec3 d);
vec3 roomEnvironment(vec3 d);
vec3 facesEnvironment(vec3 d);

// The names proceduralEnvironment accepts ("sky", "room", "checker-room", "faces").
const std::vector<std::string>& proceduralEnvironmentNames();
// The function of a name; texel::Error naming the known ones for any other.
EnvironmentFunction proceduralEnvironmentFunction(const std::string& name);

// Baked (each texel the average of 2x2 directions through it), RGBA8, no mipmaps:
// a cube map with faces of faceSize texels (GL's face order and orientation, §8.13);
TextureCube proceduralCube(const std::string& name, int faceSize);
// a lat-long panorama (texture/environment.hpp's layout: centre column -Z, top row +Y;
// row 0 = the picture's top, as an image file);
Image proceduralLatLong(const std::string& name, int width, int height);
// a GL_SPHERE_MAP image (the mirror ball seen looking down -Z with +Y up; row 0 = top;
// outside the disk, the rim's colour).
Image proceduralSphereMap(const std::string& name, int size);

}  // namespace texel
