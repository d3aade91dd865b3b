// OBJ + MTL import: index forms, triangulation, normals, texture orientation, materials,
// and degenerate coordinates — through texel::loadObj / loadModel and the real CLI.
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "texel/error.hpp"
#include "texel/geometry/obj.hpp"
#include "texel/image/io.hpp"
#include "texel/scene/model.hpp"
#include "texel/scene/render.hpp"

namespace texel::clitest {
namespace {

const std::string kHeader =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
    "vt 0.1 0.2\nvt 0.9 0.2\nvt 0.1 0.8\n"
    "vn 0.6 0 0.8\n";

Mesh loadText(const fs::path& dir, const std::string& name, const std::string& text) {
  writeFile(dir / name, text);
  return loadObj((dir / name).string());
}

void expectVec(const vec3& got, const vec3& want, float tol = 1e-5f) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

// The corner positions of triangle t.
std::array<vec3, 3> corners(const Mesh& m, size_t t) {
  return {m.positions[m.indices[3 * t]], m.positions[m.indices[3 * t + 1]], m.positions[m.indices[3 * t + 2]]};
}

// The triangle's vertex k must be OBJ vertex k (0, 1 or 2 of kHeader).
void expectCornersAreTheObjVertices(const Mesh& m) {
  ASSERT_EQ(m.triangleCount(), 1u);
  const auto c = corners(m, 0);
  expectVec(c[0], vec3(0, 0, 0));
  expectVec(c[1], vec3(1, 0, 0));
  expectVec(c[2], vec3(0, 1, 0));
}

void expectTexcoords(const Mesh& m) {
  ASSERT_EQ(m.texcoords.size(), m.positions.size());
  const vec2 want[3] = {{0.1f, 0.2f}, {0.9f, 0.2f}, {0.1f, 0.8f}};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(m.texcoords[m.indices[size_t(k)]].x, want[k].x, 1e-6f);
    EXPECT_NEAR(m.texcoords[m.indices[size_t(k)]].y, want[k].y, 1e-6f);
  }
}

void expectNormals(const Mesh& m, const vec3& n) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (int k = 0; k < 3; ++k) expectVec(m.normals[m.indices[size_t(k)]], n);
}

TEST(ObjImport, PositionsOnly) {
  const Mesh m = loadText(scratchDir(), "a.obj", kHeader + "f 1 2 3\n");
  expectCornersAreTheObjVertices(m);
  EXPECT_TRUE(m.texcoords.empty());
  expectNormals(m, vec3(0, 0, 1));  // computed: CCW in XY seen from +Z
}

TEST(ObjImport, PositionsAndTexcoords) {
  const Mesh m = loadText(scratchDir(), "a.obj", kHeader + "f 1/1 2/2 3/3\n");
  expectCornersAreTheObjVertices(m);
  expectTexcoords(m);
  expectNormals(m, vec3(0, 0, 1));
}

TEST(ObjImport, PositionsAndNormals) {
  const Mesh m = loadText(scratchDir(), "a.obj", kHeader + "f 1//1 2//1 3//1\n");
  expectCornersAreTheObjVertices(m);
  EXPECT_TRUE(m.texcoords.empty());
  expectNormals(m, vec3(0.6f, 0, 0.8f));  // the file's, not a computed one
}

TEST(ObjImport, PositionsTexcoordsAndNormals) {
  const Mesh m = loadText(scratchDir(), "a.obj", kHeader + "f 1/1/1 2/2/1 3/3/1\n");
  expectCornersAreTheObjVertices(m);
  expectTexcoords(m);
  expectNormals(m, vec3(0.6f, 0, 0.8f));
}

