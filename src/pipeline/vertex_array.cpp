#include "texel/pipeline/vertex_array.hpp"

#include <cstring>
#include <limits>
#include <string>

#include "texel/error.hpp"

namespace texel {

size_t attribTypeSize(AttribType type) {
  switch (type) {
    case AttribType::Byte:
    case AttribType::UnsignedByte: return 1;
    case AttribType::Short:
    case AttribType::UnsignedShort:
    case AttribType::HalfFloat: return 2;
    case AttribType::Int:
    case AttribType::UnsignedInt:
    case AttribType::Fixed:
    case AttribType::Float: return 4;
    case AttribType::Double: return 8;
  }
  throw Error("invalid vertex attribute type");
}

void VertexArray::setAttrib(int index, const VertexAttribPointer& pointer) {
  if (index < 0 || index >= VertexIn::kMaxAttribs)
    throw Error("vertex attribute index " + std::to_string(index) + " is out of range 0..15");
  if (pointer.size < 1 || pointer.size > 4)
    throw Error("vertex attribute " + std::to_string(index) + ": size must be 1..4");
  attribTypeSize(pointer.type);  // validates the enum
  attribs_[size_t(index)] = pointer;
  used_[size_t(index)] = pointer.enabled;
  listEnabled();
}

void VertexArray::listEnabled() {
  enabledCount_ = 0;
  for (size_t i = 0; i < used_.size(); ++i)
    if (used_[i]) enabled_[size_t(enabledCount_++)] = uint8_t(i);
}

void VertexArray::disableAttrib(int index) {
  if (index < 0 || index >= VertexIn::kMaxAttribs) throw Error("vertex attribute index out of range");
  used_[size_t(index)] = false;
  listEnabled();
}

void VertexArray::setCurrentValue(int index, vec4 value) {
  if (index < 0 || index >= VertexIn::kMaxAttribs) throw Error("vertex attribute index out of range");
  current_[size_t(index)] = value;
}

size_t VertexArray::vertexCount() const {
  size_t count = std::numeric_limits<size_t>::max();
  bool any = false;
  for (size_t i = 0; i < attribs_.size(); ++i) {
    if (!used_[i]) continue;
    any = true;
    const VertexAttribPointer& a = attribs_[i];
    const size_t elem = size_t(a.size) * attribTypeSize(a.type);
    const size_t bytes = a.buffer.size();
    size_t n = 0;
    if (bytes >= a.offset + elem) n = (bytes - a.offset - elem) / a.effectiveStride() + 1;
    count = std::min(count, n);
  }
  return any ? count : std::numeric_limits<size_t>::max();
}

namespace {

float halfToFloat(uint16_t h) {
  const uint32_t sign = uint32_t(h >> 15) << 31;
  const uint32_t exp = (h >> 10) & 0x1f, man = h & 0x3ff;
  uint32_t bits;
  if (exp == 0) {
    if (man == 0) {
      bits = sign;
    } else {  // subnormal
      float f = std::ldexp(float(man), -24);
      return (h >> 15) ? -f : f;
    }
  } else if (exp == 31) {
    bits = sign | 0x7f800000u | (man << 13);
  } else {
    bits = sign | ((exp + 112) << 23) | (man << 13);
  }
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

template <class T>
T load(const std::byte* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

// §10.3.8: unsigned normalized c / (2^b - 1); signed normalized max(c / (2^(b-1) - 1), -1).
float component(const std::byte* p, AttribType type, bool normalized) {
  switch (type) {
    case AttribType::Byte: {
      float c = float(load<int8_t>(p));
      return normalized ? std::max(c / 127.0f, -1.0f) : c;
    }
    case AttribType::UnsignedByte: {
      float c = float(load<uint8_t>(p));
      return normalized ? c / 255.0f : c;
    }
    case AttribType::Short: {
      float c = float(load<int16_t>(p));
      return normalized ? std::max(c / 32767.0f, -1.0f) : c;
    }
    case AttribType::UnsignedShort: {
      float c = float(load<uint16_t>(p));
      return normalized ? c / 65535.0f : c;
    }
    case AttribType::Int: {
      double c = double(load<int32_t>(p));
      return float(normalized ? std::max(c / 2147483647.0, -1.0) : c);
    }
    case AttribType::UnsignedInt: {
      double c = double(load<uint32_t>(p));
      return float(normalized ? c / 4294967295.0 : c);
    }
    case AttribType::Fixed: return float(double(load<int32_t>(p)) / 65536.0);  // 16.16
    case AttribType::HalfFloat: return halfToFloat(load<uint16_t>(p));
    case AttribType::Float: return load<float>(p);
    case AttribType::Double: return float(load<double>(p));
  }
  return 0.0f;
}

}  // namespace

void VertexArray::fetch(uint32_t index, VertexIn& out) const {
  out.attrib = current_;  // what the disabled attributes read
  fetchEnabled(index, out);
}

void VertexArray::fetchEnabled(uint32_t index, VertexIn& out) const {
  out.vertexID = index;
  for (int k = 0; k < enabledCount_; ++k) {
    const size_t i = enabled_[size_t(k)];
    const VertexAttribPointer& a = attribs_[i];
    if (a.type == AttribType::Float) {  // the common case: the floats as they are
      float v[4] = {0, 0, 0, 1};
      const std::byte* p = a.buffer.data() + a.offset + size_t(index) * (a.stride ? a.stride : size_t(a.size) * 4);
      switch (a.size) {  // fixed sizes, so that each copy is a load or two
        case 1: std::memcpy(v, p, 4); break;
        case 2: std::memcpy(v, p, 8); break;
        case 3: std::memcpy(v, p, 12); break;
        default: std::memcpy(v, p, 16); break;
      }
      out.attrib[i] = vec4(v[0], v[1], v[2], v[3]);
      continue;
    }
    const std::byte* p = a.buffer.data() + a.offset + size_t(index) * a.effectiveStride();
    const size_t step = attribTypeSize(a.type);
    vec4 v(0, 0, 0, 1);
    for (int c = 0; c < a.size; ++c) v[c] = component(p + size_t(c) * step, a.type, a.normalized);
    out.attrib[i] = v;
  }
}

}  // namespace texel
