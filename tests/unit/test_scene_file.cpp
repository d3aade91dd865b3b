// Scene files (texel/scene/scene_file.hpp, docs/scene-files.md): every key lands in its
// Scene field; broken files give one line naming the file, the key's path and the reason;
// the example scenes parse; docs/scene.schema.json names exactly the parser's keys.
// Procedural images (texel/image/procedural.hpp): known texels, ranges, tiling, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "texel/error.hpp"
#include "texel/geometry/parametric.hpp"
#include "texel/geometry/primitives.hpp"
#include "texel/geometry/teapot.hpp"
#include "texel/geometry/terrain.hpp"
#include "texel/image/io.hpp"
#include "texel/image/procedural.hpp"
#include "texel/scene/builtin.hpp"
#include "texel/scene/names.hpp"
#include "texel/scene/scene_file.hpp"

namespace texel {
namespace {

namespace fs = std::filesystem;

Scene parse(const std::string& json, const std::string& dir = ".") { return parseSceneText(json, "scene.json", dir); }

// The message parsing throws, or "" when it does not throw.
std::string errorOf(const std::string& json, const std::string& dir = ".") {
  try {
    parse(json, dir);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A scene with one object whose JSON is `object`.
std::string withObject(const std::string& object) { return R"({"objects": [)" + object + "]}"; }

void expectNear(const mat4& a, const mat4& b, float tol = 1e-5f) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], tol) << "element [col " << c << "][row " << r << "]";
}

// --- every key mapped ------------------------------------------------------------------------

TEST(SceneFile, MinimalSceneTakesTheDefaults) {
  const Scene s = parse(withObject(R"({"primitive": "sphere"})"));
  EXPECT_EQ(s.width, 1280);
  EXPECT_EQ(s.height, 720);
  EXPECT_TRUE(s.lights.empty());  // renderScene's one default light
  ASSERT_EQ(s.objects.size(), 1u);
  const SceneObject& o = s.objects[0];
  EXPECT_EQ(o.name, "object 0");
  EXPECT_EQ(o.mesh->vertexCount(), makeUVSphere(1.0f, 32, 16).vertexCount());
  EXPECT_EQ(o.material.shader, ShaderKind::Phong);
  EXPECT_FALSE(o.wave.has_value());
  EXPECT_FALSE(o.morph.has_value());
  EXPECT_FALSE(o.edges.enabled);
  expectNear(o.transform, mat4(1));
  // No camera: it frames the unit sphere from the front (+z), looking at its centre.
  EXPECT_NEAR(s.camera.target.x, 0.0f, 1e-5f);
  EXPECT_NEAR(s.camera.target.y, 0.0f, 1e-5f);
  EXPECT_GT(s.camera.eye.z, 1.0f);
  EXPECT_EQ(s.environment.kind, EnvironmentKind::None);
}

TEST(SceneFile, TopLevelKeys) {
  const Scene s = parse(R"({
    "$schema": "../docs/scene.schema.json",
    "title": "T", "slide": "S", "description": "D",
    "size": [320, 200], "background": "#ff8000",
    "camera": {"eye": [1, 2, 3], "target": [0, 1, 0], "up": [0, 0, 1], "fov": 30, "near": 0.5, "far": 20},
    "animation": {"start": 1, "end": 5, "light_orbit": 45, "camera_orbit": -10},
    "time": 2.5,
    "objects": [{"primitive": "cube"}]})");
  EXPECT_EQ(s.title, "T");
  EXPECT_EQ(s.slide, "S");
  EXPECT_EQ(s.description, "D");
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.height, 200);
  EXPECT_FLOAT_EQ(s.background.r, 1.0f);
  EXPECT_FLOAT_EQ(s.background.g, 128.0f / 255.0f);
  EXPECT_FLOAT_EQ(s.background.b, 0.0f);
  EXPECT_EQ(s.camera.eye, vec3(1, 2, 3));
  EXPECT_EQ(s.camera.target, vec3(0, 1, 0));
  EXPECT_EQ(s.camera.up, vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(s.camera.fovY, 30.0f);
  EXPECT_FLOAT_EQ(s.camera.zNear, 0.5f);
  EXPECT_FLOAT_EQ(s.camera.zFar, 20.0f);
  EXPECT_FLOAT_EQ(s.animation.start, 1.0f);
  EXPECT_FLOAT_EQ(s.animation.end, 5.0f);
  EXPECT_FLOAT_EQ(s.animation.lightOrbit, 45.0f);
  EXPECT_FLOAT_EQ(s.animation.cameraOrbit, -10.0f);
  EXPECT_FLOAT_EQ(s.time, 2.5f);
}

TEST(SceneFile, Lights) {
  const Scene s = parse(R"({"objects": [{"primitive": "cube"}], "lights": [
    {"type": "directional", "direction": [0, -1, 0], "color": [1, 0.5, 0.25], "intensity": 0.7},
    {"position": [1, 2, 3], "attenuation": [1, 0.1, 0.01]},
    {"type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "cutoff": 20, "exponent": 12}]})");
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].type, LightType::Directional);
  EXPECT_EQ(s.lights[0].direction, vec3(0, -1, 0));
  EXPECT_EQ(s.lights[0].color, vec3(1, 0.5f, 0.25f));
  EXPECT_FLOAT_EQ(s.lights[0].intensity, 0.7f);
  EXPECT_EQ(s.lights[1].type, LightType::Point);  // the default type
  EXPECT_EQ(s.lights[1].position, vec3(1, 2, 3));
  EXPECT_EQ(s.lights[1].attenuation, vec3(1, 0.1f, 0.01f));
  EXPECT_EQ(s.lights[2].type, LightType::Spot);
  EXPECT_FLOAT_EQ(s.lights[2].spotCutoff, 20.0f);
  EXPECT_FLOAT_EQ(s.lights[2].spotExponent, 12.0f);
}

TEST(SceneFile, SpotLightAimsAtTheOriginByDefault) {
  const Scene s = parse(R"({"objects": [{"primitive": "cube"}], "lights": [{"type": "spot", "position": [0, 4, 0]}]})");
  EXPECT_EQ(s.lights[0].direction, vec3(0, -4, 0));
}