TEST(ObjImport, NegativeRelativeIndices) {
  const fs::path dir = scratchDir();
  // Vertices after the header, then the header again: -3..-1 refer to the last three.
  const std::string junk = "v 5 5 5\nv 6 6 6\nv 7 7 7\nvt 0.5 0.5\nvn 1 0 0\n";
  const Mesh a = loadText(dir, "a.obj", junk + kHeader + "f -3/-3/-1 -2/-2/-1 -1/-1/-1\n");
  expectCornersAreTheObjVertices(a);
  expectTexcoords(a);
  expectNormals(a, vec3(0.6f, 0, 0.8f));
  const Mesh b = loadText(dir, "b.obj", junk + kHeader + "f -3 -2 -1\n");
  expectCornersAreTheObjVertices(b);
  const Mesh c = loadText(dir, "c.obj", junk + kHeader + "f -3//-1 -2//-1 -1//-1\n");
  expectCornersAreTheObjVertices(c);
  expectNormals(c, vec3(0.6f, 0, 0.8f));
  // Relative to where the face is: "f -3 -2 -1" right after the first three vertices.
  const Mesh d = loadText(dir, "d.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 9 9 9\n");
  expectCornersAreTheObjVertices(d);
}

float area(const std::array<vec3, 3>& c) { return 0.5f * length(cross(c[1] - c[0], c[2] - c[0])); }

void expectTriangulated(const Mesh& m, size_t triangles, float polygonArea) {
  ASSERT_EQ(m.triangleCount(), triangles);
  float sum = 0;
  for (size_t t = 0; t < m.triangleCount(); ++t) {
    const auto c = corners(m, t);
    sum += area(c);
    // Each triangle keeps the polygon's counter-clockwise winding (faces +Z).
    EXPECT_GT(cross(c[1] - c[0], c[2] - c[0]).z, 0.0f) << "triangle " << t << " is flipped or degenerate";
  }
  EXPECT_NEAR(sum, polygonArea, 1e-4f) << "the triangles must cover the polygon exactly once";
}

TEST(ObjImport, QuadBecomesTwoTriangles) {
  const Mesh m = loadText(scratchDir(), "q.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 1 2 3 4\n");
  expectTriangulated(m, 2, 2.0f);
  EXPECT_EQ(m.vertexCount(), 4u);
}

TEST(ObjImport, PentagonBecomesThreeTriangles) {
  std::ostringstream s;
  for (int i = 0; i < 5; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 5.0;
    s << "v " << std::cos(a) << " " << std::sin(a) << " 0\n";
  }
  s << "vt 0 0\nf 1/1 2/1 3/1 4/1 5/1\n";
  const Mesh m = loadText(scratchDir(), "p.obj", s.str());
  const float pentagon = float(2.5 * std::sin(2.0 * std::numbers::pi / 5.0));  // (n/2) r^2 sin(2pi/n)
  expectTriangulated(m, 3, pentagon);
}

TEST(ObjImport, QuadAndTriangleMixed) {
  const Mesh m = loadText(scratchDir(), "m.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nf 1 2 3 4\nf 2 5 3\n");
  expectTriangulated(m, 3, 1.5f);
}

