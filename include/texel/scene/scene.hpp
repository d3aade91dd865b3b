// texel/scene/scene.hpp — a scene as a scene file describes it: a camera, lights, objects
// with their materials and vertex-stage motion, particle emitters, an environment, and an
// animation that says what moves with time. renderScene draws it at one time t.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "texel/geometry/mesh.hpp"
#include "texel/pipeline/context.hpp"
#include "texel/pipeline/framebuffer.hpp"
#include "texel/scene/camera.hpp"
#include "texel/shading/deform.hpp"
#include "texel/shading/environment_map.hpp"
#include "texel/shading/light.hpp"
#include "texel/shading/material.hpp"

namespace texel {

// Morphing between two meshes of the same topology: p = mix(p0, p1, w), with
// w = weight, or w = (1 - cos(2 pi t / period)) / 2 when period > 0.
struct Morph {
  std::shared_ptr<const Mesh> target;  // same vertex count as the object's mesh
  float weight = 0.5f;
  float period = 0.0f;  // seconds; 0 = the still weight
};

// The geometric silhouette: edges shared by a front- and a back-facing triangle, drawn as
// lines over the shaded object.
struct EdgeLines {
  bool enabled = false;
  vec3 color{0};
  float width = 2.0f;  // pixels
};

// A rotation about an axis through the object's origin, applied before `transform`.
struct Spin {
  vec3 axis{0, 1, 0};
  float degreesPerSecond = 0.0f;
};

struct SceneObject {
  std::string name;
  std::shared_ptr<const Mesh> mesh;  // positions, normals, texcoords (tangents when bump/normal mapped)
  mat4 transform{1};                 // model matrix: object to world
  ShaderMaterial material;
  std::optional<Wave> wave;
  std::optional<Morph> morph;
  EdgeLines edges;
  Spin spin;
};

// A particle system (the slides' free fall): each particle leaves the emitter at its birth
// time with velocity v (the emitter's, spread over a cone) and is at
//   p(t) = p0 + v t + g t^2 / 2      (t = time since birth)
// until its lifetime ends; drawn as point sprites, optionally textured.
struct ParticleEmitter {
  vec3 position{0};
  vec3 velocity{0, 4, 0};
  float spread = 20.0f;          // half-angle of the cone of initial velocities, degrees
  vec3 gravity{0, -9.8f, 0};     // g
  float rate = 200.0f;           // particles born per second
  float lifetime = 1.5f;         // seconds
  float size = 6.0f;             // point size, pixels
  vec4 color{1, 0.8f, 0.3f, 1};  // fades out over the lifetime when fade is set
  bool fade = true;
  TextureBinding sprite;         // modulates the colour at gl_PointCoord, if set
  unsigned seed = 1;
};

// What changes with time t (seconds): light and camera orbits about the world y axis, and
// the times the waves, morphs, spins and particles read.
struct Animation {
  float start = 0.0f, end = 4.0f;      // the clip's time range
  float lightOrbit = 0.0f;             // degrees per second, every light
  float cameraOrbit = 0.0f;            // degrees per second, about camera.target
};

struct Scene {
  std::string title;        // what the picture shows
  std::string slide;        // which slide it reproduces (the gallery's caption)
  std::string description;  // a sentence or two for the gallery
  int width = 1280, height = 720;
  vec3 background{0.18f, 0.2f, 0.24f};
  Camera camera;
  std::vector<Light> lights;  // none: one default point light
  std::vector<SceneObject> objects;
  std::vector<ParticleEmitter> particles;
  EnvironmentMap environment;
  bool skybox = false;  // draw the environment behind everything
  Animation animation;
  float time = 0.0f;  // the time of a still picture
};

// Clears fb to the background and draws the scene as it is at time t.
void renderScene(Context& ctx, Framebuffer& fb, const Scene& scene, float t);

}  // namespace texel
