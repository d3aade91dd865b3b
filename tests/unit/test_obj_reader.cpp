// texel's Wavefront OBJ + MTL reader (geometry/obj_reader.hpp, geometry/obj.hpp): correctly
// rounded numbers, statements (comments, continuation, CR LF), every face index form, the fan
// of convex faces (concave ones: test_polygon.cpp), the error messages with their line
// numbers, .mtl texture options, d and Tr, and materials from several .mtl files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "texel/error.hpp"
#include "texel/geometry/obj.hpp"
#include "texel/geometry/obj_reader.hpp"

namespace fs = std::filesystem;
using texel::Mesh;
using texel::vec2;
using texel::vec3;
using texel::wavefront::NumberKind;
using texel::wavefront::parseFloat;

namespace {

// A fresh folder of its own for each test.
fs::path folderFor(const std::string& test) {
  const fs::path dir = fs::temp_directory_path() / ("texel_obj_reader_" + test);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

Mesh load(const fs::path& dir, const std::string& text, std::string* warnings = nullptr) {
  write(dir / "a.obj", text);
  return texel::loadObj((dir / "a.obj").string(), warnings);
}

// The message loadObj throws for `text`, after "DIR/a.obj".
std::string errorOf(const fs::path& dir, const std::string& text) {
  write(dir / "a.obj", text);
  const std::string path = (dir / "a.obj").string();
  try {
    (void)texel::loadObj(path);
  } catch (const texel::Error& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) != 0) return "(does not begin with the path) " + what;
    return what.substr(path.size());
  }
  return "(no error)";
}

float number(std::string_view word) {
  float v = -12345.0f;
  EXPECT_EQ(parseFloat(word, v), NumberKind::Finite) << word;
  return v;
}

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

}  // namespace

// --- numbers --------------------------------------------------------------------------------

TEST(ObjReaderNumbers, CorrectlyRounded) {
  // The nearest float to each decimal (round to nearest, ties to even).
  EXPECT_EQ(number("0.1"), 0.1f);
  EXPECT_EQ(number("0.3"), 0.3f);
  EXPECT_EQ(number("-0.000500000024"), -0.0005f);
  EXPECT_EQ(number("1e-45"), std::numeric_limits<float>::denorm_min());  // 1.4013e-45 is the nearest
  EXPECT_EQ(number("8e-46"), std::numeric_limits<float>::denorm_min());  // above half of it
  EXPECT_EQ(number("1.17549435e-38"), std::numeric_limits<float>::min());
  EXPECT_EQ(number("3.4028235e38"), std::numeric_limits<float>::max());
  EXPECT_EQ(number("16777217"), 16777216.0f);  // halfway between two floats: the even one
  EXPECT_EQ(number("16777219"), 16777220.0f);
  EXPECT_EQ(number("16777217.000001"), 16777218.0f);  // just past halfway: up
  const float minusZero = number("-0");
  EXPECT_EQ(minusZero, 0.0f);
  EXPECT_TRUE(std::signbit(minusZero));
  EXPECT_EQ(number(".5"), 0.5f);
  EXPECT_EQ(number("5."), 5.0f);
  EXPECT_EQ(number("+2"), 2.0f);
  EXPECT_EQ(number("-.25e+2"), -25.0f);
  EXPECT_EQ(number("1E3"), 1000.0f);
  EXPECT_EQ(number("007"), 7.0f);
}

