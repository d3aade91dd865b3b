// glbench — the four scenes of shared/bench/SCENES.md rendered and timed by Mesa's OpenGL
// (llvmpipe, headless EGL as tools/glref sets it up), exactly as `texel bench` times texel:
// set-up untimed, warm-up frames, then N frames of glClear + one glDrawElements + glFinish on
// the steady clock, and the median. The anchor of docs/performance.md (scripts/perf-compare).
//
//   glbench SCENE [--size WxH] [--frames N] [--warmup N] [--png OUT.png]
//                 [--min-filter NAME] [--mag-filter NAME]                  (threads: LP_NUM_THREADS)
//   -> RESULT scene=... size=WxH threads=N frames=N median_ms=... fps=... mpix_per_s=...
// --png writes the last frame (row 0 = top), to check it against shared/bench/ref/.
// --min-filter / --mag-filter replace the scene texture's filters (SCENES.md's
// GL_LINEAR_MIPMAP_LINEAR and GL_LINEAR), by texel bench's names: nearest, linear,
// nearest-mipmap-nearest, linear-mipmap-nearest, nearest-mipmap-linear, linear-mipmap-linear.
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include <stdexcept>
#include <string>
#include <vector>

#ifndef EGL_PLATFORM_SURFACELESS_MESA
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD
#endif

namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

// --- EGL: a 3.3 core context on the surfaceless platform, no surface ----------------------
void initGl() {
  setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  auto getDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getDisplay) fail("eglGetPlatformDisplayEXT not found");
  EGLDisplay dpy = getDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) fail("eglInitialize failed");
  if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI failed");
  const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config;
  EGLint n = 0;
  if (!eglChooseConfig(dpy, configAttribs, &config, 1, &n) || n < 1) fail("eglChooseConfig failed");
  const EGLint ctxAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, ctxAttribs);
  if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) fail("no GL context");
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (!renderer || !std::strstr(renderer, "llvmpipe")) fail(std::string("not llvmpipe: ") + (renderer ? renderer : "?"));
}

GLuint compile(GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    fail(std::string("shader: ") + log);
  }
  return s;
}

GLuint program(const char* vs, const char* fs) {
  const GLuint p = glCreateProgram();
  glAttachShader(p, compile(GL_VERTEX_SHADER, vs));
  glAttachShader(p, compile(GL_FRAGMENT_SHADER, fs));
  glLinkProgram(p);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) fail("link failed");
  return p;
}

// --- SCENES.md §2: textures ----------------------------------------------------------------
std::vector<uint32_t> checker(int size, int sq, uint32_t a, uint32_t b) {
  std::vector<uint32_t> t(size_t(size) * size_t(size));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) t[size_t(y) * size_t(size) + size_t(x)] = ((x / sq + y / sq) % 2) ? b : a;
  return t;
}

GLuint texture2D(const void* texels, int size, GLenum internal, GLenum format) {
  GLuint t;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal), size, size, 0, format, GL_UNSIGNED_BYTE, texels);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return t;
}

uint8_t toByte(float c) { return uint8_t(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); }

GLuint environmentCube() {
  const float base[6][3] = {{1.00f, 0.25f, 0.20f}, {0.20f, 0.85f, 0.90f}, {0.35f, 0.55f, 1.00f},
                            {0.55f, 0.40f, 0.20f}, {0.25f, 0.90f, 0.30f}, {0.95f, 0.85f, 0.20f}};
  GLuint t;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t);
  std::vector<uint32_t> face(512 * 512);
  for (int f = 0; f < 6; ++f) {
    for (int y = 0; y < 512; ++y)
      for (int x = 0; x < 512; ++x) {
        const float s = (float(x) + 0.5f) / 512.0f, tt = (float(y) + 0.5f) / 512.0f;
        float rgb[3];
        for (int c = 0; c < 3; ++c) rgb[c] = base[f][c] * (0.35f + 0.65f * 0.5f * (s + tt));
        if (x % 64 < 4 || y % 64 < 4) rgb[0] = rgb[1] = rgb[2] = 0.06f;
        const float dx = float(x) + 0.5f - float(128 + 48 * f), dy = float(y) + 0.5f - 384.0f;
        if (dx * dx + dy * dy < 40.0f * 40.0f) rgb[0] = rgb[1] = rgb[2] = 1.0f;
        face[size_t(y) * 512 + size_t(x)] =
            uint32_t(toByte(rgb[0])) | uint32_t(toByte(rgb[1])) << 8 | uint32_t(toByte(rgb[2])) << 16 | 0xff000000u;
      }
    glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGBA8, 512, 512, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 face.data());
  }
  glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, w, GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  return t;
}