TEST(SceneFile, TransformIsTranslateRotateScale) {
  const Scene s = parse(withObject(R"({"primitive": "cube",
      "transform": {"translate": [1, 2, 3], "rotate": {"axis": [0, 1, 0], "angle": 90}, "scale": [2, 3, 4]}})"));
  const mat4 expected = glm::scale(glm::rotate(glm::translate(mat4(1), vec3(1, 2, 3)), glm::radians(90.0f), vec3(0, 1, 0)),
                                    vec3(2, 3, 4));
  expectNear(s.objects[0].transform, expected);
  // A point on +x: scaled to x = 2, turned onto -z, moved by (1, 2, 3).
  const vec4 p = s.objects[0].transform * vec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 1.0f, 1e-5f);
  EXPECT_NEAR(p.y, 2.0f, 1e-5f);
  EXPECT_NEAR(p.z, 1.0f, 1e-5f);
}

TEST(SceneFile, EulerRotationTurnsAboutXThenYThenZ) {
  const Scene s = parse(withObject(R"({"primitive": "cube", "transform": {"rotate": [90, 90, 0]}})"));
  // Rx(90) takes +y to +z; Ry(90) then takes +z to +x.
  const vec4 p = s.objects[0].transform * vec4(0, 1, 0, 0);
  EXPECT_NEAR(p.x, 1.0f, 1e-5f);
  EXPECT_NEAR(p.y, 0.0f, 1e-5f);
  EXPECT_NEAR(p.z, 0.0f, 1e-5f);
}

TEST(SceneFile, MatrixIsRowByRow) {
  const Scene a = parse(withObject(R"({"primitive": "cube", "matrix": [1, 0, 0, 5,  0, 1, 0, 6,  0, 0, 1, 7,  0, 0, 0, 1]})"));
  expectNear(a.objects[0].transform, glm::translate(mat4(1), vec3(5, 6, 7)));
  const Scene b = parse(withObject(R"({"primitive": "cube", "matrix": [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 1], [0, 0, 0, 1]]})"));
  expectNear(b.objects[0].transform, glm::translate(mat4(1), vec3(0, 0, 1)) * glm::scale(mat4(1), vec3(2)));
}

TEST(SceneFile, PrimitivesAndTheirParameters) {
  struct Case {
    const char* json;
    size_t vertices;
  };
  const Case cases[] = {
      {R"({"type": "sphere", "radius": 2, "segments": 8, "rings": 4})", makeUVSphere(2, 8, 4).vertexCount()},
      {R"("cube")", makeCube().vertexCount()},
      {R"({"type": "quad", "size": [2, 1], "repeat": [3, 3]})", makeQuad(2, 1, 3, 3).vertexCount()},
      {R"({"type": "torus", "major_radius": 1, "minor_radius": 0.3, "segments": 10, "rings": 6})", makeTorus(1, 0.3f, 10, 6).vertexCount()},
      {R"({"type": "cylinder", "segments": 12, "rings": 2, "caps": true})", makeCylinder(1, 1, 12, 2, true).vertexCount()},
      {R"({"type": "cone", "segments": 12, "cap": true})", makeCone(1, 1, 12, 1, true).vertexCount()},
      {R"({"type": "disk", "segments": 10, "rings": 3})", makeDisk(1, 10, 3).vertexCount()},
      {R"({"type": "teapot", "subdivisions": 4})", makeTeapot(4).vertexCount()},
      {R"({"type": "grid", "size": 4, "segments": 10})", 11u * 11u},
      {R"("plane")", 4u},
      {R"({"type": "terrain", "detail": 3, "method": "fbm", "octaves": 3})", 9u * 9u},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.json);
    const Scene s = parse(withObject(std::string(R"({"primitive": )") + c.json + "}"));
    EXPECT_EQ(s.objects[0].mesh->vertexCount(), c.vertices);
    EXPECT_EQ(s.objects[0].mesh->normals.size(), c.vertices);
  }
  // The sphere's radius reaches the mesh.
  const Scene s = parse(withObject(R"({"primitive": {"type": "sphere", "radius": 2}})"));
  EXPECT_NEAR(bounds(*s.objects[0].mesh).max.y, 2.0f, 1e-5f);
}

TEST(SceneFile, MaterialKeys) {
  const Scene s = parse(R"({"environment": {"procedural": "faces", "size": 4}, "objects": [{"primitive": "sphere", "material": {
      "shader": "fresnel", "color": [0.1, 0.2, 0.3, 0.4], "ambient": 0.3, "diffuse": 0.6, "specular": 0.7,
      "shininess": 50, "specular_color": [0.5, 0.5, 1], "combine": "decal", "bump_strength": 0.25,
      "toon": {"thresholds": [0.9, 0.4], "tones": [[1, 1, 1], [0.5, 0.5, 0.5], [0, 0, 0]]},
      "silhouette": {"threshold": 0.2, "color": [1, 0, 0]},
      "ior": 1.33, "reflectivity": 0.6, "refraction_tint": [0.8, 0.9, 1]}}]})");
  const ShaderMaterial& m = s.objects[0].material;
  EXPECT_EQ(m.shader, ShaderKind::Fresnel);
  EXPECT_EQ(m.baseColor, vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_FLOAT_EQ(m.ambient, 0.3f);
  EXPECT_FLOAT_EQ(m.diffuse, 0.6f);
  EXPECT_FLOAT_EQ(m.specular, 0.7f);
  EXPECT_FLOAT_EQ(m.shininess, 50.0f);
  EXPECT_EQ(m.specularColor, vec3(0.5f, 0.5f, 1));
  EXPECT_EQ(m.combine, CombineMode::Decal);
  EXPECT_FLOAT_EQ(m.bumpStrength, 0.25f);
  EXPECT_EQ(m.toonThresholds, (std::vector<float>{0.9f, 0.4f}));
  ASSERT_EQ(m.toonTones.size(), 3u);
  EXPECT_EQ(m.toonTones[1], vec3(0.5f));
  EXPECT_FLOAT_EQ(m.silhouetteThreshold, 0.2f);
  EXPECT_EQ(m.silhouetteColor, vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(m.ior, 1.33f);
  EXPECT_FLOAT_EQ(m.reflectivity, 0.6f);
  EXPECT_EQ(m.refractionTint, vec3(0.8f, 0.9f, 1));
  EXPECT_EQ(s.environment.kind, EnvironmentKind::Cube);
}

TEST(SceneFile, EveryShaderName) {
  for (const Named<ShaderKind>& n : shaderNames()) {
    SCOPED_TRACE(std::string(n.name));
    const std::string maps = R"(, "height_map": {"procedural": {"name": "ramp", "size": 4}}, "normal_map": {"procedural": {"name": "checker", "size": 4}})";
    const Scene s = parse(R"({"environment": {"procedural": "faces", "size": 2}, "objects": [{"primitive": "quad", "material": {"shader": ")" +
                          std::string(n.name) + "\"" + maps + "}}]}");
    EXPECT_EQ(s.objects[0].material.shader, n.value);
  }
}