TEST(ObjReaderNumbers, PastTheFloatRangeRoundsToInfinityOrZero) {
  // IEEE 754 rounding: a decimal past the largest float (by more than half an ulp) is infinite,
  // one below half the smallest subnormal is zero, with its sign.
  EXPECT_EQ(number("3.40282357e38"), std::numeric_limits<float>::infinity());
  EXPECT_EQ(number("1e39"), std::numeric_limits<float>::infinity());
  EXPECT_EQ(number("-1e39"), -std::numeric_limits<float>::infinity());
  EXPECT_EQ(number("1e400"), std::numeric_limits<float>::infinity());
  EXPECT_EQ(number("123456789012345678901234567890123456789012"), std::numeric_limits<float>::infinity());
  EXPECT_EQ(number("7e-46"), 0.0f);
  EXPECT_EQ(number("1e-50"), 0.0f);
  EXPECT_EQ(number("0.000000000000000000000000000000000000000000000000001"), 0.0f);
  const float tiny = number("-1e-400");
  EXPECT_EQ(tiny, 0.0f);
  EXPECT_TRUE(std::signbit(tiny));
}

TEST(ObjReaderNumbers, NotFiniteAndNotNumbers) {
  float v = 0.0f;
  for (const char* word : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "+inf"})
    EXPECT_EQ(parseFloat(word, v), NumberKind::NotFinite) << word;
  for (const char* word : {"", "abc", "1e", "1e+", "0x10", "1.2.3", "+-1", "++1", "1,5", "-", "+", ".", "e5", "1f"})
    EXPECT_EQ(parseFloat(word, v), NumberKind::NotANumber) << "'" << word << "'";
}

TEST(ObjReaderNumbers, IntegersAndKeywords) {
  int64_t i = 0;
  EXPECT_TRUE(texel::wavefront::parseInteger("-17", i));
  EXPECT_EQ(i, -17);
  EXPECT_TRUE(texel::wavefront::parseInteger("4000000000", i));
  EXPECT_EQ(i, 4000000000);
  EXPECT_FALSE(texel::wavefront::parseInteger("", i));
  EXPECT_FALSE(texel::wavefront::parseInteger("1.0", i));
  EXPECT_FALSE(texel::wavefront::parseInteger("99999999999999999999", i));
  EXPECT_TRUE(texel::wavefront::sameKeyword("map_Kd", "MAP_kd"));
  EXPECT_FALSE(texel::wavefront::sameKeyword("map_Kd", "map_Ks"));
}

TEST(ObjReaderNumbers, PositionsInAFileAreExact) {
  const Mesh m = load(folderFor("exact"), "v 0.1 1e-45 -0\nv 3.4028235e38 .5 5.\nv +2 0.3 16777217\nf 1 2 3\n");
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[0].x, 0.1f);
  EXPECT_EQ(m.positions[0].y, std::numeric_limits<float>::denorm_min());
  EXPECT_TRUE(std::signbit(m.positions[0].z));
  EXPECT_EQ(m.positions[1].x, std::numeric_limits<float>::max());
  EXPECT_EQ(m.positions[1].y, 0.5f);
  EXPECT_EQ(m.positions[1].z, 5.0f);
  EXPECT_EQ(m.positions[2].x, 2.0f);
  EXPECT_EQ(m.positions[2].y, 0.3f);
  EXPECT_EQ(m.positions[2].z, 16777216.0f);
}

// --- statements -----------------------------------------------------------------------------

TEST(ObjReaderStatements, CommentsContinuationAndLineNumbers) {
  using texel::wavefront::Statement;
  texel::wavefront::StatementScanner s(
      "# a comment\n"
      "v 1 2 3 # trailing comment\n"
      "\n"
      "   \t\n"
      "f 1 \\\n"
      "  2 \\\r\n"
      "3\r\n"
      "g # a backslash in a comment joins nothing \\\n"
      "usemtl x\r\n"
      "last");
  Statement st;
  ASSERT_TRUE(s.next(st));
  EXPECT_EQ(st.text, "v 1 2 3");
  EXPECT_EQ(st.number, 2);
  ASSERT_TRUE(s.next(st));
  EXPECT_EQ(st.text, "f 1  2  3");  // each backslash-newline is a blank
  EXPECT_EQ(st.number, 5);
  ASSERT_TRUE(s.next(st));
  EXPECT_EQ(st.text, "g");
  EXPECT_EQ(st.number, 8);
  ASSERT_TRUE(s.next(st));
  EXPECT_EQ(st.text, "usemtl x");
  EXPECT_EQ(st.number, 9);
  ASSERT_TRUE(s.next(st));
  EXPECT_EQ(st.text, "last");  // no newline at the end
  EXPECT_EQ(st.number, 10);
  EXPECT_FALSE(s.next(st));
}

