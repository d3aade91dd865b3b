// texel_scaling — how texel's frame time grows with resolution, triangle count and texture
// size: the figures behind docs/performance.md's plots (scripts/perf-plots draws them).
// Frames are timed as `texel bench` times them (shared/bench/SCENES.md §1 "Timing"): set-up
// untimed (geometry, textures, mipmaps, threads), warm-up frames, then N frames of
// clear + draw + finish on the steady clock; the median is reported.
//
//   texel_scaling [--threads N] [--frames N] [--warmup N] [--sweep resolution|triangles|texture|all]
//   -> CSV on stdout, a header and then one line per measurement:
//      sweep,scene,x,median_ms,mpix_per_s   (x: pixels, triangles, or texture side in texels)
//
// The sweeps:
//   resolution  the four bench scenes (plane, cubes, envmap, bump), 480x270 to 3840x2160;
//   triangles   a UV sphere with a 1024² checker (makeUVSphere, shaders::Unlit, depth test, back-face
//               culling, framed by frameBounds) at 1920x1080, about 128 to 2M triangles;
//   texture     SCENES.md's plane (its quad, camera and checker of 128x128 squares) with the
//               checker at 64² to 4096² texels (mipmapped, trilinear, GL_REPEAT), 1920x1080.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "texel/geometry/parametric.hpp"
#include "texel/pipeline/context.hpp"
#include "texel/pipeline/draw.hpp"
#include "texel/pipeline/framebuffer.hpp"
#include "texel/scene/bench_scenes.hpp"
#include "texel/scene/camera.hpp"
#include "texel/shading/basic.hpp"

