// Wavefront OBJ import: the file's statements (v, vt, vn, f, usemtl, mtllib) to an indexed
// triangle mesh, one part per material. Format: Wavefront "Object Files (.obj)", File Formats
// 4.2 (1995); the text layer (statements, numbers, .mtl) is geometry/obj_reader.hpp.
//
// Two readers give the same ObjContent: ObjParser reads the statements in order (the
// reference), readInChunks (for large files) reads pieces of the text on several threads and
// merges them. finish() makes the mesh of either.
#include "texel/geometry/obj.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <limits>
#include <span>
#include <system_error>
#include <thread>
#include <unordered_map>

#include "texel/error.hpp"
#include "texel/geometry/obj_reader.hpp"
#include "texel/geometry/obj_text.hpp"
#include "texel/geometry/polygon.hpp"

namespace texel {

namespace {

namespace fs = std::filesystem;
using namespace wavefront;

// One face corner, resolved: a 0-based position, and texcoord / normal + 1 (0: none given).
struct Corner {
  uint32_t v = 0, vt = 0, vn = 0;
  bool operator==(const Corner&) const = default;
};

// OBJ indexes each attribute on its own, GL one index per vertex: each distinct (position,
// texcoord, normal) triple becomes one vertex. An open-addressing table (linear probing,
// Fibonacci hashing: the product's high bits) from the triple to its vertex. A slot holds
// only the vertex (4 bytes, so that the table stays in cache); the vertices' triples are kept
// in vertex order, which is the order the file first uses them in.
class VertexTable {
 public:
  VertexTable() { resize(12); }

  // The vertex of `c`; a new one becomes vertex corners().size().
  uint32_t find(const Corner& c) {
    if (2 * (corners_.size() + 1) > slots_.size()) resize(bits_ + 1);  // keep at most half full
    for (size_t i = slot(c);; i = (i + 1) & mask_) {
      const uint32_t vertex = slots_[i];
      if (vertex == kEmpty) {
        slots_[i] = uint32_t(corners_.size());
        corners_.push_back(c);
        return slots_[i];
      }
      if (corners_[vertex] == c) return vertex;
    }
  }

  const std::vector<Corner>& corners() const { return corners_; }  // by vertex

  // Room for `n` vertices without growing.
  void reserve(size_t n) {
    unsigned bits = bits_;
    while (2 * (n + 1) > (size_t(1) << bits)) ++bits;
    if (bits != bits_) resize(bits);
    corners_.reserve(n);
  }

 private:
  static constexpr uint32_t kEmpty = ~uint32_t(0);

  size_t slot(const Corner& c) const {
    const uint64_t h = (uint64_t(c.v) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(c.vt) * 0xC2B2AE3D27D4EB4Full) ^
                       (uint64_t(c.vn) * 0x165667B19E3779F9ull);
    return size_t((h * 0x9E3779B97F4A7C15ull) >> (64 - bits_));
  }

  void resize(unsigned bits) {
    bits_ = bits;
    mask_ = (size_t(1) << bits) - 1;
    slots_.assign(size_t(1) << bits, kEmpty);
    for (uint32_t vertex = 0; vertex < corners_.size(); ++vertex) {
      size_t i = slot(corners_[vertex]);
      while (slots_[i] != kEmpty) i = (i + 1) & mask_;
      slots_[i] = vertex;
    }
  }

