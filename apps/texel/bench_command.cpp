// texel bench builtin:NAME: frames timed as shared/bench/SCENES.md times them — set-up
// untimed, one warm-up frame (or --warmup N), then N frames of clear + draw + finish on the
// host's steady clock; the median is reported. --min-filter / --mag-filter replace the scene's
// texture filters (SCENES.md's GL_LINEAR_MIPMAP_LINEAR and GL_LINEAR), to time the others
// against benchmarks/glbench's same options.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "parse.hpp"
#include "texel/error.hpp"
#include "texel/pipeline/context.hpp"
#include "texel/pipeline/framebuffer.hpp"
#include "texel/scene/bench_scenes.hpp"

namespace texel::cli {

void addBenchOptions(CLI::App* app, BenchArgs& b) {
  app->add_option("input", b.input, "builtin:NAME, a benchmark scene: plane, cubes, envmap, bump")->required();
  app->add_option("--size", b.size, "framebuffer WxH (default 1920x1080)");
  app->add_option("--frames", b.frames, "timed frames (default 20)");
  app->add_option("--warmup", b.warmup, "untimed frames first (default 1)");
  app->add_option("--threads", b.threads, "worker threads, 0 = one per core (default 0)");
  app->add_option("--min-filter", b.minFilter,
                  "the scene's minification filter instead of SCENES.md's: nearest, linear, nearest-mipmap-nearest, "
                  "linear-mipmap-nearest, nearest-mipmap-linear, linear-mipmap-linear (default), ewa");
  app->add_option("--mag-filter", b.magFilter, "the scene's magnification filter: nearest or linear (default)");
}

int runBench(const BenchArgs& b) {
  if (b.input.rfind("builtin:", 0) != 0 || !isBenchScene(b.input.substr(8)))
    throw Error(b.input + ": not a benchmark scene (builtin:plane, builtin:cubes, builtin:envmap, builtin:bump)");
  const std::string name = b.input.substr(8);
  const ivec2 size = b.size.empty() ? ivec2(1920, 1080) : parseSize("--size", b.size);
  const int frames = parseInt("--frames", b.frames, 1, 100000);
  const int warmup = parseInt("--warmup", b.warmup, 0, 100000);
  const int threads = parseInt("--threads", b.threads, 0, 256);
  const std::optional<MinFilter> minFilter =
      b.minFilter.empty() ? std::nullopt : std::optional(parseMinFilter("--min-filter", b.minFilter));
  const std::optional<MagFilter> magFilter =
      b.magFilter.empty() ? std::nullopt : std::optional(parseMagFilter("--mag-filter", b.magFilter));

  // Set-up: not timed (buffers, textures, mipmaps, threads).
  const std::unique_ptr<BenchScene> scene = makeBenchScene(name);
  if (minFilter) scene->sampler.minFilter = *minFilter;  // the textures are mipmapped whatever the filter
  if (magFilter) scene->sampler.magFilter = *magFilter;
  Context ctx(threads);
  Framebuffer fb(size.x, size.y);
  for (int i = 0; i < warmup; ++i) scene->frame(ctx, fb);
  std::vector<double> ms;
  ms.reserve(size_t(frames));
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    scene->frame(ctx, fb);  // clear + draw; the draw returns when every tile is written (finish)
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  const double median = frames % 2 ? ms[size_t(frames / 2)] : 0.5 * (ms[size_t(frames / 2 - 1)] + ms[size_t(frames / 2)]);
  std::string filters;  // only where they are not SCENES.md's
  if (minFilter) filters += " min_filter=" + b.minFilter;
  if (magFilter) filters += " mag_filter=" + b.magFilter;
  std::printf("RESULT scene=%s size=%dx%d threads=%d frames=%d median_ms=%.3f fps=%.2f mpix_per_s=%.2f%s\n",
              name.c_str(), size.x, size.y, ctx.threads(), frames, median, 1000.0 / median,
              double(size.x) * double(size.y) / (median * 1000.0), filters.c_str());
  return 0;
}

}  // namespace texel::cli
