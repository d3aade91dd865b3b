// loadGltf (geometry/gltf.hpp): .gltf + .bin, .glb, data: URIs, node transforms, materials,
// samplers, KHR_texture_transform, accessor formats, strips and fans, and malformed files.
// Every test writes its own files into a fresh folder under the system's temp folder.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "texel/error.hpp"
#include "texel/geometry/gltf.hpp"
#include "texel/image/io.hpp"

using namespace texel;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr int kUByte = 5121, kUShort = 5123, kUInt = 5125, kFloat = 5126;

class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("texel_gltf_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) +
                                         "_" + (info ? info->name() : "x"));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

void writeBytes(const std::string& path, const void* data, size_t size) {
  std::ofstream out(path, std::ios::binary);
  out.write(static_cast<const char*>(data), std::streamsize(size));
  ASSERT_TRUE(out.good()) << path;
}

void writeText(const std::string& path, const std::string& text) { writeBytes(path, text.data(), text.size()); }

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t b0 = bytes[i], b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0, b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[v & 63] : '=';
  }
  return out;
}

// A 2x2 RGB PNG: red, green / blue, white (row 0 = top).
std::vector<uint8_t> smallPng() {
  Image img(2, 2, 3);
  const uint8_t px[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) std::memcpy(img.pixel8(x, y), px[y * 2 + x], 3);
  const std::vector<unsigned char> png = encodePng(img);
  return std::vector<uint8_t>(png.begin(), png.end());
}

// Builds a glTF document and its one binary buffer.
class Gltf {
 public:
  json j;
  std::vector<uint8_t> bin;

  Gltf() { j["asset"] = {{"version", "2.0"}}; }

  int view(const void* data, size_t size, size_t stride = 0) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", size}};
    if (stride != 0) v["byteStride"] = stride;
    const auto* p = static_cast<const uint8_t*>(data);
    bin.insert(bin.end(), p, p + size);
    return push("bufferViews", v);
  }
  int accessor(int bufferView, int componentType, size_t count, const std::string& type, bool normalized = false,
               size_t byteOffset = 0) {
    json a = {{"bufferView", bufferView}, {"componentType", componentType}, {"count", count}, {"type", type}};
    if (normalized) a["normalized"] = true;
    if (byteOffset != 0) a["byteOffset"] = byteOffset;
    return push("accessors", a);
  }
  template <typename T>
  int data(const std::vector<T>& values, int componentType, const std::string& type, bool normalized = false) {
    const size_t comps = type == "SCALAR" ? 1 : size_t(type[3] - '0');
    return accessor(view(values.data(), values.size() * sizeof(T)), componentType, values.size() / comps, type,
                    normalized);
  }
  int floats(const std::vector<float>& values, const std::string& type) { return data(values, kFloat, type); }
  int push(const std::string& key, const json& value) {
    j[key].push_back(value);
    return int(j[key].size()) - 1;
  }
  int mesh(std::initializer_list<json> primitives) {
    json list = json::array();
    for (const json& p : primitives) list.push_back(p);
    return push("meshes", {{"primitives", list}});
  }
  int node(const json& n) { return push("nodes", n); }
  void scene(const std::vector<int>& nodes) {
    j["scenes"] = json::array({{{"nodes", nodes}}});
    j["scene"] = 0;
  }

  // A unit quad in z = 0, counter-clockwise from +z; glTF UVs (v = 0 at the image's top):
  // uv = (x, 1 - y). Normals +z unless told otherwise.
  json quad(bool normals = true, int material = -1) {
    json prim = {{"attributes",
                  {{"POSITION", floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3")},
                   {"TEXCOORD_0", floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2")}}},
                 {"indices", data(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, kUShort, "SCALAR")}};
    if (normals) prim["attributes"]["NORMAL"] = floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    if (material >= 0) prim["material"] = material;
    return prim;
  }
  // A scene of one node holding one mesh of the given primitives.
  void single(std::initializer_list<json> primitives, json nodeExtra = json::object()) {
    nodeExtra["mesh"] = mesh(primitives);
    scene({node(nodeExtra)});
  }

  // .gltf beside a .bin
  std::string writeGltf(const TempDir& dir, const std::string& name = "model") {
    j["buffers"] = json::array({{{"uri", name + ".bin"}, {"byteLength", bin.size()}}});
    writeBytes(dir.file(name + ".bin"), bin.data(), bin.size());
    writeText(dir.file(name + ".gltf"), j.dump(1));
    return dir.file(name + ".gltf");
  }
  // .gltf with the buffer as a data: URI
  std::string writeEmbedded(const TempDir& dir, const std::string& name = "embedded") {
    j["buffers"] =
        json::array({{{"uri", "data:application/octet-stream;base64," + base64(bin)}, {"byteLength", bin.size()}}});
    writeText(dir.file(name + ".gltf"), j.dump());
    return dir.file(name + ".gltf");
  }
  std::vector<uint8_t> glb() {
    while (bin.size() % 4 != 0) bin.push_back(0);
    j["buffers"] = json::array({{{"byteLength", bin.size()}}});
    std::string text = j.dump();
    while (text.size() % 4 != 0) text += ' ';
    std::vector<uint8_t> out;
    auto u32 = [&](uint32_t v) {
      for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
    };
    for (char c : {'g', 'l', 'T', 'F'}) out.push_back(uint8_t(c));  // (insert of a list: GCC 12's false -Wstringop-overflow)
    u32(2);
    u32(uint32_t(12 + 8 + text.size() + 8 + bin.size()));
    u32(uint32_t(text.size()));
    u32(0x4E4F534A);
    out.insert(out.end(), text.begin(), text.end());
    u32(uint32_t(bin.size()));
    u32(0x004E4942);
    out.insert(out.end(), bin.begin(), bin.end());
    return out;
  }
  std::string writeGlb(const TempDir& dir, const std::string& name = "model") {
    const std::vector<uint8_t> bytes = glb();
    writeBytes(dir.file(name + ".glb"), bytes.data(), bytes.size());
    return dir.file(name + ".glb");
  }

  // A material with a base-colour texture of an image at `uri`, sampler `sampler` (-1: none).
  int texturedMaterial(const json& image, int sampler = -1, const json& textureInfoExtra = json::object()) {
    const int img = push("images", image);
    json tex = {{"source", img}};
    if (sampler >= 0) tex["sampler"] = sampler;
    json info = textureInfoExtra;
    info["index"] = push("textures", tex);
    return push("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", info}}}});
  }
};

