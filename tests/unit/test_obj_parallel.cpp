// The chunked OBJ reader (geometry/obj_text.hpp) against the serial one, the reference: for
// generated files of every statement (negative indices, usemtl / mtllib / o / g / s, comments,
// CR LF, backslash continuations, byte-order marks, polygons), read in 1 to 16 chunks, the
// meshes are identical field by field (bit for bit), the warnings the same; for files with
// errors in them, the message is the serial reader's, which names the first bad line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "texel/error.hpp"
#include "texel/geometry/obj.hpp"
#include "texel/geometry/obj_text.hpp"

namespace fs = std::filesystem;
using texel::Mesh;
using texel::wavefront::parseObj;
using texel::wavefront::parseObjInChunks;

namespace {

// A folder of its own for each test, with the .mtl files the generated OBJ files name; the
// OBJ's path in it.
std::string makeFolder() {
  const fs::path dir = fs::temp_directory_path() /
                       (std::string("texel_obj_parallel_") + testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir / "sub dir");
  std::ofstream(dir / "m.mtl") << "newmtl a\nKd 1 0 0\nmap_Kd a.png\nnewmtl b\nKd 0 1 0\n";
  std::ofstream(dir / "sub dir" / "n 2.mtl") << "newmtl c\nKd 0 0 1\nbump -bm 2 h.png\nnewmtl a\nKd 1 1 1\n";
  return (dir / "a.obj").string();
}

// Random OBJ text: statements of every kind, written in every way the reader takes.
class Generator {
 public:
  explicit Generator(unsigned seed) : rng_(seed) {}

  std::string file(int statements) {
    text_.clear();
    v_ = vt_ = vn_ = 0;
    if (chance(0.2)) text_ += "\xEF\xBB\xBF";
    if (chance(0.7)) line("mtllib m.mtl");
    for (int i = 0; i < statements; ++i) statement();
    if (chance(0.3)) text_ += "f 1 2 3";  // no newline at the end
    return text_;
  }