TEST(ObjReaderStatements, ContinuedFaceCrlfAndTrailingComments) {
  const Mesh m = load(folderFor("continued"),
                      "\xEF\xBB\xBFv 0 0 0 # origin\r\nv 1 0 0\r\nv 0 1 \\\r\n 0\r\n"
                      "vt 0.25 # one value: v = 0\r\n"
                      "o thing\r\ng group\r\ns 1\r\nl 1 2\r\np 1\r\nvp 0.5\r\ncstype bezier\r\ndeg 3\r\nfrobnicate 7\r\n"
                      "f 1/1 \\\r\n2/1 3/1# no blank before the comment\r\n");
  ASSERT_EQ(m.triangleCount(), 1u);
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[2], vec3(0, 1, 0));
  ASSERT_EQ(m.texcoords.size(), 3u);
  for (const vec2& t : m.texcoords) EXPECT_EQ(t, vec2(0.25f, 0.0f));
}

TEST(ObjReaderStatements, ExtraVertexValuesAreIgnored) {
  // v x y z w, and v x y z r g b (vertex colours): only xyz is used.
  const Mesh m = load(folderFor("extra"), "v 1 2 3 0.5\nv 4 5 6 0.1 0.2 0.3\nv 7 8 9 nan what\nvt 0.5 0.75 0.9\nf 1/1 2/1 3/1\n");
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[0], vec3(1, 2, 3));
  EXPECT_EQ(m.positions[1], vec3(4, 5, 6));
  EXPECT_EQ(m.positions[2], vec3(7, 8, 9));
  EXPECT_EQ(m.texcoords[0], vec2(0.5f, 0.75f));
}

// --- faces ----------------------------------------------------------------------------------

TEST(ObjReaderFaces, EveryIndexForm) {
  const fs::path dir = folderFor("forms");
  const std::string header = kTriangle + "vt 0.1 0.2\nvt 0.3 0.4\nvt 0.5 0.6\nvn 0 0 1\nvn 0 1 0\nvn 1 0 0\n";
  struct Case {
    const char* face;
    bool texcoords, normals;  // does the face give them
  };
  for (const Case& c : {Case{"f 1 2 3", false, false}, Case{"f 1/1 2/2 3/3", true, false},
                        Case{"f 1//1 2//2 3//3", false, true}, Case{"f 1/1/1 2/2/2 3/3/3", true, true},
                        Case{"f -3/-3/-3 -2/-2/-2 -1/-1/-1", true, true}, Case{"f -3 -2 -1", false, false},
                        Case{"f 1/-3 2/2 -1/3", true, false}, Case{"f 1/ 2/ 3/", false, false},
                        Case{"f 1/1/ 2/2/ 3/3/", true, false}}) {
    const Mesh m = load(dir, header + c.face + "\n");
    ASSERT_EQ(m.triangleCount(), 1u) << c.face;
    ASSERT_EQ(m.positions.size(), 3u) << c.face;
    EXPECT_EQ(m.positions[m.indices[0]], vec3(0, 0, 0)) << c.face;
    EXPECT_EQ(m.positions[m.indices[1]], vec3(1, 0, 0)) << c.face;
    EXPECT_EQ(m.positions[m.indices[2]], vec3(0, 1, 0)) << c.face;
    if (c.texcoords) {
      ASSERT_EQ(m.texcoords.size(), 3u) << c.face;
      EXPECT_EQ(m.texcoords[m.indices[0]], vec2(0.1f, 0.2f)) << c.face;
      EXPECT_EQ(m.texcoords[m.indices[1]], vec2(0.3f, 0.4f)) << c.face;
      EXPECT_EQ(m.texcoords[m.indices[2]], vec2(0.5f, 0.6f)) << c.face;
    } else {
      EXPECT_TRUE(m.texcoords.empty()) << c.face;
    }
    ASSERT_EQ(m.normals.size(), 3u) << c.face;
    if (c.normals) {
      EXPECT_EQ(m.normals[m.indices[0]], vec3(0, 0, 1)) << c.face;  // the file's, per corner
      EXPECT_EQ(m.normals[m.indices[1]], vec3(0, 1, 0)) << c.face;
      EXPECT_EQ(m.normals[m.indices[2]], vec3(1, 0, 0)) << c.face;
    } else {
      for (const vec3& n : m.normals) EXPECT_EQ(n, vec3(0, 0, 1)) << c.face;  // computed: CCW seen from +Z
    }
  }
}