std::string errorOf(const std::string& path) {
  try {
    loadGltf(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "'" << (haystack) << "' lacks '" << (needle) << "'"

void expectVec(vec3 a, vec3 b, float tol = 1e-6f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// The face normal of triangle t (from its winding).
vec3 faceNormal(const Mesh& m, size_t t) {
  const vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]], c = m.positions[m.indices[3 * t + 2]];
  return normalize(cross(b - a, c - a));
}

void expectQuad(const Mesh& m) {
  ASSERT_EQ(m.positions.size(), 4u);
  expectVec(m.positions[0], vec3(0, 0, 0), 0);
  expectVec(m.positions[2], vec3(1, 1, 0), 0);
  ASSERT_EQ(m.texcoords.size(), 4u);
  EXPECT_EQ(m.texcoords[0], vec2(0, 1));
  EXPECT_EQ(m.texcoords[1], vec2(1, 1));
  EXPECT_EQ(m.texcoords[3], vec2(0, 0));
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  ASSERT_EQ(m.normals.size(), 4u);
  for (const vec3& n : m.normals) EXPECT_EQ(n, vec3(0, 0, 1));
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(m.parts[0].firstIndex, 0u);
  EXPECT_EQ(m.parts[0].indexCount, 6u);
}

}  // namespace

TEST(Gltf, QuadWithSeparateBinAndImageFile) {
  TempDir dir;
  Gltf g;
  const int mat = g.texturedMaterial({{"uri", "tex%20one.png"}});
  g.j["materials"][0]["name"] = "paint";
  g.j["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {0.5, 0.25, 1.0, 0.75};
  g.j["materials"][0]["doubleSided"] = true;
  g.single({g.quad(true, mat)});
  const std::vector<uint8_t> png = smallPng();
  writeBytes(dir.file("tex one.png"), png.data(), png.size());
  std::string warnings = "stale";
  const Mesh m = loadGltf(g.writeGltf(dir), &warnings);
  EXPECT_EQ(warnings, "");
  expectQuad(m);
  EXPECT_EQ(m.parts[0].material, 0);
  ASSERT_EQ(m.materials.size(), 1u);
  const Material& mt = m.materials[0];
  EXPECT_EQ(mt.name, "paint");
  EXPECT_EQ(mt.baseColor, vec4(0.5f, 0.25f, 1.0f, 0.75f));
  EXPECT_TRUE(mt.doubleSided);
  EXPECT_EQ(mt.imageOrigin, ImageOrigin::TopLeft);
  EXPECT_EQ(fs::path(mt.baseColorTexture.path), fs::path(dir.file("tex one.png")));
  EXPECT_EQ(mt.baseColorTexture.image, nullptr);
  EXPECT_FALSE(mt.baseColorTexture.sampler.has_value());  // the texture names none
  EXPECT_TRUE(mt.baseColorTexture.transform.isIdentity());
  EXPECT_FALSE(mt.normalTexture.present());
  EXPECT_TRUE(m.tangents.empty());  // no normal texture, no TANGENT
}

TEST(Gltf, GlbWithEmbeddedPng) {
  TempDir dir;
  Gltf g;
  const std::vector<uint8_t> png = smallPng();
  const int imageView = g.view(png.data(), png.size());
  const int mat = g.texturedMaterial({{"bufferView", imageView}, {"mimeType", "image/png"}, {"name", "checker"}});
  g.single({g.quad(true, mat)});
  const Mesh m = loadGltf(g.writeGlb(dir));
  expectQuad(m);
  const MaterialTexture& t = m.materials.at(0).baseColorTexture;
  EXPECT_TRUE(t.path.empty());
  ASSERT_NE(t.image, nullptr);
  ASSERT_EQ(t.image->width(), 2);
  ASSERT_EQ(t.image->height(), 2);
  ASSERT_EQ(t.image->channels(), 3);
  EXPECT_EQ(t.image->pixel8(0, 0)[0], 255);  // row 0 = the image's top: red, as stored
  EXPECT_EQ(t.image->pixel8(0, 1)[2], 255);  // bottom-left blue
  EXPECT_EQ(m.materials[0].imageOrigin, ImageOrigin::TopLeft);
}

TEST(Gltf, DataUriBufferAndImage) {
  TempDir dir;
  Gltf g;
  const int mat = g.texturedMaterial({{"uri", "data:image/png;base64," + base64(smallPng())}});
  g.single({g.quad(true, mat)});
  const Mesh m = loadGltf(g.writeEmbedded(dir));
  expectQuad(m);
  ASSERT_NE(m.materials.at(0).baseColorTexture.image, nullptr);
  EXPECT_EQ(m.materials[0].baseColorTexture.image->pixel8(1, 0)[1], 255);  // top-right green
}

TEST(Gltf, SameEmbeddedImageIsDecodedOnce) {
  TempDir dir;
  Gltf g;
  const std::vector<uint8_t> png = smallPng();
  const int img = g.push("images", {{"bufferView", g.view(png.data(), png.size())}, {"mimeType", "image/png"}});
  const int tex = g.push("textures", {{"source", img}});
  g.push("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", tex}}}}}});
  g.push("materials", {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", tex}}}}}});
  g.single({g.quad(true, 0), g.quad(true, 1)});
  const Mesh m = loadGltf(g.writeGlb(dir));
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[0].baseColorTexture.image, m.materials[1].baseColorTexture.image);
}

