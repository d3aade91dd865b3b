// The scene-file key tables (texel/scene/scene_file.hpp): which keys each kind of JSON object
// of a scene file may hold. The parser rejects any other key with these lists, and a test
// holds docs/scene.schema.json's "properties" to them.
#include "texel/image/procedural.hpp"
#include "texel/scene/scene_file.hpp"

namespace texel {

namespace {

std::vector<SceneFileKeyTable> makeTables() {
  using V = SceneFileKeyTable::Variant;
  std::vector<SceneFileKeyTable> t;
  t.push_back({"scene", "",
               {"$schema", "title", "slide", "description", "size", "background", "camera", "lights", "objects",
                "particles", "environment", "animation", "time"},
               "",
               {}});
  t.push_back({"camera", "/$defs/camera", {"eye", "target", "up", "fov", "near", "far"}, "", {}});
  t.push_back({"light", "/$defs/light",
               {"type", "position", "direction", "color", "intensity", "attenuation", "cutoff", "exponent"},
               "type",
               {V{"directional", {"type", "direction", "color", "intensity"}},
                V{"point", {"type", "position", "color", "intensity", "attenuation"}},
                V{"spot", {"type", "position", "direction", "color", "intensity", "attenuation", "cutoff", "exponent"}}}});
  t.push_back({"object", "/$defs/object",
               {"name", "primitive", "mesh", "transform", "matrix", "projector", "material", "wave", "morph",
                "displacement", "edges", "spin"},
               "",
               {}});
  t.push_back({"primitive", "/$defs/primitive_spec",
               {"type", "radius", "segments", "rings", "size", "repeat", "major_radius", "minor_radius", "height",
                "caps", "cap", "subdivisions", "detail", "roughness", "seed", "method", "octaves"},
               "type",
               {V{"sphere", {"type", "radius", "segments", "rings"}},
                V{"cube", {"type", "size"}},
                V{"plane", {"type", "size", "segments"}},
                V{"grid", {"type", "size", "segments"}},
                V{"quad", {"type", "size", "repeat"}},
                V{"torus", {"type", "major_radius", "minor_radius", "segments", "rings"}},
                V{"cylinder", {"type", "radius", "height", "segments", "rings", "caps"}},
                V{"cone", {"type", "radius", "height", "segments", "rings", "cap"}},
                V{"disk", {"type", "radius", "segments", "rings"}},
                V{"teapot", {"type", "subdivisions"}},
                V{"terrain", {"type", "size", "detail", "height", "roughness", "seed", "method", "octaves"}}}});
  t.push_back({"transform", "/$defs/transform", {"translate", "rotate", "scale"}, "", {}});
  t.push_back({"rotation", "/$defs/rotation", {"axis", "angle"}, "", {}});
  t.push_back({"projector", "/$defs/projector_spec",
               {"type", "second_mapping", "axis", "center", "height", "radius", "fit", "scale", "offset", "rotate"},
               "",
               {}});
  t.push_back({"material", "/$defs/material",
               {"shader", "color", "ambient", "diffuse", "specular", "shininess", "specular_color", "combine", "texture",
                "height_map", "normal_map", "bump_strength", "toon", "silhouette", "ior", "reflectivity",
                "refraction_tint"},
               "",
               {}});
  t.push_back({"texture", "/$defs/texture_spec", {"file", "procedural", "sampler"}, "", {}});
  SceneFileKeyTable procedural{"procedural", "/$defs/procedural_spec", {"name"}, "name", {}};
  for (const ProceduralInfo& info : proceduralImages()) {
    V v{info.name, {"name"}};
    for (const std::string& k : info.params) {
      v.keys.push_back(k);
      bool known = false;
      for (const std::string& have : procedural.keys) known = known || have == k;
      if (!known) procedural.keys.push_back(k);
    }
    procedural.variants.push_back(v);
  }
  t.push_back(procedural);
  t.push_back({"sampler", "/$defs/sampler",
               {"wrap", "wrap_s", "wrap_t", "min_filter", "mag_filter", "max_anisotropy", "lod_bias", "min_lod",
                "max_lod", "border_color", "lod_log2", "seamless"},
               "",
               {}});
  t.push_back({"toon", "/$defs/toon", {"thresholds", "tones"}, "", {}});
  t.push_back({"silhouette", "/$defs/silhouette", {"threshold", "color"}, "", {}});
  t.push_back({"wave", "/$defs/wave", {"height", "xs", "zs", "speed"}, "", {}});
  t.push_back({"morph", "/$defs/morph", {"target", "weight", "period"}, "", {}});
  t.push_back({"morph_target", "/$defs/morph_target_spec",
               {"generator", "radius", "half_size", "degrees_per_unit", "primitive", "mesh"},
               "",
               {}});
  t.push_back({"displacement", "/$defs/displacement", {"height_map", "scale", "subdivisions"}, "", {}});
  t.push_back({"edges", "/$defs/edges", {"color", "width"}, "", {}});
  t.push_back({"spin", "/$defs/spin", {"axis", "speed"}, "", {}});
  t.push_back({"particles", "/$defs/particles",
               {"position", "velocity", "spread", "gravity", "rate", "lifetime", "size", "color", "fade", "sprite",
                "seed"},
               "",
               {}});
  t.push_back({"environment", "/$defs/environment",
               {"cube", "faces", "sphere", "latlong", "procedural", "layout", "size", "skybox", "sampler"},
               "",
               {}});
  t.push_back({"animation", "/$defs/animation", {"start", "end", "light_orbit", "camera_orbit"}, "", {}});
  return t;
}

}  // namespace

const std::vector<SceneFileKeyTable>& sceneFileKeyTables() {
  static const std::vector<SceneFileKeyTable> tables = makeTables();
  return tables;
}

}  // namespace texel