  std::vector<uint32_t> slots_;
  std::vector<Corner> corners_;  // by vertex
  size_t mask_ = 0;
  unsigned bits_ = 0;
};

std::string counted(size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The attribute lists an index may refer to, for the messages.
struct Attribute {
  const char* name;    // "vertex"
  const char* plural;  // "vertices"
};
constexpr Attribute kPosition{"vertex", "vertices"}, kTexcoord{"texture coordinate", "texture coordinates"},
    kNormal{"normal", "normals"};

// A run of triangle corners after one usemtl.
struct Run {
  int slot;      // index into the usemtl names, -1: none
  size_t begin;  // first corner
};

// Faces to triangles over distinct vertices, with the runs of one material each.
struct Triangles {
  VertexTable vertices;
  std::vector<uint32_t> corners;  // three vertices per triangle, in face order
  std::vector<Run> runs;

  // A face of material `slot` whose corners index `positions`: n - 2 triangles, its winding
  // kept (the fan when convex, else ear clipping); none for a point or a line.
  void addFace(std::span<const Corner> face, int slot, const std::vector<vec3>& positions) {
    if (face.size() < 3) return;
    faceVertices_.clear();
    for (const Corner& c : face) faceVertices_.push_back(vertices.find(c));
    if (runs.empty() || runs.back().slot != slot) runs.push_back({slot, corners.size()});
    if (faceVertices_.size() == 3) {
      corners.insert(corners.end(), faceVertices_.begin(), faceVertices_.end());
      return;
    }
    polygon_.clear();
    for (const Corner& c : face) polygon_.push_back(positions[c.v]);
    polygonTriangles_.clear();
    triangulatePolygon(polygon_, polygonTriangles_);
    for (const uint32_t k : polygonTriangles_) corners.push_back(faceVertices_[k]);
  }

 private:
  std::vector<uint32_t> faceVertices_;      // reused from face to face
  std::vector<vec3> polygon_;               // a face's corner positions, when not a triangle
  std::vector<uint32_t> polygonTriangles_;  // its triangles, three indices into the face each
};

using Libraries = std::vector<std::pair<std::string, int>>;  // mtllib files (as written), their lines

// The v, vt and vn statements of a stretch of the file.
struct Counts {
  size_t v = 0, vt = 0, vn = 0;
};

// What the statements give the mesh.
struct ObjContent {
  std::vector<vec3> positions, normals;  // as the file lists them
  std::vector<vec2> texcoords;
  Triangles triangles;
  std::vector<std::string> materialNames;  // usemtl names, in order of first use
  std::vector<int> materialLines;          // the line each was first used on
  Libraries libraries;
};

// --- statements, shared by both readers -------------------------------------------------------

// Up to `want` numbers into `out`: how many there were, or -1 at the first one that is not
// a finite number (`word`). Words after those are ignored.
int readNumbers(Words& words, float* out, int want, std::string_view& word) {
  int got = 0;
  NumberKind kind;
  for (; got < want && words.nextFloat(out[got], kind, word); ++got)
    if (kind != NumberKind::Finite) return -1;
  return got;
}

// A decimal integer at p (an optional '-', 1 to 18 digits); p moves past it. False if none.
bool readIndex(const char*& p, const char* end, int64_t& value) {
  const bool negative = p != end && *p == '-';
  const char* q = negative ? p + 1 : p;
  const char* first = q;
  const char* limit = end - q > 18 ? q + 18 : end;
  int64_t v = 0;
  for (unsigned digit; q != limit && (digit = unsigned(*q) - '0') < 10; ++q) v = 10 * v + digit;
  if (q == first || (q != end && unsigned(*q) - '0' < 10)) return false;  // no digits, or too many
  value = negative ? -v : v;
  p = q;
  return true;
}

// One corner at p: v, v/vt, v//vn or v/vt/vn (an empty field: not given), up to a blank or the
// end; p moves past what it read. False when the word is not of one of those forms.
bool readCornerForm(const char*& p, const char* end, int64_t index[3], bool given[3]) {
  index[0] = index[1] = index[2] = 0;
  given[0] = true;
  given[1] = given[2] = false;
  bool ok = readIndex(p, end, index[0]);
  if (ok && p != end && *p == '/') {
    ++p;
    if (p != end && *p != '/' && !isBlank(*p)) ok = given[1] = readIndex(p, end, index[1]);
    if (ok && p != end && *p == '/') {
      ++p;
      if (p != end && !isBlank(*p)) ok = given[2] = readIndex(p, end, index[2]);
    }
  }
  return ok && (p == end || isBlank(*p));
}

// mtllib file [file…], relative to the OBJ's folder: a single name with blanks in it when that
// file exists, else blank-separated names; appended to `libraries` with the statement's line.
void addLibraries(Words& words, const std::string& path, int line, Libraries& libraries) {
  const std::string_view rest = words.rest();
  std::error_code ec;
  if (rest.find_first_of(" \t") != std::string_view::npos &&
      fs::is_regular_file(fs::path(path).parent_path() / rest, ec)) {
    libraries.emplace_back(std::string(rest), line);
    return;
  }
  for (std::string_view name = words.next(); !name.empty(); name = words.next()) libraries.emplace_back(std::string(name), line);
}

// Each .mtl once, in the order mtllib names them, its materials appended to `materials`; a
// texture path is relative to the folder of the .mtl that names it. One that cannot be read
// is a note "PATH:LINE: mtllib: …".
void readLibraries(const Libraries& libraries, const std::string& path, std::vector<Material>& materials,
                   std::vector<std::string>& notes) {
  const fs::path folder = fs::path(path).parent_path();
  std::vector<fs::path> read;
  for (const auto& [name, line] : libraries) {
    const fs::path mtl = (folder / name).lexically_normal();
    if (std::find(read.begin(), read.end(), mtl) != read.end()) continue;
    read.push_back(mtl);
    try {
      const std::string mtlText = readWholeFile(mtl.string(), "MTL");
      parseMtl(mtlText, mtl.string(), mtl.parent_path(), materials, notes);
    } catch (const Error& e) {
      notes.push_back(path + ":" + std::to_string(line) + ": mtllib: " + e.what());
    }
  }
}

// --- the reference reader: the statements in order ------------------------------------------

class ObjParser {
 public:
  ObjParser(const std::string& path, ObjContent& out) : path_(path), out_(out) {}

  void parse(std::string_view text);

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(path_ + ":" + std::to_string(line_) + ": " + what);
  }
  // `need` numbers of statement `key` (and up to `want`; words after those are ignored).
  int numbers(std::string_view key, Words& words, float* out, int need, int want) const;
  uint32_t resolve(int64_t index, size_t count, const Attribute& a) const;
  [[gnu::noinline]] uint32_t resolveOther(int64_t index, size_t count, const Attribute& a) const;  // < 1, or past
  void readCorners(std::string_view text);  // a face's corners to face_

  const std::string& path_;
  ObjContent& out_;
  int line_ = 0;
  std::vector<Corner> face_;  // reused from face to face
  int slot_ = -1;
  std::unordered_map<std::string, int> slotOf_;
};

int ObjParser::numbers(std::string_view key, Words& words, float* out, int need, int want) const {
  std::string_view word;
  const int got = readNumbers(words, out, want, word);
  if (got < 0) fail(std::string(key) + ": '" + std::string(word) + "' is not a finite number");
  if (got < need)
    fail(std::string(key) + ": expected " + counted(size_t(need), "number", "numbers") + ", found " +
         std::to_string(got));
  return got;
}

// A 1-based index, or a negative one counted back from the end of the list so far (-1: the
// last), to a 0-based one; OBJ defines attributes before the faces that use them.
uint32_t ObjParser::resolve(int64_t index, size_t count, const Attribute& a) const {
  if (index > 0 && uint64_t(index) <= count) [[likely]]
    return uint32_t(index - 1);
  return resolveOther(index, count, a);
}

uint32_t ObjParser::resolveOther(int64_t index, size_t count, const Attribute& a) const {
  if (index == 0) fail("f: index 0 is not valid (OBJ indices start at 1)");
  if (index > 0)
    fail(std::string("f: ") + a.name + " index " + std::to_string(index) + " is past the last " + a.name + " (" +
         counted(count, a.name, a.plural) + ")");
  if (index < -int64_t(count))
    fail(std::string("f: ") + a.name + " index " + std::to_string(index) + " is before the first " + a.name + " (" +
         counted(count, a.name, a.plural) + ")");
  return uint32_t(int64_t(count) + index);
}

// Blank-separated corners; each one's form is checked, then its indices.
void ObjParser::readCorners(std::string_view text) {
  face_.clear();
  const char* p = text.data();
  const char* end = p + text.size();
  while (p != end) {
    const char* word = p;
    int64_t index[3];  // v, vt, vn as written
    bool given[3];
    if (!readCornerForm(p, end, index, given)) {
      while (p != end && !isBlank(*p)) ++p;
      fail("f: '" + std::string(word, p) + "' is not a vertex reference (v, v/vt, v//vn or v/vt/vn)");
    }
    Corner c;
    c.v = resolve(index[0], out_.positions.size(), kPosition);
    if (given[1]) c.vt = resolve(index[1], out_.texcoords.size(), kTexcoord) + 1;
    if (given[2]) c.vn = resolve(index[2], out_.normals.size(), kNormal) + 1;
    face_.push_back(c);
    while (p != end && isBlank(*p)) ++p;
  }
}

void ObjParser::parse(std::string_view text) {
  StatementScanner scanner(text);
  Statement s;
  while (scanner.next(s)) {
    line_ = s.number;
    Words words(s.text);
    const std::string_view key = words.next();
    if (key == "v") {  // v x y z [w]; a w, or colours after xyz, are not used
      float p[3];
      numbers(key, words, p, 3, 3);
      out_.positions.emplace_back(p[0], p[1], p[2]);
    } else if (key == "vt") {  // vt u [v [w]]: v = 0 when absent
      float t[2] = {0.0f, 0.0f};
      numbers(key, words, t, 1, 2);
      out_.texcoords.emplace_back(t[0], t[1]);
    } else if (key == "vn") {
      float n[3];
      numbers(key, words, n, 3, 3);
      out_.normals.emplace_back(n[0], n[1], n[2]);
    } else if (key == "f") {
      readCorners(words.rest());
      out_.triangles.addFace(face_, slot_, out_.positions);
    } else if (key == "usemtl") {
      const std::string name(words.rest());
      if (name.empty()) {
        slot_ = -1;
        continue;
      }
      const auto [it, inserted] = slotOf_.try_emplace(name, int(out_.materialNames.size()));
      if (inserted) {
        out_.materialNames.push_back(name);
        out_.materialLines.push_back(line_);
      }
      slot_ = it->second;
    } else if (key == "mtllib") {
      addLibraries(words, path_, line_, out_.libraries);
    }
    // o, g, s, l, p, vp, mg, cstype, deg, curv, surf and the rest: no part of a triangle mesh.
  }
}

// --- the chunked reader -----------------------------------------------------------------------
//
// Pass 1 (a thread per chunk): its v / vt / vn / f statements counted. Then the file's lists
// are made at their full size, each chunk's part of them known. Pass 2 (a thread per chunk):
// the statements read into the chunk's parts, the faces resolved as the serial reader resolves
// them, each chunk with its own table of distinct vertices and its own triangles. Then, in
// file order, each chunk's vertices and usemtl names to the file's (a vertex new to the file
// is new at its first use in its chunk, so the first-use order is the serial one) and its runs
// joined. Pass 3 (a thread per chunk): the polygons cut (their corners may be in any chunk, so
// after pass 2), the chunk's triangles renumbered to the file's vertices. Anything wrong:
// false, and the caller reads the text in order, which names the first bad line.

constexpr int kInherited = -2;  // the slot the chunk before this one ended with

// A corner of a face of more than three: its vertex (in the chunk's table) and position.
struct PolygonCorner {
  uint32_t vertex, position;
};
struct Polygon {
  size_t firstCorner;  // into the chunk's triangle corners
  size_t begin, end;   // its PolygonCorners
};

struct Chunk {
  std::string_view text;  // whole lines
  size_t lines = 0;       // newlines in it
  Counts counts;          // its v, vt and vn statements
  size_t faces = 0;       // its f statements
  // Pass 2:
  VertexTable vertices;                    // its distinct corners (the file's indices)
  std::vector<uint32_t> corners;           // three of its vertices per triangle
  std::vector<Run> runs;                   // into its corners, in its own slots
  std::vector<Polygon> polygons;           // to be cut in pass 3
  std::vector<PolygonCorner> polygonCorners;
  std::vector<std::string> materialNames;  // its usemtl names, in order of first use
  std::vector<int> materialLines;          // their lines, counted from the chunk's start
  Libraries libraries;                     // lines counted from the chunk's start
  int lastSlot = kInherited;               // the slot in force at its end
  bool bad = false;                        // something is wrong
};

// The newlines in `s`, counted 255 bytes at a time in a byte: a loop the compiler vectorizes.
size_t newlines(std::string_view s) {
  size_t n = 0;
  for (size_t at = 0; at < s.size(); at += 255) {
    const size_t stop = std::min(s.size(), at + 255);
    uint8_t block = 0;
    for (size_t i = at; i < stop; ++i) block += uint8_t(s[i] == '\n');
    n += block;
  }
  return n;
}

// Pass 1: the statements that pass 2 reads into the file's lists, counted.
void countStatements(Chunk& c) {
  StatementScanner scanner(c.text);
  Statement s;
  while (scanner.next(s)) {
    const std::string_view key = Words(s.text).next();
    c.counts.v += key == "v";
    c.counts.vt += key == "vt";
    c.counts.vn += key == "vn";
    c.faces += key == "f";
  }
  c.lines = newlines(c.text);
}

// ObjParser::resolve's rule, without the message: false for an index it does not take.
bool toIndex(int64_t index, size_t count, uint32_t& out) {
  if (index > 0 && uint64_t(index) <= count) {
    out = uint32_t(index - 1);
    return true;
  }
  if (index < 0 && uint64_t(-index) <= count) {
    out = uint32_t(int64_t(count) + index);
    return true;
  }
  return false;
}

// ObjParser::readCorners without the messages: false when it would throw. `have`: the file's
// v, vt and vn statements so far.
bool readFace(std::string_view text, const Counts& have, std::vector<Corner>& face) {
  face.clear();
  const char* p = text.data();
  const char* end = p + text.size();
  while (p != end) {
    int64_t index[3];
    bool given[3];
    Corner c;
    if (!readCornerForm(p, end, index, given) || !toIndex(index[0], have.v, c.v) ||
        (given[1] && !toIndex(index[1], have.vt, c.vt)) || (given[2] && !toIndex(index[2], have.vn, c.vn)))
      return false;
    c.vt += given[1];
    c.vn += given[2];
    face.push_back(c);
    while (p != end && isBlank(*p)) ++p;
  }
  return true;
}

// Where pass 2 puts a chunk's v, vt and vn: the file's lists, from the chunk's first entries.
struct ChunkOutput {
  vec3* positions;
  vec2* texcoords;
  vec3* normals;
  Counts before;  // the v, vt and vn statements of the chunks before it
};

// Pass 2: ObjParser::parse's statements, into the chunk's parts of the file's lists and its
// own triangles; false at anything the serial reader would throw at.
bool readStatements(Chunk& c, const ChunkOutput& out, const std::string& path) {
  StatementScanner scanner(c.text);
  Statement s;
  std::unordered_map<std::string, int> slotOf;
  std::vector<Corner> face;
  Counts have;  // in this chunk
  int slot = kInherited;
  c.corners.reserve(3 * c.faces);  // triangles; polygons make more
  // A closed triangle mesh has about half as many vertices as faces: room for that many
  // distinct corners at once, rather than a table grown (and rehashed) five times over.
  c.vertices.reserve(c.faces / 2 + 64);
  std::string_view word;
  float x[3];
  while (scanner.next(s)) {
    Words words(s.text);
    const std::string_view key = words.next();
    if (key == "v") {
      if (have.v == c.counts.v || readNumbers(words, x, 3, word) < 3) return false;
      out.positions[have.v++] = vec3(x[0], x[1], x[2]);
    } else if (key == "vt") {
      x[1] = 0.0f;
      if (have.vt == c.counts.vt || readNumbers(words, x, 2, word) < 1) return false;
      out.texcoords[have.vt++] = vec2(x[0], x[1]);
    } else if (key == "vn") {
      if (have.vn == c.counts.vn || readNumbers(words, x, 3, word) < 3) return false;
      out.normals[have.vn++] = vec3(x[0], x[1], x[2]);
    } else if (key == "f") {
      const Counts file{out.before.v + have.v, out.before.vt + have.vt, out.before.vn + have.vn};
      if (!readFace(words.rest(), file, face)) return false;
      const size_t n = face.size();
      if (n < 3) continue;  // a point or a line: no surface
      if (c.runs.empty() || c.runs.back().slot != slot) c.runs.push_back({slot, c.corners.size()});
      if (n == 3) {
        for (const Corner& corner : face) c.corners.push_back(c.vertices.find(corner));
        continue;
      }
      c.polygons.push_back({c.corners.size(), c.polygonCorners.size(), c.polygonCorners.size() + n});
      for (const Corner& corner : face) c.polygonCorners.push_back({c.vertices.find(corner), corner.v});
      c.corners.resize(c.corners.size() + 3 * (n - 2));  // pass 3 cuts it
    } else if (key == "usemtl") {
      const std::string name(words.rest());
      if (name.empty()) {
        slot = -1;
        continue;
      }
      const auto [it, inserted] = slotOf.try_emplace(name, int(c.materialNames.size()));
      if (inserted) {
        c.materialNames.push_back(name);
        c.materialLines.push_back(s.number);
      }
      slot = it->second;
    } else if (key == "mtllib") {
      addLibraries(words, path, s.number, c.libraries);
    }
  }
  c.lastSlot = slot;
  return have.v == c.counts.v && have.vt == c.counts.vt && have.vn == c.counts.vn;
}

// Pass 3: the chunk's polygons cut (as Triangles::addFace cuts them: n - 2 triangles), then its
// triangles, in the file's vertices (`fileVertex`, empty when they are the same), to `corners`.
void cutAndRenumber(Chunk& c, const std::vector<vec3>& positions, const std::vector<uint32_t>& fileVertex,
                    uint32_t* corners) {
  std::vector<vec3> polygon;
  std::vector<uint32_t> triangles;
  for (const Polygon& p : c.polygons) {
    polygon.clear();
    for (size_t k = p.begin; k < p.end; ++k) polygon.push_back(positions[c.polygonCorners[k].position]);
    triangles.clear();
    triangulatePolygon(polygon, triangles);
    for (size_t i = 0; i < triangles.size(); ++i) c.corners[p.firstCorner + i] = c.polygonCorners[p.begin + triangles[i]].vertex;
  }
  if (fileVertex.empty())  // the first chunk: its vertices are the file's
    std::copy(c.corners.begin(), c.corners.end(), corners);
  else
    for (size_t i = 0; i < c.corners.size(); ++i) corners[i] = fileVertex[c.corners[i]];
}

// Does this line (no newline) continue on the next one? StatementScanner's rule: a backslash
// at its end, blanks after it aside, and no comment on it.
bool continues(std::string_view line) {
  if (line.find('#') != std::string_view::npos) return false;
  while (!line.empty() && isBlank(line.back())) line.remove_suffix(1);
  return !line.empty() && line.back() == '\\';
}

// The first line start after `at` where a chunk may begin: not after a line that continues,
// nor before a byte-order mark (the scanner skips one at the start of its text only).
size_t chunkStart(std::string_view text, size_t at) {
  for (size_t newline = text.find('\n', at); newline != std::string_view::npos; newline = text.find('\n', newline + 1)) {
    const size_t lineStart = newline == 0 ? 0 : text.find_last_of('\n', newline - 1) + 1;  // npos + 1 = 0
    if (!continues(text.substr(lineStart, newline - lineStart)) && text.substr(newline + 1, 3) != "\xEF\xBB\xBF")
      return newline + 1;
  }
  return text.size();
}

// Runs job(i) for i in [0, n) on up to one thread per hardware thread (this one among them),
// each taking the next i until none is left, and waits for all; then rethrows the first job's
// exception, if any threw.
template <class Job>
void onThreads(size_t n, const Job& job) {
  std::vector<std::exception_ptr> errors(n);
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t i; (i = next.fetch_add(1, std::memory_order_relaxed)) < n;) {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const size_t threads = std::min<size_t>(n, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> helpers;
  helpers.reserve(threads);
  for (size_t t = 1; t < threads; ++t) {
    try {
      helpers.emplace_back(work);
    } catch (const std::system_error&) {  // no more threads to be had: those there are do it
      break;
    }
  }
  work();
  for (std::thread& t : helpers) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

// `text` in `n` chunks; false when something in it is wrong (`out` is then to be discarded).
bool readInChunks(std::string_view text, const std::string& path, size_t n, ObjContent& out) {
  std::vector<Chunk> chunks;
  for (size_t begin = 0, i = 1; begin < text.size(); ++i) {
    const size_t end = i >= n ? text.size() : chunkStart(text, std::max(begin, text.size() / n * i));
    chunks.emplace_back().text = text.substr(begin, end - begin);
    begin = end;
  }
  if (chunks.empty()) return true;  // no statements

  onThreads(chunks.size(), [&](size_t i) { countStatements(chunks[i]); });
  std::vector<ChunkOutput> parts(chunks.size());
  Counts total;
  for (size_t i = 0; i < chunks.size(); ++i) {
    parts[i].before = total;
    total.v += chunks[i].counts.v;
    total.vt += chunks[i].counts.vt;
    total.vn += chunks[i].counts.vn;
  }
  constexpr size_t kMost = std::numeric_limits<uint32_t>::max() - 1;  // Corner's texcoord and normal + 1
  if (total.v > kMost || total.vt > kMost || total.vn > kMost) return false;
  out.positions.resize(total.v);
  out.texcoords.resize(total.vt);
  out.normals.resize(total.vn);
  for (size_t i = 0; i < chunks.size(); ++i) {
    parts[i].positions = out.positions.data() + parts[i].before.v;
    parts[i].texcoords = out.texcoords.data() + parts[i].before.vt;
    parts[i].normals = out.normals.data() + parts[i].before.vn;
  }

  onThreads(chunks.size(), [&](size_t i) { chunks[i].bad = !readStatements(chunks[i], parts[i], path); });
  if (std::any_of(chunks.begin(), chunks.end(), [](const Chunk& c) { return c.bad; })) return false;

  // In file order: vertices, usemtl names, mtllib files and runs to the file's. The first
  // chunk's vertices are the file's first ones, as they are.
  Triangles& file = out.triangles;
  size_t vertices = 0;
  for (const Chunk& c : chunks) vertices += c.vertices.corners().size();
  file.vertices = std::move(chunks[0].vertices);
  file.vertices.reserve(vertices);
  std::unordered_map<std::string, int> slotOf;
  std::vector<std::vector<uint32_t>> fileVertex(chunks.size());  // a chunk's vertex to the file's (none: the same)
  std::vector<size_t> firstCorner(chunks.size());
  size_t lines = 0, corners = 0;
  int slot = -1;  // in force at the chunk's start
  for (size_t i = 0; i < chunks.size(); ++i) {
    Chunk& c = chunks[i];
    std::vector<int> fileSlot(c.materialNames.size());
    for (size_t j = 0; j < c.materialNames.size(); ++j) {
      const auto [it, inserted] = slotOf.try_emplace(c.materialNames[j], int(out.materialNames.size()));
      if (inserted) {
        out.materialNames.push_back(c.materialNames[j]);
        out.materialLines.push_back(int(lines) + c.materialLines[j]);
      }
      fileSlot[j] = it->second;
    }
    const auto slotOfFile = [&](int s) { return s == kInherited ? slot : s < 0 ? s : fileSlot[size_t(s)]; };
    for (auto& [name, line] : c.libraries) out.libraries.emplace_back(std::move(name), int(lines) + line);
    if (i > 0) {
      fileVertex[i].reserve(c.vertices.corners().size());
      for (const Corner& v : c.vertices.corners()) fileVertex[i].push_back(file.vertices.find(v));
    }
    for (const Run& r : c.runs) {
      const int s = slotOfFile(r.slot);
      if (file.runs.empty() || file.runs.back().slot != s) file.runs.push_back({s, corners + r.begin});
    }
    slot = slotOfFile(c.lastSlot);
    firstCorner[i] = corners;
    corners += c.corners.size();
    lines += c.lines;
  }

  file.corners.resize(corners);
  onThreads(chunks.size(), [&](size_t i) {
    cutAndRenumber(chunks[i], out.positions, fileVertex[i], file.corners.data() + firstCorner[i]);
  });
  return true;
}

// --- the mesh ---------------------------------------------------------------------------------

Mesh finish(ObjContent& obj, const std::string& path, std::string* warnings) {
  Mesh mesh;
  const std::vector<Corner>& vertices = obj.triangles.vertices.corners();
  bool anyTexcoord = false, anyNormal = false;
  mesh.positions.reserve(vertices.size());
  mesh.texcoords.reserve(vertices.size());
  mesh.normals.reserve(vertices.size());
  for (const Corner& c : vertices) {
    mesh.positions.push_back(obj.positions[c.v]);
    mesh.texcoords.push_back(c.vt ? obj.texcoords[c.vt - 1] : vec2(0.0f));
    mesh.normals.push_back(c.vn ? obj.normals[c.vn - 1] : vec3(0.0f));
    anyTexcoord |= c.vt != 0;
    anyNormal |= c.vn != 0;
  }

  std::vector<std::string> notes;
  readLibraries(obj.libraries, path, mesh.materials, notes);
  std::unordered_map<std::string, int> materialIndex;  // the first material of a name wins
  for (size_t i = 0; i < mesh.materials.size(); ++i) materialIndex.try_emplace(mesh.materials[i].name, int(i));
  std::vector<int> materialOfSlot;
  for (size_t i = 0; i < obj.materialNames.size(); ++i) {
    const auto it = materialIndex.find(obj.materialNames[i]);
    materialOfSlot.push_back(it == materialIndex.end() ? -1 : it->second);
    if (it == materialIndex.end())
      notes.push_back(path + ":" + std::to_string(obj.materialLines[i]) + ": usemtl: no .mtl defines material '" +
                      obj.materialNames[i] + "' (its faces get the default material)");
  }
  if (warnings) {
    warnings->clear();
    for (const std::string& n : notes) *warnings += (warnings->empty() ? "" : "\n") + n;
  }
  std::vector<uint32_t>& corners = obj.triangles.corners;
  if (corners.empty()) throw Error(path + ": no faces");

  // One part per material, in ascending material order (-1, the default, first); a part's
  // triangles in face order.
  const auto materialOf = [&](const Run& r) { return r.slot < 0 ? -1 : materialOfSlot[size_t(r.slot)]; };
  const std::vector<Run>& runs = obj.triangles.runs;
  const size_t total = corners.size();
  const auto endOf = [&](size_t r) { return r + 1 < runs.size() ? runs[r + 1].begin : total; };
  std::vector<std::pair<int, size_t>> order;  // (material, run)
  for (size_t r = 0; r < runs.size(); ++r) order.emplace_back(materialOf(runs[r]), r);
  std::sort(order.begin(), order.end());  // by material, then run: face order kept within one
  if (order.front().first == order.back().first) {
    mesh.indices = std::move(corners);
  } else {
    mesh.indices.reserve(corners.size());
    for (const auto& [material, r] : order)
      mesh.indices.insert(mesh.indices.end(), corners.begin() + ptrdiff_t(runs[r].begin),
                          corners.begin() + ptrdiff_t(endOf(r)));
  }
  size_t at = 0;
  for (size_t i = 0; i < order.size();) {
    const int material = order[i].first;
    size_t count = 0;
    for (; i < order.size() && order[i].first == material; ++i)
      count += endOf(order[i].second) - runs[order[i].second].begin;
    mesh.parts.push_back({uint32_t(at), uint32_t(count), material});
    at += count;
  }

  if (!anyTexcoord) mesh.texcoords.clear();
  if (!anyNormal) {
    computeNormals(mesh);
  } else if (std::find(mesh.normals.begin(), mesh.normals.end(), vec3(0.0f)) != mesh.normals.end()) {
    // Faces that gave no normal (or a zero one) get the computed smooth normal.
    Mesh computed;
    computed.positions = mesh.positions;
    computed.indices = mesh.indices;
    computeNormals(computed);
    for (size_t i = 0; i < mesh.normals.size(); ++i)
      if (mesh.normals[i] == vec3(0.0f)) mesh.normals[i] = computed.normals[i];
  }
  validate(mesh, path);
  return mesh;
}

}  // namespace

Mesh wavefront::parseObj(std::string_view text, const std::string& path, size_t chunks, std::string* warnings) {
  if (chunks > 1)
    if (std::optional<Mesh> mesh = parseObjInChunks(text, path, chunks, warnings)) return std::move(*mesh);
  ObjContent content;
  ObjParser(path, content).parse(text);
  return finish(content, path, warnings);
}

std::optional<Mesh> wavefront::parseObjInChunks(std::string_view text, const std::string& path, size_t chunks,
                                                std::string* warnings) {
  ObjContent content;
  if (!readInChunks(text, path, chunks, content)) return std::nullopt;
  return finish(content, path, warnings);
}

size_t wavefront::objChunkCount(size_t bytes) {
  constexpr size_t kSerialBelow = size_t(256) << 10, kChunkAtLeast = size_t(128) << 10;
  if (bytes < kSerialBelow) return 1;
  const unsigned threads = std::thread::hardware_concurrency();  // 0: unknown
  return std::max<size_t>(1, std::min<size_t>({threads == 0 ? 2 : threads, 8, bytes / kChunkAtLeast}));
}

std::vector<Material> wavefront::leadingObjMaterials(std::string_view text, const std::string& path) {
  Libraries libraries;
  StatementScanner scanner(text);
  Statement s;
  while (scanner.next(s)) {
    Words words(s.text);
    const std::string_view key = words.next();
    if (key == "v" || key == "vt" || key == "vn" || key == "f") break;  // the geometry begins
    if (key == "mtllib") addLibraries(words, path, s.number, libraries);
  }
  std::vector<Material> materials;
  std::vector<std::string> notes;
  readLibraries(libraries, path, materials, notes);
  return materials;
}

Mesh loadObj(const std::string& path, std::string* warnings) {
  const std::string text = readWholeFile(path, "OBJ");
  return wavefront::parseObj(text, path, wavefront::objChunkCount(text.size()), warnings);
}

}  // namespace texel