 private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  int upTo(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  std::string number() {
    static const char* forms[] = {"%.6f", "%g", "%.3e", "%.1f"};
    char s[64];
    std::snprintf(s, sizeof s, forms[upTo(4)], std::uniform_real_distribution<double>(-4, 4)(rng_));
    std::string n = s;
    if (chance(0.05)) n = chance(0.5) ? "+1" : ".5";
    return n;
  }

  // One line, its end: LF or CR LF, sometimes blanks or a comment before it.
  void line(const std::string& s) {
    text_ += s;
    if (chance(0.1)) text_ += " \t";
    if (chance(0.1)) text_ += "  # a comment \\";
    text_ += chance(0.3) ? "\r\n" : "\n";
  }

  // The words of a statement, some of them on continuation lines.
  void statementOf(const std::vector<std::string>& words) {
    std::string s;
    for (size_t i = 0; i < words.size(); ++i) {
      if (i > 0 && chance(0.08)) {
        text_ += s + (chance(0.5) ? " \\\r\n" : "\\\n");
        s.clear();
      }
      s += (s.empty() ? "" : " ") + words[i];
    }
    line(s);
  }

  // An index of a list of n, 1-based or negative (relative to the list's end).
  std::string index(int n) {
    int i = chance(0.7) ? n - upTo(std::min(n, 12)) : 1 + upTo(n);  // mostly near the end: shared corners
    return std::to_string(chance(0.3) ? i - n - 1 : i);
  }

  void face() {
    int corners = 3;
    if (chance(0.2)) corners = 4 + upTo(4);
    if (chance(0.03)) corners = 1 + upTo(2);  // a point or a line: no triangle
    const int form = upTo(4);                  // v, v/vt, v//vn, v/vt/vn
    const bool t = (form == 1 || form == 3) && vt_ > 0, n = (form == 2 || form == 3) && vn_ > 0;
    std::vector<std::string> words{"f"};
    for (int c = 0; c < corners; ++c)
      words.push_back(index(v_) + (t ? "/" + index(vt_) : n ? "/" : "") + (n ? "/" + index(vn_) : ""));
    statementOf(words);
  }

  void statement() {
    const int kind = upTo(100);
    if (kind < 25 || v_ < 3) {
      statementOf({"v", number(), number(), number()});
      ++v_;
    } else if (kind < 35) {
      statementOf(chance(0.8) ? std::vector<std::string>{"vt", number(), number()} : std::vector<std::string>{"vt", number()});
      ++vt_;
    } else if (kind < 45) {
      statementOf({"vn", number(), number(), number()});
      ++vn_;
    } else if (kind < 85) {
      face();
    } else if (kind < 90) {
      static const char* names[] = {"a", "b", "c", "missing", ""};
      line(std::string("usemtl ") + names[upTo(5)]);
    } else if (kind < 91) {
      line(chance(0.5) ? "mtllib sub dir/n 2.mtl" : "mtllib m.mtl nowhere.mtl");
    } else if (kind < 95) {
      static const char* others[] = {"o thing", "g a b", "s 1", "s off", "l 1 2", "# just a comment", "", "  \t",
                                     "\xEF\xBB\xBFv 9 9 9", "cstype bezier"};
      line(others[upTo(10)]);
    } else {
      line("# comment");
    }
  }

  std::mt19937 rng_;
  std::string text_;
  int v_ = 0, vt_ = 0, vn_ = 0;
};

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameMesh(const Mesh& a, const Mesh& b, const std::string& what) {
  EXPECT_TRUE(sameBits(a.positions, b.positions)) << what;
  EXPECT_TRUE(sameBits(a.normals, b.normals)) << what;
  EXPECT_TRUE(sameBits(a.texcoords, b.texcoords)) << what;
  EXPECT_TRUE(sameBits(a.tangents, b.tangents)) << what;
  EXPECT_EQ(a.indices, b.indices) << what;
  ASSERT_EQ(a.parts.size(), b.parts.size()) << what;
  for (size_t i = 0; i < a.parts.size(); ++i) {
    EXPECT_EQ(a.parts[i].firstIndex, b.parts[i].firstIndex) << what;
    EXPECT_EQ(a.parts[i].indexCount, b.parts[i].indexCount) << what;
    EXPECT_EQ(a.parts[i].material, b.parts[i].material) << what;
  }
  ASSERT_EQ(a.materials.size(), b.materials.size()) << what;
  for (size_t i = 0; i < a.materials.size(); ++i) {
    const texel::Material &x = a.materials[i], &y = b.materials[i];
    EXPECT_EQ(x.name, y.name) << what;
    EXPECT_EQ(x.baseColor, y.baseColor) << what;
    EXPECT_EQ(x.baseColorTexture.path, y.baseColorTexture.path) << what;
    EXPECT_EQ(x.normalTexture.path, y.normalTexture.path) << what;
    EXPECT_EQ(x.normalScale, y.normalScale) << what;
    EXPECT_EQ(x.imageOrigin, y.imageOrigin) << what;
  }
}

// What reading `text` gives: the mesh and warnings, or the error's message.
struct Outcome {
  Mesh mesh;
  std::string warnings, error = "(none)";
};

Outcome readText(const std::string& text, const std::string& path, size_t chunks) {
  Outcome o;
  try {
    o.mesh = parseObj(text, path, chunks, &o.warnings);
  } catch (const texel::Error& e) {
    o.error = e.what();
  }
  return o;
}

constexpr size_t kChunkCounts[] = {2, 3, 7, 16};

class ObjParallel : public testing::Test {
 protected:
  void SetUp() override { path = makeFolder(); }
  void TearDown() override { fs::remove_all(fs::path(path).parent_path()); }
  Outcome read(const std::string& text, size_t chunks) const { return readText(text, path, chunks); }
  std::string path;
};

}  // namespace

TEST_F(ObjParallel, GeneratedFilesReadTheSameInAnyNumberOfChunks) {
  for (unsigned seed = 1; seed <= 60; ++seed) {
    const std::string text = Generator(seed).file(60 + int(seed) * 7);
    const Outcome serial = read(text, 1);
    ASSERT_EQ(serial.error, "(none)") << "seed " << seed;
    for (const size_t chunks : kChunkCounts) {
      const std::string what = "seed " + std::to_string(seed) + ", " + std::to_string(chunks) + " chunks";
      std::string warnings;
      const std::optional<Mesh> mesh = parseObjInChunks(text, path, chunks, &warnings);
      ASSERT_TRUE(mesh.has_value()) << what << ": the chunked reader gave up on a good file";
      expectSameMesh(serial.mesh, *mesh, what);
      EXPECT_EQ(serial.warnings, warnings) << what;
    }
  }
}

TEST_F(ObjParallel, ErrorsNameTheFirstBadLineAsTheSerialReaderDoes) {
  // Each bad statement, put on a line of a good file (and sometimes a second one further on).
  const char* bad[] = {"v 1 2",          "v 1 x 3",         "vt nan",          "vn 1 2 inf",
                       "f 1 2 x",        "f 0 1 2",         "f 1 2 99999",     "f -99999 1 2",
                       "f 1/99999 2 3",  "f 1//0 2//1 3//1", "f 1 2 3000000000", "f 1 2 99999999999999999999",
                       "f 99999 1/x",    "f 1 2 3/4/5/6",   "f 1 \\\n2 99999"};
  for (unsigned seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    std::string text = Generator(seed + 1000).file(200);
    std::vector<size_t> inserted;  // where the bad statements begin
    for (int k = 0; k < 1 + int(seed % 2); ++k) {
      const size_t at = text.find('\n', std::uniform_int_distribution<size_t>(0, text.size() - 1)(rng));
      if (at == std::string::npos || (at > 0 && text[at - 1] == '\\') || (at > 1 && text[at - 2] == '\\')) continue;
      const std::string statement = std::string(bad[rng() % std::size(bad)]) + "\n";
      text.insert(at + 1, statement);
      for (size_t& b : inserted)
        if (b > at) b += statement.size();
      inserted.push_back(at + 1);
    }
    const Outcome serial = read(text, 1);
    if (!inserted.empty()) {  // the message names the line of the first
      const auto first = std::min_element(inserted.begin(), inserted.end());
      const std::string line = path + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + ptrdiff_t(*first), '\n')) + ": ";
      EXPECT_EQ(serial.error.substr(0, line.size()), line) << "seed " << seed;
    }
    for (const size_t chunks : kChunkCounts) {
      const std::string what = "seed " + std::to_string(seed) + ", " + std::to_string(chunks) + " chunks";
      const Outcome chunked = read(text, chunks);
      EXPECT_EQ(serial.error, chunked.error) << what;
      if (serial.error == "(none)") expectSameMesh(serial.mesh, chunked.mesh, what);
    }
  }
}