TEST(SceneFile, TexturesAndSamplers) {
  const Scene s = parse(withObject(R"({"primitive": "quad", "material": {
      "texture": {"procedural": {"name": "checker", "size": [16, 8], "squares": 4}, "sampler": {
          "wrap_s": "clamp-to-edge", "wrap_t": "mirrored-repeat", "min_filter": "nearest-mipmap-linear",
          "mag_filter": "nearest", "max_anisotropy": 8, "lod_bias": -1, "min_lod": 0, "max_lod": 3,
          "border_color": [1, 0, 0, 1], "lod_log2": "exact", "seamless": false}},
      "height_map": {"procedural": "fbm"}}})"));
  const ShaderMaterial& m = s.objects[0].material;
  ASSERT_TRUE(m.color);
  EXPECT_EQ(m.color.texture->width(0), 16);
  EXPECT_EQ(m.color.texture->height(0), 8);
  EXPECT_GT(m.color.texture->levelCount(), 1) << "a mipmapping min filter makes the mipmaps";
  const SamplerState& st = m.color.sampler;
  EXPECT_EQ(st.wrapS, Wrap::ClampToEdge);
  EXPECT_EQ(st.wrapT, Wrap::MirroredRepeat);
  EXPECT_EQ(st.minFilter, MinFilter::NearestMipmapLinear);
  EXPECT_EQ(st.magFilter, MagFilter::Nearest);
  EXPECT_FLOAT_EQ(st.maxAnisotropy, 8.0f);
  EXPECT_FLOAT_EQ(st.lodBias, -1.0f);
  EXPECT_FLOAT_EQ(st.minLod, 0.0f);
  EXPECT_FLOAT_EQ(st.maxLod, 3.0f);
  EXPECT_EQ(st.borderColor, vec4(1, 0, 0, 1));
  EXPECT_EQ(st.lodLog2, LodLog2::Exact);
  EXPECT_FALSE(st.cubeMapSeamless);
  ASSERT_TRUE(m.height);
  EXPECT_EQ(m.height.texture->width(0), 256);  // fbm's default size
  EXPECT_EQ(m.height.sampler.minFilter, MinFilter::LinearMipmapLinear);  // the default sampler: glTF's
}

TEST(SceneFile, ATextureFileResolvesAgainstTheSceneFolder) {
  const fs::path dir = fs::temp_directory_path() / "texel_scene_file_test_dir";
  fs::create_directories(dir / "textures");
  Image im(4, 2, 4);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) im.pixel8(x, y)[0] = uint8_t(60 * x), im.pixel8(x, y)[3] = 255;
  writePng((dir / "textures" / "t.png").string(), im);
  {
    std::ofstream obj(dir / "tri.obj");
    obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
  }
  std::ofstream(dir / "s.json") << R"({"objects": [{"mesh": "tri.obj", "material": {"texture": "textures/t.png"}}]})";
  const Scene s = loadSceneFile((dir / "s.json").string());
  EXPECT_EQ(s.objects[0].mesh->vertexCount(), 3u);
  EXPECT_EQ(s.objects[0].material.color.texture->width(0), 4);
  const std::string e = errorOf(R"({"objects": [{"mesh": "tri.obj", "material": {"texture": "textures/none.png"}}]})", dir.string());
  EXPECT_EQ(e, "scene.json: objects[0].material.texture: no such file 'textures/none.png' (looked in " + dir.string() + ")");
  fs::remove_all(dir);
}