GLuint heightMap() {
  std::vector<uint8_t> h(512 * 512);
  const float tau = float(2.0 * kPi);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      const float u = (float(x) + 0.5f) / 512.0f, v = (float(y) + 0.5f) / 512.0f;
      const float wu = 0.15f * std::sin(tau * (3 * u + 2 * v)), wv = 0.15f * std::sin(tau * (2 * u - 3 * v));
      const float depth = 0.75f + 0.25f * std::sin(tau * (5 * u + 7 * v));
      const float p = std::cos(tau * (64 * u + wu)) * std::cos(tau * (32 * v + wv));
      const float m = std::max(p, 0.0f);
      h[size_t(y) * 512 + size_t(x)] = toByte(1.0f - depth * m * m);
    }
  return texture2D(h.data(), 512, GL_R8, GL_RED);
}

// --- SCENES.md §3: geometry ----------------------------------------------------------------
struct Mesh {
  std::vector<float> vertices;
  std::vector<uint32_t> indices;
  int floatsPerVertex = 0;
};

Mesh sphere() {
  constexpr int kSegs = 256, kRings = 128, W = kSegs + 1;
  Mesh m;
  m.floatsPerVertex = 11;
  for (int r = 0; r <= kRings; ++r)
    for (int s = 0; s <= kSegs; ++s) {
      const double theta = kPi * r / kRings, phi = 2 * kPi * s / kSegs;
      const double p[3] = {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
      const double t[3] = {std::cos(phi), 0, -std::sin(phi)};
      for (double c : p) m.vertices.push_back(float(c));
      for (double c : p) m.vertices.push_back(float(c));
      for (double c : t) m.vertices.push_back(float(c));
      m.vertices.push_back(float(double(s) / kSegs));
      m.vertices.push_back(float(double(r) / kRings));
    }
  for (int r = 0; r < kRings; ++r)
    for (int s = 0; s < kSegs; ++s) {
      const uint32_t a = uint32_t(r * W + s), b = uint32_t((r + 1) * W + s), c = a + 1, d = b + 1;
      m.indices.insert(m.indices.end(), {a, b, c, c, b, d});
    }
  return m;
}

Mesh cubes() {
  struct Face {
    float c[4][3];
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
  const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const float ax = float(20 * kPi / 180), ay = float(30 * kPi / 180);
  const glm::mat3 rx = glm::transpose(glm::mat3(1, 0, 0, 0, std::cos(ax), -std::sin(ax), 0, std::sin(ax), std::cos(ax)));
  const glm::mat3 ry = glm::transpose(glm::mat3(std::cos(ay), 0, std::sin(ay), 0, 1, 0, -std::sin(ay), 0, std::cos(ay)));
  const glm::mat3 R = ry * rx;
  Mesh m;
  m.floatsPerVertex = 6;
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 40; ++k)
      for (int i = 0; i < 40; ++i) {
        const glm::vec3 centre((float(i) - 19.5f) * 2.0f, float(j) * 2.0f, (float(k) - 19.5f) * 2.0f);
        for (const Face& f : faces) {
          const uint32_t base = uint32_t(m.vertices.size() / 6);
          for (int v = 0; v < 4; ++v) {
            const glm::vec3 p = R * glm::vec3(f.c[v][0], f.c[v][1], f.c[v][2]) + centre;
            m.vertices.insert(m.vertices.end(), {p.x, p.y, p.z, uv[v][0], uv[v][1], f.shade});
          }
          m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        }
      }
  return m;
}

// --- SCENES.md §4: the scenes ----------------------------------------------------------------
const char* kUvVs = R"(#version 330 core
layout(location = 0) in vec3 aPos; layout(location = 1) in vec2 aUV; layout(location = 2) in float aShade;
uniform mat4 uMVP; out vec2 vUV; out float vShade;
void main() { gl_Position = uMVP * vec4(aPos, 1.0); vUV = aUV; vShade = aShade; })";
const char* kPlaneFs = R"(#version 330 core
in vec2 vUV; in float vShade; uniform sampler2D uTex; layout(location = 0) out vec4 oColor;
void main() { oColor = texture(uTex, vUV); })";
const char* kCubesFs = R"(#version 330 core
in vec2 vUV; in float vShade; uniform sampler2D uTex; layout(location = 0) out vec4 oColor;
void main() { oColor = vec4(texture(uTex, vUV).rgb * vShade, 1.0); })";
const char* kEnvVs = R"(#version 330 core
layout(location = 0) in vec3 aPos; layout(location = 1) in vec3 aNormal;
uniform mat4 uView, uProj; out vec3 vPosE, vNormE;
void main() { vec4 pe = uView * vec4(aPos, 1.0); vPosE = pe.xyz; vNormE = mat3(uView) * aNormal; gl_Position = uProj * pe; })";
const char* kEnvFs = R"(#version 330 core
in vec3 vPosE, vNormE; uniform mat3 uInvViewRot; uniform samplerCube uEnv; layout(location = 0) out vec4 oColor;
void main() { vec3 I = normalize(vPosE); vec3 N = normalize(vNormE); vec3 R = reflect(I, N);
  oColor = vec4(texture(uEnv, uInvViewRot * R).rgb, 1.0); })";
