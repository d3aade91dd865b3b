// texel/scene/names.hpp — the names that scene files and the command line give the
// library's enums (sampler state, projectors, shaders, lights, combine modes), one table per
// enum so that both read the same words. Names are lower-case with hyphens, as GL's
// constants read without the GL_ prefix: GL_LINEAR_MIPMAP_LINEAR -> linear-mipmap-linear.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "texel/mapping/projector.hpp"
#include "texel/shading/light.hpp"
#include "texel/shading/material.hpp"
#include "texel/texture/sampler.hpp"

namespace texel {

template <class E>
struct Named {
  std::string_view name;
  E value;
};

std::span<const Named<Wrap>> wrapNames();                    // repeat, mirrored-repeat, clamp-to-edge, ...
std::span<const Named<MinFilter>> minFilterNames();          // nearest, linear, nearest-mipmap-nearest, ..., ewa
std::span<const Named<MagFilter>> magFilterNames();          // nearest, linear
std::span<const Named<LodLog2>> lodLog2Names();              // llvmpipe, exact
std::span<const Named<ProjectorKind>> projectorNames();      // planar-xy, planar-yz, planar-xz, cylindrical, spherical, box
std::span<const Named<SecondMapping>> secondMappingNames();  // intermediate-normal, object-normal, center
std::span<const Named<ShaderKind>> shaderNames();            // unlit, flat, gouraud, phong, blinn-phong, toon, ...
std::span<const Named<CombineMode>> combineNames();          // modulate, replace, decal
std::span<const Named<LightType>> lightTypeNames();          // directional, point, spot

// The value called `name`, or none.
template <class E>
std::optional<E> lookupName(std::span<const Named<E>> table, std::string_view name) {
  for (const Named<E>& n : table)
    if (n.name == name) return n.value;
  return std::nullopt;
}

// The name of a value ("?" if it has none).
template <class E>
std::string_view nameOf(std::span<const Named<E>> table, E value) {
  for (const Named<E>& n : table)
    if (n.value == value) return n.name;
  return "?";
}

// "a, b, c": the names in table order, for error messages.
template <class E>
std::string nameList(std::span<const Named<E>> table) {
  std::string s;
  for (const Named<E>& n : table) {
    if (!s.empty()) s += ", ";
    s += n.name;
  }
  return s;
}

}  // namespace texel