TEST(ObjImport, ComputedNormalsAreUnitAndFaceTheCcwSide) {
  const fs::path dir = scratchDir();
  // Facing +X: (0,0,0), (0,1,0), (0,0,1) counter-clockwise seen from +X.
  const Mesh x = loadText(dir, "x.obj", "v 0 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
  expectNormals(x, vec3(1, 0, 0));
  // The same triangle wound the other way faces -X.
  const Mesh nx = loadText(dir, "nx.obj", "v 0 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\n");
  expectNormals(nx, vec3(-1, 0, 0));
  // A tilted, scaled triangle: the normal is unit length and on the CCW side.
  const Mesh t = loadText(dir, "t.obj", "v 0 0 0\nv 30 0 0\nv 0 30 30\nf 1 2 3\n");
  ASSERT_EQ(t.normals.size(), t.positions.size());
  for (const vec3& n : t.normals) {
    EXPECT_NEAR(length(n), 1.0f, 1e-5f);
    expectVec(n, normalize(vec3(0, -1, 1)));
  }
  // A closed tetrahedron: every smooth normal is unit length and points outwards.
  const Mesh tet = loadText(dir, "tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const vec3 centre(0.25f);
  ASSERT_EQ(tet.normals.size(), tet.positions.size());
  for (size_t i = 0; i < tet.positions.size(); ++i) {
    EXPECT_NEAR(length(tet.normals[i]), 1.0f, 1e-5f);
    EXPECT_GT(dot(tet.normals[i], tet.positions[i] - centre), 0.0f) << "vertex " << i << " normal points inwards";
  }
}

TEST(ObjImport, FacesWithoutNormalsGetComputedOnesBesideFacesWithNormals) {
  const Mesh m = loadText(scratchDir(), "mix.obj",
                          "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 -1\n"
                          "f 1//1 2//1 3//1\n"  // the file's normals (against the winding, on purpose)
                          "f 1 3 4\n");         // no normals: computed
  ASSERT_EQ(m.triangleCount(), 2u);
  for (int k = 0; k < 3; ++k) expectVec(m.normals[m.indices[size_t(k)]], vec3(0, 0, -1));
  // (0,0,0), (0,1,0), (0,0,1) counter-clockwise seen from +X: the computed normal is +X.
  for (int k = 3; k < 6; ++k) {
    const vec3 n = m.normals[m.indices[size_t(k)]];
    EXPECT_NEAR(length(n), 1.0f, 1e-5f);
    EXPECT_GT(n.x, 0.5f) << "computed normal " << n.x << "," << n.y << "," << n.z;
  }
}

TEST(ObjImport, ErrorsNameTheFile) {
  const fs::path dir = scratchDir();
  const auto expectError = [&](const std::string& name, const std::string& text, const std::string& what) {
    writeFile(dir / name, text);
    const std::string path = (dir / name).string();
    try {
      (void)loadObj(path);
      ADD_FAILURE() << name << ": expected texel::Error (" << what << ")";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
    }
  };
  expectError("past.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "vertex index past the last");
  expectError("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "index 0");
  expectError("vt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n", "texcoord index past the last");
  expectError("vn.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n", "normal index past the last");
  expectError("empty.obj", "", "no faces");
  expectError("points.obj", "v 0 0 0\nv 1 0 0\n", "no faces");
  try {
    (void)loadObj((dir / "nothere.obj").string());
    ADD_FAILURE() << "expected texel::Error for a missing file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "nothere.obj").string()), std::string::npos) << e.what();
  }
}

TEST(ObjImport, CrlfLineEndings) {
  const Mesh m = loadText(scratchDir(), "crlf.obj",
                          "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nvt 0.1 0.2\r\nvt 0.9 0.2\r\n"
                          "vt 0.1 0.8\r\nf 1/1 2/2 3/3\r\n");
  expectCornersAreTheObjVertices(m);
  expectTexcoords(m);
}

TEST(ObjImport, MissingMtlIsAWarningNotAnError) {
  const fs::path dir = scratchDir();
  writeFile(dir / "a.obj", "mtllib nothere.mtl\nusemtl m\n" + kHeader + "f 1 2 3\n");
  std::string warnings;
  const Mesh m = loadObj((dir / "a.obj").string(), &warnings);
  EXPECT_EQ(m.triangleCount(), 1u);
  EXPECT_FALSE(warnings.empty());
}

// --- through the CLI ----------------------------------------------------------------------

const std::vector<std::string> kFillFrame = {"--eye",  "0,0,0.9", "--target",  "0,0,0", "--fov",
                                             "90",     "--near",  "0.1",       "--far", "10",
                                             "--size", "64x64",   "--shading", "unlit", "--quiet"};

Image renderObj(const fs::path& dir, const std::string& obj, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"render", obj, "-o", "out.png"};
  args.insert(args.end(), kFillFrame.begin(), kFillFrame.end());
  args.insert(args.end(), extra.begin(), extra.end());
  const RunResult r = runTexel(dir, args);
  EXPECT_EQ(r.status, 0) << r;
  if (r.status != 0) return Image();
  return loadImage((dir / "out.png").string());
}

std::string rgb(const Image& im, int x, int y) {
  const uint8_t* p = im.pixel8(x, y);
  return std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]);
}

bool isColour(const Image& im, int x, int y, uint32_t c, int tol = 2) {
  const uint8_t* p = im.pixel8(x, y);
  for (int k = 0; k < 3; ++k)
    if (std::abs(int(p[k]) - int((c >> (8 * k)) & 0xff)) > tol) return false;
  return true;
}

TEST(ObjTexture, VtZeroIsTheImagesBottomLeft) {
  const fs::path dir = scratchDir();
  // The picture's top half (rows 0..31 of the file) blue, its bottom half red.
  writeTestPng(dir / "halves.png", 64, 64, [](int, int y) { return y < 32 ? kBlue : kRed; });
  writeFile(dir / "quad.mtl", "newmtl m\nKd 1 1 1\nmap_Kd halves.png\n");
  writeFile(dir / "quad.obj", squareObj(1.0f, "mtllib quad.mtl\nusemtl m\n"));
  const Image im = renderObj(dir, "quad.obj");
  ASSERT_EQ(im.width(), 64);
  for (int x : {2, 32, 61}) {
    EXPECT_TRUE(isColour(im, x, 2, kBlue)) << "top of the output at x=" << x << ": " << rgb(im, x, 2);
    EXPECT_TRUE(isColour(im, x, 61, kRed)) << "bottom of the output at x=" << x << ": " << rgb(im, x, 61);
  }
}

TEST(ObjTexture, TextureFlagUsesTheSameOrientation) {
  const fs::path dir = scratchDir();
  // Quadrants: top-left blue, top-right green, bottom-left red, bottom-right white.
  writeTestPng(dir / "quadrants.png", 64, 64,
               [](int x, int y) { return y < 32 ? (x < 32 ? kBlue : kGreen) : (x < 32 ? kRed : 0xffffffffu); });
  writeFile(dir / "quad.obj", squareObj(1.0f));
  const Image im = renderObj(dir, "quad.obj", {"--texture", "quadrants.png"});
  ASSERT_EQ(im.width(), 64);
  EXPECT_TRUE(isColour(im, 8, 8, kBlue)) << rgb(im, 8, 8);
  EXPECT_TRUE(isColour(im, 56, 8, kGreen)) << rgb(im, 56, 8);
  EXPECT_TRUE(isColour(im, 8, 56, kRed)) << rgb(im, 8, 56);
  EXPECT_TRUE(isColour(im, 56, 56, 0xffffffffu)) << rgb(im, 56, 56);
}

// Two squares side by side, each its own material and map_Kd.
std::string twoMaterialObj(const std::string& mtllib) {
  return "mtllib " + mtllib +
         "\n"
         "v -1 -1 0\nv 0 -1 0\nv 0 1 0\nv -1 1 0\nv 1 -1 0\nv 1 1 0\n"
         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
         "usemtl left\nf 1/1 2/2 3/3 4/4\n"
         "usemtl right\nf 2/1 5/2 6/3 3/4\n";
}

TEST(ObjTexture, TwoMaterialsTwoTexturesTwoParts) {
  const fs::path dir = scratchDir();
  writeTestPng(dir / "red.png", 4, 4, [](int, int) { return kRed; });
  writeTestPng(dir / "green.png", 4, 4, [](int, int) { return kGreen; });
  writeFile(dir / "two.mtl", "newmtl left\nKd 1 1 1\nmap_Kd red.png\n\nnewmtl right\nKd 1 1 1\nmap_Kd green.png\n");
  writeFile(dir / "two.obj", twoMaterialObj("two.mtl"));

  const Mesh m = loadObj((dir / "two.obj").string());
  ASSERT_EQ(m.materials.size(), 2u);
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.triangleCount(), 4u);
  std::set<int> materials;
  for (const Submesh& p : m.parts) {
    EXPECT_EQ(p.indexCount, 6u) << "each square is two triangles";
    ASSERT_GE(p.material, 0);
    materials.insert(p.material);
    const Material& mat = m.materials[size_t(p.material)];
    const fs::path want = dir / (mat.name == "left" ? "red.png" : "green.png");
    EXPECT_EQ(fs::path(mat.baseColorTexture.path).lexically_normal(), want.lexically_normal()) << mat.name;
    // The part's triangles are the square of its material.
    for (uint32_t i = p.firstIndex; i < p.firstIndex + p.indexCount; ++i) {
      const float x = m.positions[m.indices[i]].x;
      if (mat.name == "left")
        EXPECT_LE(x, 0.0f);
      else
        EXPECT_GE(x, 0.0f);
    }
  }
  EXPECT_EQ(materials.size(), 2u);

  const Model model = loadModel((dir / "two.obj").string());
  ASSERT_EQ(model.materialTextures.size(), 2u);
  ASSERT_TRUE(model.materialTextures[0] && model.materialTextures[1]);
  EXPECT_NE(model.materialTextures[0], model.materialTextures[1]);

  const Image im = renderObj(dir, "two.obj");
  ASSERT_EQ(im.width(), 64);
  for (int y : {4, 32, 60}) {
    EXPECT_TRUE(isColour(im, 8, y, kRed)) << rgb(im, 8, y);
    EXPECT_TRUE(isColour(im, 56, y, kGreen)) << rgb(im, 56, y);
  }
}

