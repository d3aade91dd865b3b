#include "texel/scene/bench_scenes.hpp"

#include <cmath>

#include "texel/error.hpp"
#include "texel/pipeline/draw.hpp"
#include "texel/shading/bump.hpp"
#include "texel/shading/environment.hpp"
#include "texel/texture/sample.hpp"

namespace texel {

namespace {

constexpr double kPi = 3.14159265358979323846;

float radians(float deg) { return float(double(deg) * kPi / 180.0); }

// Rx(a), Ry(a) of SCENES.md §1 (degrees, row-major as written there).
mat3 rotationX(float deg) {
  const float c = std::cos(radians(deg)), s = std::sin(radians(deg));
  return glm::transpose(mat3(1, 0, 0, 0, c, -s, 0, s, c));
}
mat3 rotationY(float deg) {
  const float c = std::cos(radians(deg)), s = std::sin(radians(deg));
  return glm::transpose(mat3(c, 0, s, 0, 1, 0, -s, 0, c));
}

Camera benchCamera(vec3 eye, vec3 center) {
  Camera c;
  c.eye = eye;
  c.target = center;
  c.up = vec3(0, 1, 0);
  c.fovY = 60.0f;
  c.zNear = 0.1f;
  c.zFar = 500.0f;
  return c;
}

// SCENES.md's glClear(COLOR | DEPTH): the clear colour with alpha 1, depth 1 (carried out by
// the draw that follows, tile by tile: Framebuffer::clearColor).
void clearFrame(Framebuffer& fb, vec3 color) {
  fb.clearColor(vec4(color, 1.0f));
  fb.clearDepth(1.0f);
}

DrawState benchState(CullFace cull, PerspectiveHint hint) {
  DrawState st;
  st.depth = {true, DepthFunc::Less, true};
  st.cull = cull;
  st.frontFace = FrontFace::CCW;
  st.perspective = hint;
  return st;
}

float aspectOf(const Framebuffer& fb) { return float(fb.width()) / float(fb.height()); }

// --- plane -----------------------------------------------------------------------------------
struct TexturedUV {  // gl_Position = uMVP * vec4(aPos, 1); oColor = texture(uTex, vUV)
  struct Uniforms {
    mat4 mvp;
    const Texture2D* tex;
    SamplerState sampler;
  };
  struct Varyings {
    vec2 uv;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    gl.position = u.mvp * vec4(vec3(in[0]), 1.0f);
    return {vec2(in[1])};
  }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static constexpr bool varyingsAcrossLanes = true;    // the quad and pair forms: inLanes only
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    return texture(*u.tex, u.sampler, f, &Varyings::uv);
  }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 color[4]) {
    texture(*u.tex, u.sampler, q, &Varyings::uv, color);
  }
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 color[8]) {
    texture(*u.tex, u.sampler, p, &Varyings::uv, color);
  }
  static void fragmentQuadPairs(const Uniforms& u, QuadPairs<Varyings>& p, vec4 color[16]) {
    texture(*u.tex, u.sampler, p, &Varyings::uv, color);
  }
};

class PlaneScene : public BenchScene {
 public:
  PlaneScene() : texture_(benchChecker(1024, 8, 0xffffffffu, 0xff2828dcu)) {
    vertices_ = {-100, 0, -100, 0, 0, 100, 0, -100, 50, 0, 100, 0, 100, 50, 50, -100, 0, 100, 0, 50};
    indices_ = {0, 3, 2, 0, 2, 1};
    const vec3 eye(0, 1.5f, 0);
    camera = benchCamera(eye, eye + vec3(0, std::sin(radians(-10)), -std::cos(radians(-10))));
    clearColor = vec3(0.53f, 0.72f, 0.92f);
    cull = CullFace::None;
  }
  void frame(Context& ctx, Framebuffer& fb) const override {
    clearFrame(fb, clearColor);
    VertexArray va;  // pos3, uv2: 5 floats per vertex
    va.setAttrib<float>(0, vertices_, 3, AttribType::Float, false, 20, 0);
    va.setAttrib<float>(1, vertices_, 2, AttribType::Float, false, 20, 12);
    const TexturedUV::Uniforms u{camera.projection(aspectOf(fb)) * camera.view(), &texture_, sampler};
    draw<TexturedUV>(ctx, fb, benchState(cull, interpolation), va, u, DrawCall::elements(indices_));
  }
  size_t triangleCount() const override { return 2; }

 private:
  Texture2D texture_;
  std::vector<float> vertices_;
  std::vector<uint32_t> indices_;
};