TEST(SceneFile, WaveMorphDisplacementEdgesSpin) {
  const Scene s = parse(withObject(R"({"primitive": {"type": "sphere", "segments": 8, "rings": 4},
      "wave": {"height": 0.2, "xs": 3, "zs": 5, "speed": 2},
      "morph": {"target": "cube", "weight": 0.25, "period": 3},
      "edges": {"color": [0, 0, 1], "width": 3},
      "spin": {"axis": [1, 0, 0], "speed": 30}})"));
  const SceneObject& o = s.objects[0];
  ASSERT_TRUE(o.wave.has_value());
  EXPECT_FLOAT_EQ(o.wave->height, 0.2f);
  EXPECT_FLOAT_EQ(o.wave->xs, 3.0f);
  EXPECT_FLOAT_EQ(o.wave->zs, 5.0f);
  EXPECT_FLOAT_EQ(o.wave->speed, 2.0f);
  ASSERT_TRUE(o.morph.has_value());
  EXPECT_FLOAT_EQ(o.morph->weight, 0.25f);
  EXPECT_FLOAT_EQ(o.morph->period, 3.0f);
  ASSERT_EQ(o.morph->target->vertexCount(), o.mesh->vertexCount());
  // cubify onto the cube of half-size 1 (the unit sphere's box): every vertex has a coordinate +-1.
  for (const vec3& p : o.morph->target->positions)
    EXPECT_NEAR(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 1.0f, 1e-4f);
  EXPECT_TRUE(o.edges.enabled);
  EXPECT_EQ(o.edges.color, vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(o.edges.width, 3.0f);
  EXPECT_EQ(o.spin.axis, vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(o.spin.degreesPerSecond, 30.0f);

  // Displacement: one midpoint subdivision of the quad's 2 triangles (4 vertices, 5 edges) gives
  // 9 vertices; the ramp lifts x = +1/2 by scale * (ramp at s = 1 - 1/8 ...) along +z.
  const Scene d = parse(withObject(R"({"primitive": "quad",
      "displacement": {"height_map": {"procedural": {"name": "ramp", "size": [4, 1]}, "sampler": {"min_filter": "nearest", "mag_filter": "nearest", "wrap": "clamp-to-edge"}},
                       "scale": 0.5, "subdivisions": 1}})"));
  EXPECT_EQ(d.objects[0].mesh->vertexCount(), 9u);
  float zMax = 0.0f;
  for (const vec3& p : d.objects[0].mesh->positions) zMax = std::max(zMax, p.z);
  EXPECT_NEAR(zMax, 0.5f * 0.875f, 1e-5f) << "s = 1 reads the last ramp texel, (3 + 1/2) / 4";
}

TEST(SceneFile, MorphTargetsAndGenerators) {
  const Scene a = parse(withObject(R"({"primitive": "cube", "morph": {"target": {"generator": "sphere", "radius": 2}}})"));
  for (const vec3& p : a.objects[0].morph->target->positions) EXPECT_NEAR(length(p), 2.0f, 1e-4f);
  const Scene b = parse(withObject(
      R"({"primitive": {"type": "sphere", "segments": 8, "rings": 4}, "morph": {"target": {"primitive": {"type": "sphere", "radius": 3, "segments": 8, "rings": 4}}}})"));
  EXPECT_NEAR(length(b.objects[0].morph->target->positions[5]), 3.0f, 1e-4f);
  EXPECT_FLOAT_EQ(b.objects[0].morph->weight, 0.5f);
}

TEST(SceneFile, ProjectorRemapsTextureCoordinates) {
  // planar-xy with scale 2: the quad's corner (0.5, 0.5) maps to (1, 1).
  const Scene s = parse(withObject(R"({"primitive": {"type": "quad", "size": 1}, "projector": {"type": "planar-xy", "scale": [2, 2]}})"));
  const Mesh& m = *s.objects[0].mesh;
  bool found = false;
  for (size_t i = 0; i < m.positions.size(); ++i)
    if (m.positions[i].x > 0.4f && m.positions[i].y > 0.4f) {
      EXPECT_NEAR(m.texcoords[i].x, 1.0f, 1e-5f);
      EXPECT_NEAR(m.texcoords[i].y, 1.0f, 1e-5f);
      found = true;
    }
  EXPECT_TRUE(found);
}

TEST(SceneFile, ProjectorCenterAndCorresponder) {
  // planar-xy about centre (0.5, 0.5): (u, v) = (x - 0.5, y - 0.5); then the corresponder
  // (s, t) = T(offset) R(rotate) S(scale) (u, v), as KHR_texture_transform.
  const Scene s = parse(withObject(R"({"name": "q", "primitive": {"type": "quad", "size": 1},
      "projector": {"type": "planar-xy", "center": [0.5, 0.5, 0], "scale": [2, 3], "rotate": 90, "offset": [0.25, 0]}})"));
  EXPECT_EQ(s.objects[0].name, "q");
  Corresponder c;
  c.scale = vec2(2, 3);
  c.rotation = glm::radians(90.0f);
  c.offset = vec2(0.25f, 0);
  const Mesh& m = *s.objects[0].mesh;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const vec2 expected = c(vec2(m.positions[i].x - 0.5f, m.positions[i].y - 0.5f));
    EXPECT_NEAR(m.texcoords[i].x, expected.x, 1e-5f);
    EXPECT_NEAR(m.texcoords[i].y, expected.y, 1e-5f);
  }
}

TEST(SceneFile, CylindricalProjectorFittedToTheMesh) {
  // A cylinder about +z from z = 0 to 2: fitted, v = z / 2 runs 0..1.
  const Scene s = parse(withObject(R"({"primitive": {"type": "cylinder", "height": 2, "segments": 8},
      "projector": {"type": "cylindrical", "axis": [0, 0, 1], "second_mapping": "center", "fit": true}})"));
  const Mesh& m = *s.objects[0].mesh;
  float lo = 1e9f, hi = -1e9f;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(m.texcoords[i].y, m.positions[i].z / 2.0f, 1e-5f);
    lo = std::min(lo, m.texcoords[i].y);
    hi = std::max(hi, m.texcoords[i].y);
  }
  EXPECT_NEAR(lo, 0.0f, 1e-6f);
  EXPECT_NEAR(hi, 1.0f, 1e-6f);
}

TEST(SceneFile, TerrainParameters) {
  const Scene a = parse(withObject(R"({"primitive": {"type": "terrain", "size": 4, "detail": 4, "height": 0.5, "roughness": 0.5, "seed": 3}})"));
  const Scene b = parse(withObject(R"({"primitive": {"type": "terrain", "size": 4, "detail": 4, "height": 0.5, "roughness": 0.5, "seed": 4}})"));
  const Bounds box = bounds(*a.objects[0].mesh);
  EXPECT_NEAR(box.max.x - box.min.x, 4.0f, 1e-5f);
  TerrainParams t;
  t.size = 4;
  t.detail = 4;
  t.height = 0.5f;
  t.roughness = 0.5f;
  t.seed = 3;
  EXPECT_LE(std::max(std::abs(box.min.y), std::abs(box.max.y)), terrainHeightBound(t) + 1e-5f);
  EXPECT_EQ(a.objects[0].mesh->positions, makeFractalTerrain(t).positions);
  EXPECT_NE(a.objects[0].mesh->positions, b.objects[0].mesh->positions) << "the seed changes the terrain";
}

TEST(SceneFile, BumpMappedObjectsGetTangents) {
  const Scene s = parse(withObject(R"({"primitive": "cube", "projector": "box", "material": {"shader": "bump", "height_map": {"procedural": "dimples"}}})"));
  EXPECT_EQ(s.objects[0].mesh->tangents.size(), s.objects[0].mesh->vertexCount());
}

