// A shader's quad form (fragmentQuad, QuadFragment in texel/pipeline/fragment.hpp) must give
// every running lane exactly what its per-lane fragment() gives: each of texel's shaders with
// a quad form is drawn both ways, the per-lane way through a wrapper that hides fragmentQuad,
// and the pictures (colour and depth) must agree bit for bit — over textured and untextured
// materials, every wrap mode, nearest / linear / mipmapped / anisotropic filters, partial quads
// at triangle edges and at an odd-sized framebuffer's border, and discarded lanes.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "simd_levels.hpp"
#include "texel/geometry/parametric.hpp"
#include "shader_forms.hpp"
#include "test_pictures.hpp"
#include "texel/pipeline/draw.hpp"
#include "texel/pipeline/simd.hpp"
#include "texel/scene/camera.hpp"
#include "texel/shading/basic.hpp"
#include "texel/shading/bump.hpp"
#include "texel/shading/environment.hpp"
#include "texel/texture/sample.hpp"
#include "texel/texture/texture_unit.hpp"

namespace texel {
namespace {

using test::differing;
using test::LevelGuard;
using test::simdLevels;
using test::PairOnly;
using test::PerLane;
using test::Picture;
using test::pictureOf;
using test::QuadOnly;

static_assert(raster::HasQuadForm<shaders::Phong>);
static_assert(!raster::HasQuadForm<PerLane<shaders::Phong>>);

// A mipmapped texture of random texels: every lane's sample differs from its neighbours'.
Texture2D noiseTexture(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<uint32_t> texels(size_t(w) * size_t(h));
  for (uint32_t& t : texels) t = uint32_t(rng()) | 0xff000000u;
  Texture2D tex(w, h, std::move(texels));
  tex.generateMipmaps();
  return tex;
}


// A sphere of 24 x 12 quads seen obliquely, at 97 x 61 pixels (partial tiles, an odd border).
struct SphereDraw {
  Mesh mesh = makeUVSphere(1.0f, 24, 12);
  VertexArray va;
  mat4 view, projection;
  SphereDraw() {
    va.setAttrib<vec3>(shaders::kPosition, std::span<const vec3>(mesh.positions), 3);
    va.setAttrib<vec3>(shaders::kNormal, std::span<const vec3>(mesh.normals), 3);
    va.setAttrib<vec2>(shaders::kTexCoord, std::span<const vec2>(mesh.texcoords), 2);
    Camera c;
    c.eye = vec3(1.2f, 0.9f, 2.6f);
    c.target = vec3(0.1f, 0, 0);
    c.fovY = 50.0f;
    c.zNear = 0.1f;
    c.zFar = 10.0f;
    view = c.view();
    projection = c.projection(97.0f / 61.0f);
  }