// --- cubes -----------------------------------------------------------------------------------
struct ShadedTexture {  // oColor = vec4(texture(uTex, vUV).rgb * vShade, 1)
  struct Uniforms {
    mat4 mvp;
    const Texture2D* tex;
    SamplerState sampler;
  };
  struct Varyings {
    vec2 uv;
    float shade;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    gl.position = u.mvp * vec4(vec3(in[0]), 1.0f);
    return {vec2(in[1]), in[2].x};
  }
  static vec4 shade(vec4 texel, float shade) { return vec4(vec3(texel) * shade, 1.0f); }
  static constexpr bool hiddenSurfaceRemoval = true;  // no discard, no side effects
  static constexpr bool varyingsAcrossLanes = true;    // the quad and pair forms: inLanes and inQuad only
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    return shade(texture(*u.tex, u.sampler, f, &Varyings::uv), f.in().shade);
  }
  // The quad form (QuadFragment) and the pair form (QuadPair, lane l being lane l % 4 of quad
  // l / 4): the same code on 4 or 8 lanes.
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 color[4]) {
    texture(*u.tex, u.sampler, q, &Varyings::uv, color);
    const Lanes4 s = q.inQuad(&Varyings::shade);
    q.forEachLane([&](int l) { color[l] = shade(color[l], s[l]); });
  }
  static void fragmentQuadPair(const Uniforms& u, QuadPair<Varyings>& p, vec4 color[8]) {
    texture(*u.tex, u.sampler, p, &Varyings::uv, color);
    const Lanes4 s[2] = {p.quad[0].inQuad(&Varyings::shade), p.quad[1].inQuad(&Varyings::shade)};
    p.forEachLane([&](int l) { color[l] = shade(color[l], s[l >> 2][l & 3]); });
  }
};

class CubesScene : public BenchScene {
 public:
  CubesScene() : texture_(benchChecker(256, 32, 0xffffffffu, 0xffc83c28u)) {
    struct Face {
      vec3 c[4];
      float shade;
    };
    const Face faces[6] = {
        {{{.5f, -.5f, .5f}, {.5f, -.5f, -.5f}, {.5f, .5f, -.5f}, {.5f, .5f, .5f}}, 0.85f},
        {{{-.5f, -.5f, -.5f}, {-.5f, -.5f, .5f}, {-.5f, .5f, .5f}, {-.5f, .5f, -.5f}}, 0.60f},
        {{{-.5f, .5f, .5f}, {.5f, .5f, .5f}, {.5f, .5f, -.5f}, {-.5f, .5f, -.5f}}, 1.00f},
        {{{-.5f, -.5f, -.5f}, {.5f, -.5f, -.5f}, {.5f, -.5f, .5f}, {-.5f, -.5f, .5f}}, 0.45f},
        {{{-.5f, -.5f, .5f}, {.5f, -.5f, .5f}, {.5f, .5f, .5f}, {-.5f, .5f, .5f}}, 0.75f},
        {{{.5f, -.5f, -.5f}, {-.5f, -.5f, -.5f}, {-.5f, .5f, -.5f}, {.5f, .5f, -.5f}}, 0.65f},
    };
    const vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const mat3 R = rotationY(30) * rotationX(20);  // Rx first
    vertices_.reserve(153600 * 6);
    indices_.reserve(76800 * 3);
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 40; ++k)
        for (int i = 0; i < 40; ++i) {
          const vec3 centre((float(i) - 19.5f) * 2.0f, float(j) * 2.0f, (float(k) - 19.5f) * 2.0f);
          for (const Face& f : faces) {
            const uint32_t base = uint32_t(vertices_.size() / 6);
            for (int v = 0; v < 4; ++v) {
              const vec3 p = R * f.c[v] + centre;
              vertices_.insert(vertices_.end(), {p.x, p.y, p.z, uv[v].x, uv[v].y, f.shade});
            }
            indices_.insert(indices_.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
          }
        }
    camera = benchCamera(vec3(0, 26, 40), vec3(0, 0, -8));
    clearColor = vec3(0.20f, 0.20f, 0.22f);
    cull = CullFace::Back;
  }
  void frame(Context& ctx, Framebuffer& fb) const override {
    clearFrame(fb, clearColor);
    VertexArray va;  // pos3, uv2, shade1: 6 floats per vertex
    va.setAttrib<float>(0, vertices_, 3, AttribType::Float, false, 24, 0);
    va.setAttrib<float>(1, vertices_, 2, AttribType::Float, false, 24, 12);
    va.setAttrib<float>(2, vertices_, 1, AttribType::Float, false, 24, 20);
    const ShadedTexture::Uniforms u{camera.projection(aspectOf(fb)) * camera.view(), &texture_, sampler};
    draw<ShadedTexture>(ctx, fb, benchState(cull, interpolation), va, u, DrawCall::elements(indices_));
  }
  size_t triangleCount() const override { return indices_.size() / 3; }