TEST(Gltf, NodeTrsTransformsPositionsAndNormals) {
  TempDir dir;
  Gltf g;
  // One triangle in the plane x + y = 1 with normal (1, 1, 0) / sqrt 2.
  const float r = float(1.0 / std::sqrt(2.0));
  json prim = {{"attributes",
                {{"POSITION", g.floats({1, 0, 0, 0, 1, 0, 1, 0, 1}, "VEC3")},
                 {"NORMAL", g.floats({r, r, 0, r, r, 0, r, r, 0}, "VEC3")}}}};
  const int meshIndex = g.mesh({prim});
  // child: scale (2, 1, 1); parent: translation (1, 2, 3) and a quarter turn about +z.
  const double h = std::sqrt(0.5);
  const int child = g.node({{"mesh", meshIndex}, {"scale", {2, 1, 1}}});
  const int parent = g.node({{"children", json::array({child})}, {"translation", {1, 2, 3}}, {"rotation", {0, 0, h, h}}});
  g.scene({parent});
  const Mesh m = loadGltf(g.writeGltf(dir));
  ASSERT_EQ(m.positions.size(), 3u);
  // world = T R S: (x, y, z) -> (2x, y, z) -> (-y, 2x, z) -> (1 - y, 2 + 2x, 3 + z)
  expectVec(m.positions[0], vec3(1, 4, 3));
  expectVec(m.positions[1], vec3(0, 2, 3));
  expectVec(m.positions[2], vec3(1, 4, 4));
  // normals by the inverse transpose: S^-1 (1, 1, 0) = (0.5, 1, 0) -> R: (-1, 0.5, 0), unit.
  const vec3 n = normalize(vec3(-1.0f, 0.5f, 0.0f));
  for (const vec3& v : m.normals) expectVec(v, n);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(Gltf, NodeMatrixTransformsPositionsAndNormals) {
  TempDir dir;
  Gltf g;
  // Column-major: x -> +y, y -> -x, z -> 3z, translation (5, 6, 7).
  g.single({g.quad()}, {{"matrix", {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 3, 0, 5, 6, 7, 1}}});
  const Mesh m = loadGltf(g.writeGltf(dir));
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[0], vec3(5, 6, 7));
  EXPECT_EQ(m.positions[1], vec3(5, 7, 7));  // (1, 0, 0)
  EXPECT_EQ(m.positions[2], vec3(4, 7, 7));  // (1, 1, 0)
  EXPECT_EQ(m.positions[3], vec3(4, 6, 7));  // (0, 1, 0)
  for (const vec3& n : m.normals) expectVec(n, vec3(0, 0, 1));
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));  // a rotation keeps the winding
  for (size_t t = 0; t < 2; ++t) expectVec(faceNormal(m, t), vec3(0, 0, 1));
}

