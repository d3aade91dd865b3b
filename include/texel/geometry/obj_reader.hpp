// texel/geometry/obj_reader.hpp — reading Wavefront's text files (.obj and .mtl): the
// statement scanner and numbers the OBJ reader (geometry/obj.hpp) is built on, and the .mtl
// material library reader.
//
// Both formats are lines of "keyword arguments…" (Wavefront "Object Files (.obj)" and "Material
// Library File (.mtl)", File Formats 4.2, 1995): `#` begins a comment that runs to the line's
// end, a backslash at a line's end joins the next line to it, and CR LF ends a line as LF does.
// Numbers are decimal, read with std::from_chars: correctly rounded to the nearest float.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "texel/geometry/mesh.hpp"

namespace texel::wavefront {

// The whole file, read in one go. Throws texel::Error "PATH: cannot open file" or "PATH: is a
// folder, not an KIND file" (KIND: "OBJ", "MTL").
std::string readWholeFile(const std::string& path, const char* kind);

inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// One statement: a line with its comment and the blanks around it removed, continuation lines
// joined (each backslash-newline becomes a blank). `number` is the line it begins on (1-based).
struct Statement {
  std::string_view text;
  int number = 0;
};

// Walks a file's text statement by statement; blank and comment-only lines are skipped.
class StatementScanner {
 public:
  explicit StatementScanner(std::string_view text);
  bool next(Statement& statement);  // false at the end of the text

 private:
  const char* p_;
  const char* end_;
  int line_ = 0;           // the last line read
  std::string joined_;     // a statement that continued over several lines
};

// A whole word as a float, correctly rounded (std::from_chars, round to nearest even): decimal
// forms "1", "-0.5", ".5", "5.", "+2", "1e-3"; a value past the largest float rounds to
// infinity and one below half the smallest subnormal to zero, as IEEE 754 rounding does.
// Finite = a number; NotFinite = "nan"/"inf" spelled out; NotANumber = anything else.
enum class NumberKind { Finite, NotFinite, NotANumber };
NumberKind parseFloat(std::string_view word, float& value);
// The same for the word that begins at `p` (and ends at a blank or `end`): returns its end.
const char* readFloat(const char* p, const char* end, float& value, NumberKind& kind);

// The blank-separated words of a statement.
class Words {
 public:
  explicit Words(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}
  // The next word, or an empty view at the end.
  std::string_view next() {
    while (p_ != end_ && isBlank(*p_)) ++p_;
    const char* b = p_;
    while (p_ != end_ && !isBlank(*p_)) ++p_;
    return {b, size_t(p_ - b)};
  }
  // What is left, without the blanks around it (a file name may hold blanks).
  std::string_view rest() const {
    const char* b = p_;
    const char* e = end_;
    while (b != e && isBlank(*b)) ++b;
    while (e != b && isBlank(e[-1])) --e;
    return {b, size_t(e - b)};
  }
  // The next word read as a float (readFloat); false at the end. `word`: the word read.
  bool nextFloat(float& value, NumberKind& kind, std::string_view& word) {
    while (p_ != end_ && isBlank(*p_)) ++p_;
    if (p_ == end_) return false;
    const char* b = p_;
    p_ = readFloat(p_, end_, value, kind);
    word = {b, size_t(p_ - b)};
    return true;
  }

 private:
  const char* p_;
  const char* end_;
};

// A whole word as a decimal integer (an optional '-' then digits); false otherwise, or when
// it does not fit in 64 bits.
bool parseInteger(std::string_view word, int64_t& value);

// Case-insensitive keyword match (MTL exporters differ: map_Kd, map_kd, MAP_KD).
bool sameKeyword(std::string_view a, std::string_view b);

// --- .mtl -----------------------------------------------------------------------------------

// A texture-map statement's arguments, "[options] file": the options (-blendu on, -bm 2.5,
// -o u [v [w]], -s u [v [w]], -t u [v [w]], -mm base gain, -clamp on, …) take their
// documented number of arguments; the file name is the rest (it may hold blanks).
struct TextureStatement {
  std::string file;
  float bumpMultiplier = 1.0f;  // -bm
  bool hasBumpMultiplier = false;
};
// Returns an empty string, or what is wrong (one line, no file prefix).
std::string parseTextureStatement(std::string_view arguments, TextureStatement& out);

// Reads the materials of one .mtl text and appends them to `materials` in file order: newmtl,
// Kd (base colour), d / Tr (its alpha; d wins), map_Kd (base-colour texture), norm, map_Bump
// or bump (normal texture; norm wins, bump's -bm is the normal scale). Texture paths are made
// relative to `folder` (the .mtl's). Problems are warnings "NAME:LINE: …" added to `warnings`;
// statements it does not use are ignored.
void parseMtl(std::string_view text, const std::string& name, const std::filesystem::path& folder,
              std::vector<Material>& materials, std::vector<std::string>& warnings);

}  // namespace texel::wavefront