  // The sphere's triangles with these vertex arrays (the basic shaders' attributes by
  // default), depth-tested, at 97 x 61 on `threads` threads.
  template <class S>
  Picture draw(const typename S::Uniforms& u, CullFace cull = CullFace::None, const VertexArray* arrays = nullptr,
               int threads = 2) const {
    DrawState st;
    st.depth = {true, DepthFunc::Less, true};
    st.cull = cull;
    return drawWith<S>(st, arrays ? *arrays : va, u, DrawCall::elements(mesh.indices), threads);
  }
  template <class S>
  static Picture drawWith(const DrawState& st, const VertexArray& arrays, const typename S::Uniforms& u,
                          const DrawCall& call, int threads, HiddenSurfaces mode = HiddenSurfaces::Auto) {
    Context ctx(threads);
    ctx.setHiddenSurfaces(mode);
    Framebuffer fb(97, 61);
    fb.clearColor(vec4(0.1f, 0.2f, 0.3f, 1.0f));
    fb.clearDepth(1.0f);
    texel::draw<S>(ctx, fb, st, arrays, u, call);
    return pictureOf(fb);
  }
};

std::vector<SamplerState> samplers() {
  std::vector<SamplerState> list;
  for (Wrap wrap : {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge, Wrap::ClampToBorder}) {
    for (MinFilter min : {MinFilter::Nearest, MinFilter::Linear, MinFilter::NearestMipmapNearest,
                          MinFilter::LinearMipmapNearest, MinFilter::NearestMipmapLinear,
                          MinFilter::LinearMipmapLinear}) {
      SamplerState s;
      s.wrapS = s.wrapT = wrap;
      s.minFilter = min;
      s.magFilter = min == MinFilter::Nearest ? MagFilter::Nearest : MagFilter::Linear;
      s.borderColor = vec4(1, 0, 1, 1);
      list.push_back(s);
    }
  }
  SamplerState aniso;
  aniso.maxAnisotropy = 8.0f;
  list.push_back(aniso);
  return list;
}

template <class S>
void expectQuadFormMatches(const char* name) {
  const SphereDraw scene;
  const Texture2D tex = noiseTexture(64, 32, 7);  // a power of two, GL_REPEAT's fast path
  const Texture2D npot = noiseTexture(45, 27, 8);  // not: the general path
  shaders::MaterialUniforms u;
  u.modelView = scene.view;
  u.projection = scene.projection;
  u.normalMatrix = mat3(scene.view);
  u.uvTransform = mat3(3, 0, 0, 0, 2, 0, -0.5f, -0.25f, 1);  // coordinates beyond [0, 1]: the wraps show
  for (const Texture2D* t : {&tex, &npot}) {
    for (const SamplerState& s : samplers()) {
      u.texture = t;
      u.sampler = s;
      const Picture quadForm = scene.draw<S>(u), perLane = scene.draw<PerLane<S>>(u);
      EXPECT_EQ(differing(quadForm, perLane), 0u)
          << name << ", texture " << t->width() << "x" << t->height() << ", wrap " << int(s.wrapS) << ", min filter "
          << int(s.minFilter) << ", anisotropy " << s.maxAnisotropy;
    }
  }
  u.texture = nullptr;  // the base colour alone
  u.baseColor = vec4(0.8f, 0.5f, 0.2f, 1.0f);
  EXPECT_EQ(differing(scene.draw<S>(u), scene.draw<PerLane<S>>(u)), 0u) << name << " without a texture";
}

TEST(QuadShaders, UnlitMatchesItsPerLaneForm) { expectQuadFormMatches<shaders::Unlit>("unlit"); }
TEST(QuadShaders, FlatMatchesItsPerLaneForm) { expectQuadFormMatches<shaders::Flat>("flat"); }
TEST(QuadShaders, GouraudMatchesItsPerLaneForm) { expectQuadFormMatches<shaders::Gouraud>("gouraud"); }
TEST(QuadShaders, PhongMatchesItsPerLaneForm) { expectQuadFormMatches<shaders::Phong>("phong"); }

// Large triangles, whose quads the forward pass batches (eight for a two-pair form, four
// without it) and, on AVX-512, prepares four side by side (runs, stamp_prepare.hpp): a tilted
// near quad drawn first, then a far one that it partly hides, so that runs hold quads the
// depth test leaves wholly hidden. Each form on every SIMD level gives the per-lane picture.
template <class S>
void expectLargeTrianglesMatch(const char* name) {
  LevelGuard guard;
  const std::vector<vec3> pos = {{-1.5f, -1.0f, -2.5f}, {0.3f, -1.2f, -2.0f}, {0.5f, 1.1f, -2.2f},
                                 {-1.4f, 0.9f, -2.6f},  {-4.0f, -3.0f, -5.0f}, {4.0f, -3.0f, -6.0f},
                                 {4.0f, 3.0f, -6.0f},   {-4.0f, 3.0f, -5.0f}};
  const std::vector<vec3> normals = {{0.2f, 0.1f, 1.0f}, {0.3f, 0.0f, 1.0f}, {0.1f, -0.2f, 1.0f},
                                     {0.0f, 0.1f, 1.0f}, {0.0f, 0.0f, 1.0f}, {0.1f, 0.1f, 1.0f},
                                     {-0.1f, 0.2f, 1.0f}, {0.0f, -0.1f, 1.0f}};
  const std::vector<vec2> uv = {{0, 0}, {3, 0}, {3, 2}, {0, 2}, {0, 0}, {5, 0}, {5, 4}, {0, 4}};
  const std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
  VertexArray va;
  va.setAttrib<vec3>(shaders::kPosition, std::span<const vec3>(pos), 3);
  va.setAttrib<vec3>(shaders::kNormal, std::span<const vec3>(normals), 3);
  va.setAttrib<vec2>(shaders::kTexCoord, std::span<const vec2>(uv), 2);
  const Texture2D tex = noiseTexture(64, 32, 9);
  shaders::MaterialUniforms u;
  u.projection = perspective(60.0f, 211.0f / 133.0f, 0.5f, 20.0f);
  u.texture = &tex;
  DrawState st;
  st.depth = {true, DepthFunc::Less, true};
  auto draw = [&]<class Form>(int threads) {
    Context ctx(threads);
    ctx.setHiddenSurfaces(HiddenSurfaces::Off);
    Framebuffer fb(211, 133);
    fb.clearColor(vec4(0.1f, 0.2f, 0.3f, 1.0f));
    fb.clearDepth(1.0f);
    texel::draw<Form>(ctx, fb, st, va, u, DrawCall::elements(indices));
    return pictureOf(fb);
  };
  for (const MinFilter min : {MinFilter::LinearMipmapLinear, MinFilter::Nearest}) {
    u.sampler.minFilter = min;
    const Picture perLane = draw.template operator()<PerLane<S>>(1);
    for (simd::Level level : simdLevels()) {
      simd::setLevel(level);
      for (int threads : {1, 2}) {
        const std::string how = std::string(name) + ", min filter " + std::to_string(int(min)) + ", " +
                                simd::name(level) + ", " + std::to_string(threads) + " threads";
        EXPECT_EQ(differing(draw.template operator()<S>(threads), perLane), 0u) << how;
        EXPECT_EQ(differing(draw.template operator()<PairOnly<S>>(threads), perLane), 0u) << how << ", pair form";
        EXPECT_EQ(differing(draw.template operator()<QuadOnly<S>>(threads), perLane), 0u) << how << ", quad form";
      }
    }
  }
}
TEST(QuadShaders, UnlitMatchesOnLargeTriangles) { expectLargeTrianglesMatch<shaders::Unlit>("unlit"); }
TEST(QuadShaders, FlatMatchesOnLargeTriangles) { expectLargeTrianglesMatch<shaders::Flat>("flat"); }
TEST(QuadShaders, GouraudMatchesOnLargeTriangles) { expectLargeTrianglesMatch<shaders::Gouraud>("gouraud"); }
TEST(QuadShaders, PhongMatchesOnLargeTriangles) { expectLargeTrianglesMatch<shaders::Phong>("phong"); }

// The lit shaders' quad forms turn the normal for back faces (gl_FrontFacing false) and for
// the far side of a face as their per-lane forms do: only the back faces drawn, and the light
// from behind the sphere as well as in front of it.
template <class S>
void expectBackFacesMatch(const char* name) {
  const SphereDraw scene;
  const Texture2D tex = noiseTexture(64, 32, 5);
  shaders::MaterialUniforms u;
  u.modelView = scene.view;
  u.projection = scene.projection;
  u.normalMatrix = mat3(scene.view);
  u.texture = &tex;
  for (const vec3 light : {vec3(-0.35f, 0.55f, 1.0f), vec3(0.2f, -0.4f, -1.0f)}) {
    u.light.direction = normalize(light);
    EXPECT_EQ(differing(scene.draw<S>(u, CullFace::Front), scene.draw<PerLane<S>>(u, CullFace::Front)), 0u)
        << name << ", back faces, light " << light.x << ", " << light.y << ", " << light.z;
    EXPECT_EQ(differing(scene.draw<S>(u, CullFace::Back), scene.draw<PerLane<S>>(u, CullFace::Back)), 0u)
        << name << ", front faces, light " << light.x << ", " << light.y << ", " << light.z;
  }
}
TEST(QuadShaders, FlatMatchesOnBackFaces) { expectBackFacesMatch<shaders::Flat>("flat"); }
TEST(QuadShaders, PhongMatchesOnBackFaces) { expectBackFacesMatch<shaders::Phong>("phong"); }

static_assert(raster::HasQuadPairForm<shaders::BlinnBump> && !raster::HasQuadPairForm<QuadOnly<shaders::BlinnBump>>);

// A mipmapped R8 texture of random heights.
Texture2D noiseHeights(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<vec4> heights(size_t(w) * size_t(h));
  for (vec4& v : heights) v = vec4(float(rng() % 256) / 255.0f, 0, 0, 1);
  Texture2D tex(InternalFormat::R8);
  tex.setLevel(0, w, h, heights);
  tex.generateMipmaps();
  return tex;
}

// Blinn's bump mapping in its three forms: the pair form (both quads' heights in two
// textureQuads batches) and the quad form (one batch of three) give every lane what the
// per-lane form gives it, on every SIMD level (the batch kernel is AVX-512's), forward and
// with hidden surfaces removed, on one and two threads, over height maps magnified all over
// (8 x 8), minified all over (512 x 256), both (64 x 64, and 45 x 27, not a power of two),
// R8 as the bench scene has it and RGBA8, and every sampler.
TEST(QuadShaders, BlinnBumpMatchesItsPerLaneForm) {
  const SphereDraw scene;
  // Attributes as the bench scene binds them: 0 position, 1 normal, 2 tangent, 3 uv.
  VertexArray va;
  std::vector<vec3> tangents;
  for (const vec3& n : scene.mesh.normals) tangents.push_back(normalize(cross(vec3(0, 1, 0.01f), n)));
  va.setAttrib<vec3>(0, std::span<const vec3>(scene.mesh.positions), 3);
  va.setAttrib<vec3>(1, std::span<const vec3>(scene.mesh.normals), 3);
  va.setAttrib<vec3>(2, std::span<const vec3>(tangents), 3);
  va.setAttrib<vec2>(3, std::span<const vec2>(scene.mesh.texcoords), 2);
  const Texture2D heights[] = {noiseHeights(64, 64, 9), noiseHeights(8, 8, 10), noiseHeights(512, 256, 11),
                               noiseHeights(45, 27, 12), noiseTexture(64, 64, 9)};
  DrawState st;
  st.depth = {true, DepthFunc::Less, true};
  st.cull = CullFace::Back;
  const DrawCall call = DrawCall::elements(scene.mesh.indices);
  const simd::Level saved = simd::active();
  for (simd::Level level : {simd::Level::Scalar, simd::Level::AVX2, simd::Level::AVX512}) {
    if (int(level) > int(simd::supported())) continue;
    simd::setLevel(level);
    for (const Texture2D& height : heights) {
      shaders::BlinnBump::Uniforms u;
      u.mvp = scene.projection * scene.view;
      u.height = &height;
      u.texelStep = 1.0f / float(height.width());
      u.eye = vec3(1.2f, 0.9f, 2.6f);
      u.shininess = &height == &heights[1] ? 7.5f : 48.0f;  // a power that is not whole: std::pow lane by lane
      for (const SamplerState& s : samplers()) {
        u.sampler = s;
        const std::string name = std::string(simd::name(level)) + ", shininess " + std::to_string(u.shininess) +
                                 ", height map " + std::to_string(height.width()) +
                                 "x" + std::to_string(height.height()) + " format " +
                                 std::to_string(int(height.format())) + ", wrap " + std::to_string(int(s.wrapS)) +
                                 ", min filter " + std::to_string(int(s.minFilter));
        const Picture perLane = SphereDraw::drawWith<PerLane<shaders::BlinnBump>>(st, va, u, call, 1);
        for (HiddenSurfaces mode : {HiddenSurfaces::Off, HiddenSurfaces::Always})
          for (int threads : {1, 2}) {
            const std::string how = name + (mode == HiddenSurfaces::Off ? ", forward, " : ", resolved, ") +
                                    std::to_string(threads) + " threads";
            EXPECT_EQ(differing(SphereDraw::drawWith<shaders::BlinnBump>(st, va, u, call, threads, mode), perLane), 0u)
                << how << ", pair form";
            EXPECT_EQ(
                differing(SphereDraw::drawWith<QuadOnly<shaders::BlinnBump>>(st, va, u, call, threads, mode), perLane),
                0u)
                << how << ", quad form";
          }
      }
    }
  }
  simd::setLevel(saved);
  // The heights are there: without the bumps (k = 0), most of the sphere's pixels change.
  shaders::BlinnBump::Uniforms u;
  u.mvp = scene.projection * scene.view;
  u.height = &heights[0];
  u.texelStep = 1.0f / 64.0f;
  const Picture bumped = SphereDraw::drawWith<shaders::BlinnBump>(st, va, u, call, 1);
  u.strength = 0.0f;
  const size_t changed = differing(SphereDraw::drawWith<shaders::BlinnBump>(st, va, u, call, 1), bumped);
  u.mvp = mat4(0.0f);  // nothing drawn: the sphere's pixels are those that differ from this
  const size_t sphere = differing(SphereDraw::drawWith<shaders::BlinnBump>(st, va, u, call, 1), bumped);
  EXPECT_GT(sphere, size_t(97 * 61) / 4);
  EXPECT_GT(changed, sphere / 2) << "of " << sphere << " pixels";
}

TEST(QuadShaders, ReflectionMapMatchesItsPerLaneForm) {
  const SphereDraw scene;
  VertexArray va;
  va.setAttrib<vec3>(0, std::span<const vec3>(scene.mesh.positions), 3);
  va.setAttrib<vec3>(1, std::span<const vec3>(scene.mesh.normals), 3);
  constexpr int kSize = 16;
  std::mt19937 rng(12);
  std::vector<vec4> faces(size_t(kSize) * kSize * 6);
  for (vec4& t : faces) t = vec4(float(rng() % 256), float(rng() % 256), float(rng() % 256), 255.0f) / 255.0f;
  TextureCube cube(InternalFormat::RGBA8);
  cube.setLevel(0, kSize, faces);
  cube.generateMipmaps();
  shaders::ReflectionMap::Uniforms u;
  u.view = scene.view;
  u.projection = scene.projection;
  u.invViewRotation = glm::transpose(mat3(u.view));
  u.environment = &cube;
  // On every SIMD level, each with its cube-map kernels: the AVX-512 pair kernel takes a pair's
  // quad inside its face where the other's footprint crosses an edge (the 16-texel faces have
  // many such).
  LevelGuard guard;
  for (simd::Level level : simdLevels()) {
    simd::setLevel(level);
    for (bool seamless : {true, false}) {
      for (const SamplerState& s : samplers()) {
        u.sampler = s;
        u.sampler.cubeMapSeamless = seamless;
        EXPECT_EQ(differing(scene.draw<shaders::ReflectionMap>(u, CullFace::None, &va, 1),
                            scene.draw<PerLane<shaders::ReflectionMap>>(u, CullFace::None, &va, 1)),
                  0u)
            << simd::name(level) << ", seamless " << seamless << ", wrap " << int(s.wrapS) << ", min filter "
            << int(s.minFilter);
      }
    }
  }
}

// GLSL's sampler uniforms (texture_unit.hpp) in both forms, bound and unbound.
struct TwoSamplers {
  struct Uniforms {
    mat4 mvp;
    Sampler2D diffuse, detail;
  };
  struct Varyings {
    vec2 uv;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    gl.position = u.mvp * vec4(vec3(in[shaders::kPosition]), 1.0f);
    return {vec2(in[shaders::kTexCoord]) * 3.0f};
  }
  static vec2 detailCoord(const Varyings& v) { return v.uv * 5.0f + vec2(0.25f, 0.5f); }
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    return texture(u.diffuse, f, &Varyings::uv) * texture(u.detail, f, [](const Varyings& v) { return detailCoord(v); });
  }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 color[4]) {
    vec4 detail[4];
    texture(u.diffuse, q, &Varyings::uv, color);
    texture(u.detail, q, [](const Varyings& v) { return detailCoord(v); }, detail);
    q.forEachLane([&](int l) { color[l] *= detail[l]; });
  }
};