TEST_F(ObjParallel, StatementsAcrossChunkBoundaries) {
  // Continuations and usemtl switches on every line, so that every cut lands next to one.
  std::string text = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n";
  for (int i = 0; i < 40; ++i) {
    text += i % 3 == 0 ? "usemtl a\n" : i % 3 == 1 ? "usemtl missing\n" : "usemtl\n";
    text += "f 1/1 \\\r\n 2/1 \\\n\\\n 3/1\n";
    text += "v " + std::to_string(i) + " \\\n 1 2 # no continuation \\\n";
    text += "\xEF\xBB\xBF" "f -1 -2 -3\n";  // a byte-order mark not at the start: an unknown statement
  }
  const Outcome serial = read(text, 1);
  ASSERT_EQ(serial.error, "(none)");
  for (size_t chunks = 2; chunks <= 40; ++chunks) {
    const std::optional<Mesh> mesh = parseObjInChunks(text, path, chunks);
    ASSERT_TRUE(mesh.has_value()) << chunks;
    expectSameMesh(serial.mesh, *mesh, std::to_string(chunks) + " chunks");
  }
}

TEST_F(ObjParallel, LoadObjReadsLargeFilesInChunksTheSame) {
  // Past 256 KiB loadObj takes the chunked reader (on a machine of more than one thread).
  std::string text = Generator(7).file(40000);
  ASSERT_GT(text.size(), size_t(256) << 10);
  std::ofstream(path, std::ios::binary) << text;
  std::string warnings, serialWarnings;
  const Mesh loaded = texel::loadObj(path, &warnings);
  const Mesh serial = parseObj(text, path, 1, &serialWarnings);
  expectSameMesh(serial, loaded, "loadObj");
  EXPECT_TRUE(parseObjInChunks(text, path, 3).has_value());  // not read again in order
  EXPECT_EQ(serialWarnings, warnings);
}

TEST_F(ObjParallel, ChunkCounts) {
  using texel::wavefront::objChunkCount;
  EXPECT_EQ(objChunkCount(0), 1u);
  EXPECT_EQ(objChunkCount((size_t(256) << 10) - 1), 1u);  // small files: no threads
  EXPECT_LE(objChunkCount(size_t(256) << 10), 2u);         // at least 128 KiB each
  EXPECT_LE(objChunkCount(size_t(1) << 30), 8u);
  EXPECT_GE(objChunkCount(size_t(1) << 30), 1u);
}

TEST_F(ObjParallel, EmptyAndFaceless) {
  for (const std::string text : {"", "\n\n", "v 1 2 3\n", "# nothing\nusemtl a\n"})
    for (const size_t chunks : kChunkCounts) EXPECT_EQ(read(text, 1).error, read(text, chunks).error) << text;
}