const char* kBumpVs = R"(#version 330 core
layout(location = 0) in vec3 aPos; layout(location = 1) in vec3 aNormal; layout(location = 2) in vec3 aTangent;
layout(location = 3) in vec2 aUV; uniform mat4 uMVP; out vec3 vPosW, vNormW, vTanW; out vec2 vUV;
void main() { vPosW = aPos; vNormW = aNormal; vTanW = aTangent; vUV = aUV; gl_Position = uMVP * vec4(aPos, 1.0); })";
const char* kBumpFs = R"(#version 330 core
in vec3 vPosW, vNormW, vTanW; in vec2 vUV; uniform sampler2D uHeight; uniform vec3 uLight, uEye;
layout(location = 0) out vec4 oColor;
const float D = 1.0 / 512.0; const float BUMP = 1.5; const vec3 BASE = vec3(1.0, 0.45, 0.05);
void main() {
  float h0 = texture(uHeight, vUV).r, hu = texture(uHeight, vUV + vec2(D, 0.0)).r, hv = texture(uHeight, vUV + vec2(0.0, D)).r;
  vec3 N = normalize(vNormW); vec3 T = normalize(vTanW - N * dot(N, vTanW)); vec3 B = cross(T, N);
  vec3 Np = normalize(N - BUMP * ((hu - h0) * T + (hv - h0) * B));
  vec3 L = normalize(uLight - vPosW); vec3 V = normalize(uEye - vPosW); vec3 H = normalize(L + V);
  float diff = max(dot(Np, L), 0.0); float spec = pow(max(dot(Np, H), 0.0), 48.0);
  vec3 c = BASE * (0.12 + 0.88 * diff) + vec3(0.45) * spec; oColor = vec4(min(c, vec3(1.0)), 1.0); })";

struct Scene {
  GLuint program = 0, vao = 0;
  GLsizei count = 0;
  glm::vec3 clear{0};
  bool cull = true;
};

void upload(const Mesh& m, const std::vector<int>& sizes, Scene& sc) {
  glGenVertexArrays(1, &sc.vao);
  glBindVertexArray(sc.vao);
  GLuint vbo, ibo;
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m.vertices.size() * 4), m.vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.indices.size() * 4), m.indices.data(), GL_STATIC_DRAW);
  size_t offset = 0;
  for (size_t i = 0; i < sizes.size(); ++i) {
    glEnableVertexAttribArray(GLuint(i));
    glVertexAttribPointer(GLuint(i), sizes[i], GL_FLOAT, GL_FALSE, m.floatsPerVertex * 4,
                          reinterpret_cast<const void*>(offset * 4));
    offset += size_t(sizes[i]);
  }
  sc.count = GLsizei(m.indices.size());
}

