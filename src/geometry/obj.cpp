// Wavefront OBJ import: the file's statements (v, vt, vn, f, usemtl, mtllib) to an indexed
// triangle mesh, one part per material. Format: Wavefront "Object Files (.obj)", File Formats
// 4.2 (1995); the text layer (statements, numbers, .mtl) is geometry/obj_reader.hpp.
#include "texel/geometry/obj.hpp"

#include <algorithm>
#include <filesystem>
#include <unordered_map>

#include "texel/error.hpp"
#include "texel/geometry/obj_reader.hpp"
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

  // The vertex of `c`; when `c` is new it becomes vertex vertexCount() and `inserted` is set.
  uint32_t find(const Corner& c, bool& inserted) {
    if (2 * (corners_.size() + 1) > slots_.size()) resize(bits_ + 1);  // keep at most half full
    for (size_t i = slot(c);; i = (i + 1) & mask_) {
      const uint32_t vertex = slots_[i];
      if (vertex == kEmpty) {
        slots_[i] = uint32_t(corners_.size());
        corners_.push_back(c);
        inserted = true;
        return slots_[i];
      }
      if (corners_[vertex] == c) {
        inserted = false;
        return vertex;
      }
    }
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

// The file's statements, read.
class ObjParser {
 public:
  explicit ObjParser(const std::string& path) : path_(path) {}

  void parse(std::string_view text, Mesh& mesh);

  std::vector<uint32_t> corners;  // three per triangle, in face order
  std::vector<Run> runs;
  std::vector<std::string> materialNames;  // usemtl names, in order of first use
  std::vector<int> materialLines;          // the line each was first used on
  std::vector<std::pair<std::string, int>> libraries;  // mtllib files (as written) and their lines
  bool anyTexcoord = false, anyNormal = false;

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(path_ + ":" + std::to_string(line_) + ": " + what);
  }
  // `need` numbers of statement `key` (and up to `want`; words after those are ignored).
  int numbers(std::string_view key, Words& words, float* out, int need, int want) const;
  uint32_t resolve(int64_t index, size_t count, const Attribute& a) const;
  [[gnu::noinline]] uint32_t resolveOther(int64_t index, size_t count, const Attribute& a) const;  // < 1, or past
  void readCorners(std::string_view text);  // a face's corners to face_
  void face(Words& words, Mesh& mesh);

  const std::string& path_;
  int line_ = 0;
  std::vector<vec3> positions_, normals_;  // as the file lists them
  std::vector<vec2> texcoords_;
  VertexTable vertexOf_;
  std::vector<Corner> face_;  // reused from face to face
  std::vector<uint32_t> faceVertices_;
  std::vector<vec3> polygon_;               // a face's corner positions, when not a triangle
  std::vector<uint32_t> polygonTriangles_;  // its triangles, three indices into face_ each
  int slot_ = -1;
  std::unordered_map<std::string, int> slotOf_;
};

