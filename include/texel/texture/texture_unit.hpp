// texel/texture/texture_unit.hpp — GLSL's sampler uniforms: a texture object bound to a
// texture unit together with a sampler object's state (glActiveTexture + glBindTexture +
// glBindSampler, and glUniform1i(location, unit) rolled into one value). A shader's
// Uniforms holds as many as it samples:
//
//   struct Uniforms { Sampler2D diffuse, detail; SamplerCube environment; };
//   vec4 c = texture(u.diffuse, f, &Varyings::uv) * texture(u.detail, f, &Varyings::uv2);
#pragma once

#include <string>

#include "texel/error.hpp"
#include "texel/texture/sample.hpp"

namespace texel {

// Throws texel::Error naming the parameter for an invalid enum value (for example one cast
// from an integer) or an out-of-range value: what glSamplerParameter answers with
// GL_INVALID_ENUM / GL_INVALID_VALUE.
void validate(const SamplerState& s);

template <class T>
struct Sampler {
  const T* texture = nullptr;
  SamplerState state;

  Sampler() = default;
  Sampler(const T& t, const SamplerState& s = {}) : texture(&t), state(s) { validate(state); }
  explicit operator bool() const { return texture != nullptr; }
};

using Sampler1D = Sampler<Texture1D>;
using Sampler2D = Sampler<Texture2D>;
using Sampler3D = Sampler<Texture3D>;
using Sampler2DArray = Sampler<Texture2DArray>;
using SamplerCube = Sampler<TextureCube>;

// texture(sampler, f, coord): as in GLSL, with the derivatives from the fragment's quad.
// An unbound sampler reads (0, 0, 0, 1), like an incomplete texture.
template <class T, class V, class C>
vec4 texture(const Sampler<T>& s, const Fragment<V>& f, C&& coord, float bias = 0.0f) {
  if (!s.texture) return vec4(0, 0, 0, 1);
  return texture(*s.texture, s.state, f, std::forward<C>(coord), bias);
}
// The same in a shader's quad form (QuadFragment): out[k] for each running lane k.
template <class T, class V, class C>
void texture(const Sampler<T>& s, const QuadFragment<V>& q, C&& coord, vec4 out[4], float bias = 0.0f) {
  if (!s.texture) {
    q.forEachLane([&](int l) { out[l] = vec4(0, 0, 0, 1); });
    return;
  }
  texture(*s.texture, s.state, q, std::forward<C>(coord), out, bias);
}
template <class T, class C>
vec4 textureLod(const Sampler<T>& s, const C& coord, float lod) {
  if (!s.texture) return vec4(0, 0, 0, 1);
  return textureLod(*s.texture, s.state, coord, lod);
}
template <class T, class C, class D>
vec4 textureGrad(const Sampler<T>& s, const C& coord, const D& dPdx, const D& dPdy) {
  if (!s.texture) return vec4(0, 0, 0, 1);
  return textureGrad(*s.texture, s.state, coord, dPdx, dPdy);
}
// textureOffset(sampler, P, offset) for 2D: implicit derivatives, a constant texel offset.
template <class V>
vec4 textureOffset(const Sampler2D& s, const Fragment<V>& f, vec2 V::*coord, ivec2 offset, float bias = 0.0f) {
  if (!s.texture) return vec4(0, 0, 0, 1);
  return textureGradOffset(*s.texture, s.state, f.in().*coord, f.dFdx(coord), f.dFdy(coord), offset, bias);
}

}  // namespace texel
