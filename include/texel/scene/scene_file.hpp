// texel/scene/scene_file.hpp — scene files: a Scene (scene.hpp) written as JSON, as
// docs/scene-files.md documents and docs/scene.schema.json (JSON Schema 2020-12) describes.
//
// Loading checks everything before anything is rendered: an unknown key, a value of the wrong
// type or out of range, a missing file, or a JSON syntax error throws texel::Error with one
// line naming the file, the key's path and the reason, e.g.
//   scene.json: objects[2].material.shader: unknown shader 'tooon' (expected one of: unlit, ...)
//   scene.json:7:12: syntax error while parsing object - unexpected '}'; expected string literal
#pragma once

#include <string>
#include <vector>

#include "texel/scene/scene.hpp"

namespace texel {

// Reads and parses a scene file; relative paths in it (meshes, textures, environments)
// resolve against the file's folder.
Scene loadSceneFile(const std::string& path);

// Parses scene JSON held in memory. `name` is what messages call it; relative paths resolve
// against baseDir.
Scene parseSceneText(const std::string& text, const std::string& name, const std::string& baseDir = ".");

// The keys the parser knows, one table per kind of JSON object, for the documentation and
// for the test that holds docs/scene.schema.json to the parser: `schemaPointer` is the JSON
// pointer of the object's schema ("" for the top level, "/$defs/camera", ...), whose
// "properties" name exactly `keys`. Where the allowed keys depend on one key's value (a
// light's "type", a primitive's "type", a procedural image's "name"), `variants` lists, per
// value, the keys allowed with it; the schema says the same with an "allOf" of
// {"if": {"properties": {KEY: {"const": VALUE}}}, "then": {"propertyNames": {"enum": [...]}}}.
struct SceneFileKeyTable {
  std::string name;           // "scene", "camera", "light", ...
  std::string schemaPointer;  // where docs/scene.schema.json defines it
  std::vector<std::string> keys;
  std::string discriminator;  // "" or the key that selects a variant
  struct Variant {
    std::string value;
    std::vector<std::string> keys;  // including the discriminator
  };
  std::vector<Variant> variants;
};
const std::vector<SceneFileKeyTable>& sceneFileKeyTables();

}  // namespace texel