int ObjParser::numbers(std::string_view key, Words& words, float* out, int need, int want) const {
  int got = 0;
  NumberKind kind;
  std::string_view word;
  for (; got < want && words.nextFloat(out[got], kind, word); ++got)
    if (kind != NumberKind::Finite) fail(std::string(key) + ": '" + std::string(word) + "' is not a finite number");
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

// Corners v, v/vt, v//vn or v/vt/vn (an empty field: none given), blank-separated.
void ObjParser::readCorners(std::string_view text) {
  face_.clear();
  const char* p = text.data();
  const char* end = p + text.size();
  while (p != end) {
    const char* word = p;
    int64_t index[3] = {0, 0, 0};  // v, vt, vn as written
    bool given[3] = {true, false, false};
    bool ok = readIndex(p, end, index[0]);
    if (ok && p != end && *p == '/') {
      ++p;
      if (p != end && *p != '/' && !isBlank(*p)) ok = given[1] = readIndex(p, end, index[1]);
      if (ok && p != end && *p == '/') {
        ++p;
        if (p != end && !isBlank(*p)) ok = given[2] = readIndex(p, end, index[2]);
      }
    }
    if (!ok || (p != end && !isBlank(*p))) {  // the form first, then the indices
      while (p != end && !isBlank(*p)) ++p;
      fail("f: '" + std::string(word, p) + "' is not a vertex reference (v, v/vt, v//vn or v/vt/vn)");
    }
    Corner c;
    c.v = resolve(index[0], positions_.size(), kPosition);
    if (given[1]) c.vt = resolve(index[1], texcoords_.size(), kTexcoord) + 1;
    if (given[2]) c.vn = resolve(index[2], normals_.size(), kNormal) + 1;
    face_.push_back(c);
    while (p != end && isBlank(*p)) ++p;
  }
}

void ObjParser::face(Words& words, Mesh& mesh) {
  readCorners(words.rest());
  if (face_.size() < 3) return;  // a point or a line: no surface
  faceVertices_.clear();
  for (const Corner& c : face_) {
    bool inserted = false;
    const uint32_t vertex = vertexOf_.find(c, inserted);
    if (inserted) {
      mesh.positions.push_back(positions_[c.v]);
      mesh.texcoords.push_back(c.vt ? texcoords_[c.vt - 1] : vec2(0.0f));
      mesh.normals.push_back(c.vn ? normals_[c.vn - 1] : vec3(0.0f));
      anyTexcoord |= c.vt != 0;
      anyNormal |= c.vn != 0;
    }
    faceVertices_.push_back(vertex);
  }
  if (runs.empty() || runs.back().slot != slot_) runs.push_back({slot_, corners.size()});
  if (faceVertices_.size() == 3) {
    corners.insert(corners.end(), faceVertices_.begin(), faceVertices_.end());
    return;
  }
  // A polygon: n - 2 triangles, its winding kept (the fan when convex, else ear clipping).
  polygon_.clear();
  for (const Corner& c : face_) polygon_.push_back(positions_[c.v]);
  polygonTriangles_.clear();
  triangulatePolygon(polygon_, polygonTriangles_);
  for (const uint32_t k : polygonTriangles_) corners.push_back(faceVertices_[k]);
}

void ObjParser::parse(std::string_view text, Mesh& mesh) {
  StatementScanner scanner(text);
  Statement s;
  while (scanner.next(s)) {
    line_ = s.number;
    Words words(s.text);
    const std::string_view key = words.next();
    if (key == "v") {  // v x y z [w]; a w, or colours after xyz, are not used
      float p[3];
      numbers(key, words, p, 3, 3);
      positions_.emplace_back(p[0], p[1], p[2]);
    } else if (key == "vt") {  // vt u [v [w]]: v = 0 when absent
      float t[2] = {0.0f, 0.0f};
      numbers(key, words, t, 1, 2);
      texcoords_.emplace_back(t[0], t[1]);
    } else if (key == "vn") {
      float n[3];
      numbers(key, words, n, 3, 3);
      normals_.emplace_back(n[0], n[1], n[2]);
    } else if (key == "f") {
      face(words, mesh);
    } else if (key == "usemtl") {
      const std::string name(words.rest());
      if (name.empty()) {
        slot_ = -1;
        continue;
      }
      const auto [it, inserted] = slotOf_.try_emplace(name, int(materialNames.size()));
      if (inserted) {
        materialNames.push_back(name);
        materialLines.push_back(line_);
      }
      slot_ = it->second;
    } else if (key == "mtllib") {  // mtllib file [file…]: relative to the OBJ's folder
      const std::string_view rest = words.rest();
      std::error_code ec;
      // A single name with blanks in it, when that file exists; else blank-separated names.
      if (rest.find_first_of(" \t") != std::string_view::npos &&
          fs::is_regular_file(fs::path(path_).parent_path() / rest, ec)) {
        libraries.emplace_back(std::string(rest), line_);
        continue;
      }
      for (std::string_view name = words.next(); !name.empty(); name = words.next())
        libraries.emplace_back(std::string(name), line_);
    }
    // o, g, s, l, p, vp, mg, cstype, deg, curv, surf and the rest: no part of a triangle mesh.
  }
}

}  // namespace

Mesh loadObj(const std::string& path, std::string* warnings) {
  const std::string text = readWholeFile(path, "OBJ");
  Mesh mesh;
  ObjParser obj(path);
  obj.parse(text, mesh);

  // Materials: each .mtl once, in the order mtllib names them; a texture path is relative to
  // the folder of the .mtl that names it.
  std::vector<std::string> notes;
  const fs::path folder = fs::path(path).parent_path();
  std::vector<fs::path> read;
  for (const auto& [name, line] : obj.libraries) {
    const fs::path mtl = (folder / name).lexically_normal();
    if (std::find(read.begin(), read.end(), mtl) != read.end()) continue;
    read.push_back(mtl);
    try {
      const std::string mtlText = readWholeFile(mtl.string(), "MTL");
      parseMtl(mtlText, mtl.string(), mtl.parent_path(), mesh.materials, notes);
    } catch (const Error& e) {
      notes.push_back(path + ":" + std::to_string(line) + ": mtllib: " + e.what());
    }
  }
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
  if (obj.corners.empty()) throw Error(path + ": no faces");

  // One part per material, in ascending material order (-1, the default, first); a part's
  // triangles in face order.
  const auto materialOf = [&](const Run& r) { return r.slot < 0 ? -1 : materialOfSlot[size_t(r.slot)]; };
  const std::vector<Run>& runs = obj.runs;
  const size_t total = obj.corners.size();
  const auto endOf = [&](size_t r) { return r + 1 < runs.size() ? runs[r + 1].begin : total; };
  std::vector<std::pair<int, size_t>> order;  // (material, run)
  for (size_t r = 0; r < runs.size(); ++r) order.emplace_back(materialOf(runs[r]), r);
  std::sort(order.begin(), order.end());  // by material, then run: face order kept within one
  if (order.front().first == order.back().first) {
    mesh.indices = std::move(obj.corners);
  } else {
    mesh.indices.reserve(obj.corners.size());
    for (const auto& [material, r] : order)
      mesh.indices.insert(mesh.indices.end(), obj.corners.begin() + ptrdiff_t(runs[r].begin),
                          obj.corners.begin() + ptrdiff_t(endOf(r)));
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

  if (!obj.anyTexcoord) mesh.texcoords.clear();
  if (!obj.anyNormal) {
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

}  // namespace texel
