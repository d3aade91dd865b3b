#include "texel/scene/builtin.hpp"

#include <cmath>
#include <cstdio>

#include "texel/error.hpp"
#include "texel/geometry/parametric.hpp"
#include "texel/geometry/primitives.hpp"
#include "texel/geometry/projection.hpp"
#include "texel/geometry/teapot.hpp"
#include "texel/image/checker.hpp"

namespace texel {

Image slidesCheckerboard(bool magenta) {
  Image image(64, 64, 4);
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      const uint8_t c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255;
      uint8_t* p = image.pixel8(j, i);  // image[i][j]: row i, column j
      p[0] = c;
      p[1] = magenta ? 0 : c;
      p[2] = c;
      p[3] = 255;
    }
  }
  return image;
}

namespace {

// The grey-blue the slides' figures sit on.
constexpr vec3 kSlideBackground{0.55f, 0.6f, 0.68f};

Camera viewFrom(vec3 eye, vec3 target, float fovY, float zNear, float zFar, vec3 up = vec3(0, 1, 0)) {
  Camera c;
  c.eye = eye;
  c.target = target;
  c.up = up;
  c.fovY = fovY;
  c.zNear = zNear;
  c.zFar = zFar;
  return c;
}

BuiltinScene checkerCube() {
  BuiltinScene s;
  s.model.mesh = makeCube(1.0f);
  s.model.mesh.materials.resize(2);
  s.model.mesh.materials[0].name = "checkerboard";
  s.model.mesh.materials[1].name = "checkerboard2";
  // Adjacent faces alternate between the two checkerboards (+X, +Z, -Y: the first).
  const int faceMaterial[6] = {0, 1, 1, 0, 0, 1};
  for (int f = 0; f < 6; ++f) s.model.mesh.parts[size_t(f)].material = faceMaterial[f];
  // glTexImage2D takes row 0 as t = 0: the arrays are uploaded as they are.
  s.model.materialTextures = {std::make_shared<const Texture2D>(slidesCheckerboard(false), ImageOrigin::TopLeft),
                              std::make_shared<const Texture2D>(slidesCheckerboard(true), ImageOrigin::TopLeft)};
  s.model.sampler = SamplerState::nearest();  // the slide's GL_NEAREST / GL_REPEAT
  s.model.camera = viewFrom(vec3(1.55f, 1.25f, 2.1f), vec3(0), 40.0f, 0.5f, 10.0f);
  s.model.background = kSlideBackground;
  return s;
}

BuiltinScene checkerQuad() {
  BuiltinScene s;
  s.model.mesh = makeQuad(2.0f, 2.0f);
  s.model.texture = std::make_shared<const Texture2D>(
      checkerImage(256, 256, 32, {255, 255, 255, 255}, {30, 30, 30, 255}), ImageOrigin::TopLeft);
  s.model.sampler = SamplerState::linear();
  // The rectangle seen from below its lower edge, receding into the distance.
  s.model.camera = viewFrom(vec3(0.0f, -2.1f, 0.9f), vec3(0.0f, 0.1f, 0.0f), 50.0f, 0.1f, 10.0f, vec3(0, 0, 1));
  s.model.background = kSlideBackground;
  return s;
}

// A colourful, asymmetric 64x64 texture: the slides' checkerboard tinted by a red-green
// gradient, with a blue first row and column, so orientation and clamped edges show.
Image wrapTexture() {
  Image image = slidesCheckerboard(false);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      uint8_t* p = image.pixel8(x, y);
      const float c = p[0] / 255.0f * 0.6f + 0.4f;
      p[0] = uint8_t(std::lround(255 * c * (x + 0.5f) / 64.0f));
      p[1] = uint8_t(std::lround(255 * c * (y + 0.5f) / 64.0f));
      p[2] = uint8_t(std::lround(255 * c * 0.35f));
      if (x == 0 || y == 0) p[0] = p[1] = 40, p[2] = 230;
    }
  return image;
}