TEST(Gltf, MirroredNodeFlipsWinding) {
  TempDir dir;
  Gltf g;
  json prim = g.quad();
  prim["attributes"]["TANGENT"] = g.floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
  g.single({prim}, {{"scale", {-1, 1, 1}}});
  const Mesh m = loadGltf(g.writeGltf(dir));
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[1], vec3(-1, 0, 0));
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 2, 1, 0, 3, 2}));
  for (size_t t = 0; t < 2; ++t) {
    expectVec(faceNormal(m, t), vec3(0, 0, 1));  // still counter-clockwise towards its normal
    EXPECT_GT(dot(faceNormal(m, t), m.normals[m.indices[3 * t]]), 0.99f);
  }
  for (const vec3& n : m.normals) expectVec(n, vec3(0, 0, 1));
  // Tangent xyz by the matrix; B = w cross(N, T) stays the world's dP/dv: v = 1 - y there, so
  // dP/dv = -y, and cross(+z, -x) = -y: w = +1.
  ASSERT_EQ(m.tangents.size(), 4u);
  for (const vec4& t : m.tangents) {
    expectVec(vec3(t), vec3(-1, 0, 0));
    EXPECT_EQ(t.w, 1.0f);
  }
}

TEST(Gltf, FileTangentsFollowTexelsConventionAndMatchGeneratedOnes) {
  TempDir dir;
  Gltf g;
  // As Blender writes this quad: T = +x, w = +1 (glTF's bitangent up the image, +y).
  json given = g.quad();
  given["attributes"]["TANGENT"] = g.floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
  const int img = g.push("images", {{"uri", "data:image/png;base64," + base64(smallPng())}});
  const int tex = g.push("textures", {{"source", img}});
  g.push("materials", {{"normalTexture", {{"index", tex}, {"scale", 0.5}}}});
  given["material"] = 0;
  json generated = g.quad(true, 0);  // no TANGENT: computed
  g.single({given, generated});
  const Mesh m = loadGltf(g.writeEmbedded(dir));
  ASSERT_EQ(m.tangents.size(), 8u);
  EXPECT_FLOAT_EQ(m.materials.at(0).normalScale, 0.5f);
  EXPECT_TRUE(m.materials[0].normalTexture.present());
  for (const vec4& t : m.tangents) {
    expectVec(vec3(t), vec3(1, 0, 0));
    EXPECT_EQ(t.w, -1.0f);  // B = -cross(N, T) = -y = dP/dv with v = 1 - y
  }
}

TEST(Gltf, TwoPrimitivesTwoMaterials) {
  TempDir dir;
  Gltf g;
  g.push("materials", {{"name", "first"}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}}}});
  g.push("materials", {{"name", "second"}});
  json tri = {{"attributes", {{"POSITION", g.floats({0, 0, 1, 1, 0, 1, 0, 1, 1}, "VEC3")}}}, {"material", 0}};
  g.single({g.quad(true, 1), tri});
  const Mesh m = loadGltf(g.writeGltf(dir));
  ASSERT_EQ(m.materials.size(), 2u);
  EXPECT_EQ(m.materials[0].name, "first");
  EXPECT_EQ(m.materials[0].baseColor, vec4(1, 0, 0, 1));
  EXPECT_EQ(m.materials[1].name, "second");
  EXPECT_EQ(m.materials[1].baseColor, vec4(1, 1, 1, 1));
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.parts[0].firstIndex, 0u);
  EXPECT_EQ(m.parts[0].indexCount, 6u);
  EXPECT_EQ(m.parts[0].material, 1);
  EXPECT_EQ(m.parts[1].firstIndex, 6u);
  EXPECT_EQ(m.parts[1].indexCount, 3u);
  EXPECT_EQ(m.parts[1].material, 0);
  ASSERT_EQ(m.positions.size(), 7u);
  EXPECT_EQ(std::vector<uint32_t>(m.indices.begin() + 6, m.indices.end()), (std::vector<uint32_t>{4, 5, 6}));
  EXPECT_EQ(m.positions[5], vec3(1, 0, 1));
  // The triangle had no normals (computed: +z) and no UVs (zeros beside the quad's).
  for (size_t i = 4; i < 7; ++i) expectVec(m.normals[i], vec3(0, 0, 1));
  ASSERT_EQ(m.texcoords.size(), 7u);
  EXPECT_EQ(m.texcoords[6], vec2(0, 0));
}