TEST(SceneFile, ParticlesAndEnvironment) {
  const Scene s = parse(R"({"environment": {"procedural": "sky", "layout": "latlong", "size": 8, "skybox": true,
        "sampler": {"mag_filter": "nearest"}},
      "particles": [{"position": [1, 2, 3], "velocity": [0, 1, 0], "spread": 10, "gravity": [0, -1, 0], "rate": 50,
        "lifetime": 2, "size": 4, "color": [1, 0, 0, 0.5], "fade": false, "seed": 9,
        "sprite": {"procedural": {"name": "checker", "size": 8}}}]})");
  ASSERT_EQ(s.particles.size(), 1u);
  const ParticleEmitter& e = s.particles[0];
  EXPECT_EQ(e.position, vec3(1, 2, 3));
  EXPECT_EQ(e.velocity, vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(e.spread, 10.0f);
  EXPECT_EQ(e.gravity, vec3(0, -1, 0));
  EXPECT_FLOAT_EQ(e.rate, 50.0f);
  EXPECT_FLOAT_EQ(e.lifetime, 2.0f);
  EXPECT_FLOAT_EQ(e.size, 4.0f);
  EXPECT_EQ(e.color, vec4(1, 0, 0, 0.5f));
  EXPECT_FALSE(e.fade);
  EXPECT_EQ(e.seed, 9u);
  EXPECT_TRUE(e.sprite);
  EXPECT_TRUE(s.skybox);
  EXPECT_EQ(s.environment.kind, EnvironmentKind::LatLong);
  EXPECT_EQ(s.environment.map.texture->width(0), 32);  // the panorama is 4 size x 2 size
  EXPECT_EQ(s.environment.map.sampler.magFilter, MagFilter::Nearest);
}

// --- errors: one line, the file, the key's path, the reason ----------------------------------

struct Broken {
  const char* json;
  const char* message;
};

