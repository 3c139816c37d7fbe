// A vertex layout built attribute by attribute, as in `format.add<float>(3)` for a vec3 position.
// Pure data (no GL calls), so strides, offsets and attribute indices are unit-tested without a
// context. Mesh turns a format into glVertexAttribPointer calls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gfx {

enum class AttribType : std::uint8_t { Float, Int8, UInt8, Int16, UInt16, Int32, UInt32 };

std::size_t attribTypeSize(AttribType t);

struct VertexAttribute {
  AttribType type = AttribType::Float;
  int components = 1;        // 1..4
  bool normalized = false;   // integer types read as [0,1] / [-1,1] floats
  bool integer = false;      // integer types read as ivec/uvec (glVertexAttribIPointer)
  std::size_t offset = 0;    // bytes from the start of the vertex
  std::size_t bytes() const { return attribTypeSize(type) * static_cast<std::size_t>(components); }
};

template <typename T> struct AttribTypeOf;
template <> struct AttribTypeOf<float> { static constexpr AttribType value = AttribType::Float; };
template <> struct AttribTypeOf<std::int8_t> { static constexpr AttribType value = AttribType::Int8; };
template <> struct AttribTypeOf<std::uint8_t> { static constexpr AttribType value = AttribType::UInt8; };
template <> struct AttribTypeOf<std::int16_t> { static constexpr AttribType value = AttribType::Int16; };
template <> struct AttribTypeOf<std::uint16_t> { static constexpr AttribType value = AttribType::UInt16; };
template <> struct AttribTypeOf<std::int32_t> { static constexpr AttribType value = AttribType::Int32; };
template <> struct AttribTypeOf<std::uint32_t> { static constexpr AttribType value = AttribType::UInt32; };

class VertexFormat {
 public:
  // Appends an attribute of `components` values of type T; returns *this for chaining.
  template <typename T>
  VertexFormat& add(int components, bool normalized = false) {
    return add(AttribTypeOf<T>::value, components, normalized, false);
  }
  // Appends an integer attribute read in the shader as int/uint vectors.
  template <typename T>
  VertexFormat& addInteger(int components) {
    return add(AttribTypeOf<T>::value, components, false, true);
  }
  VertexFormat& add(AttribType type, int components, bool normalized, bool integer);

  const std::vector<VertexAttribute>& attributes() const { return attributes_; }
  std::size_t stride() const { return stride_; }
  std::size_t size() const { return attributes_.size(); }
  bool empty() const { return attributes_.empty(); }

 private:
  std::vector<VertexAttribute> attributes_;
  std::size_t stride_ = 0;
};

// One glVertexAttrib*Pointer call: which location, from which stream, advancing per vertex
// (divisor 0) or per instance (divisor 1).
struct AttributeBinding {
  unsigned location = 0;
  VertexAttribute attribute;
  std::size_t stride = 0;
  unsigned divisor = 0;
  int stream = 0;  // 0: per-vertex buffer, 1: per-instance buffer
};

// Locations are assigned in order: the vertex format's attributes take 0..n-1, the instance
// format's take n.. . Shaders declare the same locations (see shaders/common.glsl).
std::vector<AttributeBinding> layoutAttributes(const VertexFormat& perVertex, const VertexFormat* perInstance);

}  // namespace gfx