TEST(Gltf, SamplerEnumsMapped) {
  TempDir dir;
  Gltf g;
  const int minFilters[] = {9728, 9729, 9984, 9985, 9986, 9987};
  const MinFilter expectedMin[] = {MinFilter::Nearest, MinFilter::Linear, MinFilter::NearestMipmapNearest,
                                   MinFilter::LinearMipmapNearest, MinFilter::NearestMipmapLinear,
                                   MinFilter::LinearMipmapLinear};
  const std::string uri = "data:image/png;base64," + base64(smallPng());
  for (int i = 0; i < 6; ++i) {
    const int s = g.push("samplers", {{"minFilter", minFilters[i]}, {"magFilter", i % 2 ? 9729 : 9728},
                                      {"wrapS", 33071}, {"wrapT", i % 2 ? 33648 : 10497}});
    g.texturedMaterial({{"uri", uri}}, s);
  }
  g.texturedMaterial({{"uri", uri}}, g.push("samplers", json::object()));  // every field absent
  g.single({g.quad(true, 0)});
  const Mesh m = loadGltf(g.writeEmbedded(dir));
  ASSERT_EQ(m.materials.size(), 7u);
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(m.materials[size_t(i)].baseColorTexture.sampler.has_value());
    const SamplerState& s = *m.materials[size_t(i)].baseColorTexture.sampler;
    EXPECT_EQ(s.minFilter, expectedMin[i]) << i;
    EXPECT_EQ(s.magFilter, i % 2 ? MagFilter::Linear : MagFilter::Nearest) << i;
    EXPECT_EQ(s.wrapS, Wrap::ClampToEdge) << i;
    EXPECT_EQ(s.wrapT, i % 2 ? Wrap::MirroredRepeat : Wrap::Repeat) << i;
  }
  ASSERT_TRUE(m.materials[6].baseColorTexture.sampler.has_value());
  const SamplerState& d = *m.materials[6].baseColorTexture.sampler;
  EXPECT_EQ(d.minFilter, MinFilter::LinearMipmapLinear);
  EXPECT_EQ(d.magFilter, MagFilter::Linear);
  EXPECT_EQ(d.wrapS, Wrap::Repeat);
  EXPECT_EQ(d.wrapT, Wrap::Repeat);
}

TEST(Gltf, KhrTextureTransformRead) {
  TempDir dir;
  Gltf g;
  const std::string uri = "data:image/png;base64," + base64(smallPng());
  g.j["extensionsUsed"] = json::array({"KHR_texture_transform"});
  g.texturedMaterial({{"uri", uri}}, -1,
                     {{"extensions",
                       {{"KHR_texture_transform", {{"offset", {0.5, 0.25}}, {"rotation", 1.5}, {"scale", {2, 3}}}}}}});
  g.texturedMaterial({{"uri", uri}}, -1,
                     {{"texCoord", 0}, {"extensions", {{"KHR_texture_transform", {{"texCoord", 1}}}}}});
  g.single({g.quad(true, 0)});
  std::string warnings;
  const Mesh m = loadGltf(g.writeEmbedded(dir), &warnings);
  const TextureTransform& t = m.materials.at(0).baseColorTexture.transform;
  EXPECT_EQ(t.offset, vec2(0.5f, 0.25f));
  EXPECT_FLOAT_EQ(t.rotation, 1.5f);
  EXPECT_EQ(t.scale, vec2(2, 3));
  EXPECT_EQ(m.materials[0].baseColorTexture.texCoord, 0);
  EXPECT_TRUE(m.materials.at(1).baseColorTexture.transform.isIdentity());
  EXPECT_EQ(m.materials[1].baseColorTexture.texCoord, 1);
  EXPECT_CONTAINS(warnings, "TEXCOORD_1");
}

TEST(Gltf, NormalizedIntegerTexcoordsAndByteStride) {
  TempDir dir;
  Gltf g;
  // Interleaved: position (3 floats) + pad (4 bytes) per vertex, stride 16.
  std::vector<float> interleaved = {0, 0, 0, -1, 1, 0, 0, -1, 1, 1, 0, -1, 0, 1, 0, -1};
  const int v = g.view(interleaved.data(), interleaved.size() * 4, 16);
  const int pos = g.accessor(v, kFloat, 4, "VEC3");
  const int uvShort = g.data(std::vector<uint16_t>{0, 65535, 65535, 65535, 65535, 0, 32768, 0}, kUShort, "VEC2", true);
  const int uvByte = g.data(std::vector<uint8_t>{0, 255, 255, 255, 255, 0, 51, 0}, kUByte, "VEC2", true);
  const int idx = g.data(std::vector<uint8_t>{0, 1, 2, 0, 2, 3}, kUByte, "SCALAR");
  const int idx32 = g.data(std::vector<uint32_t>{0, 1, 2, 0, 2, 3}, kUInt, "SCALAR");
  g.single({{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uvShort}}}, {"indices", idx}},
            {{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uvByte}}}, {"indices", idx32}}});
  const Mesh m = loadGltf(g.writeGltf(dir));
  ASSERT_EQ(m.positions.size(), 8u);
  EXPECT_EQ(m.positions[2], vec3(1, 1, 0));
  EXPECT_EQ(m.positions[7], vec3(0, 1, 0));
  EXPECT_EQ(m.texcoords[0], vec2(0, 1));
  EXPECT_EQ(m.texcoords[2], vec2(1, 0));
  EXPECT_FLOAT_EQ(m.texcoords[3].x, 32768.0f / 65535.0f);
  EXPECT_EQ(m.texcoords[5], vec2(1, 1));
  EXPECT_FLOAT_EQ(m.texcoords[7].x, 0.2f);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7}));
  for (const vec3& n : m.normals) expectVec(n, vec3(0, 0, 1));  // computed
}

