#include "projector_options.hpp"

#include <cmath>

#include "parse.hpp"
#include "texel/error.hpp"
#include "texel/scene/names.hpp"

namespace texel::cli {

namespace {

vec2 parseVec2(const std::string& flag, const std::string& value) {
  const size_t comma = value.find(',');
  if (comma == std::string::npos || value.find(',', comma + 1) != std::string::npos)
    throw Error(flag + ": '" + value + "' is not two numbers U,V");
  return {parseFloat(flag, value.substr(0, comma), -1e30f, 1e30f), parseFloat(flag, value.substr(comma + 1), -1e30f, 1e30f)};
}

}  // namespace

void addProjectorOptions(CLI::App* app, ProjectorArgs& p, bool required) {
  auto* opt = app->add_option("--projector", p.projector,
                              "projector function: planar-xy (u = x, v = y), planar-yz, planar-xz, cylindrical, "
                              "spherical, box" + std::string(required ? "" : " (maps texture coordinates onto the mesh)"));
  if (required) opt->required();
  app->add_option("--second-mapping", p.secondMapping,
                  "how points reach the intermediate surface: intermediate-normal (default), object-normal (a ray "
                  "along the object's normal), center (a ray from the surface's centre)");
  app->add_option("--axis", p.axis, "cylinder or sphere axis X,Y,Z (default 0,0,1)");
  app->add_option("--center", p.center,
                  "centre X,Y,Z: the plane's origin, the cylinder's base, the sphere's or box's centre (default 0,0,0)");
  app->add_option("--height", p.height, "cylinder height h in v = z/h (default 1)");
  app->add_option("--radius", p.radius,
                  "radius of the intermediate cylinder or sphere for object-normal and center (default: reaches the "
                  "farthest vertex)");
  app->add_option("--scale", p.scale, "corresponder scale U,V (default 1,1)");
  app->add_option("--offset", p.offset, "corresponder offset U,V (default 0,0)");
  app->add_option("--rotate", p.rotate, "corresponder rotation in degrees, as KHR_texture_transform turns (counter-clockwise in its v-down UV space) (default 0)");
  app->add_flag("--fit", p.fit,
                "fit the projector to the mesh's bounding box: centre, cylinder height (v from 0 to 1), radius, box");
}

Mapping parseMapping(const ProjectorArgs& a, const Mesh& mesh) {
  Mapping m;
  Projector& p = m.projector;
  // The names are the library's tables (texel/scene/names.hpp), which scene files read too.
  const auto kind = lookupName(projectorNames(), a.projector);
  if (!kind) throw Error("--projector: '" + a.projector + "' is not one of " + nameList(projectorNames()));
  p.kind = *kind;
  const auto second = lookupName(secondMappingNames(), a.secondMapping.empty() ? "intermediate-normal" : a.secondMapping);
  if (!second)
    throw Error("--second-mapping: '" + a.secondMapping + "' is not one of " + nameList(secondMappingNames()));
  p.second = *second;
  if (!a.axis.empty()) {
    p.axis = parseVec3("--axis", a.axis);
    if (!(length(p.axis) > 0.0f)) throw Error("--axis: '" + a.axis + "' must not be zero");
    p.axis = normalize(p.axis);
  }
  // The reference direction for u = 0: +x, or +y when the axis is close to x.
  p.reference = std::abs(p.axis.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0);

  const Bounds b = bounds(mesh);
  if (a.fit && !b.empty) {
    p.center = b.center();
    if (p.kind == ProjectorKind::Cylindrical) {  // the base: the lowest point along the axis
      float lo = 1e30f, hi = -1e30f;
      for (const vec3& q : mesh.positions) {
        if (!std::isfinite(q.x + q.y + q.z)) continue;
        lo = std::min(lo, dot(q - p.center, p.axis));
        hi = std::max(hi, dot(q - p.center, p.axis));
      }
      p.center += p.axis * lo;
      p.height = hi > lo ? hi - lo : 1.0f;
    }
  }
  if (!a.center.empty()) p.center = parseVec3("--center", a.center);
  if (!a.height.empty()) p.height = parseFloat("--height", a.height, 0.0f, 1e30f, true);
  // Radius and box: what reaches every vertex from the centre, unless given.
  float far = 0.0f;
  vec3 half(0.0f);
  for (const vec3& q : mesh.positions) {
    if (!std::isfinite(q.x + q.y + q.z)) continue;
    const vec3 d = q - p.center;
    far = std::max(far, p.kind == ProjectorKind::Cylindrical ? length(d - p.axis * dot(d, p.axis)) : length(d));
    half = max(half, abs(d));
  }
  p.radius = far > 0.0f ? far : 1.0f;
  if (!a.radius.empty()) p.radius = parseFloat("--radius", a.radius, 0.0f, 1e30f, true);
  for (int i = 0; i < 3; ++i) p.halfSize[i] = half[i] > 0.0f ? half[i] : 1.0f;

  if (!a.scale.empty()) m.corresponder.scale = parseVec2("--scale", a.scale);
  if (!a.offset.empty()) m.corresponder.offset = parseVec2("--offset", a.offset);
  if (!a.rotate.empty())
    m.corresponder.rotation = parseFloat("--rotate", a.rotate, -1e6f, 1e6f) * 3.14159265358979f / 180.0f;
  return m;
}

}  // namespace texel::cli
