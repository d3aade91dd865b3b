// texel/image/procedural.hpp — named procedural images ("Creating a Texture Image": the
// texels computed rather than read from a file), for scene files and the gallery:
//
//   checker        two-colour checkerboard, `squares` across the width
//   slides-checker the slides' 64x64 checkerboard (black/white, or black/magenta)
//   orange         an orange's peel colour with a subtle mottling (the slides' orange)
//   dimples        a height map of many small round dimples (the orange's bump map)
//   fbm            fractal Brownian motion: `octaves` of gradient noise, each `gain` as strong
//   bricks         a running-bond brick wall's colour
//   brick-height   the same wall as a height map (bricks 1, mortar 0, bevelled)
//   ramp           a linear ramp 0..1 along u or v (tests: its bump normal is known)
//   marble         veins of sin(x + turbulence * fbm) between two colours
//   wood           rings about the image centre, perturbed by fbm
//
// Every image but wood tiles (noise and dimples are periodic over the image), and each is
// deterministic:
// the same parameters and seed give the same texels on every platform (integer hashing, no
// std:: distributions). Row y of the image is t = (y + 1/2) / height when uploaded with
// ImageOrigin::TopLeft (no flip), column x is s = (x + 1/2) / width.
// Colour images are RGBA8; height maps (dimples, fbm, brick-height, ramp) are RGBA32F grey
// (r = g = b = d(u, v) in 0..1, a = 1), so that bump mapping's finite differences are not
// quantised to 1/255.
#pragma once

#include <string>
#include <vector>

#include "texel/image/image.hpp"
#include "texel/math.hpp"

namespace texel {

// The parameters of every generator; each reads the ones its table entry lists. The names
// in comments are the scene-file keys (docs/scene-files.md).
struct ProceduralParams {
  int width = 0, height = 0;      // size: N or [W, H]; 0 = the generator's default size
  unsigned seed = 1;              // seed
  std::vector<vec4> colors;       // colors: the generator's palette; empty = its defaults
  int squares = 8;                // squares: checker squares across the width
  bool magenta = false;           // magenta: slides-checker's second board
  float scale = 4.0f;             // scale: noise cells across the width at the first octave
  int octaves = 5;                // octaves: fbm octaves (each twice the frequency)
  float gain = 0.5f;              // gain: amplitude ratio between octaves
  int count = 600;                // count: dimples
  float radius = 0.025f;          // radius: dimple radius, a fraction of the height
  float depth = 1.0f;             // depth: dimple depth (0..1 of the height range)
  ivec2 bricks{4, 8};             // bricks: [columns, rows]
  float mortar = 0.1f;            // mortar: mortar width, a fraction of a brick's height
  int axis = 0;                   // axis: ramp direction, 0 = u (along the width), 1 = v
  float from = 0.0f, to = 1.0f;   // from, to: the ramp's values at s (or t) = 0 and 1
  float mottle = 0.25f;           // mottle: orange's mottling strength, 0..1
  float turbulence = 4.0f;        // turbulence: marble and wood's noise strength
  float rings = 8.0f;             // rings: wood rings from the centre to the edge
};

struct ProceduralInfo {
  std::string name, description;
  bool heightMap = false;           // RGBA32F grey; otherwise RGBA8 colour
  std::vector<std::string> params;  // the scene-file keys it reads (besides "name")
  ivec2 defaultSize{256, 256};
  int colorCount = 0;               // how many `colors` it takes (0: none)
};

// Every generator, in the order above.
const std::vector<ProceduralInfo>& proceduralImages();
// The entry for `name`, or nullptr.
const ProceduralInfo* findProcedural(const std::string& name);

// The image. Throws texel::Error for an unknown name (listing the known ones) or a bad
// parameter (size outside 1..8192, squares < 1, octaves outside 1..12, ...).
Image makeProcedural(const std::string& name, const ProceduralParams& params);

// Periodic 2D gradient noise (Perlin's, with the quintic fade) in about -1..1, repeating
// every period.x cells in x and period.y in y; and its fractal sum over `octaves` (octave i
// at 2^i times the frequency and gain^i the amplitude, normalised by the sum of amplitudes).
float periodicNoise(vec2 p, ivec2 period, unsigned seed);
float periodicFbm(vec2 p, ivec2 period, int octaves, float gain, unsigned seed);

}  // namespace texel
