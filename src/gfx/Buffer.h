// A GL buffer object: move-only, owns its name, deletes it on destruction. The label names it in
// every message, so "grass instances: out of memory" says which of many buffers failed.
#pragma once

#include "gfx/Gl.h"

#include <cstddef>
#include <string>

namespace gfx {

struct NoCreateT {};
inline constexpr NoCreateT NoCreate{};

class Buffer {
 public:
  explicit Buffer(NoCreateT) {}
  Buffer(GLenum target, std::string label);
  ~Buffer();
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  Buffer(Buffer&& o) noexcept;
  Buffer& operator=(Buffer&& o) noexcept;

  // Uploads `bytes` bytes (data may be null to allocate). Returns false, with a message on stderr
  // naming the buffer, if the driver could not allocate; allocations under 1 MiB are not checked.
  bool setData(const void* data, std::size_t bytes, GLenum usage = GL_STATIC_DRAW);
  void setSubData(std::size_t offset, const void* data, std::size_t bytes);
  void bind() const;

  GLuint id() const { return id_; }
  GLenum target() const { return target_; }
  std::size_t size() const { return size_; }
  const std::string& label() const { return label_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  GLuint id_ = 0;
  GLenum target_ = GL_ARRAY_BUFFER;
  std::size_t size_ = 0;
  std::string label_;
};

}  // namespace gfx
