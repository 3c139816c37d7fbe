#include "gfx/VertexFormat.h"

#include <stdexcept>
#include <string>

namespace gfx {

std::size_t attribTypeSize(AttribType t) {
  switch (t) {
    case AttribType::Float: return 4;
    case AttribType::Int8:
    case AttribType::UInt8: return 1;
    case AttribType::Int16:
    case AttribType::UInt16: return 2;
    case AttribType::Int32:
    case AttribType::UInt32: return 4;
  }
  return 0;
}

VertexFormat& VertexFormat::add(AttribType type, int components, bool normalized, bool integer) {
  if (components < 1 || components > 4)
    throw std::invalid_argument("VertexFormat: an attribute has 1 to 4 components, not " + std::to_string(components));
  if (integer && type == AttribType::Float)
    throw std::invalid_argument("VertexFormat: an integer attribute cannot have type float");
  VertexAttribute a;
  a.type = type;
  a.components = components;
  a.normalized = normalized && !integer && type != AttribType::Float;
  a.integer = integer;
  // Keep every attribute 4-byte aligned, as WebGL requires offsets and strides to be multiples of
  // the type size and some drivers are slow on unaligned attributes.
  a.offset = stride_;
  attributes_.push_back(a);
  stride_ += (a.bytes() + 3) & ~std::size_t(3);
  return *this;
}

std::vector<AttributeBinding> layoutAttributes(const VertexFormat& perVertex, const VertexFormat* perInstance) {
  std::vector<AttributeBinding> out;
  unsigned location = 0;
  for (const auto& a : perVertex.attributes()) out.push_back({location++, a, perVertex.stride(), 0, 0});
  if (perInstance)
    for (const auto& a : perInstance->attributes()) out.push_back({location++, a, perInstance->stride(), 1, 1});
  return out;
}

}  // namespace gfx