 private:
  Texture2D texture_;
  std::vector<float> vertices_;
  std::vector<uint32_t> indices_;
};

// --- the UV sphere of envmap and bump --------------------------------------------------------
struct UVSphere {
  std::vector<float> vertices;  // pos3, normal3, tangent3, uv2: 11 floats
  std::vector<uint32_t> indices;
  UVSphere() {
    constexpr int kSegs = 256, kRings = 128, W = kSegs + 1;
    vertices.reserve(size_t(kRings + 1) * W * 11);
    for (int r = 0; r <= kRings; ++r)
      for (int s = 0; s <= kSegs; ++s) {
        const double theta = kPi * r / kRings, phi = 2 * kPi * s / kSegs;
        const float px = float(std::sin(theta) * std::sin(phi)), py = float(std::cos(theta)),
                    pz = float(std::sin(theta) * std::cos(phi));
        const float tx = float(std::cos(phi)), tz = float(-std::sin(phi));
        vertices.insert(vertices.end(), {px, py, pz, px, py, pz, tx, 0.0f, tz, float(s) / kSegs, float(r) / kRings});
      }
    indices.reserve(size_t(kRings) * kSegs * 6);
    for (int r = 0; r < kRings; ++r)
      for (int s = 0; s < kSegs; ++s) {
        const uint32_t a = uint32_t(r * W + s), b = uint32_t((r + 1) * W + s), c = a + 1, d = b + 1;
        indices.insert(indices.end(), {a, b, c, c, b, d});
      }
  }
  void bind(VertexArray& va, int position, int normal, int tangent, int uv) const {
    if (position >= 0) va.setAttrib<float>(position, vertices, 3, AttribType::Float, false, 44, 0);
    if (normal >= 0) va.setAttrib<float>(normal, vertices, 3, AttribType::Float, false, 44, 12);
    if (tangent >= 0) va.setAttrib<float>(tangent, vertices, 3, AttribType::Float, false, 44, 24);
    if (uv >= 0) va.setAttrib<float>(uv, vertices, 2, AttribType::Float, false, 44, 36);
  }
};

Camera sphereCamera() {
  const float c20 = std::cos(radians(20)), s20 = std::sin(radians(20));
  return benchCamera(2.1f * vec3(c20 * std::sin(radians(30)), s20, c20 * std::cos(radians(30))), vec3(0));
}

class EnvmapScene : public BenchScene {
 public:
  EnvmapScene() : cube_(benchEnvironmentCube()) {
    camera = sphereCamera();
    clearColor = vec3(0.10f, 0.10f, 0.12f);
    cull = CullFace::Back;
    sampler.wrapS = sampler.wrapT = sampler.wrapR = Wrap::ClampToEdge;
  }
  void frame(Context& ctx, Framebuffer& fb) const override {
    clearFrame(fb, clearColor);
    VertexArray va;
    sphere_.bind(va, 0, 1, -1, -1);
    shaders::ReflectionMap::Uniforms u;
    u.view = camera.view();
    u.projection = camera.projection(aspectOf(fb));
    u.invViewRotation = glm::transpose(mat3(u.view));
    u.environment = environment ? environment.get() : &cube_;
    u.sampler = sampler;
    draw<shaders::ReflectionMap>(ctx, fb, benchState(cull, interpolation), va, u, DrawCall::elements(sphere_.indices));
  }
  size_t triangleCount() const override { return sphere_.indices.size() / 3; }

 private:
  UVSphere sphere_;
  TextureCube cube_;
};

class BumpScene : public BenchScene {
 public:
  BumpScene() : height_(benchHeightMap()) {
    camera = sphereCamera();
    clearColor = vec3(0.10f, 0.10f, 0.12f);
    cull = CullFace::Back;
  }
  void frame(Context& ctx, Framebuffer& fb) const override {
    clearFrame(fb, clearColor);
    VertexArray va;
    sphere_.bind(va, 0, 1, 2, 3);
    shaders::BlinnBump::Uniforms u;
    u.mvp = camera.projection(aspectOf(fb)) * camera.view();
    u.height = &height_;
    u.sampler = sampler;
    u.eye = camera.eye;
    draw<shaders::BlinnBump>(ctx, fb, benchState(cull, interpolation), va, u, DrawCall::elements(sphere_.indices));
  }
  size_t triangleCount() const override { return sphere_.indices.size() / 3; }

