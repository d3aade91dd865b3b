// texel render: a mesh, a builtin, a benchmark scene or a scene file to a PNG; a scene file's
// animation to a numbered PNG sequence, an MP4 or a GIF.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "animation_output.hpp"
#include "commands.hpp"
#include "parse.hpp"
#include "projector_options.hpp"
#include "texel/error.hpp"
#include "texel/geometry/projection.hpp"
#include "texel/image/io.hpp"
#include "texel/scene/bench_scenes.hpp"
#include "texel/scene/builtin.hpp"
#include "texel/scene/model.hpp"
#include "texel/scene/panels.hpp"
#include "texel/scene/render.hpp"
#include "texel/scene/scene_file.hpp"
#include "texel/texture/environment.hpp"

namespace texel::cli {

namespace {


// The flags' values, parsed and checked; empty where the flag was not given.
struct RenderOptions {
  std::optional<ivec2> size;
  std::optional<vec3> eye, target, up, background;
  std::optional<float> fov, zNear, zFar;
  std::optional<CullFace> cull;
  std::optional<PerspectiveHint> interpolation;
  std::optional<Shading> shading;
  int threads = 0;
  std::optional<Wrap> wrap;
  std::optional<MinFilter> minFilter;
  std::optional<MagFilter> magFilter;
  std::optional<float> lodBias, anisotropy;
  std::optional<vec4> border;
  std::optional<LodLog2> lodLog2;
};

RenderOptions parseOptions(const RenderArgs& a) {
  RenderOptions o;
  if (!a.size.empty()) o.size = cli::parseSize("--size", a.size);
  if (!a.eye.empty()) o.eye = cli::parseVec3("--eye", a.eye);
  if (!a.target.empty()) o.target = cli::parseVec3("--target", a.target);
  if (!a.up.empty()) o.up = cli::parseVec3("--up", a.up);
  if (!a.background.empty()) o.background = cli::parseColor("--background", a.background);
  if (!a.fov.empty()) o.fov = cli::parseFloat("--fov", a.fov, 0.0f, 180.0f, true, true);
  if (!a.zNear.empty()) o.zNear = cli::parseFloat("--near", a.zNear, 0.0f, 1e30f, true);
  if (!a.zFar.empty()) o.zFar = cli::parseFloat("--far", a.zFar, 0.0f, 1e30f, true);
  if (o.zNear && o.zFar && !(*o.zFar > *o.zNear)) throw Error("--far: must be greater than --near");
  if (!a.cull.empty()) o.cull = cli::parseCull("--cull", a.cull);
  if (!a.interpolation.empty()) o.interpolation = cli::parseInterpolation("--interpolation", a.interpolation);
  if (!a.shading.empty()) o.shading = cli::parseShading("--shading", a.shading);
  o.threads = cli::parseInt("--threads", a.threads, 0, 256);
  if (!a.wrap.empty()) o.wrap = cli::parseWrap("--wrap", a.wrap);
  if (!a.minFilter.empty()) o.minFilter = cli::parseMinFilter("--min-filter", a.minFilter);
  if (!a.magFilter.empty()) o.magFilter = cli::parseMagFilter("--mag-filter", a.magFilter);
  if (!a.lodBias.empty()) o.lodBias = cli::parseFloat("--lod-bias", a.lodBias, -64.0f, 64.0f);
  if (!a.border.empty()) o.border = cli::parseColor4("--border", a.border);
  if (!a.anisotropy.empty()) o.anisotropy = cli::parseFloat("--anisotropy", a.anisotropy, 1.0f, 16.0f);
  if (!a.lodLog2.empty()) o.lodLog2 = cli::parseLodLog2("--lod-log2", a.lodLog2);
  return o;
}

void applySampler(const RenderOptions& o, SamplerState& s) {
  if (o.wrap) s.wrapS = s.wrapT = s.wrapR = *o.wrap;
  if (o.minFilter) s.minFilter = *o.minFilter;
  if (o.magFilter) s.magFilter = *o.magFilter;
  if (o.lodBias) s.lodBias = *o.lodBias;
  if (o.border) s.borderColor = *o.border;
  if (o.anisotropy) s.maxAnisotropy = *o.anisotropy;
  if (o.lodLog2) s.lodLog2 = *o.lodLog2;
}

// The camera flags over a scene's own camera. refit: the near and far planes follow a moved
// camera (meshes framed automatically), else they stay.
void applyCamera(const RenderOptions& o, Camera& camera, const Bounds* refit) {
  if (o.eye) camera.eye = *o.eye;
  if (o.target) camera.target = *o.target;
  if (o.up) camera.up = *o.up;
  if (o.fov) camera.fovY = *o.fov;
  const glm::dvec3 view = glm::dvec3(camera.target) - glm::dvec3(camera.eye);  // double: far-off cameras
  if (!(glm::length(view) > 0.0)) throw Error("--eye: the eye must not be at the target");
  if (!(glm::length(glm::cross(glm::normalize(view), glm::normalize(glm::dvec3(camera.up)))) > 1e-6))
    throw Error("--up: the up vector must not be parallel to the viewing direction");
  if (refit && (o.eye || o.target || o.up)) fitDepthRange(camera, *refit);
  if (o.zNear) camera.zNear = *o.zNear;
  if (o.zFar) camera.zFar = *o.zFar;
  if (!(camera.zFar > camera.zNear)) {
    if (o.zFar && !o.zNear)
      throw Error("--far: must be greater than the near plane (" + std::to_string(camera.zNear) + ")");
    throw Error("--near: must be less than the far plane (" + std::to_string(camera.zFar) + ")");
  }
}

struct Rendered {
  Framebuffer fb;
  size_t triangles = 0;
  double ms = 0;
  std::vector<std::string> notes;  // panel descriptions
};

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// builtin:plane, cubes, envmap, bump: SCENES.md's definitions, 1920x1080 unless --size.
Rendered renderBenchScene(const std::string& name, const RenderOptions& o, const std::string& environmentPath,
                          Context& ctx) {
  if (o.shading) throw Error("--shading: builtin:" + name + " has its own shader (see SCENES.md)");
  std::unique_ptr<BenchScene> scene = makeBenchScene(name);
  applySampler(o, scene->sampler);
  applyCamera(o, scene->camera, nullptr);
  if (o.cull) scene->cull = *o.cull;
  if (o.interpolation) scene->interpolation = *o.interpolation;
  if (o.background) scene->clearColor = *o.background;
  if (!environmentPath.empty()) {
    if (name != "envmap") throw Error("--environment: builtin:" + name + " has no environment map");
    std::vector<std::string> files;
    std::string rest = environmentPath;
    for (size_t comma; (comma = rest.find(',')) != std::string::npos; rest = rest.substr(comma + 1))
      files.push_back(rest.substr(0, comma));
    files.push_back(rest);
    if (files.size() != 1 && files.size() != 6)
      throw Error("--environment: give one file (a cross or a panorama) or six face files +X,-X,+Y,-Y,+Z,-Z");
    TextureCube cube = files.size() == 1 ? loadEnvironment(files[0])
                                         : loadEnvironment({files[0], files[1], files[2], files[3], files[4], files[5]});
    if (usesMipmaps(scene->sampler.minFilter)) cube.generateMipmaps();
    scene->environment = std::make_shared<const TextureCube>(std::move(cube));
  }
  const ivec2 size = o.size.value_or(ivec2(1920, 1080));
  Rendered r{Framebuffer(size.x, size.y), scene->triangleCount(), 0, {}};
  const auto t0 = Clock::now();
  scene->frame(ctx, r.fb);
  r.ms = msSince(t0);
  return r;
}

// A mesh file or one of the model builtins (some of them side-by-side panels).
Rendered renderModelInput(const RenderArgs& a, const RenderOptions& o, Context& ctx) {
  Model model;
  std::optional<Shading> defaultShading;
  std::vector<Panel> panels;
  int columns = 0;
  if (a.input.rfind("builtin:", 0) == 0) {
    BuiltinScene b = makeBuiltin(a.input.substr(8));
    model = std::move(b.model);
    defaultShading = b.shading;
    panels = std::move(b.panels);
    columns = b.columns;
  } else {
    const std::string ext = lower(std::filesystem::path(a.input).extension().string());
    if (!std::filesystem::exists(a.input)) throw Error(a.input + ": no such file");
    model = loadModel(a.input);
  }
  if (a.mapping.given()) {  // map texture coordinates on the fly, as `texel project` does
    const Mapping m = parseMapping(a.mapping, model.mesh);
    projectTexcoords(model.mesh, m.projector, m.corresponder);
  }
  if (!a.texture.empty()) overrideTexture(model, a.texture);
  // Sampler flags apply to every panel; a comparison panel still varies its own parameter.
  applySampler(o, model.sampler);
  for (auto& s : model.materialSamplers)
    if (s) applySampler(o, *s);  // the flags win over a model's own samplers too
  bool mipmapped = usesMipmaps(model.sampler.minFilter);
  for (const auto& s : model.materialSamplers) mipmapped = mipmapped || (s && usesMipmaps(s->minFilter));
  for (const Panel& p : panels) mipmapped = mipmapped || (p.minFilter && usesMipmaps(*p.minFilter));
  if (mipmapped) model.ensureMipmaps();  // mipmaps are built whenever the min filter uses them

  RenderSettings settings;
  const ivec2 size = o.size.value_or(ivec2(1280, 720));
  settings.width = size.x;
  settings.height = size.y;
  settings.cull = o.cull.value_or(CullFace::None);
  settings.interpolation = o.interpolation.value_or(PerspectiveHint::Nicest);
  settings.shading = o.shading.value_or(defaultShading.value_or(Shading::Phong));
  settings.background = o.background.value_or(model.background.value_or(settings.background));

  // The camera: the builtin's or one that frames the bounding box, then the flags.
  const Bounds box = bounds(model.mesh);
  Camera camera = model.camera.value_or(frameBounds(box, o.fov.value_or(45.0f), float(size.x) / float(size.y)));
  applyCamera(o, camera, model.camera ? nullptr : &box);

  Rendered r{Framebuffer(size.x, size.y), model.mesh.triangleCount(), 0, {}};
  const auto t0 = Clock::now();
  if (panels.empty())
    renderModel(ctx, r.fb, model, camera, settings);
  else
    renderPanels(ctx, r.fb, model, camera, settings, panels, columns);
  r.ms = msSince(t0);
  const std::vector<Rect> rects = panelLayout(size.x, size.y, int(panels.size()), columns);
  for (size_t i = 0; i < panels.size(); ++i)
    r.notes.push_back("panel " + std::to_string(i + 1) + " at x=" + std::to_string(rects[i].x) +
                      " y=" + std::to_string(size.y - rects[i].y - rects[i].height) + " (from the top) " +
                      std::to_string(rects[i].width) + "x" + std::to_string(rects[i].height) + ": " + panels[i].label);
  return r;
}

// --- scene files ---------------------------------------------------------------------------

// The flags that have no meaning for a scene file (its objects carry their own shaders,
// textures, samplers, mappings and environment): each is rejected by name.
void rejectMeshFlags(const RenderArgs& a) {
  const std::pair<const char*, const std::string*> flags[] = {
      {"--texture", &a.texture},           {"--shading", &a.shading},       {"--cull", &a.cull},
      {"--interpolation", &a.interpolation}, {"--wrap", &a.wrap},           {"--min-filter", &a.minFilter},
      {"--mag-filter", &a.magFilter},       {"--lod-bias", &a.lodBias},     {"--border", &a.border},
      {"--anisotropy", &a.anisotropy},      {"--lod-log2", &a.lodLog2},     {"--environment", &a.environment},
      {"--projector", &a.mapping.projector}, {"--second-mapping", &a.mapping.secondMapping},
      {"--axis", &a.mapping.axis},          {"--center", &a.mapping.center}, {"--height", &a.mapping.height},
      {"--radius", &a.mapping.radius},      {"--scale", &a.mapping.scale},   {"--offset", &a.mapping.offset},
      {"--rotate", &a.mapping.rotate}};
  for (const auto& [flag, value] : flags)
    if (!value->empty())
      throw Error(std::string(flag) + ": not used with a scene file, which sets its objects' materials, textures, samplers, "
                                      "projectors and environment itself (see docs/scene-files.md)");
  if (a.mapping.fit) throw Error("--fit: not used with a scene file (set \"fit\" in an object's \"projector\")");
}

int renderSceneFile(const RenderArgs& a) {
  rejectMeshFlags(a);
  const RenderOptions o = parseOptions(a);
  const bool animated = !a.frames.empty() || !a.fps.empty() || looksLikeFramePattern(a.output) ||
                        extensionOf(a.output) == ".mp4" || extensionOf(a.output) == ".gif";
  std::optional<float> time;
  if (!a.time.empty()) {
    if (animated)
      throw Error("--time: sets the time of a still picture, and an animation starts at the scene's animation.start: "
                  "drop --time, or drop --frames/--fps and the frame pattern");
    time = parseFloat("--time", a.time, -1e6f, 1e6f);
  }
  AnimationOutput out;
  std::string ffmpeg;
  int frames = 0;
  float fps = 24.0f;
  if (animated) {
    out = parseAnimationOutput("-o", a.output);
    if (!a.fps.empty()) fps = parseFloat("--fps", a.fps, 0.0f, 1000.0f, true);
    if (!a.frames.empty()) frames = parseInt("--frames", a.frames, 1, 100000);
    if (out.kind != AnimationOutput::Kind::Frames) {  // before anything is rendered
      ffmpeg = findOnPath("ffmpeg");
      if (ffmpeg.empty())
        throw Error("-o: writing '" + a.output + "' needs ffmpeg, which is not on PATH (install ffmpeg, or write frames "
                    "with -o out/frame_%04d.png)");
    }
  } else {
    if (extensionOf(a.output) != ".png")
      throw Error("-o: '" + a.output + "' must name a .png file (or, for an animation, a frame pattern such as "
                  "frame_%04d.png, a .mp4 or a .gif)");
    const std::filesystem::path outDir = std::filesystem::path(a.output).parent_path();
    if (!outDir.empty() && !std::filesystem::is_directory(outDir))
      throw Error("-o: folder '" + outDir.string() + "' does not exist");
  }

  Scene scene = loadSceneFile(a.input);
  if (o.size) {
    scene.width = o.size->x;
    scene.height = o.size->y;
  }
  if (o.background) scene.background = *o.background;
  applyCamera(o, scene.camera, nullptr);
  Context ctx(o.threads);
  Framebuffer fb(scene.width, scene.height);

  if (!animated) {
    const float t = time.value_or(scene.time);
    const auto t0 = Clock::now();
    renderScene(ctx, fb, scene, t);
    const double ms = msSince(t0);
    ctx.releaseBuffers();  // the draws' working memory, before the encoder takes its own
    writePng(a.output, fb.colorRows());
    if (!a.quiet)
      std::fprintf(stderr, "texel: wrote %s (%dx%d, %zu objects, t = %g, %.1f ms to render on %d threads)\n",
                   a.output.c_str(), fb.width(), fb.height(), scene.objects.size(), double(t), ms, ctx.threads());
    return 0;
  }

  // Frame i shows t = start + i / fps; by default the frames cover [start, end).
  const float start = scene.animation.start;
  if (frames == 0) frames = std::max(1, int(std::lround(double(scene.animation.end - start) * fps)));
  std::optional<TempDir> temp;
  std::string pattern = out.path;
  if (out.kind == AnimationOutput::Kind::Frames) {
    const std::filesystem::path dir = std::filesystem::path(frameName(pattern, 0)).parent_path();
    std::error_code ec;
    if (!dir.empty()) std::filesystem::create_directories(dir, ec);  // a frame sequence makes its folder
    if (ec) throw Error("-o: cannot create folder '" + dir.string() + "': " + ec.message());
  } else {
    const std::filesystem::path dir = std::filesystem::path(out.path).parent_path();
    std::error_code ec;
    if (!dir.empty()) std::filesystem::create_directories(dir, ec);
    if (ec) throw Error("-o: cannot create folder '" + dir.string() + "': " + ec.message());
    temp.emplace();
    pattern = (temp->path() / "frame_%06d.png").string();
  }
  ProgressBar progress(frames, !a.quiet && stderrIsTerminal());
  const auto t0 = Clock::now();
  for (int i = 0; i < frames; ++i) {
    progress.update(i);
    renderScene(ctx, fb, scene, start + float(i) / fps);
    writePng(frameName(pattern, i), fb.colorRows());
  }
  progress.update(frames);
  progress.finish();
  const double msPerFrame = msSince(t0) / frames;
  if (out.kind != AnimationOutput::Kind::Frames) encodeClip(ffmpeg, pattern, fps, out.kind, out.path);
  if (!a.quiet) {
    const float last = start + float(frames - 1) / fps;
    if (out.kind == AnimationOutput::Kind::Frames)
      std::fprintf(stderr, "texel: wrote %d frames %s .. %s (%dx%d, t = %g .. %g at %g fps, %.1f ms per frame on %d threads)\n",
                   frames, frameName(pattern, 0).c_str(), frameName(pattern, frames - 1).c_str(), fb.width(), fb.height(),
                   double(start), double(last), double(fps), msPerFrame, ctx.threads());
    else
      std::fprintf(stderr, "texel: wrote %s (%d frames, %dx%d, t = %g .. %g at %g fps, %.1f ms per frame on %d threads)\n",
                   out.path.c_str(), frames, fb.width(), fb.height(), double(start), double(last), double(fps), msPerFrame,
                   ctx.threads());
  }
  return 0;
}

}  // namespace

int runRender(const RenderArgs& a) {
  // Everything is checked before anything is rendered or written.
  if (a.input.rfind("builtin:", 0) != 0 && extensionOf(a.input) == ".json") return renderSceneFile(a);
  for (const auto& [flag, value] : {std::pair{"--time", &a.time}, {"--frames", &a.frames}, {"--fps", &a.fps}})
    if (!value->empty()) throw Error(std::string(flag) + ": only scene files (.json) have a time and an animation");
  if (lower(std::filesystem::path(a.output).extension().string()) != ".png")
    throw Error("-o: '" + a.output + "' must name a .png file");
  const std::filesystem::path outDir = std::filesystem::path(a.output).parent_path();
  if (!outDir.empty() && !std::filesystem::is_directory(outDir))
    throw Error("-o: folder '" + outDir.string() + "' does not exist");
  const RenderOptions o = parseOptions(a);

  Context ctx(o.threads);
  const bool bench = a.input.rfind("builtin:", 0) == 0 && isBenchScene(a.input.substr(8));
  if (bench && !a.texture.empty()) throw Error("--texture: builtin:" + a.input.substr(8) + " makes its own textures");
  if (!bench && !a.environment.empty()) throw Error("--environment: only builtin:envmap uses an environment map");
  Rendered r = bench ? renderBenchScene(a.input.substr(8), o, a.environment, ctx) : renderModelInput(a, o, ctx);
  ctx.releaseBuffers();  // the draws' working memory, before the encoder takes its own
  writePng(a.output, r.fb.colorRows());
  if (!a.quiet) {
    for (const std::string& note : r.notes) std::fprintf(stderr, "texel: %s\n", note.c_str());
    std::fprintf(stderr, "texel: wrote %s (%dx%d, %zu triangles, %.1f ms to render on %d threads)\n", a.output.c_str(),
                 r.fb.width(), r.fb.height(), r.triangles, r.ms, ctx.threads());
  }
  return 0;
}

void addRenderOptions(CLI::App* app, RenderArgs& r) {
  std::string builtinList;
  for (const BuiltinInfo& b : builtinScenes()) builtinList += "\n  builtin:" + b.name + "  " + b.description;
  for (const std::string& b : benchSceneNames())
    builtinList += "\n  builtin:" + b + "  the benchmark scene '" + b + "' of SCENES.md (1920x1080 by default)";
  app->add_option("input", r.input,
                  "INPUT: a scene file (.json, see docs/scene-files.md), a mesh (.obj, .gltf, .glb) or builtin:NAME, one "
                  "of:" + builtinList)->required();
  app->add_option("-o,--output", r.output,
                  "output PNG file (written whole or not at all); for a scene file's animation a frame pattern such as "
                  "out/frame_%04d.png (its folder is created), or a .mp4 / .gif clip (needs ffmpeg)")->required();
  app->add_option("--size", r.size, "image size WxH (default 1280x720; 1920x1080 for the benchmark scenes)");
  app->add_option("--eye", r.eye, "camera position X,Y,Z (default: frames the model's bounding box)");
  app->add_option("--target", r.target, "point looked at X,Y,Z (default: the bounding box's centre)");
  app->add_option("--up", r.up, "up direction X,Y,Z (default 0,1,0)");
  app->add_option("--fov", r.fov, "vertical field of view in degrees, (0, 180) (default 45)");
  app->add_option("--near", r.zNear, "near plane distance > 0 (default: fits the bounding sphere)");
  app->add_option("--far", r.zFar, "far plane distance > near (default: fits the bounding sphere)");
  app->add_option("--texture", r.texture, "base-colour texture (PNG, JPEG, TGA, BMP), overriding the model's");
  app->add_option("--background", r.background, "clear colour R,G,B in 0..1");
  app->add_option("--cull", r.cull, "face culling: back, front or none (default none; the benchmark scenes' own)");
  app->add_option("--interpolation", r.interpolation,
                     "perspective (GL_NICEST, default) or affine (GL_FASTEST, linear in screen space)");
  app->add_option("--shading", r.shading,
                     "unlit (exactly the texture sample), flat, gouraud or phong (default: phong for meshes, "
                     "the builtin's own for builtins)");
  app->add_option("--wrap", r.wrap,
                     "texture wrap mode for s, t, r: repeat, mirrored-repeat, clamp-to-edge, clamp-to-border, "
                     "mirror-clamp-to-edge (default repeat)");
  app->add_option("--min-filter", r.minFilter,
                     "minification filter: nearest, linear, nearest-mipmap-nearest, linear-mipmap-nearest, "
                     "nearest-mipmap-linear, linear-mipmap-linear, ewa (default linear-mipmap-linear, as glTF); mipmaps are "
                     "built when it uses them");
  app->add_option("--mag-filter", r.magFilter, "magnification filter: nearest or linear (default linear)");
  app->add_option("--anisotropy", r.anisotropy,
                     "GL_TEXTURE_MAX_ANISOTROPY, 1..16 (default 1); for ewa the largest axis ratio (default 8)");
  app->add_option("--lod-bias", r.lodBias, "GL_TEXTURE_LOD_BIAS added to lambda, -64..64 (default 0)");
  app->add_option("--border", r.border, "GL_TEXTURE_BORDER_COLOR R,G,B,A in 0..1 for clamp-to-border (default 0,0,0,0)");
  app->add_option("--lod-log2", r.lodLog2,
                     "how lambda = log2(rho) is computed: llvmpipe (its fast log2, Mesa's pictures; default) or exact");
  app->add_option("--environment", r.environment,
                     "environment for builtin:envmap: a cross (4:3 or 3:4) or an equirectangular panorama (.hdr too), "
                     "or six face files +X,-X,+Y,-Y,+Z,-Z separated by commas");
  app->add_option("--time", r.time, "scene files: the time t in seconds of the still picture (default: the scene's \"time\")");
  app->add_option("--frames", r.frames,
                  "scene files: render an animation of N frames, frame i at t = animation.start + i / fps (default: "
                  "(animation.end - animation.start) x fps)");
  app->add_option("--fps", r.fps, "scene files: frames per second of the animation (default 24)");
  app->add_option("--threads", r.threads, "worker threads, 0 = one per core (default 0)");
  app->add_flag("--quiet", r.quiet, "print nothing on success");
  addProjectorOptions(app, r.mapping, false);
}

}  // namespace texel::cli