// A ground plane receding to the horizon, for minification: `repeats` texture tiles across
// its 400-unit width and depth (wider than the view, so its far edge is the horizon).
BuiltinScene groundPlane(std::shared_ptr<const Texture2D> texture, float repeats) {
  BuiltinScene s;
  s.model.mesh = makeQuad(400.0f, 400.0f, repeats, repeats);
  for (vec3& p : s.model.mesh.positions) p = vec3(p.x, 0.0f, -p.y - 199.0f);  // XY -> ground, far side at -z
  for (vec3& n : s.model.mesh.normals) n = vec3(0, 1, 0);
  s.model.texture = std::move(texture);
  s.model.camera = viewFrom(vec3(0.0f, 1.0f, 1.5f), vec3(0.0f, 0.0f, -6.0f), 50.0f, 0.1f, 500.0f);
  s.model.background = kSlideBackground;
  return s;
}

BuiltinScene filters() {  // the slides' four panels (Angel's textureSquare example)
  BuiltinScene s = groundPlane(std::make_shared<const Texture2D>(
                                   checkerImage(64, 64, 8, {255, 255, 255, 255}, {0, 0, 0, 255}), ImageOrigin::TopLeft),
                               400.0f);
  s.model.sampler = SamplerState::linear();
  s.panels = {{.label = "point sampling (GL_NEAREST)", .minFilter = MinFilter::Nearest, .magFilter = MagFilter::Nearest},
              {.label = "linear filtering (GL_LINEAR)", .minFilter = MinFilter::Linear, .magFilter = MagFilter::Linear},
              {.label = "mipmapped point sampling (GL_NEAREST_MIPMAP_NEAREST)",
               .minFilter = MinFilter::NearestMipmapNearest, .magFilter = MagFilter::Nearest},
              {.label = "mipmapped linear filtering (GL_LINEAR_MIPMAP_LINEAR)",
               .minFilter = MinFilter::LinearMipmapLinear, .magFilter = MagFilter::Linear}};
  return s;
}

BuiltinScene wrap() {  // the slides' "Wrapping Mode" figure: texture coordinates 0..3
  BuiltinScene s;
  s.model.mesh = makeQuad(2.0f, 2.0f, 3.0f, 3.0f);
  s.model.texture = std::make_shared<const Texture2D>(wrapTexture(), ImageOrigin::TopLeft);
  s.model.sampler = SamplerState::nearest();
  s.model.camera = viewFrom(vec3(0, 0, 2.9f), vec3(0), 45.0f, 0.5f, 10.0f);
  s.model.background = kSlideBackground;
  // GL_CLAMP clamps s, t to [0, 1]; with GL_NEAREST that is CLAMP_TO_EDGE (see sampler.hpp).
  s.panels = {{.label = "GL_REPEAT", .wrap = Wrap::Repeat},
              {.label = "GL_CLAMP (GL_CLAMP_TO_EDGE)", .wrap = Wrap::ClampToEdge}};
  return s;
}

BuiltinScene perspectiveHint() {  // "Perspective Correction Hint": GL_NICEST beside GL_FASTEST
  BuiltinScene s = checkerQuad();
  s.panels = {{.label = "GL_NICEST (perspective-correct)", .interpolation = PerspectiveHint::Nicest},
              {.label = "GL_FASTEST (linear in screen space)", .interpolation = PerspectiveHint::Fastest}};
  return s;
}

// Each mip level of a checkerboard tinted its own colour, so the picture shows where
// lambda moves from one level to the next.
BuiltinScene mipLevels() {
  static const uint32_t kTints[] = {0xffffffff, 0xff4040ff, 0xff40ff40, 0xffff5050, 0xff40ffff,
                                    0xffff40ff, 0xffffff40, 0xff8080ff, 0xff80ff80, 0xffff8080, 0xffc0c0c0};
  const Image base = checkerImage(256, 256, 16, {255, 255, 255, 255}, {90, 90, 90, 255});
  Texture2D tex(base, ImageOrigin::TopLeft);
  tex.generateMipmaps();
  auto tinted = [&](int level) {
    std::vector<uint32_t> t = tex.level(level).texels;
    const uint32_t tint = kTints[level % 11];
    for (uint32_t& p : t) {
      uint32_t out = 0xff000000u;
      for (int c = 0; c < 3; ++c)
        out |= ((((p >> (8 * c)) & 0xff) * ((tint >> (8 * c)) & 0xff) + 127) / 255) << (8 * c);
      p = out;
    }
    return t;
  };
  Texture2D result(base, ImageOrigin::TopLeft);
  const int levels = tex.levelCount();
  for (int l = 1; l < levels; ++l) result.setLevel(l, tinted(l));
  BuiltinScene s = groundPlane(std::make_shared<const Texture2D>(std::move(result)), 200.0f);
  s.model.sampler = SamplerState{};  // trilinear
  return s;
}

