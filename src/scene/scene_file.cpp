// Scene files (texel/scene/scene_file.hpp; the format: docs/scene-files.md): JSON read with
// nlohmann::json and checked key by key, every error one line "FILE: PATH: REASON".
#include "texel/scene/scene_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "texel/error.hpp"
#include "texel/geometry/displacement.hpp"
#include "texel/geometry/morph_targets.hpp"
#include "texel/geometry/parametric.hpp"
#include "texel/geometry/primitives.hpp"
#include "texel/geometry/projection.hpp"
#include "texel/geometry/tangents.hpp"
#include "texel/geometry/teapot.hpp"
#include "texel/geometry/terrain.hpp"
#include "texel/image/io.hpp"
#include "texel/image/procedural.hpp"
#include "texel/scene/model.hpp"
#include "texel/scene/names.hpp"
#include "texel/shading/scene_uniforms.hpp"
#include "texel/texture/procedural_environment.hpp"

namespace texel {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string key(const std::string& path, const std::string& k) { return path.empty() ? k : path + "." + k; }
std::string index(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

std::string typeName(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    case Json::value_t::number_float:
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned: return "a number";
    default: return "something else";
  }
}

std::string squote(const std::string& s) { return "'" + s + "'"; }

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// ", did you mean 'x'?" for a near miss (a typo: at most 2 edits, fewer for short words).
std::string suggestion(const std::string& word, const std::vector<std::string>& known) {
  std::string best;
  size_t bestDistance = std::max<size_t>(1, std::min<size_t>(2, word.size() / 3));
  for (const std::string& k : known) {
    const size_t d = editDistance(word, k);
    if (d <= bestDistance && (best.empty() || d < bestDistance)) {
      best = k;
      bestDistance = d;
    }
  }
  return best.empty() ? "" : ", did you mean " + squote(best) + "?";
}

template <class E>
std::vector<std::string> namesOf(std::span<const Named<E>> table) {
  std::vector<std::string> v;
  for (const Named<E>& n : table) v.emplace_back(n.name);
  return v;
}

const SceneFileKeyTable& table(const std::string& name) {
  for (const SceneFileKeyTable& t : sceneFileKeyTables())
    if (t.name == name) return t;
  throw Error("internal: no scene-file key table '" + name + "'");
}

const std::vector<std::string> kPrimitiveTypes = {"sphere", "cube", "plane", "grid",  "quad",   "torus",
                                                  "cylinder", "cone", "disk", "teapot", "terrain"};

// Reads one scene file. Every check throws texel::Error "NAME: PATH: REASON".
class Parser {
 public:
  Parser(std::string name, fs::path base) : name_(std::move(name)), base_(std::move(base)) {}

  Scene parse(const std::string& text) {
    const Json root = parseJson(text);
    if (!root.is_object()) throw Error(name_ + ": a scene file holds one JSON object { ... }, not " + typeName(root));
    checkKeys(root, "", "scene");
    Scene scene;
    if (auto* v = find(root, "$schema")) str(*v, "$schema");
    if (auto* v = find(root, "title")) scene.title = str(*v, "title");
    if (auto* v = find(root, "slide")) scene.slide = str(*v, "slide");
    if (auto* v = find(root, "description")) scene.description = str(*v, "description");
    if (auto* v = find(root, "size")) {
      // Integers as JSON Schema counts them: 640 and 640.0 alike.
      auto side = [](const Json& n) { return n.is_number() && std::floor(n.get<double>()) == n.get<double>() && n.get<double>() >= 1; };
      if (!v->is_array() || v->size() != 2 || !side((*v)[0]) || !side((*v)[1]))
        fail("size", "expected [width, height] of positive integers");
      if ((*v)[0].get<double>() > 16384 || (*v)[1].get<double>() > 16384) fail("size", "each side must be at most 16384");
      scene.width = int((*v)[0].get<double>());
      scene.height = int((*v)[1].get<double>());
    }
    if (auto* v = find(root, "background")) scene.background = color3(*v, "background");
    if (auto* v = find(root, "environment")) parseEnvironment(*v, "environment", scene);
    if (auto* v = find(root, "lights")) {
      const std::string path = "lights";
      if (!v->is_array()) fail(path, "expected an array of lights, got " + typeName(*v));
      if (v->size() > size_t(shaders::kMaxLights))
        fail(path, std::to_string(v->size()) + " lights, at most " + std::to_string(shaders::kMaxLights) +
                       " are supported (kMaxLights)");
      for (size_t i = 0; i < v->size(); ++i) scene.lights.push_back(parseLight((*v)[i], index(path, i)));
    }
    if (auto* v = find(root, "objects")) {
      if (!v->is_array()) fail("objects", "expected an array of objects, got " + typeName(*v));
      for (size_t i = 0; i < v->size(); ++i) {
        const std::string path = index("objects", i);
        scene.objects.push_back(parseObject((*v)[i], path, i));
        const ShaderKind k = scene.objects.back().material.shader;
        if ((k == ShaderKind::Reflect || k == ShaderKind::Refract || k == ShaderKind::Fresnel) &&
            scene.environment.kind == EnvironmentKind::None)
          fail(key(key(path, "material"), "shader"),
               "the " + std::string(nameOf(shaderNames(), k)) + " shader needs the scene's \"environment\"");
      }
    }
    if (auto* v = find(root, "particles")) {
      if (!v->is_array()) fail("particles", "expected an array of particle emitters, got " + typeName(*v));
      for (size_t i = 0; i < v->size(); ++i) scene.particles.push_back(parseEmitter((*v)[i], index("particles", i)));
    }
    if (auto* v = find(root, "animation")) parseAnimation(*v, "animation", scene.animation);
    if (auto* v = find(root, "time")) scene.time = number(*v, "time");
    if (auto* v = find(root, "camera"))
      scene.camera = parseCamera(*v, "camera");
    else
      scene.camera = frameObjects(scene);
    if (scene.objects.empty() && scene.particles.empty() && !(scene.skybox && scene.environment.kind != EnvironmentKind::None))
      throw Error(name_ + ": nothing to draw: give \"objects\", \"particles\" or an \"environment\" with \"skybox\": true");
    return scene;
  }

 private:
  std::string name_;
  fs::path base_;
  std::map<std::string, std::shared_ptr<const Texture2D>> textures_;  // each file / procedural image once

  [[noreturn]] void fail(const std::string& path, const std::string& why) const {
    throw Error(name_ + ": " + (path.empty() ? "" : path + ": ") + why);
  }