TEST(SceneFileErrors, ExactMessages) {
  const Broken cases[] = {
      // types and shapes
      {R"([1, 2])", "scene.json: a scene file holds one JSON object { ... }, not an array"},
      {R"({"size": [0, 10], "objects": [{"primitive": "cube"}]})", "scene.json: size: expected [width, height] of positive integers"},
      {R"({"size": "640x480", "objects": [{"primitive": "cube"}]})", "scene.json: size: expected [width, height] of positive integers"},
      {R"({"size": [640.5, 480], "objects": [{"primitive": "cube"}]})", "scene.json: size: expected [width, height] of positive integers"},
      {R"({"size": [640], "objects": [{"primitive": "cube"}]})", "scene.json: size: expected [width, height] of positive integers"},
      {R"({"size": [20000, 10], "objects": [{"primitive": "cube"}]})", "scene.json: size: each side must be at most 16384"},
      {R"({"background": [1, 2, 0], "objects": [{"primitive": "cube"}]})", "scene.json: background[1]: must be in [0, 1] (a colour component)"},
      {R"({"background": "red", "objects": [{"primitive": "cube"}]})", "scene.json: background: expected a colour: [r, g, b] with each in 0..1, or \"#rrggbb\""},
      {R"({"title": 5, "objects": [{"primitive": "cube"}]})", "scene.json: title: expected a string, got a number"},
      {R"({"objects": {"primitive": "cube"}})", "scene.json: objects: expected an array of objects, got an object"},
      {R"({})", "scene.json: nothing to draw: give \"objects\", \"particles\" or an \"environment\" with \"skybox\": true"},
      // unknown keys
      {R"({"objcts": []})", "scene.json: objcts: unknown key, did you mean 'objects'? (expected one of: $schema, title, slide, description, size, background, camera, lights, objects, particles, environment, animation, time)"},
      {R"({"objects": [{"primitive": "cube"}, {"primitive": "cube", "material": {"colour": [1, 0, 0]}}]})",
       "scene.json: objects[1].material.colour: unknown key, did you mean 'color'? (expected one of: shader, color, ambient, diffuse, specular, shininess, specular_color, combine, texture, height_map, normal_map, bump_strength, toon, silhouette, ior, reflectivity, refraction_tint)"},
      {R"({"objects": [{"primitive": {"type": "cube", "radius": 1}}]})", "scene.json: objects[0].primitive.radius: not used by type 'cube' (its keys: type, size)"},
      {R"({"objects": [{"primitive": "cube"}], "lights": [{"type": "directional", "position": [1, 1, 1]}]})",
       "scene.json: lights[0].position: not used by type 'directional' (its keys: type, direction, color, intensity)"},
      {R"({"objects": [{"primitive": "cube"}], "lights": [{"cutoff": 30}]})",
       "scene.json: lights[0].cutoff: not used by type 'point' (its keys: type, position, color, intensity, attenuation)"},
      // names
      {R"({"objects": [{"primitive": "cube"}, {"primitive": "cube"}, {"primitive": "cube", "material": {"shader": "tooon"}}]})",
       "scene.json: objects[2].material.shader: unknown shader 'tooon', did you mean 'toon'? (expected one of: unlit, flat, gouraud, phong, blinn-phong, toon, silhouette, reflect, refract, fresnel, bump, normal-map, emboss)"},
      {R"({"objects": [{"primitive": "sphre"}]})", "scene.json: objects[0].primitive: unknown primitive 'sphre', did you mean 'sphere'? (expected one of: sphere, cube, plane, grid, quad, torus, cylinder, cone, disk, teapot, terrain)"},
      {R"({"objects": [{"primitive": "cube", "material": {"texture": {"procedural": "checker", "sampler": {"min_filter": "trilinear"}}}}]})",
       "scene.json: objects[0].material.texture.sampler.min_filter: unknown min filter 'trilinear' (expected one of: nearest, linear, nearest-mipmap-nearest, linear-mipmap-nearest, nearest-mipmap-linear, linear-mipmap-linear, ewa)"},
      {R"({"objects": [{"primitive": "cube", "material": {"texture": {"procedural": {"name": "noise"}}}}]})",
       "scene.json: objects[0].material.texture.procedural.name: unknown procedural image 'noise' (expected one of: checker, slides-checker, orange, dimples, fbm, bricks, brick-height, domes, ramp, marble, wood)"},
      {R"({"objects": [{"primitive": "cube", "material": {"combine": "add"}}]})",
       "scene.json: objects[0].material.combine: unknown combine mode 'add' (expected one of: modulate, replace, decal)"},
      {R"({"objects": [{"primitive": "cube"}], "lights": [{"type": "area"}]})",
       "scene.json: lights[0].type: unknown light type 'area' (expected one of: directional, point, spot)"},
      // ranges
      {R"({"objects": [{"primitive": "cube", "material": {"ior": 0}}]})", "scene.json: objects[0].material.ior: must be positive (> 0)"},
      {R"({"objects": [{"primitive": "cube", "material": {"ior": -1.5}}]})", "scene.json: objects[0].material.ior: must be positive (> 0)"},
      {R"({"objects": [{"primitive": "cube", "material": {"toon": {"thresholds": [0.5, 0.9]}}}]})",
       "scene.json: objects[0].material.toon.thresholds[1]: thresholds must be descending (each less than the one before)"},
      {R"({"objects": [{"primitive": "cube", "material": {"toon": {"thresholds": [0.9, 0.5]}}}]})",
       "scene.json: objects[0].material.toon.thresholds: 2 thresholds need 3 tones, got 4"},
      {R"({"objects": [{"primitive": "cube", "material": {"reflectivity": 2}}]})", "scene.json: objects[0].material.reflectivity: must be in [0, 1]"},
      {R"({"objects": [{"primitive": {"type": "sphere", "segments": 2}}]})", "scene.json: objects[0].primitive.segments: must be an integer in 3..4096"},
      {R"({"objects": [{"primitive": {"type": "sphere", "radius": -1}}]})", "scene.json: objects[0].primitive.radius: must be positive (> 0)"},
      {R"({"objects": [{"primitive": "cube"}], "camera": {"fov": 180}})", "scene.json: camera.fov: must be in (0, 180) degrees"},
      {R"({"objects": [{"primitive": "cube"}], "camera": {"near": 5, "far": 1}})", "scene.json: camera.far: far must be greater than near"},
      {R"({"objects": [{"primitive": "cube"}], "camera": {"eye": [0, 0, 0], "target": [0, 0, 0]}})", "scene.json: camera.eye: the eye must not be at the target"},
      {R"({"objects": [{"primitive": "cube"}], "camera": {"eye": [0, 5, 0], "up": [0, 1, 0]}})",
       "scene.json: camera.up: must not be parallel to the viewing direction (target - eye)"},
      {R"({"objects": [{"primitive": "cube"}], "animation": {"start": 2, "end": 1}})", "scene.json: animation.end: end must be greater than start"},
      {R"({"objects": [{"primitive": "cube"}], "lights": [{}, {}, {}, {}, {}, {}, {}, {}, {}]})",
       "scene.json: lights: 9 lights, at most 8 are supported (kMaxLights)"},
      {R"({"objects": [{"primitive": "cube"}], "lights": [{"attenuation": [0, 0, 0]}]})", "scene.json: lights[0].attenuation: kc, kl and kq must not all be 0"},
      {R"({"objects": [{"primitive": "cube", "transform": {"scale": 0}}]})", "scene.json: objects[0].transform.scale: must not be zero (the object would be flat)"},
      {R"({"objects": [{"primitive": "cube", "transform": {"translate": [1, 2]}}]})", "scene.json: objects[0].transform.translate: expected [x, y, z] (3 numbers)"},
      {R"({"objects": [{"primitive": "cube", "matrix": [1, 0, 0]}]})", "scene.json: objects[0].matrix: expected 16 numbers row by row, or 4 rows of 4 numbers"},
      {R"({"objects": [{"primitive": "cube", "spin": {"axis": [0, 0, 0]}}]})", "scene.json: objects[0].spin.axis: must not be the zero vector"},
      {R"({"objects": [{"primitive": "cube", "edges": {"width": 0}}]})", "scene.json: objects[0].edges.width: must be positive (> 0)"},
      {R"({"particles": [{"lifetime": 0}]})", "scene.json: particles[0].lifetime: must be positive (> 0)"},
      {R"({"particles": [{"color": [1, 1, 1, 2]}]})", "scene.json: particles[0].color[3]: must be in [0, 1] (a colour component)"},
      // structure
      {R"({"objects": [{"name": "x"}]})", "scene.json: objects[0]: needs a \"primitive\" or a \"mesh\""},
      {R"({"objects": [{"primitive": "cube", "mesh": "a.obj"}]})", "scene.json: objects[0].mesh: give either \"primitive\" or \"mesh\", not both"},
      {R"({"objects": [{"primitive": "cube", "transform": {}, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}]})",
       "scene.json: objects[0].matrix: give either \"transform\" or \"matrix\", not both"},
      {R"({"objects": [{"primitive": "cube", "material": {"shader": "bump"}}]})", "scene.json: objects[0].material.shader: the bump shader needs a \"height_map\""},
      {R"({"objects": [{"primitive": "cube", "material": {"shader": "normal-map"}}]})", "scene.json: objects[0].material.shader: the normal-map shader needs a \"normal_map\""},
      {R"({"objects": [{"primitive": "cube", "material": {"shader": "reflect"}}]})", "scene.json: objects[0].material.shader: the reflect shader needs the scene's \"environment\""},
      {R"({"objects": [{"primitive": "cube", "material": {"texture": {"sampler": {}}}}]})", "scene.json: objects[0].material.texture: needs a \"file\" or a \"procedural\" image"},
      {R"({"objects": [{"primitive": "sphere", "morph": {"target": {"primitive": "cube"}}}]})",
       "scene.json: objects[0].morph.target: the target has 24 vertices, the object's mesh 559: morphing needs meshes of the same topology"},
      {R"({"objects": [{"primitive": "sphere", "morph": {"target": "pyramid"}}]})",
       "scene.json: objects[0].morph.target: unknown morph generator 'pyramid' (expected one of: sphere, cube, twist)"},
      {R"({"environment": {"procedural": "sky", "cube": "x.png"}, "objects": [{"primitive": "cube"}]})",
       "scene.json: environment.procedural: give one of \"cube\", \"faces\", \"sphere\", \"latlong\", \"procedural\", not both \"cube\" and \"procedural\""},
      {R"({"environment": {"procedural": "skye"}, "objects": [{"primitive": "cube"}]})",
       "scene.json: environment.procedural: unknown procedural environment 'skye', did you mean 'sky'? (expected one of: sky, room, checker-room, faces)"},
      {R"({"environment": {"cube": "missing.png"}, "objects": [{"primitive": "cube"}]})",
       "scene.json: environment.cube: no such file 'missing.png' (looked in .)"},
      {R"({"objects": [{"mesh": "meshes/teapot.obj"}]})", "scene.json: objects[0].mesh: no such file 'meshes/teapot.obj' (looked in .)"},
      {R"({"objects": [{"primitive": "cube", "material": {"texture": {"procedural": {"name": "checker", "octaves": 3}}}}]})",
       "scene.json: objects[0].material.texture.procedural.octaves: not used by name 'checker' (its keys: name, size, squares, colors)"},
      {R"({"objects": [{"primitive": "cube", "material": {"texture": {"procedural": {"name": "checker", "colors": [[1, 1, 1]]}}}}]})",
       "scene.json: objects[0].material.texture.procedural.colors: expected 2 colours"},
      // duplicate keys (JSON allows them; nlohmann would keep the last silently)
      {R"({"objects": [{"primitive": "cube", "material": {"shader": "flat", "shader": "phong"}}]})",
       "scene.json: objects[0].material.shader: duplicate key (each key may appear once in an object)"},
      {R"({"lights": [{}, {}], "objects": [{"primitive": "cube"}, {"primitive": "cube", "material": {"texture": {"procedural": "checker", "sampler": {"wrap": "repeat", "wrap": "clamp-to-edge"}}}}]})",
       "scene.json: objects[1].material.texture.sampler.wrap: duplicate key (each key may appear once in an object)"},
  };
  for (const Broken& c : cases) {
    SCOPED_TRACE(c.json);
    EXPECT_EQ(errorOf(c.json), c.message);
  }
}