TEST(QuadShaders, SamplerUniformsMatchThePerLaneForm) {
  const SphereDraw scene;
  const Texture2D a = noiseTexture(64, 64, 21), b = noiseTexture(16, 32, 22);
  SamplerState clamp;
  clamp.wrapS = clamp.wrapT = Wrap::ClampToEdge;
  TwoSamplers::Uniforms u{scene.projection * scene.view, Sampler2D(a), Sampler2D(b, clamp)};
  EXPECT_EQ(differing(scene.draw<TwoSamplers>(u), scene.draw<PerLane<TwoSamplers>>(u)), 0u) << "bound";
  u.detail = Sampler2D();  // unbound: (0, 0, 0, 1)
  EXPECT_EQ(differing(scene.draw<TwoSamplers>(u), scene.draw<PerLane<TwoSamplers>>(u)), 0u) << "unbound";
}

// gl_FragCoord, gl_FrontFacing and gl_PointCoord as colours, in both forms.
struct BuiltIns {
  struct Uniforms {
    mat4 mvp;
  };
  struct Varyings {
    float unused;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    gl.position = u.mvp * vec4(vec3(in[shaders::kPosition]), 1.0f);
    return {0.0f};
  }
  static vec4 color(vec4 c, bool front, vec2 point) {
    return vec4(glm::fract(c.x / 7.0f) + point.x, glm::fract(c.y / 5.0f) + point.y, c.z, c.w * 0.25f + (front ? 0.5f : 0.0f));
  }
  static vec4 fragment(const Uniforms&, Fragment<Varyings>& f) { return color(f.fragCoord, f.frontFacing, f.pointCoord); }
  static void fragmentQuad(const Uniforms&, QuadFragment<Varyings>& q, vec4 out[4]) {
    q.forEachLane([&](int l) { out[l] = color(q.fragCoord(l), q.frontFacing, q.isPoint ? q.pointCoord(l) : vec2(0)); });
  }
};