Scene makeScene(const std::string& name, int w, int h) {
  Scene sc;
  const glm::mat4 P = glm::perspective(glm::radians(60.0f), float(w) / float(h), 0.1f, 500.0f);
  const glm::vec3 orbit(2.1f * std::cos(glm::radians(20.0f)) * std::sin(glm::radians(30.0f)),
                        2.1f * std::sin(glm::radians(20.0f)),
                        2.1f * std::cos(glm::radians(20.0f)) * std::cos(glm::radians(30.0f)));
  if (name == "plane") {
    const glm::vec3 eye(0, 1.5f, 0);
    const glm::mat4 V = glm::lookAt(eye, eye + glm::vec3(0, std::sin(glm::radians(-10.0f)), -std::cos(glm::radians(-10.0f))),
                                    glm::vec3(0, 1, 0));
    Mesh m;
    m.floatsPerVertex = 5;
    m.vertices = {-100, 0, -100, 0, 0, 100, 0, -100, 50, 0, 100, 0, 100, 50, 50, -100, 0, 100, 0, 50};
    m.indices = {0, 3, 2, 0, 2, 1};
    upload(m, {3, 2}, sc);
    const std::vector<uint32_t> t = checker(1024, 8, 0xffffffffu, 0xff2828dcu);
    texture2D(t.data(), 1024, GL_RGBA8, GL_RGBA);
    sc.program = program(kUvVs, kPlaneFs);
    glUseProgram(sc.program);
    glUniformMatrix4fv(glGetUniformLocation(sc.program, "uMVP"), 1, GL_FALSE, glm::value_ptr(P * V));
    sc.clear = {0.53f, 0.72f, 0.92f};
    sc.cull = false;
  } else if (name == "cubes") {
    const glm::mat4 V = glm::lookAt(glm::vec3(0, 26, 40), glm::vec3(0, 0, -8), glm::vec3(0, 1, 0));
    upload(cubes(), {3, 2, 1}, sc);
    const std::vector<uint32_t> t = checker(256, 32, 0xffffffffu, 0xffc83c28u);
    texture2D(t.data(), 256, GL_RGBA8, GL_RGBA);
    sc.program = program(kUvVs, kCubesFs);
    glUseProgram(sc.program);
    glUniformMatrix4fv(glGetUniformLocation(sc.program, "uMVP"), 1, GL_FALSE, glm::value_ptr(P * V));
    sc.clear = {0.20f, 0.20f, 0.22f};
  } else if (name == "envmap") {
    const glm::mat4 V = glm::lookAt(orbit, glm::vec3(0), glm::vec3(0, 1, 0));
    upload(sphere(), {3, 3, 3, 2}, sc);
    environmentCube();
    sc.program = program(kEnvVs, kEnvFs);
    glUseProgram(sc.program);
    glUniformMatrix4fv(glGetUniformLocation(sc.program, "uView"), 1, GL_FALSE, glm::value_ptr(V));
    glUniformMatrix4fv(glGetUniformLocation(sc.program, "uProj"), 1, GL_FALSE, glm::value_ptr(P));
    glUniformMatrix3fv(glGetUniformLocation(sc.program, "uInvViewRot"), 1, GL_FALSE,
                       glm::value_ptr(glm::transpose(glm::mat3(V))));
    sc.clear = {0.10f, 0.10f, 0.12f};
  } else if (name == "bump") {
    const glm::mat4 V = glm::lookAt(orbit, glm::vec3(0), glm::vec3(0, 1, 0));
    upload(sphere(), {3, 3, 3, 2}, sc);
    heightMap();
    sc.program = program(kBumpVs, kBumpFs);
    glUseProgram(sc.program);
    glUniformMatrix4fv(glGetUniformLocation(sc.program, "uMVP"), 1, GL_FALSE, glm::value_ptr(P * V));
    glUniform3f(glGetUniformLocation(sc.program, "uLight"), -3, 4, 5);
    glUniform3fv(glGetUniformLocation(sc.program, "uEye"), 1, glm::value_ptr(orbit));
    sc.clear = {0.10f, 0.10f, 0.12f};
  } else {
    fail("unknown scene " + name + " (plane, cubes, envmap, bump)");
  }
  return sc;
}