TEST(SceneFileErrors, SyntaxErrorsGiveLineAndColumn) {
  // The stray '}' on line 3, column 3.
  const std::string e = errorOf("{\n  \"objects\": [\n  }\n");
  EXPECT_EQ(e.rfind("scene.json:3:3: ", 0), 0u) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
  const std::string t = errorOf("{\"objects\": [{\"primitive\": tru}]}");
  EXPECT_EQ(t.rfind("scene.json:1:", 0), 0u) << t;
  EXPECT_NE(t.find("syntax error"), std::string::npos) << t;
  const std::string empty = errorOf("");
  EXPECT_EQ(empty.rfind("scene.json:1:1: ", 0), 0u) << empty;
}

TEST(SceneFileErrors, MissingSceneFile) {
  try {
    loadSceneFile("/nonexistent/scene.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.json: no such file");
  }
}

// --- the example scenes parse ---------------------------------------------------------------

TEST(SceneFileExamples, EveryExampleAndGallerySceneParses) {
  size_t n = 0;
  for (const char* folder : {"scenes/examples", "scenes/gallery"}) {
    const fs::path dir = fs::path(TEXEL_SOURCE_DIR) / folder;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() != ".json") continue;
      SCOPED_TRACE(entry.path().string());
      EXPECT_NO_THROW({
        const Scene s = loadSceneFile(entry.path().string());
        EXPECT_FALSE(s.title.empty()) << "every example names what it shows";
      });
      ++n;
    }
  }
  EXPECT_GE(n, 5u);
}

// --- the schema names exactly the parser's keys ----------------------------------------------

nlohmann::json loadSchema() {
  std::ifstream in(fs::path(TEXEL_SOURCE_DIR) / "docs" / "scene.schema.json");
  return nlohmann::json::parse(in);  // throws (fails the test) if it is not valid JSON
}

std::set<std::string> keysOf(const nlohmann::json& properties) {
  std::set<std::string> k;
  for (auto it = properties.begin(); it != properties.end(); ++it) k.insert(it.key());
  return k;
}

TEST(SceneFileSchema, PropertiesMatchTheParsersKeyTables) {
  const nlohmann::json schema = loadSchema();
  EXPECT_EQ(schema.value("$schema", ""), "https://json-schema.org/draft/2020-12/schema");
  for (const SceneFileKeyTable& t : sceneFileKeyTables()) {
    SCOPED_TRACE(t.name + " at '" + t.schemaPointer + "'");
    const nlohmann::json::json_pointer ptr(t.schemaPointer);
    ASSERT_TRUE(schema.contains(ptr));
    const nlohmann::json& s = schema.at(ptr);
    ASSERT_TRUE(s.contains("properties"));
    EXPECT_EQ(keysOf(s["properties"]), std::set<std::string>(t.keys.begin(), t.keys.end()));
    EXPECT_EQ(s.value("additionalProperties", true), false) << "unknown keys are errors";
    // Variants: an allOf of if {KEY: const VALUE} then propertyNames enum [...].
    std::map<std::string, std::set<std::string>> schemaVariants;
    if (s.contains("allOf"))
      for (const auto& branch : s["allOf"]) {
        const std::string value = branch["if"]["properties"][t.discriminator]["const"];
        const auto& names = branch["then"]["propertyNames"]["enum"];
        schemaVariants[value] = std::set<std::string>(names.begin(), names.end());
      }
    std::map<std::string, std::set<std::string>> parserVariants;
    for (const auto& v : t.variants) parserVariants[v.value] = std::set<std::string>(v.keys.begin(), v.keys.end());
    EXPECT_EQ(schemaVariants, parserVariants);
  }
}

template <class E>
std::set<std::string> nameSet(std::span<const Named<E>> names) {
  std::set<std::string> s;
  for (const auto& n : names) s.emplace(n.name);
  return s;
}

std::set<std::string> enumAt(const nlohmann::json& schema, const std::string& pointer) {
  const auto& e = schema.at(nlohmann::json::json_pointer(pointer))["enum"];
  return std::set<std::string>(e.begin(), e.end());
}