TEST(ObjReaderFaces, NegativeIndicesAreRelativeToTheLineTheyAreOn) {
  // "f -3 -2 -1" after three vertices, then three more and the same face again.
  const Mesh m = load(folderFor("relative"), kTriangle + "f -3 -2 -1\nv 5 0 0\nv 5 1 0\nv 6 0 0\nf -3 -2 -1\n");
  ASSERT_EQ(m.triangleCount(), 2u);
  EXPECT_EQ(m.positions[m.indices[0]], vec3(0, 0, 0));
  EXPECT_EQ(m.positions[m.indices[3]], vec3(5, 0, 0));
  EXPECT_EQ(m.positions[m.indices[5]], vec3(6, 0, 0));
}

TEST(ObjReaderFaces, FanTriangulationAndFirstUseVertexOrder) {
  const Mesh m = load(folderFor("fan"), "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\nf 2 1 5\n");
  // The pentagon (1, 2, 3, 4, 5) is the fan (1,2,3), (1,3,4), (1,4,5); vertices in first use.
  const std::vector<uint32_t> want = {0, 1, 2, 0, 2, 3, 0, 3, 4, 1, 0, 4};
  EXPECT_EQ(m.indices, want);
  ASSERT_EQ(m.positions.size(), 5u);
  EXPECT_EQ(m.positions[3], vec3(1, 2, 0));
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(m.parts[0].material, -1);
  EXPECT_EQ(m.parts[0].indexCount, 12u);
}

TEST(ObjReaderFaces, DistinctTriplesAreDistinctVertices) {
  const Mesh m = load(folderFor("triples"),
                      kTriangle + "vt 0 0\nvt 1 1\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\nf 1/1/1 3/1/1 2/2/1\nf 1/2 2/1/1 3//1\n");
  // Vertices: (1,1,1) (2,1,1) (3,1,1), then (2,2,1), then (1,2,-), (3,-,1).
  ASSERT_EQ(m.positions.size(), 6u);
  const std::vector<uint32_t> want = {0, 1, 2, 0, 2, 3, 4, 1, 5};
  EXPECT_EQ(m.indices, want);
  EXPECT_EQ(m.texcoords[3], vec2(1, 1));
  EXPECT_EQ(m.texcoords[5], vec2(0, 0));  // no texcoord given
  EXPECT_EQ(m.normals[4], vec3(0, 0, 1));  // none given: the computed one (the faces face +Z)
}

TEST(ObjReaderFaces, FacesOfFewerThanThreeCornersAreSkipped) {
  const Mesh m = load(folderFor("short"), kTriangle + "f 1 2\nf 3\nf\nf 1 2 3\n");
  EXPECT_EQ(m.triangleCount(), 1u);
  EXPECT_EQ(m.positions.size(), 3u);
}

