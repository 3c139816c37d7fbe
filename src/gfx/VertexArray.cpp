#include "gfx/VertexArray.h"

#include <utility>

namespace gfx {

namespace {
GLenum toGl(AttribType t) {
  switch (t) {
    case AttribType::Float: return GL_FLOAT;
    case AttribType::Int8: return GL_BYTE;
    case AttribType::UInt8: return GL_UNSIGNED_BYTE;
    case AttribType::Int16: return GL_SHORT;
    case AttribType::UInt16: return GL_UNSIGNED_SHORT;
    case AttribType::Int32: return GL_INT;
    case AttribType::UInt32: return GL_UNSIGNED_INT;
  }
  return GL_FLOAT;
}
}  // namespace

VertexArray::VertexArray(std::string label) : label_(std::move(label)) { glGenVertexArrays(1, &id_); }

VertexArray::~VertexArray() {
  if (id_) glDeleteVertexArrays(1, &id_);
}

VertexArray::VertexArray(VertexArray&& o) noexcept : id_(std::exchange(o.id_, 0)), label_(std::move(o.label_)) {}

VertexArray& VertexArray::operator=(VertexArray&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteVertexArrays(1, &id_);
    id_ = std::exchange(o.id_, 0);
    label_ = std::move(o.label_);
  }
  return *this;
}

void VertexArray::setAttributes(const std::vector<AttributeBinding>& bindings, int stream, const Buffer& buffer) {
  glBindVertexArray(id_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
  for (const auto& b : bindings) {
    if (b.stream != stream) continue;
    const auto& a = b.attribute;
    glEnableVertexAttribArray(b.location);
    const void* offset = reinterpret_cast<const void*>(a.offset);
    if (a.integer)
      glVertexAttribIPointer(b.location, a.components, toGl(a.type), static_cast<GLsizei>(b.stride), offset);
    else
      glVertexAttribPointer(b.location, a.components, toGl(a.type), a.normalized ? GL_TRUE : GL_FALSE,
                            static_cast<GLsizei>(b.stride), offset);
    glVertexAttribDivisor(b.location, b.divisor);
  }
  GL_CHECK("VertexArray::setAttributes");
}

}  // namespace gfx
