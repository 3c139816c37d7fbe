// A GL vertex array object: move-only RAII, labelled.
#pragma once

#include "gfx/Buffer.h"
#include "gfx/Gl.h"
#include "gfx/VertexFormat.h"

#include <string>

namespace gfx {

class VertexArray {
 public:
  explicit VertexArray(NoCreateT) {}
  explicit VertexArray(std::string label);
  ~VertexArray();
  VertexArray(const VertexArray&) = delete;
  VertexArray& operator=(const VertexArray&) = delete;
  VertexArray(VertexArray&& o) noexcept;
  VertexArray& operator=(VertexArray&& o) noexcept;

  void bind() const { glBindVertexArray(id_); }
  static void unbind() { glBindVertexArray(0); }
  // Points the bindings of one stream at `buffer` (binds this VAO and the buffer).
  void setAttributes(const std::vector<AttributeBinding>& bindings, int stream, const Buffer& buffer);

  GLuint id() const { return id_; }
  const std::string& label() const { return label_; }

 private:
  GLuint id_ = 0;
  std::string label_;
};

}  // namespace gfx