TEST(ObjReaderFaces, ZeroNormalsAreFilledFromComputedOnes) {
  const Mesh m = load(folderFor("zero-normal"), kTriangle + "vn 0 0 0\nvn 1 0 0\nf 1//1 2//2 3//1\n");
  EXPECT_EQ(m.normals[0], vec3(0, 0, 1));
  EXPECT_EQ(m.normals[1], vec3(1, 0, 0));
  EXPECT_EQ(m.normals[2], vec3(0, 0, 1));
}

// --- errors ---------------------------------------------------------------------------------

TEST(ObjReaderErrors, ExactMessagesWithTheirLines) {
  const fs::path dir = folderFor("errors");
  const std::string seven = kTriangle + "vt 0 0\nvn 0 0 1\n# a comment\n";  // six lines: the face is line 7
  EXPECT_EQ(errorOf(dir, seven + "f 1 2 4\n"), ":7: f: vertex index 4 is past the last vertex (3 vertices)");
  EXPECT_EQ(errorOf(dir, seven + "f 0 1 2\n"), ":7: f: index 0 is not valid (OBJ indices start at 1)");
  EXPECT_EQ(errorOf(dir, seven + "f 1/0 2/1 3/1\n"), ":7: f: index 0 is not valid (OBJ indices start at 1)");
  EXPECT_EQ(errorOf(dir, seven + "f 1/1 2/2 3/1\n"),
            ":7: f: texture coordinate index 2 is past the last texture coordinate (1 texture coordinate)");
  EXPECT_EQ(errorOf(dir, seven + "f 1//1 2//1 3//3\n"), ":7: f: normal index 3 is past the last normal (1 normal)");
  EXPECT_EQ(errorOf(dir, seven + "f -4 -2 -1\n"), ":7: f: vertex index -4 is before the first vertex (3 vertices)");
  EXPECT_EQ(errorOf(dir, seven + "f 1/-2 2/1 3/1\n"),
            ":7: f: texture coordinate index -2 is before the first texture coordinate (1 texture coordinate)");
  EXPECT_EQ(errorOf(dir, "vt 0 0\nf 1 2 3\n"), ":2: f: vertex index 1 is past the last vertex (0 vertices)");
  EXPECT_EQ(errorOf(dir, "v 0 0 0\nf 1/1 1/1 1/1\n"),
            ":2: f: texture coordinate index 1 is past the last texture coordinate (0 texture coordinates)");
  // OBJ defines before use: a face may not name a vertex that comes later.
  EXPECT_EQ(errorOf(dir, kTriangle + "f 1 2 4\nv 1 1 0\n"), ":4: f: vertex index 4 is past the last vertex (3 vertices)");
  EXPECT_EQ(errorOf(dir, kTriangle + "f 1/2/3/4 2 3\n"),
            ":4: f: '1/2/3/4' is not a vertex reference (v, v/vt, v//vn or v/vt/vn)");
  EXPECT_EQ(errorOf(dir, kTriangle + "f 1 2 x\n"), ":4: f: 'x' is not a vertex reference (v, v/vt, v//vn or v/vt/vn)");
  EXPECT_EQ(errorOf(dir, kTriangle + "f /1 2 3\n"), ":4: f: '/1' is not a vertex reference (v, v/vt, v//vn or v/vt/vn)");
  EXPECT_EQ(errorOf(dir, kTriangle + "f 1.5 2 3\n"), ":4: f: '1.5' is not a vertex reference (v, v/vt, v//vn or v/vt/vn)");
  // Numbers.
  EXPECT_EQ(errorOf(dir, "v 0 0 0\nv nan 0 0\n"), ":2: v: 'nan' is not a finite number");
  EXPECT_EQ(errorOf(dir, "v 0 -inf 0\n"), ":1: v: '-inf' is not a finite number");
  EXPECT_EQ(errorOf(dir, "v 0 0 zero\n"), ":1: v: 'zero' is not a finite number");
  EXPECT_EQ(errorOf(dir, "v 0 0 1,5\n"), ":1: v: '1,5' is not a finite number");
  EXPECT_EQ(errorOf(dir, kTriangle + "vt 0.5 NaN\n"), ":4: vt: 'NaN' is not a finite number");
  EXPECT_EQ(errorOf(dir, kTriangle + "vn 0 0 infinity\n"), ":4: vn: 'infinity' is not a finite number");
  EXPECT_EQ(errorOf(dir, "v 0 0\n"), ":1: v: expected 3 numbers, found 2");
  EXPECT_EQ(errorOf(dir, "vt\n"), ":1: vt: expected 1 number, found 0");
  EXPECT_EQ(errorOf(dir, "vn 1\n"), ":1: vn: expected 3 numbers, found 1");
  // A continued statement's error names the line it begins on.
  EXPECT_EQ(errorOf(dir, "v 0 \\\n0 \\\nnan\n"), ":1: v: 'nan' is not a finite number");
  EXPECT_EQ(errorOf(dir, "v 0 \\\n0 \\\n0\nv x 0 0\n"), ":4: v: 'x' is not a finite number");
  // The file as a whole.
  EXPECT_EQ(errorOf(dir, ""), ": no faces");
  EXPECT_EQ(errorOf(dir, kTriangle), ": no faces");
  EXPECT_EQ(errorOf(dir, kTriangle + "f 1 2\n"), ": no faces");
  const std::string missing = (dir / "nothere.obj").string();
  try {
    (void)texel::loadObj(missing);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const texel::Error& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open file");
  }
  fs::create_directories(dir / "folder.obj");
  try {
    (void)texel::loadObj((dir / "folder.obj").string());
    ADD_FAILURE() << "no error for a folder";
  } catch (const texel::Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "folder.obj").string() + ": is a folder, not an OBJ file");
  }
}

