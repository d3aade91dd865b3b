// apps/texel/parse.cpp — strict parsing of command-line values (parse.hpp).
#include "parse.hpp"

#include <charconv>
#include <filesystem>
#include <cmath>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "texel/error.hpp"
#include "texel/scene/names.hpp"

namespace texel::cli {

namespace {

[[noreturn]] void fail(const std::string& flag, const std::string& value, const std::string& why) {
  throw Error(flag + ": '" + value + "' " + why);
}

bool toFloat(const std::string& s, float& out) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

}  // namespace

ivec2 parseSize(const std::string& flag, const std::string& value) {
  const auto parts = split(value, 'x');
  if (parts.size() != 2) fail(flag, value, "is not WIDTHxHEIGHT (for example 1280x720)");
  ivec2 size;
  for (int i = 0; i < 2; ++i) {
    int v = 0;
    const std::string& p = parts[size_t(i)];
    auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), v);
    if (p.empty() || ec != std::errc() || ptr != p.data() + p.size())
      fail(flag, value, "is not WIDTHxHEIGHT (for example 1280x720)");
    if (v < 1 || v > 16384) fail(flag, value, "has a side outside 1..16384");
    size[i] = v;
  }
  return size;
}

vec3 parseVec3(const std::string& flag, const std::string& value) {
  const auto parts = split(value, ',');
  vec3 v;
  if (parts.size() != 3) fail(flag, value, "is not three numbers X,Y,Z");
  for (int i = 0; i < 3; ++i)
    if (!toFloat(parts[size_t(i)], v[i])) fail(flag, value, "is not three finite numbers X,Y,Z");
  return v;
}

vec4 parseColor4(const std::string& flag, const std::string& value) {
  const auto parts = split(value, ',');
  vec4 v;
  if (parts.size() != 4) fail(flag, value, "is not a colour R,G,B,A (each 0..1)");
  for (int i = 0; i < 4; ++i)
    if (!toFloat(parts[size_t(i)], v[i]) || v[i] < 0.0f || v[i] > 1.0f)
      fail(flag, value, "is not a colour R,G,B,A with each component in 0..1");
  return v;
}

vec3 parseColor(const std::string& flag, const std::string& value) {
  const auto parts = split(value, ',');
  vec3 v;
  if (parts.size() != 3) fail(flag, value, "is not a colour R,G,B (each 0..1)");
  for (int i = 0; i < 3; ++i)
    if (!toFloat(parts[size_t(i)], v[i]) || v[i] < 0.0f || v[i] > 1.0f)
      fail(flag, value, "is not a colour R,G,B with each component in 0..1");
  return v;
}

float parseFloat(const std::string& flag, const std::string& value, float lo, float hi, bool openLo, bool openHi) {
  float v;
  if (!toFloat(value, v)) fail(flag, value, "is not a number");
  if (v < lo || v > hi || (openLo && v == lo) || (openHi && v == hi)) {
    std::ostringstream range;
    range << "is outside " << (openLo ? "(" : "[") << lo << ", " << hi << (openHi ? ")" : "]");
    fail(flag, value, range.str());
  }
  return v;
}

int parseInt(const std::string& flag, const std::string& value, int lo, int hi) {
  int v = 0;
  auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (value.empty() || ec != std::errc() || ptr != value.data() + value.size()) fail(flag, value, "is not an integer");
  if (v < lo || v > hi) fail(flag, value, "is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

CullFace parseCull(const std::string& flag, const std::string& value) {
  if (value == "back") return CullFace::Back;
  if (value == "front") return CullFace::Front;
  if (value == "none") return CullFace::None;
  fail(flag, value, "is not one of back, front, none");
}

PerspectiveHint parseInterpolation(const std::string& flag, const std::string& value) {
  if (value == "perspective") return PerspectiveHint::Nicest;
  if (value == "affine") return PerspectiveHint::Fastest;
  fail(flag, value, "is not one of perspective, affine");
}

Shading parseShading(const std::string& flag, const std::string& value) {
  if (value == "unlit") return Shading::Unlit;
  if (value == "flat") return Shading::Flat;
  if (value == "gouraud") return Shading::Gouraud;
  if (value == "phong") return Shading::Phong;
  fail(flag, value, "is not one of unlit, flat, gouraud, phong");
}

// The sampler names come from the library's tables (texel/scene/names.hpp), which scene
// files read too.
template <class E>
E parseNamed(const std::string& flag, const std::string& value, std::span<const Named<E>> names) {
  if (auto v = lookupName(names, value)) return *v;
  fail(flag, value, "is not one of " + nameList(names));
}

Wrap parseWrap(const std::string& flag, const std::string& value) { return parseNamed(flag, value, wrapNames()); }

MinFilter parseMinFilter(const std::string& flag, const std::string& value) {
  return parseNamed(flag, value, minFilterNames());
}

LodLog2 parseLodLog2(const std::string& flag, const std::string& value) {
  return parseNamed(flag, value, lodLog2Names());
}

MagFilter parseMagFilter(const std::string& flag, const std::string& value) {
  return parseNamed(flag, value, magFilterNames());
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string extensionOf(const std::string& path) { return lower(std::filesystem::path(path).extension().string()); }

}  // namespace texel::cli
