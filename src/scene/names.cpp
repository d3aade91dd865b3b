// The name tables of texel/scene/names.hpp.
#include "texel/scene/names.hpp"

namespace texel {

namespace {

template <class E, size_t N>
std::span<const Named<E>> span(const Named<E> (&table)[N]) {
  return std::span<const Named<E>>(table, N);
}

}  // namespace

std::span<const Named<Wrap>> wrapNames() {
  static const Named<Wrap> t[] = {{"repeat", Wrap::Repeat},
                                  {"mirrored-repeat", Wrap::MirroredRepeat},
                                  {"clamp-to-edge", Wrap::ClampToEdge},
                                  {"clamp-to-border", Wrap::ClampToBorder},
                                  {"mirror-clamp-to-edge", Wrap::MirrorClampToEdge}};
  return span(t);
}

std::span<const Named<MinFilter>> minFilterNames() {
  static const Named<MinFilter> t[] = {{"nearest", MinFilter::Nearest},
                                       {"linear", MinFilter::Linear},
                                       {"nearest-mipmap-nearest", MinFilter::NearestMipmapNearest},
                                       {"linear-mipmap-nearest", MinFilter::LinearMipmapNearest},
                                       {"nearest-mipmap-linear", MinFilter::NearestMipmapLinear},
                                       {"linear-mipmap-linear", MinFilter::LinearMipmapLinear},
                                       {"ewa", MinFilter::EWA}};
  return span(t);
}

std::span<const Named<MagFilter>> magFilterNames() {
  static const Named<MagFilter> t[] = {{"nearest", MagFilter::Nearest}, {"linear", MagFilter::Linear}};
  return span(t);
}

std::span<const Named<LodLog2>> lodLog2Names() {
  static const Named<LodLog2> t[] = {{"llvmpipe", LodLog2::Llvmpipe}, {"exact", LodLog2::Exact}};
  return span(t);
}

std::span<const Named<ProjectorKind>> projectorNames() {
  static const Named<ProjectorKind> t[] = {{"planar-xy", ProjectorKind::PlanarXY},
                                           {"planar-yz", ProjectorKind::PlanarYZ},
                                           {"planar-xz", ProjectorKind::PlanarXZ},
                                           {"cylindrical", ProjectorKind::Cylindrical},
                                           {"spherical", ProjectorKind::Spherical},
                                           {"box", ProjectorKind::Box}};
  return span(t);
}

std::span<const Named<SecondMapping>> secondMappingNames() {
  static const Named<SecondMapping> t[] = {{"intermediate-normal", SecondMapping::IntermediateNormal},
                                           {"object-normal", SecondMapping::ObjectNormal},
                                           {"center", SecondMapping::Center}};
  return span(t);
}

std::span<const Named<ShaderKind>> shaderNames() {
  static const Named<ShaderKind> t[] = {
      {"unlit", ShaderKind::Unlit},     {"flat", ShaderKind::Flat},
      {"gouraud", ShaderKind::Gouraud}, {"phong", ShaderKind::Phong},
      {"blinn-phong", ShaderKind::BlinnPhong}, {"toon", ShaderKind::Toon},
      {"silhouette", ShaderKind::Silhouette}, {"reflect", ShaderKind::Reflect},
      {"refract", ShaderKind::Refract}, {"fresnel", ShaderKind::Fresnel},
      {"bump", ShaderKind::Bump},       {"normal-map", ShaderKind::NormalMap},
      {"emboss", ShaderKind::Emboss}};
  return span(t);
}

std::span<const Named<CombineMode>> combineNames() {
  static const Named<CombineMode> t[] = {
      {"modulate", CombineMode::Modulate}, {"replace", CombineMode::Replace}, {"decal", CombineMode::Decal}};
  return span(t);
}

std::span<const Named<LightType>> lightTypeNames() {
  static const Named<LightType> t[] = {
      {"directional", LightType::Directional}, {"point", LightType::Point}, {"spot", LightType::Spot}};
  return span(t);
}

}  // namespace texel