// --- materials ------------------------------------------------------------------------------

TEST(ObjReaderMtl, TextureStatementOptions) {
  using texel::wavefront::parseTextureStatement;
  using texel::wavefront::TextureStatement;
  {
    TextureStatement t;
    EXPECT_EQ(parseTextureStatement("-bm 2.5 height.png", t), "");
    EXPECT_EQ(t.file, "height.png");
    EXPECT_TRUE(t.hasBumpMultiplier);
    EXPECT_EQ(t.bumpMultiplier, 2.5f);
  }
  {
    TextureStatement t;
    EXPECT_EQ(parseTextureStatement("height.png", t), "");
    EXPECT_EQ(t.file, "height.png");
    EXPECT_FALSE(t.hasBumpMultiplier);
    EXPECT_EQ(t.bumpMultiplier, 1.0f);
  }
  {
    TextureStatement t;  // three scale values, then a name with a blank in it
    EXPECT_EQ(parseTextureStatement("-s 1 2 3 my texture.png", t), "");
    EXPECT_EQ(t.file, "my texture.png");
  }
  {
    TextureStatement t;  // -s u [v [w]]: one value, then the file
    EXPECT_EQ(parseTextureStatement("-s 2 my texture.png", t), "");
    EXPECT_EQ(t.file, "my texture.png");
  }
  {
    TextureStatement t;
    EXPECT_EQ(parseTextureStatement("-o 0.5 0.5 -clamp on -blendu off -blendv on -mm 0 1 -cc off -imfchan l "
                                    "-texres 512 -boost 2 -t 0.1 -bm -1 -s 1 1 1   tex  file.tga  ",
                                    t),
              "");
    EXPECT_EQ(t.file, "tex  file.tga");
    EXPECT_EQ(t.bumpMultiplier, -1.0f);
  }
  {
    TextureStatement t;  // not an option: a name that begins with '-'
    EXPECT_EQ(parseTextureStatement("-x.png", t), "");
    EXPECT_EQ(t.file, "-x.png");
  }
  TextureStatement t;
  EXPECT_EQ(parseTextureStatement("", t), "no file name");
  EXPECT_EQ(parseTextureStatement("-bm 2", t), "no file name");
  EXPECT_EQ(parseTextureStatement("-bm", t), "-bm needs 1 value");
  EXPECT_EQ(parseTextureStatement("-mm 1", t), "-mm needs 2 values");
  EXPECT_EQ(parseTextureStatement("-bm x.png", t), "-bm: 'x.png' is not a number");
}