TEST(ObjTexture, MapKdIsRelativeToTheMtlsFolder) {
  const fs::path dir = scratchDir();
  writeTestPng(dir / "mats/red.png", 4, 4, [](int, int) { return kRed; });
  writeTestPng(dir / "mats/green.png", 4, 4, [](int, int) { return kGreen; });
  writeFile(dir / "mats/two.mtl", "newmtl left\nKd 1 1 1\nmap_Kd red.png\nnewmtl right\nKd 1 1 1\nmap_Kd green.png\n");
  writeFile(dir / "two.obj", twoMaterialObj("mats/two.mtl"));
  const Mesh m = loadObj((dir / "two.obj").string());
  ASSERT_EQ(m.materials.size(), 2u);
  for (const Material& mat : m.materials)
    EXPECT_EQ(fs::path(mat.baseColorTexture.path).lexically_normal(),
              (dir / "mats" / (mat.name == "left" ? "red.png" : "green.png")).lexically_normal());
  const Image im = renderObj(dir, "two.obj");
  if (im.empty()) return;
  EXPECT_TRUE(isColour(im, 8, 32, kRed)) << rgb(im, 8, 32);
  EXPECT_TRUE(isColour(im, 56, 32, kGreen)) << rgb(im, 56, 32);
}

TEST(ObjTexture, ObjInTheWorkingFolderWithARelativePath) {
  const fs::path dir = scratchDir();
  writeTestPng(dir / "green.png", 4, 4, [](int, int) { return kGreen; });
  writeFile(dir / "g.mtl", "newmtl m\nKd 1 1 1\nmap_Kd green.png\n");
  writeFile(dir / "g.obj", squareObj(1.0f, "mtllib g.mtl\nusemtl m\n"));
  const Image im = renderObj(dir, "g.obj");
  ASSERT_EQ(im.width(), 64);
  EXPECT_TRUE(isColour(im, 32, 32, kGreen)) << rgb(im, 32, 32);
}