TEST(Gltf, StripsAndFansBecomeTriangles) {
  TempDir dir;
  Gltf g;
  // A strip over x = 0..2 (two quads, zig-zag order) and a fan around the origin.
  const int strip = g.floats({0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0, 2, 1, 0}, "VEC3");
  json stripPrim = {{"attributes", {{"POSITION", strip}}}, {"mode", 5}};
  // The fan again with a repeated index (a degenerate triangle, dropped).
  const int fan = g.floats({0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1, -1, 1, 1}, "VEC3");
  const int fanIdx = g.data(std::vector<uint16_t>{0, 1, 2, 2, 3, 4}, kUShort, "SCALAR");
  json fanPrim = {{"attributes", {{"POSITION", fan}}}, {"mode", 6}, {"indices", fanIdx}};
  g.single({stripPrim, fanPrim});
  const Mesh m = loadGltf(g.writeGltf(dir));
  ASSERT_EQ(m.parts.size(), 2u);
  // Strip, glTF's rule {v_i, v_i+(1+i%2), v_i+(2-i%2)}: (0,1,2), (1,3,2), (2,3,4), (3,5,4).
  const std::vector<uint32_t> stripIdx(m.indices.begin(), m.indices.begin() + m.parts[0].indexCount);
  EXPECT_EQ(stripIdx, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4}));
  // Fan: {v_i+1, v_i+2, v_0}: (1,2,0), (2,2,0) dropped, (2,3,0), (3,4,0); offset by the strip's 6.
  const std::vector<uint32_t> fanIdx2(m.indices.begin() + m.parts[1].firstIndex, m.indices.end());
  EXPECT_EQ(fanIdx2, (std::vector<uint32_t>{7, 8, 6, 8, 9, 6, 9, 10, 6}));
  // Every strip triangle has the same (here clockwise-from-+z) orientation as its first one.
  const vec3 first = faceNormal(m, 0);
  for (size_t t = 0; t < 4; ++t) expectVec(faceNormal(m, t), first);
  for (size_t t = 4; t < 7; ++t) expectVec(faceNormal(m, t), vec3(0, 0, 1));
}

TEST(Gltf, NoSceneMeansEveryRootNode) {
  TempDir dir;
  Gltf g;
  const int meshIndex = g.mesh({g.quad()});
  const int child = g.node({{"mesh", meshIndex}, {"translation", {0, 0, 1}}});
  g.node({{"mesh", meshIndex}, {"children", json::array({child})}});          // root, z = 0 and its child at z = 1
  g.node({{"mesh", meshIndex}, {"translation", {10, 0, 0}}});   // root
  const Mesh m = loadGltf(g.writeGltf(dir));
  ASSERT_EQ(m.parts.size(), 3u);
  EXPECT_EQ(m.positions[0], vec3(0, 0, 0));   // node 1 first (node 0 is a child)
  EXPECT_EQ(m.positions[4], vec3(0, 0, 1));   // its child
  EXPECT_EQ(m.positions[8], vec3(10, 0, 0));  // node 2
}

TEST(Gltf, DefaultSceneChosen) {
  TempDir dir;
  Gltf g;
  const int meshIndex = g.mesh({g.quad()});
  const int a = g.node({{"mesh", meshIndex}});
  const int b = g.node({{"mesh", meshIndex}, {"translation", {0, 5, 0}}});
  g.j["scenes"] = json::array({json{{"nodes", json::array({a})}}, json{{"nodes", json::array({b})}}});
  g.j["scene"] = 1;
  const Mesh m = loadGltf(g.writeGltf(dir));
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[0], vec3(0, 5, 0));
}

TEST(Gltf, PointsAndLinesSkippedWithAWarning) {
  TempDir dir;
  Gltf g;
  json lines = {{"attributes", {{"POSITION", g.floats({0, 0, 0, 1, 0, 0}, "VEC3")}}}, {"mode", 1}};
  json points = {{"attributes", {{"POSITION", g.floats({0, 0, 0}, "VEC3")}}}, {"mode", 0}};
  g.single({lines, g.quad(), points});
  std::string warnings;
  const Mesh m = loadGltf(g.writeGltf(dir), &warnings);
  EXPECT_EQ(m.parts.size(), 1u);
  EXPECT_CONTAINS(warnings, "LINES skipped");
  EXPECT_CONTAINS(warnings, "POINTS skipped");
  EXPECT_CONTAINS(warnings, "primitive 0");

  Gltf onlyLines;
  onlyLines.single({{{"attributes", {{"POSITION", onlyLines.floats({0, 0, 0, 1, 0, 0}, "VEC3")}}}, {"mode", 1}}});
  const std::string path = onlyLines.writeGltf(dir, "lines");
  const std::string err = errorOf(path);
  EXPECT_CONTAINS(err, path);
  EXPECT_CONTAINS(err, "no triangles");
}