TEST(ObjReaderMtl, ColourAlphaAndTextures) {
  const fs::path dir = folderFor("mtl");
  write(dir / "m.mtl",
        "# materials\n"
        "Kd 9 9 9\n"  // before any newmtl: of no material
        "newmtl dthentr\nKd 1 0.5 0.25\nd 0.25\nTr 0.9\n"
        "newmtl trthend\nTr 0.9\nd -halo 0.5\n"
        "newmtl tronly\nKd 0.5\nTr 0.25\n"
        "newmtl plain\nmap_Kd -s 1 1 1 -o 0 0 0 tex file.png\n"
        "newmtl bumped\nmap_bump -bm 0.5 h.png\nnewmtl normal\nnorm n.png\nbump -bm 3 h.png\n"
        "newmtl bumpthennorm\nBUMP -bm 3 h.png\nnorm n.png\n");
  std::string warnings;
  const Mesh m = load(dir, "mtllib m.mtl\n" + kTriangle + "usemtl plain\nf 1 2 3\n", &warnings);
  EXPECT_EQ(warnings, "");
  ASSERT_EQ(m.materials.size(), 7u);
  EXPECT_EQ(m.materials[0].name, "dthentr");
  EXPECT_EQ(m.materials[0].baseColor, texel::vec4(1, 0.5f, 0.25f, 0.25f));  // d wins over Tr
  EXPECT_EQ(m.materials[1].baseColor.a, 0.5f);                               // whichever comes first
  EXPECT_EQ(m.materials[2].baseColor, texel::vec4(0.5f, 0.5f, 0.5f, 0.75f));  // Kd r: grey; a = 1 - Tr
  EXPECT_EQ(m.materials[3].baseColor, texel::vec4(1, 1, 1, 1));  // no Kd, d or Tr
  EXPECT_EQ(fs::path(m.materials[3].baseColorTexture.path), dir / "tex file.png");
  EXPECT_FALSE(m.materials[3].normalTexture.present());
  EXPECT_EQ(fs::path(m.materials[4].normalTexture.path), dir / "h.png");
  EXPECT_EQ(m.materials[4].normalScale, 0.5f);
  EXPECT_EQ(fs::path(m.materials[5].normalTexture.path), dir / "n.png");  // norm wins over bump
  EXPECT_EQ(m.materials[5].normalScale, 1.0f);
  EXPECT_EQ(fs::path(m.materials[6].normalTexture.path), dir / "n.png");
  EXPECT_EQ(m.materials[6].normalScale, 1.0f);
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(m.parts[0].material, 3);
}

TEST(ObjReaderMtl, MtlProblemsAreWarnings) {
  const fs::path dir = folderFor("mtl-warnings");
  write(dir / "m.mtl", "newmtl a\nKd 1 x 1\nd\nmap_Kd -bm\nKd 1 1\nmap_Kd a.png\n");
  std::string warnings;
  const Mesh m = load(dir, "mtllib m.mtl\nmtllib nothere.mtl\n" + kTriangle + "usemtl a\nf 1 2 3\n", &warnings);
  const std::string mtl = (dir / "m.mtl").string();
  EXPECT_EQ(warnings, mtl + ":2: Kd: 'x' is not a finite number\n" +  //
                          mtl + ":3: d: expected a number\n" +        //
                          mtl + ":4: map_Kd: -bm needs 1 value\n" +   //
                          mtl + ":5: Kd: expected 1 or 3 numbers, found 2\n" + (dir / "a.obj").string() +
                          ":2: mtllib: " + (dir / "nothere.mtl").string() + ": cannot open file");
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].baseColor, texel::vec4(1, 1, 1, 1));
  EXPECT_EQ(fs::path(m.materials[0].baseColorTexture.path), dir / "a.png");
}