  // --- JSON and keys ----------------------------------------------------------------------
  Json parseJson(const std::string& text) const {
    // The path of what is being parsed, for duplicate keys (nlohmann keeps the last silently).
    struct Frame {
      bool array = false;
      size_t index = 0;
      std::string key;
      std::set<std::string> keys;
    };
    std::vector<Frame> stack;
    auto objectPath = [&] {  // the innermost object's path: each outer frame's selector
      std::string p;
      for (size_t i = 0; i + 1 < stack.size(); ++i) p = stack[i].array ? index(p, stack[i].index) : key(p, stack[i].key);
      return p;
    };
    auto advance = [&] {
      if (!stack.empty() && stack.back().array) ++stack.back().index;
    };
    Json::parser_callback_t callback = [&](int, Json::parse_event_t event, Json& parsed) {
      using E = Json::parse_event_t;
      switch (event) {
        case E::object_start: stack.push_back({false, 0, "", {}}); break;
        case E::array_start: stack.push_back({true, 0, "", {}}); break;
        case E::key: {
          Frame& f = stack.back();
          f.key = parsed.get<std::string>();
          if (!f.keys.insert(f.key).second)
            fail(key(objectPath(), f.key), "duplicate key (each key may appear once in an object)");
          break;
        }
        case E::object_end:
        case E::array_end:
          stack.pop_back();
          advance();
          break;
        case E::value: advance(); break;
      }
      return true;
    };
    try {
      return Json::parse(text, callback, true, false);
    } catch (const Json::parse_error& e) {
      // nlohmann's message: "[json.exception.parse_error.101] parse error at line L, column C: WHAT".
      std::string what = e.what();
      const size_t column = what.find("column ");
      const size_t colon = column == std::string::npos ? std::string::npos : what.find(": ", column);
      if (colon != std::string::npos)
        what = what.substr(colon + 2);
      else if (const size_t bracket = what.find("] "); bracket != std::string::npos)
        what = what.substr(bracket + 2);
      // byte: the 1-based offset of the character the parser stopped at.
      size_t line = 1, col = 1;
      const size_t end = std::min(text.size(), e.byte > 0 ? size_t(e.byte - 1) : size_t(0));
      for (size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
          ++line;
          col = 1;
        } else {
          ++col;
        }
      }
      throw Error(name_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + what);
    }
  }

  static const Json* find(const Json& j, const char* k) {
    const auto it = j.find(k);
    return it == j.end() ? nullptr : &*it;
  }