TEST(QuadShaders, BuiltInsMatchThePerLaneForm) {
  const SphereDraw scene;
  const BuiltIns::Uniforms u{scene.projection * scene.view};
  EXPECT_EQ(differing(scene.draw<BuiltIns>(u), scene.draw<PerLane<BuiltIns>>(u)), 0u) << "triangles";
  DrawState points;
  points.primitive = Primitive::Points;
  points.pointSize = 6.5f;
  const DrawCall all = DrawCall::arrays(0, scene.mesh.positions.size());
  const Picture quadForm = SphereDraw::drawWith<BuiltIns>(points, scene.va, u, all, 1);
  EXPECT_EQ(differing(quadForm, SphereDraw::drawWith<PerLane<BuiltIns>>(points, scene.va, u, all, 1)), 0u) << "points";
  size_t drawn = 0;
  const uint32_t background = packRGBA8(vec4(0.1f, 0.2f, 0.3f, 1.0f));
  for (uint32_t c : quadForm.color) drawn += c != background;
  EXPECT_GT(drawn, 500u);  // the points are there
}

// A shader that discards by a rule of the lane's own values, in both forms: discarded lanes
// write neither colour nor depth, and their neighbours are unaffected.
struct Stripes {
  struct Uniforms {
    mat4 mvp;
    const Texture2D* tex;
    SamplerState sampler;
  };
  struct Varyings {
    vec2 uv;
  };
  static Varyings vertex(const Uniforms& u, const VertexIn& in, VertexOut& gl) {
    gl.position = u.mvp * vec4(vec3(in[shaders::kPosition]), 1.0f);
    return {vec2(in[shaders::kTexCoord]) * 4.0f};
  }
  static bool cut(const Varyings& v) { return int(std::floor(v.uv.x * 3.0f)) % 2 == 0; }
  static vec4 fragment(const Uniforms& u, Fragment<Varyings>& f) {
    const vec4 c = texture(*u.tex, u.sampler, f, &Varyings::uv);  // before the discard: helpers' derivatives
    if (cut(f.in())) f.discard();
    return c;
  }
  static void fragmentQuad(const Uniforms& u, QuadFragment<Varyings>& q, vec4 color[4]) {
    texture(*u.tex, u.sampler, q, &Varyings::uv, color);
    q.forEachLane([&](int l) {
      if (cut(q.in(l))) q.discard(l);
    });
  }
};

TEST(QuadShaders, DiscardedLanesWriteNothing) {
  const SphereDraw scene;
  const Texture2D tex = noiseTexture(32, 32, 11);
  Stripes::Uniforms u{scene.projection * scene.view, &tex, SamplerState{}};
  const Picture quadForm = scene.draw<Stripes>(u), perLane = scene.draw<PerLane<Stripes>>(u);
  EXPECT_EQ(differing(quadForm, perLane), 0u);
  // The stripes are there: some sphere pixels were discarded, so the background shows through.
  const Picture solid = scene.draw<shaders::Unlit>([&] {
    shaders::MaterialUniforms m;
    m.modelView = scene.view;
    m.projection = scene.projection;
    m.baseColor = vec4(1);
    return m;
  }());
  size_t sphere = 0, kept = 0;
  for (size_t i = 0; i < solid.color.size(); ++i) {
    if (solid.depth[i] == 1.0f) continue;
    ++sphere;
    kept += quadForm.depth[i] != 1.0f;
  }
  EXPECT_GT(sphere, 1000u);
  EXPECT_GT(kept, sphere / 5);
  EXPECT_LT(kept, sphere * 4 / 5);
}

}  // namespace
}  // namespace texel