// A filter by texel bench's name (--min-filter; --mag-filter takes the first two).
GLint filterNamed(const std::string& flag, const std::string& name, bool mag) {
  const struct {
    const char* name;
    GLint filter;
  } filters[] = {{"nearest", GL_NEAREST},
                 {"linear", GL_LINEAR},
                 {"nearest-mipmap-nearest", GL_NEAREST_MIPMAP_NEAREST},
                 {"linear-mipmap-nearest", GL_LINEAR_MIPMAP_NEAREST},
                 {"nearest-mipmap-linear", GL_NEAREST_MIPMAP_LINEAR},
                 {"linear-mipmap-linear", GL_LINEAR_MIPMAP_LINEAR}};
  for (const auto& f : filters)
    if (name == f.name && (!mag || f.filter == GL_NEAREST || f.filter == GL_LINEAR)) return f.filter;
  fail(flag + " " + name + ": not a " + (mag ? "magnification filter (nearest, linear)" : "minification filter"));
}

int run(int argc, char** argv) {
  if (argc < 2)
    fail("usage: glbench SCENE [--size WxH] [--frames N] [--warmup N] [--png OUT.png] [--min-filter NAME] "
         "[--mag-filter NAME]");
  const std::string name = argv[1];
  int w = 1920, h = 1080, frames = 20, warmup = 1;
  GLint minFilter = 0, magFilter = 0;  // 0: SCENES.md's
  std::string png, filterNames;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--size" && std::sscanf(value.c_str(), "%dx%d", &w, &h) == 2) continue;
    if (flag == "--png") png = value;
    else if (flag == "--frames") frames = std::max(1, std::atoi(value.c_str()));
    else if (flag == "--warmup") warmup = std::max(0, std::atoi(value.c_str()));
    else if (flag == "--min-filter") minFilter = filterNamed(flag, value, false), filterNames += " min_filter=" + value;
    else if (flag == "--mag-filter") magFilter = filterNamed(flag, value, true), filterNames += " mag_filter=" + value;
    else fail("bad option " + flag);
  }
  initGl();
  GLuint fbo, color, depth;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fail("incomplete framebuffer");
  glViewport(0, 0, w, h);
  glDisable(GL_DITHER);
  const Scene sc = makeScene(name, w, h);
  for (const GLenum target : {GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP}) {  // the scene's texture, left bound
    GLint bound = 0;
    glGetIntegerv(target == GL_TEXTURE_2D ? GL_TEXTURE_BINDING_2D : GL_TEXTURE_BINDING_CUBE_MAP, &bound);
    if (bound == 0) continue;
    if (minFilter) glTexParameteri(target, GL_TEXTURE_MIN_FILTER, minFilter);
    if (magFilter) glTexParameteri(target, GL_TEXTURE_MAG_FILTER, magFilter);
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (sc.cull) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
  }
  glClearColor(sc.clear.r, sc.clear.g, sc.clear.b, 1.0f);
  glClearDepth(1.0);
  auto frame = [&] {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, sc.count, GL_UNSIGNED_INT, nullptr);
    glFinish();
  };
  frame();  // set-up (shader compilation, texture upload) happens lazily on the first draw
  for (int i = 0; i < warmup; ++i) frame();
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    frame();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  const double median = frames % 2 ? ms[size_t(frames / 2)] : 0.5 * (ms[size_t(frames / 2 - 1)] + ms[size_t(frames / 2)]);
  if (!png.empty()) {
    std::vector<unsigned char> pixels(size_t(w) * size_t(h) * 4), flipped(pixels.size());
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    for (int y = 0; y < h; ++y)
      std::memcpy(&flipped[size_t(y) * size_t(w) * 4], &pixels[size_t(h - 1 - y) * size_t(w) * 4], size_t(w) * 4);
    if (!stbi_write_png(png.c_str(), w, h, 4, flipped.data(), w * 4)) fail("cannot write " + png);
  }
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::printf("RESULT scene=%s size=%dx%d threads=%s frames=%d median_ms=%.3f fps=%.2f mpix_per_s=%.2f%s\n", name.c_str(),
              w, h, threads ? threads : "default", frames, median, 1000.0 / median,
              double(w) * double(h) / (median * 1000.0), filterNames.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glbench: %s\n", e.what());
    return 2;
  }
}