  // j must be an object whose keys are all in the table (and in its variant's keys).
  void checkKeys(const Json& j, const std::string& path, const std::string& tableName,
                 const std::string& variant = "") const {
    if (!j.is_object()) fail(path, "expected an object { ... }, got " + typeName(j));
    const SceneFileKeyTable& t = table(tableName);
    const std::vector<std::string>* allowed = &t.keys;
    if (!variant.empty())
      for (const SceneFileKeyTable::Variant& v : t.variants)
        if (v.value == variant) allowed = &v.keys;
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string& k = it.key();
      if (std::find(allowed->begin(), allowed->end(), k) != allowed->end()) continue;
      if (allowed != &t.keys && std::find(t.keys.begin(), t.keys.end(), k) != t.keys.end())
        fail(key(path, k), "not used by " + t.discriminator + " " + squote(variant) + " (its keys: " +
                               joinNames(*allowed) + ")");
      fail(key(path, k), "unknown key" + suggestion(k, *allowed) + " (expected one of: " + joinNames(*allowed) + ")");
    }
  }

  // --- values -----------------------------------------------------------------------------
  std::string str(const Json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string, got " + typeName(j));
    return j.get<std::string>();
  }
  bool boolean(const Json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "expected true or false, got " + typeName(j));
    return j.get<bool>();
  }
  float number(const Json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number, got " + typeName(j));
    const double d = j.get<double>();
    if (!std::isfinite(d) || std::abs(d) > 3.0e38) fail(path, "must be a finite number");
    return float(d);
  }
  float positive(const Json& j, const std::string& path) const {
    const float v = number(j, path);
    if (!(v > 0.0f)) fail(path, "must be positive (> 0)");
    return v;
  }
  float nonNegative(const Json& j, const std::string& path) const {
    const float v = number(j, path);
    if (v < 0.0f) fail(path, "must not be negative");
    return v;
  }
  float inRange(const Json& j, const std::string& path, float lo, float hi) const {
    const float v = number(j, path);
    if (v < lo || v > hi) {
      std::ostringstream s;
      s << "must be in [" << lo << ", " << hi << "]";
      fail(path, s.str());
    }
    return v;
  }
  int integer(const Json& j, const std::string& path, int lo, int hi) const {
    const bool integral = j.is_number_integer() || (j.is_number_float() && std::floor(j.get<double>()) == j.get<double>());
    if (!integral) fail(path, "expected an integer, got " + (j.is_number() ? std::string("a fraction") : typeName(j)));
    const double d = j.get<double>();
    if (d < lo || d > hi) fail(path, "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return int(d);
  }
  template <int N>
  glm::vec<N, float> vec(const Json& j, const std::string& path, const char* form) const {
    if (!j.is_array() || j.size() != size_t(N)) fail(path, std::string("expected ") + form + " (" + std::to_string(N) + " numbers)");
    glm::vec<N, float> v;
    for (int i = 0; i < N; ++i) {
      if (!j[size_t(i)].is_number()) fail(path, std::string("expected ") + form + " (" + std::to_string(N) + " numbers)");
      v[i] = number(j[size_t(i)], index(path, size_t(i)));
    }
    return v;
  }
  vec3 vec3At(const Json& j, const std::string& path) const { return vec<3>(j, path, "[x, y, z]"); }
  vec2 vec2At(const Json& j, const std::string& path, const char* form = "[u, v]") const { return vec<2>(j, path, form); }
  vec3 direction(const Json& j, const std::string& path) const {
    const vec3 v = vec3At(j, path);
    if (!(length(v) > 0.0f)) fail(path, "must not be the zero vector");
    return v;
  }

  // A colour: [r, g, b] (or [r, g, b, a] where alpha is allowed) with each in 0..1, or
  // "#rrggbb" / "#rrggbbaa".
  vec4 colorAny(const Json& j, const std::string& path, bool alpha) const {
    const std::string form = alpha ? "a colour: [r, g, b] or [r, g, b, a] with each in 0..1, or \"#rrggbb\" / \"#rrggbbaa\""
                                   : "a colour: [r, g, b] with each in 0..1, or \"#rrggbb\"";
    vec4 c(1);
    if (j.is_string()) {
      const std::string s = j.get<std::string>();
      const bool ok = s.size() > 1 && s[0] == '#' && (s.size() == 7 || (alpha && s.size() == 9)) &&
                      std::all_of(s.begin() + 1, s.end(), [](char ch) { return std::isxdigit(static_cast<unsigned char>(ch)); });
      if (!ok) fail(path, "expected " + form);
      for (size_t i = 0; i < (s.size() - 1) / 2; ++i)
        c[int(i)] = float(std::stoi(s.substr(1 + 2 * i, 2), nullptr, 16)) / 255.0f;
      return c;
    }
    if (!j.is_array() || !(j.size() == 3 || (alpha && j.size() == 4))) fail(path, "expected " + form);
    for (size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_number()) fail(path, "expected " + form);
      const float v = number(j[i], index(path, i));
      if (v < 0.0f || v > 1.0f) fail(index(path, i), "must be in [0, 1] (a colour component)");
      c[int(i)] = v;
    }
    return c;
  }
  vec3 color3(const Json& j, const std::string& path) const { return vec3(colorAny(j, path, false)); }
  vec4 color4(const Json& j, const std::string& path) const { return colorAny(j, path, true); }

  template <class E>
  E named(const Json& j, const std::string& path, std::span<const Named<E>> names, const std::string& what) const {
    if (!j.is_string()) fail(path, "expected " + what + " name (one of: " + nameList(names) + "), got " + typeName(j));
    const std::string s = j.get<std::string>();
    if (auto v = lookupName(names, s)) return *v;
    fail(path, "unknown " + what + " " + squote(s) + suggestion(s, namesOf(names)) + " (expected one of: " +
                   nameList(names) + ")");
  }

  // An existing file, relative to the scene's folder.
  std::string file(const Json& j, const std::string& path) const {
    const std::string s = str(j, path);
    if (s.empty()) fail(path, "the file name is empty");
    fs::path p(s);
    if (p.is_relative()) p = base_ / p;
    std::error_code ec;
    if (!fs::exists(p, ec)) fail(path, "no such file " + squote(s) + (fs::path(s).is_relative() ? " (looked in " + base_.string() + ")" : ""));
    if (fs::is_directory(p, ec)) fail(path, squote(s) + " is a folder, not a file");
    return p.string();
  }

  // Runs a loader; its texel::Error becomes "NAME: PATH: its message".
  template <class Fn>
  auto guarded(const std::string& path, Fn&& fn) const {
    try {
      return fn();
    } catch (const Error& e) {
      fail(path, e.what());
    }
  }

  // --- camera, lights ---------------------------------------------------------------------
  Camera parseCamera(const Json& j, const std::string& path) const {
    checkKeys(j, path, "camera");
    Camera c;
    if (auto* v = find(j, "eye")) c.eye = vec3At(*v, key(path, "eye"));
    if (auto* v = find(j, "target")) c.target = vec3At(*v, key(path, "target"));
    if (auto* v = find(j, "up")) c.up = direction(*v, key(path, "up"));
    if (auto* v = find(j, "fov")) {
      c.fovY = number(*v, key(path, "fov"));
      if (!(c.fovY > 0.0f && c.fovY < 180.0f)) fail(key(path, "fov"), "must be in (0, 180) degrees");
    }
    if (auto* v = find(j, "near")) c.zNear = positive(*v, key(path, "near"));
    if (auto* v = find(j, "far")) c.zFar = positive(*v, key(path, "far"));
    if (!(c.zFar > c.zNear)) fail(key(path, find(j, "far") ? "far" : "near"), "far must be greater than near");
    const vec3 view = c.target - c.eye;
    if (!(length(view) > 0.0f)) fail(key(path, "eye"), "the eye must not be at the target");
    if (!(length(cross(normalize(view), normalize(c.up))) > 1e-6f))
      fail(key(path, "up"), "must not be parallel to the viewing direction (target - eye)");
    return c;
  }

  // No camera given: frame every object's transformed bounding box, as `texel render` frames a mesh.
  static Camera frameObjects(const Scene& scene) {
    Bounds all;
    for (const SceneObject& o : scene.objects) {
      const Bounds b = bounds(*o.mesh);
      if (b.empty) continue;
      for (int k = 0; k < 8; ++k) {
        const vec3 corner((k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y, (k & 4) ? b.max.z : b.min.z);
        const vec3 p = vec3(o.transform * vec4(corner, 1.0f));
        all.min = all.empty ? p : min(all.min, p);
        all.max = all.empty ? p : max(all.max, p);
        all.empty = false;
      }
    }
    if (all.empty) return Camera{};
    all.sphereRadius = 0.5f * length(all.max - all.min);
    return frameBounds(all, 45.0f, float(scene.width) / float(scene.height));
  }

  Light parseLight(const Json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, "expected a light object { \"type\": ..., ... }, got " + typeName(j));
    Light l;
    if (auto* v = find(j, "type")) l.type = named(*v, key(path, "type"), lightTypeNames(), "light type");
    checkKeys(j, path, "light", std::string(nameOf(lightTypeNames(), l.type)));
    if (l.type == LightType::Directional) l.direction = vec3(-1, -1, -1);  // from above, front-right
    if (l.type == LightType::Spot) l.direction = vec3(0, 0, 0);            // set below: towards the origin
    if (auto* v = find(j, "position")) l.position = vec3At(*v, key(path, "position"));
    if (auto* v = find(j, "direction")) l.direction = direction(*v, key(path, "direction"));
    else if (l.type == LightType::Spot) {
      l.direction = -l.position;
      if (!(length(l.direction) > 0.0f)) fail(key(path, "direction"), "needed: the spot light is at the origin");
    }
    if (auto* v = find(j, "color")) l.color = color3(*v, key(path, "color"));
    if (auto* v = find(j, "intensity")) l.intensity = nonNegative(*v, key(path, "intensity"));
    if (auto* v = find(j, "attenuation")) {
      const std::string p = key(path, "attenuation");
      if (!v->is_array() || v->size() != 3) fail(p, "expected [kc, kl, kq] (three numbers >= 0)");
      for (size_t i = 0; i < 3; ++i) l.attenuation[int(i)] = nonNegative((*v)[i], index(p, i));
      if (!(l.attenuation.x + l.attenuation.y + l.attenuation.z > 0.0f)) fail(p, "kc, kl and kq must not all be 0");
    }
    if (auto* v = find(j, "cutoff")) {
      l.spotCutoff = number(*v, key(path, "cutoff"));
      if (!(l.spotCutoff > 0.0f && l.spotCutoff <= 90.0f)) fail(key(path, "cutoff"), "must be in (0, 90] degrees");
    }
    if (auto* v = find(j, "exponent")) l.spotExponent = inRange(*v, key(path, "exponent"), 0.0f, 128.0f);
    return l;
  }

  // --- objects ----------------------------------------------------------------------------
  SceneObject parseObject(const Json& j, const std::string& path, size_t i) {
    checkKeys(j, path, "object");
    SceneObject o;
    o.name = "object " + std::to_string(i);
    if (auto* v = find(j, "name")) o.name = str(*v, key(path, "name"));
    const Json* prim = find(j, "primitive");
    const Json* meshFile = find(j, "mesh");
    if (!prim && !meshFile) fail(path, "needs a \"primitive\" or a \"mesh\"");
    if (prim && meshFile) fail(key(path, "mesh"), "give either \"primitive\" or \"mesh\", not both");
    Mesh mesh;
    TextureBinding modelTexture;  // a mesh file's own base-colour texture
    vec4 modelColor(1);
    bool modelHasColor = false;
    if (prim) {
      mesh = parsePrimitive(*prim, key(path, "primitive"));
    } else {
      const std::string p = key(path, "mesh");
      const std::string f = file(*meshFile, p);
      Model model = guarded(p, [&] { return loadModel(f); });
      mesh = std::move(model.mesh);
      for (const auto& t : model.materialTextures)
        if (t && !model.texture) model.texture = t;
      if (model.texture) {
        modelTexture.texture = model.texture;
        modelTexture.sampler = model.sampler;
        if (usesMipmaps(modelTexture.sampler.minFilter)) modelTexture.texture = model.withMipmaps(model.texture);
      }
      if (!mesh.materials.empty()) {
        modelColor = mesh.materials[0].baseColor;
        modelHasColor = true;
      }
    }
    if (mesh.normals.size() != mesh.positions.size()) computeNormals(mesh);
    if (auto* v = find(j, "projector")) {
      const std::string p = key(path, "projector");
      const auto [projector, corresponder] = parseProjector(*v, p, mesh);
      guarded(p, [&] {
        projectTexcoords(mesh, projector, corresponder);
        return 0;
      });
      mesh.tangents.clear();  // the texture coordinates changed
    }
    if (auto* v = find(j, "material")) o.material = parseMaterial(*v, key(path, "material"));
    else o.material = ShaderMaterial{};
    if (!o.material.color && modelTexture) o.material.color = modelTexture;
    if (!find(j, "material") || !find(*find(j, "material"), "color")) {
      if (modelHasColor) o.material.baseColor = modelColor;
    }
    if (auto* v = find(j, "displacement")) {
      const std::string p = key(path, "displacement");
      checkKeys(*v, p, "displacement");
      const Json* h = find(*v, "height_map");
      if (!h) fail(p, "needs a \"height_map\"");
      const TextureBinding height = parseTexture(*h, key(p, "height_map"));
      const float scale = find(*v, "scale") ? number(*find(*v, "scale"), key(p, "scale")) : 0.1f;
      const int subdivisions = find(*v, "subdivisions") ? integer(*find(*v, "subdivisions"), key(p, "subdivisions"), 0, 8) : 2;
      if (mesh.texcoords.size() != mesh.positions.size())
        fail(p, "the mesh has no texture coordinates to read the height map at (give a \"projector\")");
      mesh = guarded(p, [&] { return displace(mesh, *height.texture, height.sampler, scale, subdivisions); });
    }
    const ShaderKind k = o.material.shader;
    if (usesTangents(k) && mesh.tangents.size() != mesh.positions.size()) {
      if (mesh.texcoords.size() != mesh.positions.size())
        fail(key(key(path, "material"), "shader"), "bump, normal mapping and emboss need texture coordinates (give a \"projector\")");
      computeTangents(mesh);
    }
    if (auto* v = find(j, "morph")) o.morph = parseMorph(*v, key(path, "morph"), mesh);
    const Json* tr = find(j, "transform");
    const Json* mat = find(j, "matrix");
    if (tr && mat) fail(key(path, "matrix"), "give either \"transform\" or \"matrix\", not both");
    if (tr) o.transform = parseTransform(*tr, key(path, "transform"));
    if (mat) o.transform = parseMatrix(*mat, key(path, "matrix"));
    if (auto* v = find(j, "wave")) {
      const std::string p = key(path, "wave");
      checkKeys(*v, p, "wave");
      Wave w;
      if (auto* x = find(*v, "height")) w.height = number(*x, key(p, "height"));
      if (auto* x = find(*v, "xs")) w.xs = number(*x, key(p, "xs"));
      if (auto* x = find(*v, "zs")) w.zs = number(*x, key(p, "zs"));
      if (auto* x = find(*v, "speed")) w.speed = number(*x, key(p, "speed"));
      o.wave = w;
    }
    if (auto* v = find(j, "edges")) {
      const std::string p = key(path, "edges");
      checkKeys(*v, p, "edges");
      o.edges.enabled = true;
      if (auto* x = find(*v, "color")) o.edges.color = color3(*x, key(p, "color"));
      if (auto* x = find(*v, "width")) {
        o.edges.width = positive(*x, key(p, "width"));
        if (o.edges.width > 64.0f) fail(key(p, "width"), "must be at most 64 pixels");
      }
    }
    if (auto* v = find(j, "spin")) {
      const std::string p = key(path, "spin");
      checkKeys(*v, p, "spin");
      if (auto* x = find(*v, "axis")) o.spin.axis = direction(*x, key(p, "axis"));
      if (auto* x = find(*v, "speed")) o.spin.degreesPerSecond = number(*x, key(p, "speed"));
    }
    o.mesh = std::make_shared<const Mesh>(std::move(mesh));
    return o;
  }

  // A primitive: "sphere", or { "type": "sphere", "radius": 1, ... }.
  Mesh parsePrimitive(const Json& j, const std::string& path) const {
    const Json empty = Json::object();
    std::string type;
    const Json* params = &empty;
    std::string tpath = path;
    if (j.is_string()) {
      type = j.get<std::string>();
    } else if (j.is_object()) {
      const Json* t = find(j, "type");
      if (!t) fail(path, "needs a \"type\" (one of: " + joinNames(kPrimitiveTypes) + ")");
      tpath = key(path, "type");
      type = str(*t, tpath);
      params = &j;
    } else {
      fail(path, "expected a primitive name or { \"type\": ..., ... }, got " + typeName(j));
    }
    if (std::find(kPrimitiveTypes.begin(), kPrimitiveTypes.end(), type) == kPrimitiveTypes.end())
      fail(tpath, "unknown primitive " + squote(type) + suggestion(type, kPrimitiveTypes) +
                      " (expected one of: " + joinNames(kPrimitiveTypes) + ")");
    checkKeys(*params, path, "primitive", type);
    const Json& p = *params;
    auto num = [&](const char* k, float def) { return find(p, k) ? positive(*find(p, k), key(path, k)) : def; };
    auto count = [&](const char* k, int def, int lo, int hi) {
      return find(p, k) ? integer(*find(p, k), key(path, k), lo, hi) : def;
    };
    auto flag = [&](const char* k) { return find(p, k) ? boolean(*find(p, k), key(path, k)) : false; };
    auto build = [&](auto&& fn) { return guarded(path, fn); };
    if (type == "sphere") {
      const float r = num("radius", 1.0f);
      const int s = count("segments", 32, 3, 4096), n = count("rings", 16, 2, 4096);
      return build([&] { return makeUVSphere(r, s, n); });
    }
    if (type == "cube") {
      const float s = num("size", 1.0f);
      return build([&] { return makeCube(s); });
    }
    if (type == "plane" || type == "grid") {
      const bool grid = type == "grid";
      const float s = num("size", grid ? 10.0f : 2.0f);
      const int n = count("segments", grid ? 64 : 1, 1, 4096);
      return build([&] { return makeGroundGrid(s, n); });
    }
    if (type == "quad") {
      vec2 size(1), repeat(1);
      if (auto* v = find(p, "size")) {
        if (v->is_number()) {
          size = vec2(positive(*v, key(path, "size")));
        } else {
          size = vec2At(*v, key(path, "size"), "[width, height]");
          if (!(size.x > 0.0f && size.y > 0.0f)) fail(key(path, "size"), "width and height must be positive");
        }
      }
      if (auto* v = find(p, "repeat")) repeat = vec2At(*v, key(path, "repeat"), "[u, v]");
      return build([&] { return makeQuad(size.x, size.y, repeat.x, repeat.y); });
    }
    if (type == "torus") {
      const float major = num("major_radius", 1.0f), minor = num("minor_radius", 0.25f);
      const int s = count("segments", 48, 3, 4096), n = count("rings", 24, 3, 4096);
      return build([&] { return makeTorus(major, minor, s, n); });
    }
    if (type == "cylinder" || type == "cone") {
      const float r = num("radius", 1.0f), h = num("height", 1.0f);
      const int s = count("segments", 32, 3, 4096), n = count("rings", 1, 1, 4096);
      if (type == "cylinder") {
        const bool caps = flag("caps");
        return build([&] { return makeCylinder(r, h, s, n, caps); });
      }
      const bool cap = flag("cap");
      return build([&] { return makeCone(r, h, s, n, cap); });
    }
    if (type == "disk") {
      const float r = num("radius", 1.0f);
      const int s = count("segments", 32, 3, 4096), n = count("rings", 1, 1, 4096);
      return build([&] { return makeDisk(r, s, n); });
    }
    if (type == "teapot") {
      const int n = count("subdivisions", 8, 1, 64);
      return build([&] { return makeTeapot(n); });
    }
    // terrain
    TerrainParams t;
    t.size = num("size", t.size);
    t.detail = count("detail", t.detail, 1, 11);
    if (auto* v = find(p, "height")) t.height = number(*v, key(path, "height"));
    if (auto* v = find(p, "roughness")) t.roughness = nonNegative(*v, key(path, "roughness"));
    if (auto* v = find(p, "seed")) t.seed = unsigned(integer(*v, key(path, "seed"), 0, 2147483647));
    if (auto* v = find(p, "method")) {
      const std::string m = str(*v, key(path, "method"));
      if (m == "midpoint") t.method = TerrainParams::Method::MidpointDisplacement;
      else if (m == "fbm") t.method = TerrainParams::Method::FBm;
      else fail(key(path, "method"), "unknown terrain method " + squote(m) + " (expected one of: midpoint, fbm)");
    }
    t.octaves = count("octaves", t.octaves, 1, 16);
    return build([&] { return makeFractalTerrain(t); });
  }

  mat4 parseTransform(const Json& j, const std::string& path) const {
    checkKeys(j, path, "transform");
    mat4 m(1);
    if (auto* v = find(j, "translate")) m = glm::translate(m, vec3At(*v, key(path, "translate")));
    if (auto* v = find(j, "rotate")) {
      const std::string p = key(path, "rotate");
      if (v->is_object()) {
        checkKeys(*v, p, "rotation");
        const Json* axis = find(*v, "axis");
        const Json* angle = find(*v, "angle");
        if (!axis || !angle) fail(p, "needs \"axis\" [x, y, z] and \"angle\" (degrees)");
        m = glm::rotate(m, glm::radians(number(*angle, key(p, "angle"))), normalize(direction(*axis, key(p, "axis"))));
      } else if (v->is_array()) {
        // Euler angles in degrees, turned about x, then y, then z: R = Rz Ry Rx.
        const vec3 e = vec<3>(*v, p, "[x, y, z] angles in degrees, or { \"axis\": [x, y, z], \"angle\": degrees }");
        m = glm::rotate(m, glm::radians(e.z), vec3(0, 0, 1));
        m = glm::rotate(m, glm::radians(e.y), vec3(0, 1, 0));
        m = glm::rotate(m, glm::radians(e.x), vec3(1, 0, 0));
      } else {
        fail(p, "expected [x, y, z] angles in degrees, or { \"axis\": [x, y, z], \"angle\": degrees }");
      }
    }
    if (auto* v = find(j, "scale")) {
      const std::string p = key(path, "scale");
      vec3 s;
      if (v->is_number()) s = vec3(number(*v, p));
      else s = vec<3>(*v, p, "a number or [x, y, z]");
      if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f) fail(p, "must not be zero (the object would be flat)");
      m = glm::scale(m, s);
    }
    return m;
  }

  // 16 numbers, row by row as written (or 4 rows of 4); the last row is usually [0, 0, 0, 1].
  mat4 parseMatrix(const Json& j, const std::string& path) const {
    const std::string form = "16 numbers row by row, or 4 rows of 4 numbers";
    std::vector<float> e;
    if (!j.is_array()) fail(path, "expected " + form);
    if (j.size() == 4 && j[0].is_array()) {
      for (size_t r = 0; r < 4; ++r) {
        if (!j[r].is_array() || j[r].size() != 4) fail(index(path, r), "expected a row of 4 numbers");
        for (size_t c = 0; c < 4; ++c) e.push_back(number(j[r][c], index(index(path, r), c)));
      }
    } else if (j.size() == 16) {
      for (size_t i = 0; i < 16; ++i) e.push_back(number(j[i], index(path, i)));
    } else {
      fail(path, "expected " + form);
    }
    mat4 m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[c][r] = e[size_t(r * 4 + c)];  // glm is column-major
    if (!(std::abs(glm::determinant(mat3(m))) > 1e-12f)) fail(path, "is singular (its 3x3 part has no inverse)");
    return m;
  }

  std::pair<Projector, Corresponder> parseProjector(const Json& j, const std::string& path, const Mesh& mesh) const {
    Projector p;
    Corresponder c;
    const Json empty = Json::object();
    const Json* o = &empty;
    if (j.is_string()) {
      p.kind = named(j, path, projectorNames(), "projector");
    } else {
      checkKeys(j, path, "projector");
      o = &j;
      const Json* t = find(j, "type");
      if (!t) fail(path, "needs a \"type\" (one of: " + nameList(projectorNames()) + ")");
      p.kind = named(*t, key(path, "type"), projectorNames(), "projector");
    }
    if (auto* v = find(*o, "second_mapping"))
      p.second = named(*v, key(path, "second_mapping"), secondMappingNames(), "second mapping");
    if (auto* v = find(*o, "axis")) p.axis = normalize(direction(*v, key(path, "axis")));
    // The reference direction for u = 0: +x, or +y when the axis is close to x (as texel project).
    p.reference = std::abs(p.axis.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0);
    const bool fit = find(*o, "fit") && boolean(*find(*o, "fit"), key(path, "fit"));
    const Bounds b = bounds(mesh);
    if (fit && !b.empty) {
      p.center = b.center();
      if (p.kind == ProjectorKind::Cylindrical) {  // the base: the lowest point along the axis
        float lo = 1e30f, hi = -1e30f;
        for (const vec3& q : mesh.positions) {
          lo = std::min(lo, dot(q - p.center, p.axis));
          hi = std::max(hi, dot(q - p.center, p.axis));
        }
        p.center += p.axis * lo;
        p.height = hi > lo ? hi - lo : 1.0f;
      }
    }
    if (auto* v = find(*o, "center")) p.center = vec3At(*v, key(path, "center"));
    if (auto* v = find(*o, "height")) p.height = positive(*v, key(path, "height"));
    float far = 0.0f;  // radius and box: what reaches every vertex from the centre, unless given
    vec3 half(0.0f);
    for (const vec3& q : mesh.positions) {
      const vec3 d = q - p.center;
      far = std::max(far, p.kind == ProjectorKind::Cylindrical ? length(d - p.axis * dot(d, p.axis)) : length(d));
      half = max(half, abs(d));
    }
    p.radius = far > 0.0f ? far : 1.0f;
    if (auto* v = find(*o, "radius")) p.radius = positive(*v, key(path, "radius"));
    for (int i = 0; i < 3; ++i) p.halfSize[i] = half[i] > 0.0f ? half[i] : 1.0f;
    if (auto* v = find(*o, "scale")) c.scale = vec2At(*v, key(path, "scale"));
    if (auto* v = find(*o, "offset")) c.offset = vec2At(*v, key(path, "offset"));
    if (auto* v = find(*o, "rotate")) c.rotation = glm::radians(number(*v, key(path, "rotate")));
    return {p, c};
  }

  // --- materials and textures -------------------------------------------------------------
  ShaderMaterial parseMaterial(const Json& j, const std::string& path) {
    checkKeys(j, path, "material");
    ShaderMaterial m;
    if (auto* v = find(j, "shader")) m.shader = named(*v, key(path, "shader"), shaderNames(), "shader");
    if (auto* v = find(j, "color")) m.baseColor = color4(*v, key(path, "color"));
    if (auto* v = find(j, "ambient")) m.ambient = nonNegative(*v, key(path, "ambient"));
    if (auto* v = find(j, "diffuse")) m.diffuse = nonNegative(*v, key(path, "diffuse"));
    if (auto* v = find(j, "specular")) m.specular = nonNegative(*v, key(path, "specular"));
    if (auto* v = find(j, "shininess")) m.shininess = inRange(*v, key(path, "shininess"), 0.0f, 10000.0f);
    if (auto* v = find(j, "specular_color")) m.specularColor = color3(*v, key(path, "specular_color"));
    if (auto* v = find(j, "combine")) m.combine = named(*v, key(path, "combine"), combineNames(), "combine mode");
    if (auto* v = find(j, "texture")) m.color = parseTexture(*v, key(path, "texture"));
    if (auto* v = find(j, "height_map")) m.height = parseTexture(*v, key(path, "height_map"));
    if (auto* v = find(j, "normal_map")) m.normalMap = parseTexture(*v, key(path, "normal_map"));
    if (auto* v = find(j, "bump_strength")) m.bumpStrength = number(*v, key(path, "bump_strength"));
    if (auto* v = find(j, "toon")) {
      const std::string p = key(path, "toon");
      checkKeys(*v, p, "toon");
      if (auto* t = find(*v, "thresholds")) {
        const std::string tp = key(p, "thresholds");
        if (!t->is_array() || t->empty()) fail(tp, "expected an array of intensities in [0, 1], descending");
        m.toonThresholds.clear();
        for (size_t i = 0; i < t->size(); ++i) {
          m.toonThresholds.push_back(inRange((*t)[i], index(tp, i), 0.0f, 1.0f));
          if (i > 0 && !(m.toonThresholds[i] < m.toonThresholds[i - 1]))
            fail(index(tp, i), "thresholds must be descending (each less than the one before)");
        }
      }
      if (auto* t = find(*v, "tones")) {
        const std::string tp = key(p, "tones");
        if (!t->is_array() || t->empty()) fail(tp, "expected an array of colours [r, g, b]");
        m.toonTones.clear();
        for (size_t i = 0; i < t->size(); ++i) m.toonTones.push_back(color3((*t)[i], index(tp, i)));
      }
      if (m.toonTones.size() != m.toonThresholds.size() + 1)
        fail(key(p, find(*v, "tones") ? "tones" : "thresholds"),
             std::to_string(m.toonThresholds.size()) + " thresholds need " + std::to_string(m.toonThresholds.size() + 1) +
                 " tones, got " + std::to_string(m.toonTones.size()));
    }
    if (auto* v = find(j, "silhouette")) {
      const std::string p = key(path, "silhouette");
      checkKeys(*v, p, "silhouette");
      if (auto* x = find(*v, "threshold")) m.silhouetteThreshold = inRange(*x, key(p, "threshold"), 0.0f, 1.0f);
      if (auto* x = find(*v, "color")) m.silhouetteColor = color3(*x, key(p, "color"));
    }
    if (auto* v = find(j, "ior")) m.ior = positive(*v, key(path, "ior"));
    if (auto* v = find(j, "reflectivity")) m.reflectivity = inRange(*v, key(path, "reflectivity"), 0.0f, 1.0f);
    if (auto* v = find(j, "refraction_tint")) m.refractionTint = color3(*v, key(path, "refraction_tint"));
    const std::string shader = key(path, "shader");
    if ((m.shader == ShaderKind::Bump || m.shader == ShaderKind::Emboss) && !m.height)
      fail(shader, "the " + std::string(nameOf(shaderNames(), m.shader)) + " shader needs a \"height_map\"");
    if (m.shader == ShaderKind::NormalMap && !m.normalMap) fail(shader, "the normal-map shader needs a \"normal_map\"");
    return m;
  }

  SamplerState parseSampler(const Json& j, const std::string& path, SamplerState s) const {
    checkKeys(j, path, "sampler");
    if (auto* v = find(j, "wrap")) s.wrapS = s.wrapT = s.wrapR = named(*v, key(path, "wrap"), wrapNames(), "wrap mode");
    if (auto* v = find(j, "wrap_s")) s.wrapS = named(*v, key(path, "wrap_s"), wrapNames(), "wrap mode");
    if (auto* v = find(j, "wrap_t")) s.wrapT = named(*v, key(path, "wrap_t"), wrapNames(), "wrap mode");
    if (auto* v = find(j, "min_filter")) s.minFilter = named(*v, key(path, "min_filter"), minFilterNames(), "min filter");
    if (auto* v = find(j, "mag_filter")) s.magFilter = named(*v, key(path, "mag_filter"), magFilterNames(), "mag filter");
    if (auto* v = find(j, "max_anisotropy")) s.maxAnisotropy = inRange(*v, key(path, "max_anisotropy"), 1.0f, 16.0f);
    if (auto* v = find(j, "lod_bias")) s.lodBias = inRange(*v, key(path, "lod_bias"), -64.0f, 64.0f);
    if (auto* v = find(j, "min_lod")) s.minLod = number(*v, key(path, "min_lod"));
    if (auto* v = find(j, "max_lod")) s.maxLod = number(*v, key(path, "max_lod"));
    if (s.minLod > s.maxLod) fail(key(path, find(j, "max_lod") ? "max_lod" : "min_lod"), "min_lod must not exceed max_lod");
    if (auto* v = find(j, "border_color")) s.borderColor = color4(*v, key(path, "border_color"));
    if (auto* v = find(j, "lod_log2")) s.lodLog2 = named(*v, key(path, "lod_log2"), lodLog2Names(), "lod_log2 rule");
    if (auto* v = find(j, "seamless")) s.cubeMapSeamless = boolean(*v, key(path, "seamless"));
    return s;
  }

  ProceduralParams parseProcedural(const Json& j, const std::string& path, std::string& name) const {
    ProceduralParams p;
    std::vector<std::string> names;
    for (const ProceduralInfo& i : proceduralImages()) names.push_back(i.name);
    const Json empty = Json::object();
    const Json* o = &empty;
    std::string npath = path;
    if (j.is_string()) {
      name = j.get<std::string>();
    } else if (j.is_object()) {
      const Json* n = find(j, "name");
      if (!n) fail(path, "needs a \"name\" (one of: " + joinNames(names) + ")");
      npath = key(path, "name");
      name = str(*n, npath);
      o = &j;
    } else {
      fail(path, "expected a procedural image name or { \"name\": ..., ... }, got " + typeName(j));
    }
    const ProceduralInfo* info = findProcedural(name);
    if (!info)
      fail(npath, "unknown procedural image " + squote(name) + suggestion(name, names) + " (expected one of: " +
                      joinNames(names) + ")");
    checkKeys(*o, path, "procedural", name);
    if (auto* v = find(*o, "size")) {
      const std::string sp = key(path, "size");
      if (v->is_number()) {
        p.width = p.height = integer(*v, sp, 1, 8192);
      } else {
        if (!v->is_array() || v->size() != 2) fail(sp, "expected N or [width, height] of integers in 1..8192");
        p.width = integer((*v)[0], index(sp, 0), 1, 8192);
        p.height = integer((*v)[1], index(sp, 1), 1, 8192);
      }
    }
    if (auto* v = find(*o, "seed")) p.seed = unsigned(integer(*v, key(path, "seed"), 0, 2147483647));
    if (auto* v = find(*o, "colors")) {
      const std::string cp = key(path, "colors");
      if (!v->is_array() || int(v->size()) != info->colorCount)
        fail(cp, "expected " + std::to_string(info->colorCount) + " colours");
      for (size_t i = 0; i < v->size(); ++i) p.colors.push_back(color4((*v)[i], index(cp, i)));
    }
    if (auto* v = find(*o, "squares")) p.squares = integer(*v, key(path, "squares"), 1, 4096);
    if (auto* v = find(*o, "magenta")) p.magenta = boolean(*v, key(path, "magenta"));
    if (auto* v = find(*o, "scale")) p.scale = inRange(*v, key(path, "scale"), 1.0f, 1024.0f);
    if (auto* v = find(*o, "octaves")) p.octaves = integer(*v, key(path, "octaves"), 1, 12);
    if (auto* v = find(*o, "gain")) p.gain = inRange(*v, key(path, "gain"), 0.0f, 1.0f);
    if (auto* v = find(*o, "count")) p.count = integer(*v, key(path, "count"), 1, 1000000);
    if (auto* v = find(*o, "radius")) {
      p.radius = positive(*v, key(path, "radius"));
      if (p.radius > 0.5f) fail(key(path, "radius"), "must be in (0, 0.5] (a fraction of the image height)");
    }
    if (auto* v = find(*o, "depth")) p.depth = inRange(*v, key(path, "depth"), 0.0f, 1.0f);
    if (auto* v = find(*o, "bricks")) {
      const std::string bp = key(path, "bricks");
      if (!v->is_array() || v->size() != 2) fail(bp, "expected [columns, rows] of integers >= 1");
      p.bricks = {integer((*v)[0], index(bp, 0), 1, 4096), integer((*v)[1], index(bp, 1), 1, 4096)};
    }
    if (auto* v = find(*o, "mortar")) {
      p.mortar = nonNegative(*v, key(path, "mortar"));
      if (!(p.mortar < 1.0f)) fail(key(path, "mortar"), "must be in [0, 1) (a fraction of a brick's height)");
    }
    if (auto* v = find(*o, "axis")) {
      const std::string a = str(*v, key(path, "axis"));
      if (a != "u" && a != "v") fail(key(path, "axis"), "expected \"u\" or \"v\", got " + squote(a));
      p.axis = a == "u" ? 0 : 1;
    }
    if (auto* v = find(*o, "from")) p.from = number(*v, key(path, "from"));
    if (auto* v = find(*o, "to")) p.to = number(*v, key(path, "to"));
    if (auto* v = find(*o, "mottle")) p.mottle = inRange(*v, key(path, "mottle"), 0.0f, 1.0f);
    if (auto* v = find(*o, "turbulence")) p.turbulence = nonNegative(*v, key(path, "turbulence"));
    if (auto* v = find(*o, "rings")) p.rings = positive(*v, key(path, "rings"));
    return p;
  }

  // A texture: "file.png", or { "file": ... | "procedural": ..., "sampler": { ... } }.
  TextureBinding parseTexture(const Json& j, const std::string& path) {
    TextureBinding b;
    const Json* fileJ = nullptr;
    const Json* proc = nullptr;
    std::string fpath;
    if (j.is_string()) {
      fileJ = &j;
      fpath = path;
    } else {
      checkKeys(j, path, "texture");
      fileJ = find(j, "file");
      proc = find(j, "procedural");
      fpath = key(path, "file");
      if (!fileJ && !proc) fail(path, "needs a \"file\" or a \"procedural\" image");
      if (fileJ && proc) fail(key(path, "procedural"), "give either \"file\" or \"procedural\", not both");
      if (auto* s = find(j, "sampler")) b.sampler = parseSampler(*s, key(path, "sampler"), b.sampler);
    }
    const bool mips = usesMipmaps(b.sampler.minFilter);
    std::string cacheKey;
    Image image;
    ImageOrigin origin = ImageOrigin::BottomLeft;  // an image file's top row is t = 1, as OBJ reads it
    if (fileJ) {
      const std::string f = file(*fileJ, fpath);
      cacheKey = "file:" + f;
      if (!textures_.count(cacheKey + (mips ? "|mip" : ""))) image = guarded(fpath, [&] { return loadImage(f); });
    } else {
      const std::string ppath = key(path, "procedural");
      std::string name;
      const ProceduralParams params = parseProcedural(*proc, ppath, name);
      cacheKey = "procedural:" + proc->dump();
      origin = ImageOrigin::TopLeft;  // the generator's row y is t = (y + 1/2) / height
      if (!textures_.count(cacheKey + (mips ? "|mip" : "")))
        image = guarded(ppath, [&] { return makeProcedural(name, params); });
    }
    cacheKey += mips ? "|mip" : "";
    auto& cached = textures_[cacheKey];
    if (!cached) {
      auto tex = guarded(path, [&] { return std::make_shared<Texture2D>(image, origin); });
      if (mips) tex->generateMipmaps();
      cached = tex;
    }
    b.texture = cached;
    return b;
  }

  // --- motion -----------------------------------------------------------------------------
  Morph parseMorph(const Json& j, const std::string& path, const Mesh& mesh) {
    checkKeys(j, path, "morph");
    Morph m;
    const Json* t = find(j, "target");
    if (!t) fail(path, "needs a \"target\": \"sphere\", \"cube\", or { \"primitive\" | \"mesh\" | \"generator\": ... }");
    const std::string tp = key(path, "target");
    Mesh target;
    const Bounds b = bounds(mesh);
    const vec3 half = b.empty ? vec3(1) : 0.5f * (b.max - b.min);
    const float defaultRadius = b.empty ? 1.0f : std::max({half.x, half.y, half.z});
    auto generate = [&](const std::string& g, const std::string& gp, const Json* o) {
      auto param = [&](const char* k, float def) { return o && find(*o, k) ? positive(*find(*o, k), key(tp, k)) : def; };
      if (o) {
        for (const char* k : {"radius", "half_size", "degrees_per_unit"}) {
          const bool mine = (g == "sphere" && std::string(k) == "radius") || (g == "cube" && std::string(k) == "half_size") ||
                            (g == "twist" && std::string(k) == "degrees_per_unit");
          if (find(*o, k) && !mine) fail(key(tp, k), "not used by the " + squote(g) + " generator");
        }
      }
      if (g == "sphere") {
        const float r = param("radius", defaultRadius);
        return guarded(tp, [&] { return spherify(mesh, r); });
      }
      if (g == "cube") {
        const float h = param("half_size", defaultRadius);
        return guarded(tp, [&] { return cubify(mesh, h); });
      }
      if (g == "twist") {
        const float d = o && find(*o, "degrees_per_unit") ? number(*find(*o, "degrees_per_unit"), key(tp, "degrees_per_unit")) : 90.0f;
        return guarded(tp, [&] { return twist(mesh, d); });
      }
      fail(gp, "unknown morph generator " + squote(g) + " (expected one of: sphere, cube, twist)");
    };
    if (t->is_string()) {
      target = generate(t->get<std::string>(), tp, nullptr);
    } else {
      checkKeys(*t, tp, "morph_target");
      const Json* g = find(*t, "generator");
      const Json* prim = find(*t, "primitive");
      const Json* meshFile = find(*t, "mesh");
      if (int(g != nullptr) + int(prim != nullptr) + int(meshFile != nullptr) != 1)
        fail(tp, "give exactly one of \"generator\", \"primitive\" or \"mesh\"");
      if (!g)
        for (const char* k : {"radius", "half_size", "degrees_per_unit"})
          if (find(*t, k)) fail(key(tp, k), "only a \"generator\" takes this");
      if (g) {
        target = generate(str(*g, key(tp, "generator")), key(tp, "generator"), t);
      } else if (prim) {
        target = parsePrimitive(*prim, key(tp, "primitive"));
      } else {
        const std::string f = file(*meshFile, key(tp, "mesh"));
        target = guarded(key(tp, "mesh"), [&] { return loadModel(f).mesh; });
      }
    }
    if (target.normals.size() != target.positions.size()) computeNormals(target);
    if (target.positions.size() != mesh.positions.size())
      fail(tp, "the target has " + std::to_string(target.positions.size()) + " vertices, the object's mesh " +
                   std::to_string(mesh.positions.size()) + ": morphing needs meshes of the same topology");
    m.target = std::make_shared<const Mesh>(std::move(target));
    if (auto* v = find(j, "weight")) m.weight = inRange(*v, key(path, "weight"), 0.0f, 1.0f);
    if (auto* v = find(j, "period")) m.period = nonNegative(*v, key(path, "period"));
    return m;
  }

  ParticleEmitter parseEmitter(const Json& j, const std::string& path) {
    checkKeys(j, path, "particles");
    ParticleEmitter e;
    if (auto* v = find(j, "position")) e.position = vec3At(*v, key(path, "position"));
    if (auto* v = find(j, "velocity")) e.velocity = vec3At(*v, key(path, "velocity"));
    if (auto* v = find(j, "spread")) e.spread = inRange(*v, key(path, "spread"), 0.0f, 180.0f);
    if (auto* v = find(j, "gravity")) e.gravity = vec3At(*v, key(path, "gravity"));
    if (auto* v = find(j, "rate")) e.rate = inRange(*v, key(path, "rate"), 0.0f, 100000.0f);
    if (auto* v = find(j, "lifetime")) e.lifetime = positive(*v, key(path, "lifetime"));
    if (e.rate * e.lifetime > 1.0e6f) fail(key(path, "rate"), "rate x lifetime must be at most 1000000 live particles");
    if (auto* v = find(j, "size")) {
      e.size = positive(*v, key(path, "size"));
      if (e.size > 256.0f) fail(key(path, "size"), "must be at most 256 pixels");
    }
    if (auto* v = find(j, "color")) e.color = color4(*v, key(path, "color"));
    if (auto* v = find(j, "fade")) e.fade = boolean(*v, key(path, "fade"));
    if (auto* v = find(j, "sprite")) e.sprite = parseTexture(*v, key(path, "sprite"));
    if (auto* v = find(j, "seed")) e.seed = unsigned(integer(*v, key(path, "seed"), 0, 2147483647));
    return e;
  }

  void parseEnvironment(const Json& j, const std::string& path, Scene& scene) const {
    checkKeys(j, path, "environment");
    const char* sources[] = {"cube", "faces", "sphere", "latlong", "procedural"};
    const char* source = nullptr;
    for (const char* s : sources) {
      if (!find(j, s)) continue;
      if (source) fail(key(path, s), "give one of \"cube\", \"faces\", \"sphere\", \"latlong\", \"procedural\", not both \"" +
                                          std::string(source) + "\" and \"" + s + "\"");
      source = s;
    }
    if (!source) fail(path, "needs one of \"cube\", \"faces\", \"sphere\", \"latlong\" or \"procedural\"");
    const std::string src(source);
    for (const char* k : {"layout", "size"})
      if (find(j, k) && src != "procedural") fail(key(path, k), "only a \"procedural\" environment takes this");
    const std::string sp = key(path, src);
    const Json& v = *find(j, source);
    EnvironmentMap env;
    if (src == "cube") {
      const std::string f = file(v, sp);
      env = guarded(sp, [&] { return loadCubeEnvironment(f); });
    } else if (src == "faces") {
      if (!v.is_array() || v.size() != 6) fail(sp, "expected 6 files in the order +X, -X, +Y, -Y, +Z, -Z");
      std::array<std::string, 6> faces;
      for (size_t i = 0; i < 6; ++i) faces[i] = file(v[i], index(sp, i));
      env = guarded(sp, [&] { return loadCubeEnvironment(faces); });
    } else if (src == "sphere") {
      const std::string f = file(v, sp);
      env = guarded(sp, [&] { return loadSphereEnvironment(f); });
    } else if (src == "latlong") {
      const std::string f = file(v, sp);
      env = guarded(sp, [&] { return loadLatLongEnvironment(f); });
    } else {
      const std::string name = str(v, sp);
      const std::vector<std::string>& names = proceduralEnvironmentNames();
      if (std::find(names.begin(), names.end(), name) == names.end())
        fail(sp, "unknown procedural environment " + squote(name) + suggestion(name, names) + " (expected one of: " +
                     joinNames(names) + ")");
      EnvironmentKind kind = EnvironmentKind::Cube;
      if (auto* l = find(j, "layout")) {
        const std::string layout = str(*l, key(path, "layout"));
        if (layout == "cube") kind = EnvironmentKind::Cube;
        else if (layout == "sphere") kind = EnvironmentKind::Sphere;
        else if (layout == "latlong") kind = EnvironmentKind::LatLong;
        else fail(key(path, "layout"), "unknown layout " + squote(layout) + " (expected one of: cube, sphere, latlong)");
      }
      const int size = find(j, "size") ? integer(*find(j, "size"), key(path, "size"), 1, 4096) : 256;
      env = guarded(sp, [&] { return proceduralEnvironment(name, kind, size); });
    }
    if (auto* s = find(j, "sampler")) {
      const std::string p = key(path, "sampler");
      if (env.kind == EnvironmentKind::Cube) {
        env.sampler = parseSampler(*s, p, env.sampler);
      } else {
        env.map.sampler = parseSampler(*s, p, env.map.sampler);
        if (usesMipmaps(env.map.sampler.minFilter) && env.map.texture->levelCount() <= 1) {
          auto copy = std::make_shared<Texture2D>(*env.map.texture);
          copy->generateMipmaps();
          env.map.texture = copy;
        }
      }
    }
    if (auto* s = find(j, "skybox")) scene.skybox = boolean(*s, key(path, "skybox"));
    scene.environment = std::move(env);
  }

  void parseAnimation(const Json& j, const std::string& path, Animation& a) const {
    checkKeys(j, path, "animation");
    if (auto* v = find(j, "start")) a.start = number(*v, key(path, "start"));
    if (auto* v = find(j, "end")) a.end = number(*v, key(path, "end"));
    if (!(a.end > a.start)) fail(key(path, find(j, "end") ? "end" : "start"), "end must be greater than start");
    if (auto* v = find(j, "light_orbit")) a.lightOrbit = number(*v, key(path, "light_orbit"));
    if (auto* v = find(j, "camera_orbit")) a.cameraOrbit = number(*v, key(path, "camera_orbit"));
  }
};

}  // namespace

Scene parseSceneText(const std::string& text, const std::string& name, const std::string& baseDir) {
  return Parser(name, baseDir.empty() ? fs::path(".") : fs::path(baseDir)).parse(text);
}

Scene loadSceneFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(path + ": no such file");
  if (fs::is_directory(path, ec)) throw Error(path + ": is a folder, not a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path + ": cannot be read");
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  return parseSceneText(text.str(), path, dir.string());
}

}  // namespace texel