TEST(ObjTexture, SubfolderObjFindsItsMtlAndTexture) {
  const fs::path dir = scratchDir();
  writeTestPng(dir / "model/green.png", 4, 4, [](int, int) { return kGreen; });
  writeFile(dir / "model/g.mtl", "newmtl m\nKd 1 1 1\nmap_Kd green.png\n");
  writeFile(dir / "model/g.obj", squareObj(1.0f, "mtllib g.mtl\nusemtl m\n"));
  const Image im = renderObj(dir, "model/g.obj");
  ASSERT_EQ(im.width(), 64);
  EXPECT_TRUE(isColour(im, 32, 32, kGreen)) << rgb(im, 32, 32);
}

// --- degenerate coordinates -----------------------------------------------------------------

const std::string kGoodTriangles = "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n";

// A coordinate that is not a finite number ("nan", "inf" spelled out) is an error at its line:
// the reader refuses NaN, so NaN cannot reach a mesh from OBJ text; NanPositionsRenderThroughTheLibrary
// puts real NaNs through the same render path the CLI uses.
TEST(ObjDegenerate, NanCoordinatesAreAnError) {
  const fs::path dir = scratchDir();
  writeFile(dir / "nan.obj", kGoodTriangles +
                                 "v nan nan nan\nv NaN 0 0\nv 0 -nan 1\n"
                                 "f 1 2 4\nf 4 5 6\nf 2 3 6\n");
  const RunResult r = runTexel(dir, {"render", "nan.obj", "-o", "nan.png", "--size", "64x64", "--quiet"});
  EXPECT_EQ(r.status, 2) << r;
  const std::vector<std::string> lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << r;
  EXPECT_NE(lines[0].find("nan.obj:5: v: 'nan' is not a finite number"), std::string::npos) << r;
  EXPECT_FALSE(fs::exists(dir / "nan.png"));
}