 private:
  UVSphere sphere_;
  Texture2D height_;
};

}  // namespace

Texture2D benchChecker(int size, int square, uint32_t a, uint32_t b) {
  std::vector<uint32_t> texels(size_t(size) * size_t(size));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) texels[size_t(y) * size_t(size) + size_t(x)] = ((x / square + y / square) & 1) ? b : a;
  Texture2D t(size, size, std::move(texels));
  t.generateMipmaps();
  return t;
}

TextureCube benchEnvironmentCube() {
  constexpr int N = 512;
  const vec3 base[6] = {{1.00f, 0.25f, 0.20f}, {0.20f, 0.85f, 0.90f}, {0.35f, 0.55f, 1.00f},
                        {0.55f, 0.40f, 0.20f}, {0.25f, 0.90f, 0.30f}, {0.95f, 0.85f, 0.20f}};
  std::vector<uint32_t> texels(size_t(N) * N * 6);
  auto byte = [](float c) { return uint32_t(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); };
  for (int f = 0; f < 6; ++f)
    for (int y = 0; y < N; ++y)
      for (int x = 0; x < N; ++x) {
        const float s = (float(x) + 0.5f) / N, t = (float(y) + 0.5f) / N;
        vec3 rgb = base[f] * (0.35f + 0.65f * 0.5f * (s + t));
        if (x % 64 < 4 || y % 64 < 4) rgb = vec3(0.06f);
        const float dx = float(x) + 0.5f - float(128 + 48 * f), dy = float(y) + 0.5f - 384.0f;
        if (dx * dx + dy * dy < 40.0f * 40.0f) rgb = vec3(1.0f);
        texels[(size_t(f) * N + size_t(y)) * N + size_t(x)] =
            byte(rgb.r) | byte(rgb.g) << 8 | byte(rgb.b) << 16 | 0xff000000u;
      }
  std::vector<vec4> rgba(texels.size());
  TextureCube cube(InternalFormat::RGBA8);
  for (size_t i = 0; i < texels.size(); ++i)
    rgba[i] = vec4(float(texels[i] & 0xff), float((texels[i] >> 8) & 0xff), float((texels[i] >> 16) & 0xff), 255.0f) /
              255.0f;
  cube.setLevel(0, N, rgba);
  cube.generateMipmaps();
  return cube;
}

Texture2D benchHeightMap() {
  constexpr int N = 512;
  constexpr float TAU = 6.28318530717958647692f;
  std::vector<vec4> rgba(size_t(N) * N);
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x) {
      const float u = (float(x) + 0.5f) / N, v = (float(y) + 0.5f) / N;
      const float wu = 0.15f * std::sin(TAU * (3 * u + 2 * v));
      const float wv = 0.15f * std::sin(TAU * (2 * u - 3 * v));
      const float depth = 0.75f + 0.25f * std::sin(TAU * (5 * u + 7 * v));
      const float p = std::cos(TAU * (64 * u + wu)) * std::cos(TAU * (32 * v + wv));
      const float m = std::max(p, 0.0f);
      const float h = 1.0f - depth * m * m;
      const float b = float(std::lround(std::clamp(h, 0.0f, 1.0f) * 255.0f));
      rgba[size_t(y) * N + size_t(x)] = vec4(b / 255.0f, 0, 0, 1);
    }
  Texture2D t(InternalFormat::R8);
  t.setLevel(0, N, N, rgba);
  t.generateMipmaps();
  return t;
}

const std::vector<std::string>& benchSceneNames() {
  static const std::vector<std::string> names = {"plane", "cubes", "envmap", "bump"};
  return names;
}

bool isBenchScene(const std::string& name) {
  for (const std::string& n : benchSceneNames())
    if (n == name) return true;
  return false;
}

std::unique_ptr<BenchScene> makeBenchScene(const std::string& name) {
  if (name == "plane") return std::make_unique<PlaneScene>();
  if (name == "cubes") return std::make_unique<CubesScene>();
  if (name == "envmap") return std::make_unique<EnvmapScene>();
  if (name == "bump") return std::make_unique<BumpScene>();
  throw Error("builtin:" + name + ": not a benchmark scene (plane, cubes, envmap, bump)");
}

}  // namespace texel