// --- mapping ----------------------------------------------------------------------------

// The teapot stood up: Newell's data is z-up, texel's scenes are y-up (-90 degrees about +x).
Mesh uprightTeapot() {
  Mesh m = makeTeapot(10);
  for (vec3& p : m.positions) p = vec3(p.x, p.z, -p.y);
  for (vec3& n : m.normals) n = vec3(n.x, n.z, -n.y);
  for (vec4& t : m.tangents) t = vec4(t.x, t.z, -t.y, t.w);
  return m;
}

std::shared_ptr<const Texture2D> mappingTexture() {
  auto t = std::make_shared<Texture2D>(wrapTexture(), ImageOrigin::TopLeft);
  t->generateMipmaps();
  return t;
}

// A projector fitted to a mesh, as `texel project --fit` fits it, with `axis` for the
// cylinder and sphere.
Projector fitted(ProjectorKind kind, const Mesh& mesh, vec3 axis = vec3(0, 1, 0)) {
  Projector p;
  p.kind = kind;
  p.axis = axis;
  p.reference = std::abs(axis.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0);
  const Bounds b = bounds(mesh);
  p.center = b.center();
  p.halfSize = max((b.max - b.min) * 0.5f, vec3(1e-6f));
  p.radius = b.radius();
  if (kind == ProjectorKind::Cylindrical) {
    const float lo = dot(b.min - p.center, axis), hi = dot(b.max - p.center, axis);
    p.center += axis * std::min(lo, hi);
    p.height = std::abs(hi - lo);
  }
  if (kind == ProjectorKind::Planar) {  // the plane facing the viewer, spanning the box
    p.center = b.min;
    p.uAxis = vec3(b.max.x - b.min.x, 0, 0);
    p.vAxis = vec3(0, b.max.y - b.min.y, 0);
  }
  return p;
}

BuiltinScene teapot() {  // the Utah teapot with its patches' own (u, v): the slides' "surface patch"
  BuiltinScene s;
  s.model.mesh = uprightTeapot();
  s.model.texture = mappingTexture();
  s.shading = Shading::Phong;
  return s;
}

BuiltinScene projectors() {  // the slides' "Examples": one object, each projector
  BuiltinScene s = teapot();
  const Mesh& m = s.model.mesh;
  Corresponder repeat;
  repeat.scale = vec2(2, 2);
  s.panels = {{.label = "planar (XY)", .projector = fitted(ProjectorKind::Planar, m), .corresponder = repeat},
              {.label = "cylindrical (about +y)", .projector = fitted(ProjectorKind::Cylindrical, m), .corresponder = repeat},
              {.label = "spherical (about +y)", .projector = fitted(ProjectorKind::Spherical, m), .corresponder = repeat},
              {.label = "box", .projector = fitted(ProjectorKind::Box, m)},
              {.label = "surface patch (the Bezier patches' own u, v)"}};
  s.columns = 3;
  return s;
}