TEST(SceneFileSchema, NameListsMatchTheLibrarysTables) {
  const nlohmann::json schema = loadSchema();
  EXPECT_EQ(enumAt(schema, "/$defs/shader"), nameSet(shaderNames()));
  EXPECT_EQ(enumAt(schema, "/$defs/wrap"), nameSet(wrapNames()));
  EXPECT_EQ(enumAt(schema, "/$defs/min_filter"), nameSet(minFilterNames()));
  EXPECT_EQ(enumAt(schema, "/$defs/mag_filter"), nameSet(magFilterNames()));
  EXPECT_EQ(enumAt(schema, "/$defs/projector_type"), nameSet(projectorNames()));
  EXPECT_EQ(enumAt(schema, "/$defs/projector_spec/properties/second_mapping"), nameSet(secondMappingNames()));
  EXPECT_EQ(enumAt(schema, "/$defs/material/properties/combine"), nameSet(combineNames()));
  EXPECT_EQ(enumAt(schema, "/$defs/light/properties/type"), nameSet(lightTypeNames()));
  EXPECT_EQ(enumAt(schema, "/$defs/sampler/properties/lod_log2"), nameSet(lodLog2Names()));
  std::set<std::string> procedural;
  for (const ProceduralInfo& i : proceduralImages()) procedural.insert(i.name);
  EXPECT_EQ(enumAt(schema, "/$defs/procedural_name"), procedural);
}

// --- procedural images ------------------------------------------------------------------------

TEST(Procedural, RampIsLinearAtTexelCentres) {
  ProceduralParams p;
  p.width = 8;
  p.height = 2;
  const Image u = makeProcedural("ramp", p);
  ASSERT_EQ(u.type(), ComponentType::Float32);
  for (int x = 0; x < 8; ++x) EXPECT_FLOAT_EQ(u.pixelF(x, 1)[0], (float(x) + 0.5f) / 8.0f);
  p.axis = 1;
  p.from = 1.0f;
  p.to = 0.0f;
  const Image v = makeProcedural("ramp", p);
  EXPECT_FLOAT_EQ(v.pixelF(3, 0)[0], 0.75f);
  EXPECT_FLOAT_EQ(v.pixelF(3, 1)[0], 0.25f);
}

TEST(Procedural, CheckerAndTheSlidesBoards) {
  ProceduralParams p;
  p.width = p.height = 8;
  p.squares = 4;
  p.colors = {vec4(1, 0, 0, 1), vec4(0, 0, 1, 1)};
  const Image c = makeProcedural("checker", p);
  EXPECT_EQ(c.pixel8(0, 0)[0], 255);  // texel (0, 0) is the first colour
  EXPECT_EQ(c.pixel8(2, 0)[2], 255);  // the next square (2 texels wide) the second
  EXPECT_EQ(c.pixel8(2, 2)[0], 255);
  ProceduralParams m;
  m.magenta = true;
  const Image s = makeProcedural("slides-checker", m), ref = slidesCheckerboard(true);
  ASSERT_EQ(s.width(), 64);
  EXPECT_TRUE(std::equal(s.data(), s.data() + s.rowBytes() * 64, ref.data()));
}

TEST(Procedural, DimplesAreBowlsBelowTheSurface) {
  ProceduralParams p;
  p.width = 128;
  p.height = 64;
  p.count = 40;
  p.radius = 0.08f;
  p.depth = 0.5f;
  const Image d = makeProcedural("dimples", p);
  float lo = 2, hi = -2;
  size_t flat = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 128; ++x) {
      const float h = d.pixelF(x, y)[0];
      lo = std::min(lo, h);
      hi = std::max(hi, h);
      flat += h == 1.0f;
    }
  EXPECT_EQ(hi, 1.0f);          // the peel between the dimples
  EXPECT_GE(lo, 0.5f);          // no deeper than `depth`
  EXPECT_LT(lo, 0.6f);          // the bowls' centres get close to it
  EXPECT_GT(flat, 128u * 16u);  // and there is peel between them
}

TEST(Procedural, DeterministicAndSeeded) {
  ProceduralParams p;
  p.width = p.height = 32;
  for (const ProceduralInfo& info : proceduralImages()) {
    SCOPED_TRACE(info.name);
    const Image a = makeProcedural(info.name, p), b = makeProcedural(info.name, p);
    ASSERT_EQ(a.rowBytes() * size_t(a.height()), b.rowBytes() * size_t(b.height()));
    EXPECT_TRUE(std::equal(a.data(), a.data() + a.rowBytes() * size_t(a.height()), b.data()));
    EXPECT_EQ(a.type() == ComponentType::Float32, info.heightMap);
    if (std::find(info.params.begin(), info.params.end(), "seed") == info.params.end()) continue;
    ProceduralParams q = p;
    q.seed = 99;
    const Image c = makeProcedural(info.name, q);
    EXPECT_FALSE(std::equal(a.data(), a.data() + a.rowBytes() * size_t(a.height()), c.data())) << "the seed changes it";
  }
}

TEST(Procedural, NoiseTilesOverItsPeriod) {
  for (float x : {0.1f, 1.7f, 2.95f})
    for (float y : {0.3f, 1.2f}) {
      EXPECT_NEAR(periodicNoise(vec2(x, y), ivec2(3, 2), 5), periodicNoise(vec2(x + 3.0f, y + 2.0f), ivec2(3, 2), 5), 1e-5f);
      EXPECT_LE(std::abs(periodicFbm(vec2(x, y), ivec2(3, 2), 4, 0.5f, 5)), 1.0f);
    }
  EXPECT_EQ(periodicNoise(vec2(1, 1), ivec2(4, 4), 1), 0.0f);  // gradient noise is 0 at lattice points
}

TEST(Procedural, BadParametersAreErrors) {
  ProceduralParams p;
  EXPECT_THROW(makeProcedural("nope", p), Error);
  p.width = 0;
  p.height = 5;
  EXPECT_THROW(makeProcedural("checker", p), Error);
}

}  // namespace
}  // namespace texel