TEST(Gltf, NaNPositionsAreKept) {
  TempDir dir;
  Gltf g;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  json prim = {{"attributes", {{"POSITION", g.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0}, "VEC3")}}},
               {"indices", g.data(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, kUShort, "SCALAR")}};
  g.single({prim});
  // Patch a NaN into the last vertex's x (JSON cannot hold one; the buffer can).
  std::memcpy(g.bin.data() + 9 * sizeof(float), &nan, sizeof nan);
  const Mesh m = loadGltf(g.writeGltf(dir));
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_TRUE(std::isnan(m.positions[3].x));
  ASSERT_EQ(m.normals.size(), 4u);
  expectVec(m.normals[1], vec3(0, 0, 1));
  for (const vec3& n : m.normals) EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
}

TEST(Gltf, SparseAccessorOverridesValues) {
  TempDir dir;
  Gltf g;
  json prim = g.quad();
  const int base = prim["attributes"]["POSITION"];
  const int sparseIdx = g.view(std::vector<uint8_t>{2, 0, 0, 0}.data(), 1);
  const std::vector<float> value = {5, 5, 5};
  const int sparseVal = g.view(value.data(), 12);
  g.j["accessors"][size_t(base)]["sparse"] = {
      {"count", 1},
      {"indices", {{"bufferView", sparseIdx}, {"componentType", kUByte}}},
      {"values", {{"bufferView", sparseVal}}}};
  g.single({prim});
  const Mesh m = loadGltf(g.writeGltf(dir));
  EXPECT_EQ(m.positions[2], vec3(5, 5, 5));
  EXPECT_EQ(m.positions[1], vec3(1, 0, 0));
}

// --- malformed files: a texel::Error naming the file and the reason -----------------------

TEST(GltfErrors, IndexPastTheVertexCount) {
  TempDir dir;
  Gltf g;
  json prim = g.quad();
  prim["indices"] = g.data(std::vector<uint16_t>{0, 1, 2, 0, 2, 7}, kUShort, "SCALAR");
  g.single({prim});
  const std::string path = g.writeGltf(dir);
  const std::string err = errorOf(path);
  EXPECT_CONTAINS(err, path);
  EXPECT_CONTAINS(err, "index 7");
  EXPECT_CONTAINS(err, "past the last of 4 vertices");
}

TEST(GltfErrors, TruncatedGlb) {
  TempDir dir;
  Gltf g;
  g.single({g.quad()});
  std::vector<uint8_t> bytes = g.glb();
  for (size_t keep : {bytes.size() - 10, size_t(40), size_t(8)}) {
    const std::string path = dir.file("cut" + std::to_string(keep) + ".glb");
    writeBytes(path, bytes.data(), keep);
    const std::string err = errorOf(path);
    EXPECT_CONTAINS(err, path);
    EXPECT_CONTAINS(err, "truncated");
  }
  // A header whose chunk claims more than the file's length.
  bytes[12] = 0xff;
  bytes[13] = 0xff;
  const std::string path = dir.file("chunk.glb");
  writeBytes(path, bytes.data(), bytes.size());
  EXPECT_CONTAINS(errorOf(path), "truncated");
  // Not a glb at all.
  writeText(dir.file("text.glb"), "{\"asset\":{\"version\":\"2.0\"}}");
  EXPECT_CONTAINS(errorOf(dir.file("text.glb")), "not a glTF binary");
}

TEST(GltfErrors, AccessorPastTheEndOfItsBufferView) {
  TempDir dir;
  Gltf g;
  json prim = g.quad();
  g.j["accessors"][size_t(int(prim["attributes"]["POSITION"]))]["count"] = 40;
  g.single({prim});
  const std::string path = g.writeGltf(dir);
  const std::string err = errorOf(path);
  EXPECT_CONTAINS(err, path);
  EXPECT_CONTAINS(err, "reads past the end of bufferView");
}

TEST(GltfErrors, AccessorOffsetPastTheEnd) {
  TempDir dir;
  Gltf g;
  json prim = g.quad();
  g.j["accessors"][size_t(int(prim["attributes"]["TEXCOORD_0"]))]["byteOffset"] = 4;
  g.single({prim});
  const std::string err = errorOf(g.writeGltf(dir));
  EXPECT_CONTAINS(err, "accessor");
  EXPECT_CONTAINS(err, "reads past the end");
}

