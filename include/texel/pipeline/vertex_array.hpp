// texel/pipeline/vertex_array.hpp — vertex attributes described as glVertexAttribPointer
// describes them (OpenGL 4.6 §10.3): size 1-4, component type, normalized, stride, offset.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "texel/math.hpp"

namespace texel {

// GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FIXED,
// GL_HALF_FLOAT, GL_FLOAT, GL_DOUBLE.
enum class AttribType { Byte, UnsignedByte, Short, UnsignedShort, Int, UnsignedInt, Fixed, HalfFloat, Float, Double };

size_t attribTypeSize(AttribType type);

struct VertexAttribPointer {
  std::span<const std::byte> buffer;  // the buffer object's bytes
  int size = 4;                       // components, 1..4; missing ones read as (0, 0, 0, 1)
  AttribType type = AttribType::Float;
  bool normalized = false;  // integers map to [0,1] (unsigned) or [-1,1] (signed), §10.3.8 eq. 2.2/2.3
  size_t stride = 0;        // 0: tightly packed
  size_t offset = 0;        // byte offset of vertex 0 in buffer
  bool enabled = true;      // glEnableVertexAttribArray

  size_t effectiveStride() const { return stride ? stride : size_t(size) * attribTypeSize(type); }
};

// What a vertex shader reads: attribute i as a vec4 (GLSL's "in vec4 ...").
struct VertexIn {
  static constexpr int kMaxAttribs = 16;
  std::array<vec4, kMaxAttribs> attrib;
  uint32_t vertexID = 0;  // gl_VertexID
  const vec4& operator[](int i) const { return attrib[size_t(i)]; }
};

class VertexArray {
 public:
  // glVertexAttribPointer(index, ...). Throws texel::Error for an index >= 16 or a size
  // outside 1..4.
  void setAttrib(int index, const VertexAttribPointer& pointer);
  template <class T>
  void setAttrib(int index, std::span<const T> data, int size, AttribType type = AttribType::Float,
                 bool normalized = false, size_t stride = 0, size_t offset = 0) {
    setAttrib(index, VertexAttribPointer{std::as_bytes(data), size, type, normalized, stride, offset, true});
  }
  void disableAttrib(int index);
  // glVertexAttrib4f: the value a disabled attribute reads.
  void setCurrentValue(int index, vec4 value);

  // How many vertices every enabled attribute's buffer holds completely (SIZE_MAX when no
  // attribute is enabled: then only gl_VertexID varies).
  size_t vertexCount() const;

  // Vertex fetch: attribute values of vertex `index`, converted to float as §10.3 says.
  void fetch(uint32_t index, VertexIn& out) const;
  // The same for an `out` that a fetch() of this array filled before: only the enabled
  // attributes are read again (the disabled ones' current values are already there).
  void fetchEnabled(uint32_t index, VertexIn& out) const;

 private:
  std::array<VertexAttribPointer, VertexIn::kMaxAttribs> attribs_{};
  std::array<bool, VertexIn::kMaxAttribs> used_{};
  std::array<uint8_t, VertexIn::kMaxAttribs> enabled_{};  // the indices i with used_[i], ascending
  int enabledCount_ = 0;
  void listEnabled();
  std::array<vec4, VertexIn::kMaxAttribs> current_ = [] {
    std::array<vec4, VertexIn::kMaxAttribs> a{};
    a.fill(vec4(0, 0, 0, 1));
    return a;
  }();
};

}  // namespace texel