BuiltinScene distortion() {  // "Notice distortions due to object shape", measured
  BuiltinScene s;
  auto upright = [](Mesh m) {  // z-up surfaces stood up, centred
    for (vec3& p : m.positions) p = vec3(p.x, p.z, -p.y);
    for (vec3& n : m.normals) n = vec3(n.x, n.z, -n.y);
    m.tangents.clear();
    const vec3 c = bounds(m).center();
    for (vec3& p : m.positions) p -= c;
    return m;
  };
  const std::shared_ptr<const Mesh> objects[3] = {
      std::make_shared<const Mesh>(makeUVSphere(1.0f, 64, 32)),
      std::make_shared<const Mesh>(upright(makeCylinder(0.8f, 1.8f, 64, 4, true))),
      std::make_shared<const Mesh>(makeCube(1.6f))};
  const char* names[3] = {"sphere", "cylinder", "cube"};
  const ProjectorKind kinds[4] = {ProjectorKind::Planar, ProjectorKind::Cylindrical, ProjectorKind::Spherical,
                                  ProjectorKind::Box};
  const char* kindNames[4] = {"planar", "cylindrical", "spherical", "box"};
  s.model.mesh = *objects[0];
  s.model.texture = mappingTexture();
  s.shading = Shading::Phong;
  s.model.camera = viewFrom(vec3(1.6f, 1.5f, 3.6f), vec3(0), 40.0f, 0.5f, 20.0f);
  for (int o = 0; o < 3; ++o)
    for (int k = 0; k < 4; ++k) {
      Panel p;
      p.mesh = objects[o];
      p.projector = fitted(kinds[k], *objects[o]);
      Mesh mapped = *objects[o];
      projectTexcoords(mapped, *p.projector, {});
      const MeshStretch st = measureStretch(mapped);
      char label[160];
      std::snprintf(label, sizeof label,
                    "%s, %s: stretch L2 %.3f, worst triangle %.2f, mean anisotropy %.2f, %zu of %zu triangles with no "
                    "texture area",
                    names[o], kindNames[k], st.l2, st.l2Max, st.meanAnisotropy, st.degenerate, st.triangles);
      p.label = label;
      s.panels.push_back(std::move(p));
    }
  s.columns = 4;
  return s;
}

}  // namespace

const std::vector<BuiltinInfo>& builtinScenes() {
  static const std::vector<BuiltinInfo> list = {
      {"checker-cube", "the slides' cube textured with the two procedural 64x64 checkerboards"},
      {"checker-quad", "a 256x256 checkerboard mapped to a rectangle viewed in perspective"},
      {"filters", "point sampling, linear filtering, mipmapped point sampling, mipmapped linear filtering"},
      {"wrap", "GL_REPEAT beside GL_CLAMP on one quad with texture coordinates 0..3"},
      {"perspective", "GL_NICEST (perspective-correct) beside GL_FASTEST (screen-linear) interpolation"},
      {"mip-levels", "each mipmap level tinted its own colour, to show where lambda changes"},
      {"teapot", "the Utah teapot (Newell's Bezier patches) with each patch's own (u, v)"},
      {"projectors", "the teapot under planar, cylindrical, spherical and box projectors and its patches' (u, v)"},
      {"distortion", "sphere, cylinder and cube under each projector, with the texture stretch of each"},
  };
  return list;
}

BuiltinScene makeBuiltin(const std::string& name) {
  if (name == "checker-cube") return checkerCube();
  if (name == "checker-quad") return checkerQuad();
  if (name == "filters") return filters();
  if (name == "wrap") return wrap();
  if (name == "perspective") return perspectiveHint();
  if (name == "mip-levels") return mipLevels();
  if (name == "teapot") return teapot();
  if (name == "projectors") return projectors();
  if (name == "distortion") return distortion();
  std::string known;
  for (const BuiltinInfo& b : builtinScenes()) known += (known.empty() ? "" : ", ") + b.name;
  throw Error("builtin:" + name + ": unknown builtin scene (known: " + known + ")");
}

void renderBuiltin(Context& ctx, Framebuffer& fb, BuiltinScene& scene) {
  Model& model = scene.model;
  bool mipmapped = usesMipmaps(model.sampler.minFilter);
  for (const auto& s : model.materialSamplers) mipmapped = mipmapped || (s && usesMipmaps(s->minFilter));
  for (const Panel& p : scene.panels) mipmapped = mipmapped || (p.minFilter && usesMipmaps(*p.minFilter));
  if (mipmapped) model.ensureMipmaps();
  RenderSettings settings;
  settings.width = fb.width();
  settings.height = fb.height();
  settings.shading = scene.shading;
  settings.background = model.background.value_or(settings.background);
  const float aspect = float(fb.width()) / float(fb.height());
  const Camera camera = model.camera.value_or(frameBounds(bounds(model.mesh), 45.0f, aspect));
  if (scene.panels.empty())
    renderModel(ctx, fb, model, camera, settings);
  else
    renderPanels(ctx, fb, model, camera, settings, scene.panels, scene.columns);
}

}  // namespace texel