TEST(GltfErrors, BufferViewPastTheEndOfItsBuffer) {
  TempDir dir;
  Gltf g;
  json prim = g.quad();
  g.single({prim});
  g.j["bufferViews"][0]["byteLength"] = 4096;
  const std::string path = g.writeGlb(dir);
  const std::string err = errorOf(path);
  EXPECT_CONTAINS(err, path);
  EXPECT_CONTAINS(err, "past the end of buffer 0");
}

TEST(GltfErrors, MissingImageFileNamed) {
  TempDir dir;
  Gltf g;
  const int mat = g.texturedMaterial({{"uri", "textures/nothere.png"}});
  g.single({g.quad(true, mat)});
  const std::string path = g.writeGltf(dir);
  const std::string err = errorOf(path);
  EXPECT_CONTAINS(err, path);
  EXPECT_CONTAINS(err, (fs::path(dir.file("textures")) / "nothere.png").string());
}

TEST(GltfErrors, UndecodableEmbeddedImage) {
  TempDir dir;
  Gltf g;
  const std::vector<uint8_t> junk = {1, 2, 3, 4, 5, 6, 7, 8};
  const int mat = g.texturedMaterial({{"bufferView", g.view(junk.data(), junk.size())}, {"mimeType", "image/png"}});
  g.single({g.quad(true, mat)});
  const std::string path = g.writeGlb(dir);
  const std::string err = errorOf(path);
  EXPECT_CONTAINS(err, path);
  EXPECT_CONTAINS(err, "image 0");
}

TEST(GltfErrors, MalformedJsonAndUnreadableFiles) {
  TempDir dir;
  writeText(dir.file("bad.gltf"), "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [ {");
  std::string err = errorOf(dir.file("bad.gltf"));
  EXPECT_CONTAINS(err, dir.file("bad.gltf"));
  EXPECT_CONTAINS(err, "malformed JSON");

  err = errorOf(dir.file("absent.gltf"));
  EXPECT_CONTAINS(err, dir.file("absent.gltf"));
  EXPECT_CONTAINS(err, "cannot open");

  writeText(dir.file("empty.gltf"), "");
  EXPECT_CONTAINS(errorOf(dir.file("empty.gltf")), "empty");

  // The .bin is missing, then shorter than the buffer says.
  Gltf g;
  g.single({g.quad()});
  const std::string path = g.writeGltf(dir, "nobin");
  fs::remove(dir.file("nobin.bin"));
  err = errorOf(path);
  EXPECT_CONTAINS(err, path);
  EXPECT_CONTAINS(err, "nobin.bin");
  writeBytes(dir.file("nobin.bin"), g.bin.data(), g.bin.size() / 2);
  err = errorOf(path);
  EXPECT_CONTAINS(err, path);
  EXPECT_CONTAINS(err, "nobin.bin");

  // A data: URI buffer shorter than its byteLength: the message names it, cut short.
  Gltf e;
  e.single({e.quad()});
  e.bin.resize(e.bin.size() + 3000, 7);
  const std::string embedded = e.writeEmbedded(dir);
  std::string text;
  {
    std::ifstream in(embedded);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const size_t at = text.find("\"byteLength\":", text.find("\"buffers\":"));
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 13, "1");  // a longer byteLength than the data holds
  writeText(embedded, text);
  err = errorOf(embedded);
  EXPECT_CONTAINS(err, embedded);
  EXPECT_CONTAINS(err, "base64,");
  EXPECT_LT(err.size(), embedded.size() + 400);
}

TEST(GltfErrors, BadReferencesAndCycles) {
  TempDir dir;
  {
    Gltf g;
    g.single({g.quad(true, 3)});  // no such material
    const std::string err = errorOf(g.writeGltf(dir, "mat"));
    EXPECT_CONTAINS(err, "material 3");
  }
  {
    Gltf g;
    const int meshIndex = g.mesh({g.quad()});
    g.node({{"mesh", meshIndex}, {"children", json::array({1})}});
    g.node({{"children", json::array({0})}});
    g.scene({0});
    const std::string err = errorOf(g.writeGltf(dir, "cycle"));
    EXPECT_CONTAINS(err, "cycle");
  }
  {
    Gltf g;
    g.single({g.quad()});
    g.j["nodes"][0]["children"] = json::array({9});
    EXPECT_CONTAINS(errorOf(g.writeGltf(dir, "child")), "node 9");
  }
  {
    Gltf g;
    json prim = g.quad();
    prim["attributes"]["NORMAL"] = g.floats({0, 0, 1}, "VEC3");  // 1 normal for 4 positions
    g.single({prim});
    EXPECT_CONTAINS(errorOf(g.writeGltf(dir, "count")), "POSITION has 4");
  }
  {
    Gltf g;
    g.single({g.quad()});
    g.j["extensionsRequired"] = json::array({"KHR_draco_mesh_compression"});
    EXPECT_CONTAINS(errorOf(g.writeGltf(dir, "draco")), "KHR_draco_mesh_compression");
  }
}
