// Wavefront text files (.obj, .mtl): the statement scanner, correctly rounded numbers
// (std::from_chars) and the .mtl material library reader. Format: Wavefront "Object Files
// (.obj)" and "Material Library File (.mtl)", File Formats 4.2 (1995).
#include "texel/geometry/obj_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

#include "texel/error.hpp"

namespace texel::wavefront {

namespace fs = std::filesystem;

std::string readWholeFile(const std::string& path, const char* kind) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path + ": is a folder, not an " + kind + " file");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw Error(path + ": cannot open file");
  std::string data;
  const uintmax_t size = fs::file_size(path, ec);
  if (!ec) data.resize(size_t(size));
  size_t got = std::fread(data.data(), 1, data.size(), file.get());
  data.resize(got);
  // A file that is not what its size said (growing, or a pipe): read on to its end.
  char chunk[65536];
  while ((got = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) data.append(chunk, got);
  if (std::ferror(file.get())) throw Error(path + ": cannot read file");
  return data;
}

// --- statements -----------------------------------------------------------------------------

namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

StatementScanner::StatementScanner(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {
  if (text.size() >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;  // a UTF-8 byte-order mark
}

bool StatementScanner::next(Statement& statement) {
  joined_.clear();
  int first = 0;  // the line a continued statement began on
  while (p_ != end_) {
    const char* b = p_;
    const char* newline = static_cast<const char*>(std::memchr(b, '\n', size_t(end_ - b)));
    const char* e = newline ? newline : end_;
    p_ = newline ? newline + 1 : end_;
    ++line_;
    // '#' to the line's end is a comment; a backslash inside a comment joins nothing.
    const char* hash = static_cast<const char*>(std::memchr(b, '#', size_t(e - b)));
    if (hash) e = hash;
    while (b != e && isBlank(*b)) ++b;
    while (e != b && isBlank(e[-1])) --e;
    if (!hash && e != b && e[-1] == '\\') {  // continues on the next line
      if (first == 0) first = line_;
      joined_.append(b, e - 1);
      joined_ += ' ';
      continue;
    }
    if (first != 0) {
      joined_.append(b, e);
      const std::string_view text = trimmed(joined_);
      if (text.empty()) {
        joined_.clear();
        first = 0;
        continue;
      }
      statement = {text, first};
      return true;
    }
    if (b == e) continue;
    statement = {std::string_view(b, size_t(e - b)), line_};
    return true;
  }
  if (first != 0) {  // the last line ended with a backslash
    const std::string_view text = trimmed(joined_);
    if (!text.empty()) {
      statement = {text, first};
      return true;
    }
  }
  return false;
}

// --- numbers --------------------------------------------------------------------------------

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// from_chars reports a number whose nearest float is infinite or zero as out of range (it
// returns subnormals): tells which, from the decimal exponent of the first significant digit.
float outOfRangeValue(const char* b, const char* e) {
  const bool negative = *b == '-';
  const char* p = negative ? b + 1 : b;
  const char* intEnd = p;
  while (intEnd != e && isDigit(*intEnd)) ++intEnd;
  const char* firstDigit = p;
  while (firstDigit != intEnd && *firstDigit == '0') ++firstDigit;
  int64_t exponent;  // d.ddd x 10^exponent
  const char* q = intEnd;
  if (firstDigit != intEnd) {
    exponent = int64_t(intEnd - firstDigit) - 1;
  } else {
    if (q != e && *q == '.') ++q;
    int64_t zeros = 0;
    while (q != e && *q == '0') ++q, ++zeros;
    exponent = -(zeros + 1);
  }
  while (q != e && *q != 'e' && *q != 'E') ++q;
  if (q != e) {
    const char* x = q + 1;
    if (x != e && *x == '+') ++x;
    int64_t power = 0;
    if (std::from_chars(x, e, power).ec != std::errc{}) power = (x != e && *x == '-') ? -(int64_t(1) << 40) : int64_t(1) << 40;
    power = std::clamp(power, -(int64_t(1) << 40), int64_t(1) << 40);
    exponent += power;
  }
  const float magnitude = exponent >= 0 ? std::numeric_limits<float>::infinity() : 0.0f;
  return negative ? -magnitude : magnitude;
}

}  // namespace

const char* readFloat(const char* p, const char* end, float& value, NumberKind& kind) {
  const auto wordEnd = [end](const char* q) {
    while (q != end && !isBlank(*q)) ++q;
    return q;
  };
  kind = NumberKind::NotANumber;
  const char* b = p;
  if (b != end && *b == '+') {  // from_chars takes no '+' sign
    ++b;
    if (b != end && (*b == '+' || *b == '-')) return wordEnd(b);
  }
  float v = 0.0f;
  // chars_format::general: decimal with an optional exponent; hexadecimal is not taken.
  const auto [stop, ec] = std::from_chars(b, end, v, std::chars_format::general);
  if (stop == b) return wordEnd(b);                          // no number at all
  if (stop != end && !isBlank(*stop)) return wordEnd(stop);  // a number, then more of the word
  if (ec == std::errc::result_out_of_range) {
    value = outOfRangeValue(b, stop);
    kind = NumberKind::Finite;
  } else if (ec == std::errc{}) {
    kind = std::isfinite(v) ? NumberKind::Finite : NumberKind::NotFinite;  // "nan", "inf" spelled out
    if (kind == NumberKind::Finite) value = v;
  }
  return stop;
}

NumberKind parseFloat(std::string_view word, float& value) {
  NumberKind kind;
  const char* end = word.data() + word.size();
  if (word.empty() || readFloat(word.data(), end, value, kind) != end) return NumberKind::NotANumber;
  return kind;
}

bool parseInteger(std::string_view word, int64_t& value) {
  const char* e = word.data() + word.size();
  const auto [p, ec] = std::from_chars(word.data(), e, value);
  return ec == std::errc{} && p == e && !word.empty();
}

bool sameKeyword(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

// --- texture map options --------------------------------------------------------------------

namespace {

// The texture map options of the .mtl format and how many arguments each takes.
struct TextureOption {
  std::string_view name;
  int minArguments, maxArguments;
  bool numeric;
};
constexpr TextureOption kTextureOptions[] = {
    {"-blendu", 1, 1, false}, {"-blendv", 1, 1, false}, {"-cc", 1, 1, false},     {"-clamp", 1, 1, false},
    {"-imfchan", 1, 1, false}, {"-type", 1, 1, false},  {"-texres", 1, 1, false}, {"-bm", 1, 1, true},
    {"-boost", 1, 1, true},    {"-mm", 2, 2, true},     {"-o", 1, 3, true},       {"-s", 1, 3, true},
    {"-t", 1, 3, true},
};

}  // namespace

std::string parseTextureStatement(std::string_view arguments, TextureStatement& out) {
  Words words(arguments);
  for (;;) {
    const std::string_view rest = words.rest();
    if (rest.empty()) return "no file name";
    const Words beforeOption = words;
    const std::string_view name = words.next();
    const TextureOption* option = nullptr;
    for (const TextureOption& o : kTextureOptions)
      if (sameKeyword(name, o.name)) option = &o;
    if (!option) {  // not an option (a file name may begin with '-'): the rest is the file
      out.file = std::string(beforeOption.rest());
      return {};
    }
    for (int i = 0; i < option->maxArguments; ++i) {
      const Words beforeArgument = words;
      const std::string_view argument = words.next();
      if (argument.empty()) {
        if (i < option->minArguments)
          return std::string(option->name) + " needs " + std::to_string(option->minArguments) +
                 (option->minArguments == 1 ? " value" : " values");
        break;
      }
      if (!option->numeric) continue;
      float v = 0.0f;
      if (parseFloat(argument, v) != NumberKind::Finite) {
        if (i < option->minArguments)
          return std::string(option->name) + ": '" + std::string(argument) + "' is not a number";
        words = beforeArgument;  // an optional value absent: this word begins the file name
        break;
      }
      if (option->name == "-bm") {
        out.bumpMultiplier = v;
        out.hasBumpMultiplier = true;
      }
    }
  }
}

// --- .mtl -----------------------------------------------------------------------------------

void parseMtl(std::string_view text, const std::string& name, const fs::path& folder, std::vector<Material>& materials,
              std::vector<std::string>& warnings) {
  StatementScanner scanner(text);
  Statement s;
  const auto warn = [&](const std::string& what) {
    warnings.push_back(name + ":" + std::to_string(s.number) + ": " + what);
  };
  Material* m = nullptr;
  bool hasD = false, hasNorm = false;
  // Reads 1..3 numbers after `key`; false (with a warning) if one is not a number.
  const auto numbers = [&](std::string_view key, Words& words, float* out, int want, int need) {
    int got = 0;
    for (; got < want; ++got) {
      const std::string_view word = words.next();
      if (word.empty()) break;
      if (parseFloat(word, out[got]) != NumberKind::Finite) {
        warn(std::string(key) + ": '" + std::string(word) + "' is not a finite number");
        return -1;
      }
    }
    if (got < need) {
      warn(std::string(key) + ": expected a number");
      return -1;
    }
    return got;
  };
  const auto texture = [&](std::string_view key, const Words& words, TextureStatement& t) {
    const std::string problem = parseTextureStatement(words.rest(), t);
    if (!problem.empty()) warn(std::string(key) + ": " + problem);
    return problem.empty();
  };
  while (scanner.next(s)) {
    Words words(s.text);
    const std::string_view key = words.next();
    if (sameKeyword(key, "newmtl")) {
      m = &materials.emplace_back();
      m->name = std::string(words.rest());
      hasD = hasNorm = false;
      continue;
    }
    if (!m) continue;  // before the first newmtl: of no material
    if (sameKeyword(key, "Kd")) {
      // Kd r [g b] (g = b = r when only r is given); "Kd spectral file" and "Kd xyz x y z"
      // are other colour spaces, not used.
      const std::string_view first = Words(words).next();
      if (sameKeyword(first, "spectral") || sameKeyword(first, "xyz")) continue;
      float rgb[3];
      const int got = numbers(key, words, rgb, 3, 1);
      if (got < 0) continue;
      if (got == 2) {
        warn("Kd: expected 1 or 3 numbers, found 2");
        continue;
      }
      if (got == 1) rgb[1] = rgb[2] = rgb[0];
      m->baseColor = vec4(rgb[0], rgb[1], rgb[2], m->baseColor.a);
    } else if (sameKeyword(key, "d")) {  // d [-halo] factor: 1 opaque, 0 fully dissolved
      Words probe = words;
      if (sameKeyword(probe.next(), "-halo")) words = probe;
      float a;
      if (numbers(key, words, &a, 1, 1) < 0) continue;
      m->baseColor.a = a;
      hasD = true;
    } else if (sameKeyword(key, "Tr")) {  // transparency, 1 - d; d wins when both are given
      float t;
      if (numbers(key, words, &t, 1, 1) < 0 || hasD) continue;
      m->baseColor.a = 1.0f - t;
    } else if (sameKeyword(key, "map_Kd")) {
      TextureStatement t;
      if (texture(key, words, t)) m->baseColorTexture.path = (folder / t.file).string();
    } else if (sameKeyword(key, "norm")) {  // a tangent-space normal map; wins over bump
      TextureStatement t;
      if (!texture(key, words, t)) continue;
      m->normalTexture.path = (folder / t.file).string();
      m->normalScale = 1.0f;
      hasNorm = true;
    } else if (sameKeyword(key, "map_Bump") || sameKeyword(key, "bump")) {
      // A height map to Blinn's bump mapping, a normal map to most exporters: kept as the
      // material's normal texture, its -bm multiplier as the scale.
      TextureStatement t;
      if (!texture(key, words, t) || hasNorm) continue;
      m->normalTexture.path = (folder / t.file).string();
      m->normalScale = t.hasBumpMultiplier ? t.bumpMultiplier : 1.0f;
    }
  }
}

}  // namespace texel::wavefront