namespace texel {
namespace {

struct Options {
  int threads = 2, frames = 7, warmup = 1;
  std::string sweep = "all";
};

// texel bench's loop: `warmup` untimed frames, then the median of `frames` timed ones (ms).
template <class Frame>
double medianMs(const Options& o, Frame&& frame) {
  for (int i = 0; i < o.warmup; ++i) frame();
  std::vector<double> ms;
  for (int i = 0; i < o.frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    frame();  // clear + draw; the draw returns when every tile is written (finish)
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  const size_t n = ms.size();
  return n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
}

// One CSV line; Mpix/s counts every pixel, background included (SCENES.md).
void result(const char* sweep, const std::string& scene, double x, const Framebuffer& fb, double ms) {
  std::printf("%s,%s,%.0f,%.3f,%.2f\n", sweep, scene.c_str(), x, ms,
              double(fb.width()) * double(fb.height()) / (ms * 1000.0));
  std::fflush(stdout);
}

// A textured mesh drawn with shaders::Unlit (oColor = texture(uTex, uv)): clear, one indexed
// draw with depth test GL_LESS, the given culling.
struct UnlitMesh {
  const Mesh& mesh;
  const Texture2D& texture;
  Camera camera;
  CullFace cull;
  vec3 clearColor;

  void frame(Context& ctx, Framebuffer& fb) const {
    fb.clearColor(vec4(clearColor, 1.0f));
    fb.clearDepth(1.0f);
    VertexArray va;
    va.setAttrib<vec3>(shaders::kPosition, std::span<const vec3>(mesh.positions), 3);
    va.setAttrib<vec2>(shaders::kTexCoord, std::span<const vec2>(mesh.texcoords), 2);
    DrawState st;
    st.depth = {true, DepthFunc::Less, true};
    st.cull = cull;
    st.frontFace = FrontFace::CCW;
    shaders::MaterialUniforms u;
    u.modelView = camera.view();
    u.projection = camera.projection(float(fb.width()) / float(fb.height()));
    u.texture = &texture;
    draw<shaders::Unlit>(ctx, fb, st, va, u, DrawCall::elements(mesh.indices));
  }
};

void resolutionSweep(const Options& o, Context& ctx) {
  const ivec2 sizes[] = {{480, 270}, {960, 540}, {1280, 720}, {1920, 1080}, {2560, 1440}, {3840, 2160}};
  for (const std::string& name : benchSceneNames()) {
    const std::unique_ptr<BenchScene> scene = makeBenchScene(name);
    for (const ivec2 s : sizes) {
      Framebuffer fb(s.x, s.y);
      result("resolution", name, double(s.x) * s.y, fb, medianMs(o, [&] { scene->frame(ctx, fb); }));
    }
  }
}

void triangleSweep(const Options& o, Context& ctx) {
  // A 1024² checker of 16 x 16 squares in the cubes' colours (the size of issue 6's thumbnail texture).
  const Texture2D checker = benchChecker(1024, 64, 0xffffffffu, 0xffc83c28u);
  Framebuffer fb(1920, 1080);
  for (const double target : {128.0, 512.0, 2048.0, 8192.0, 32768.0, 131072.0, 524288.0, 2097152.0}) {
    // 2 segments (rings - 1) triangles, with segments about 2 rings (square quads at the equator).
    const int rings = std::max(2, int(std::lround((1.0 + std::sqrt(1.0 + target)) / 2.0)));
    const int segments = std::max(3, int(std::lround(target / (2.0 * (rings - 1)))));
    const Mesh sphere = makeUVSphere(1.0f, segments, rings);
    const UnlitMesh m{sphere, checker, frameBounds(bounds(sphere), 60.0f, 1920.0f / 1080.0f), CullFace::Back,
                      vec3(0.10f, 0.10f, 0.12f)};
    result("triangles", "sphere", double(sphere.triangleCount()), fb, medianMs(o, [&] { m.frame(ctx, fb); }));
  }
}

void textureSweep(const Options& o, Context& ctx) {
  // SCENES.md §3 "Ground quad" and §4 plane: its camera and clear colour are the bench scene's.
  const std::unique_ptr<BenchScene> plane = makeBenchScene("plane");
  Mesh quad;
  quad.positions = {{-100, 0, -100}, {100, 0, -100}, {100, 0, 100}, {-100, 0, 100}};
  quad.texcoords = {{0, 0}, {50, 0}, {50, 50}, {0, 50}};
  quad.indices = {0, 3, 2, 0, 2, 1};
  Framebuffer fb(1920, 1080);
  for (const int side : {64, 128, 256, 512, 1024, 2048, 4096}) {
    // 128 x 128 squares as in SCENES.md's checker(1024, 8); 1-texel squares below 128.
    const Texture2D checker = benchChecker(side, std::max(1, side / 128), 0xffffffffu, 0xff2828dcu);
    const UnlitMesh m{quad, checker, plane->camera, CullFace::None, plane->clearColor};
    result("texture", "plane", side, fb, medianMs(o, [&] { m.frame(ctx, fb); }));
  }
}

int run(int argc, char** argv) {
  Options o;
  CLI::App app("texel_scaling: frame time against resolution, triangle count and texture size (CSV)");
  app.add_option("--threads", o.threads, "worker threads, 0 = one per core (default 2)")->check(CLI::Range(0, 256));
  app.add_option("--frames", o.frames, "timed frames per measurement (default 7)")->check(CLI::Range(1, 100000));
  app.add_option("--warmup", o.warmup, "untimed frames first (default 1)")->check(CLI::Range(0, 100000));
  app.add_option("--sweep", o.sweep, "resolution, triangles, texture or all (default all)")
      ->check(CLI::IsMember({"resolution", "triangles", "texture", "all"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // one line and status 2, as texel's own command line
    std::string message = e.what();
    for (char& c : message)
      if (c == '\n') c = ' ';
    std::fprintf(stderr, "texel_scaling: %s (see texel_scaling --help)\n", message.c_str());
    return 2;
  }

  Context ctx(o.threads);
  std::printf("sweep,scene,x,median_ms,mpix_per_s\n");
  if (o.sweep == "resolution" || o.sweep == "all") resolutionSweep(o, ctx);
  if (o.sweep == "triangles" || o.sweep == "all") triangleSweep(o, ctx);
  if (o.sweep == "texture" || o.sweep == "all") textureSweep(o, ctx);
  return 0;
}

}  // namespace
}  // namespace texel

int main(int argc, char** argv) {
  try {
    return texel::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "texel_scaling: %s\n", e.what());
    return 1;
  }
}