TEST(ObjDegenerate, NanPositionsRenderThroughTheLibrary) {
  const fs::path dir = scratchDir();
  // Triangle 1 2 3 finite; triangle 4 5 6 (its own vertices) is made NaN below.
  writeFile(dir / "tri.obj", kGoodTriangles + "v 0 0 1\nv 0.5 0 1\nv 0 0.5 1\nf 4 5 6\n");
  Model model = loadModel((dir / "tri.obj").string());
  ASSERT_EQ(model.mesh.triangleCount(), 2u);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  model.mesh.positions[model.mesh.indices[3]] = vec3(nan, nan, nan);
  model.mesh.positions[model.mesh.indices[4]].y = nan;
  computeNormals(model.mesh);
  const Bounds box = bounds(model.mesh);
  ASSERT_FALSE(box.empty);
  const Camera camera = frameBounds(box, 45.0f, 1.0f);
  Context ctx(2);
  Framebuffer fb(48, 48);
  RenderSettings settings;
  settings.width = settings.height = 48;
  settings.background = vec3(1, 0, 0);
  for (Shading s : {Shading::Unlit, Shading::Flat, Shading::Gouraud, Shading::Phong}) {
    settings.shading = s;
    renderModel(ctx, fb, model, camera, settings);
    // The finite triangle is still drawn (white, lit or not): the centre is not the red background.
    const Image im = fb.toImage();
    const uint8_t* c = im.pixel8(24, 24);
    EXPECT_GT(int(c[1]), 0) << "shading " << int(s) << ": centre " << int(c[0]) << "," << int(c[1]) << "," << int(c[2]);
  }
}

TEST(ObjDegenerate, InfiniteCoordinatesRender) {
  const fs::path dir = scratchDir();
  // 1e39 is past the largest float: the coordinate is infinite.
  writeFile(dir / "inf.obj", kGoodTriangles + "v 1e39 0 0\nv 0 -1e39 0\nf 1 2 4\nf 4 5 3\n");
  const Mesh m = loadObj((dir / "inf.obj").string());
  bool sawInf = false;
  for (const vec3& p : m.positions) sawInf |= std::isinf(p.x) || std::isinf(p.y);
  EXPECT_TRUE(sawInf);
  const RunResult r = runTexel(dir, {"render", "inf.obj", "-o", "inf.png", "--size", "64x64", "--quiet"});
  EXPECT_EQ(r.status, 0) << r;
  EXPECT_TRUE(fs::exists(dir / "inf.png"));
}

TEST(ObjDegenerate, HugeCoordinatesRender) {
  const fs::path dir = scratchDir();
  writeFile(dir / "huge.obj", kGoodTriangles + "v 1e30 0 0\nv 0 1e30 -1e30\nf 1 2 4\nf 4 5 3\n");
  const Mesh m = loadObj((dir / "huge.obj").string());
  bool sawHuge = false;
  for (const vec3& p : m.positions) sawHuge |= p.x == 1e30f;
  EXPECT_TRUE(sawHuge);
  const RunResult r = runTexel(dir, {"render", "huge.obj", "-o", "huge.png", "--size", "64x64"});
  EXPECT_EQ(r.status, 0) << r;
  EXPECT_TRUE(fs::exists(dir / "huge.png"));
}

TEST(ObjDegenerate, HugeCoordinatesRenderWithAnExplicitCamera) {
  const fs::path dir = scratchDir();
  writeFile(dir / "huge.obj", kGoodTriangles + "v 1e30 0 0\nf 1 2 4\n");
  const RunResult r = runTexel(dir, {"render", "huge.obj", "-o", "huge.png", "--size", "64x64", "--eye", "0,0,3",
                                     "--target", "0,0,0", "--near", "0.1", "--far", "10", "--quiet"});
  EXPECT_EQ(r.status, 0) << r;
  EXPECT_TRUE(fs::exists(dir / "huge.png"));
}

TEST(ObjDegenerate, AllVerticesAtOnePointRender) {
  const fs::path dir = scratchDir();
  writeFile(dir / "point.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n");
  const RunResult r = runTexel(dir, {"render", "point.obj", "-o", "p.png", "--size", "32x32", "--quiet"});
  EXPECT_EQ(r.status, 0) << r;
  EXPECT_TRUE(fs::exists(dir / "p.png"));
}

}  // namespace
}  // namespace texel::clitest