TEST(ObjReaderMtl, UnknownMaterialIsAWarningAndTheDefault) {
  const fs::path dir = folderFor("unknown");
  write(dir / "m.mtl", "newmtl known\nKd 1 0 0\n");
  std::string warnings;
  const Mesh m = load(dir,
                      "mtllib m.mtl\n" + kTriangle +
                          "v 1 1 0\nusemtl known\nf 1 2 3\nusemtl ghost\nf 2 4 3\nusemtl known\nf 1 3 4\nusemtl ghost\nf 3 2 1\n",
                      &warnings);
  EXPECT_EQ(warnings, (dir / "a.obj").string() + ":8: usemtl: no .mtl defines material 'ghost' (its faces get the default material)");
  // Parts in ascending material order: the default (-1) first; face order within each.
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.parts[0].material, -1);
  EXPECT_EQ(m.parts[0].firstIndex, 0u);
  EXPECT_EQ(m.parts[0].indexCount, 6u);
  EXPECT_EQ(m.parts[1].material, 0);
  EXPECT_EQ(m.parts[1].firstIndex, 6u);
  EXPECT_EQ(m.parts[1].indexCount, 6u);
  // Vertices in first use: 1 2 3 are 0 1 2, 4 is 3.
  const std::vector<uint32_t> want = {1, 3, 2, 2, 1, 0, 0, 1, 2, 0, 2, 3};
  EXPECT_EQ(m.indices, want);
}

TEST(ObjReaderMtl, TwoMtlFilesInDifferentFolders) {
  const fs::path dir = folderFor("two-mtl");
  write(dir / "left/one.mtl", "newmtl red\nKd 1 0 0\nmap_Kd red.png\nnewmtl shared\nKd 0 0 1\n");
  write(dir / "right/two.mtl", "newmtl green\nKd 0 1 0\nmap_Kd -s 2 2 1 sub/green tex.png\nnewmtl shared\nKd 1 1 0\n");
  std::string warnings;
  const Mesh m = load(dir,
                      "mtllib left/one.mtl right/two.mtl\nmtllib left/one.mtl\n" + kTriangle +
                          "v 1 1 0\nusemtl green\nf 1 2 3\nusemtl red\nf 2 4 3\nusemtl shared\nf 1 3 4\n",
                      &warnings);
  EXPECT_EQ(warnings, "");
  ASSERT_EQ(m.materials.size(), 4u);  // in file order, each .mtl once
  EXPECT_EQ(m.materials[0].name, "red");
  EXPECT_EQ(m.materials[2].name, "green");
  EXPECT_EQ(fs::path(m.materials[0].baseColorTexture.path), dir / "left" / "red.png");
  EXPECT_EQ(fs::path(m.materials[2].baseColorTexture.path), dir / "right" / "sub" / "green tex.png");
  ASSERT_EQ(m.parts.size(), 3u);
  EXPECT_EQ(m.parts[0].material, 0);  // red
  EXPECT_EQ(m.parts[1].material, 1);  // the first "shared" wins
  EXPECT_EQ(m.parts[2].material, 2);  // green
  EXPECT_EQ(m.positions[m.indices[m.parts[2].firstIndex]], vec3(0, 0, 0));
}

TEST(ObjReaderMtl, MtllibNameWithABlank) {
  const fs::path dir = folderFor("blank-name");
  write(dir / "my materials.mtl", "newmtl a\nKd 0 1 0\n");
  std::string warnings;
  const Mesh m = load(dir, "mtllib my materials.mtl\n" + kTriangle + "usemtl a\nf 1 2 3\n", &warnings);
  EXPECT_EQ(warnings, "");
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.parts[0].material, 0);
}
