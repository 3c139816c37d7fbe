#include "gfx/Buffer.h"

#include <cstdio>
#include <utility>

namespace gfx {

Buffer::Buffer(GLenum target, std::string label) : target_(target), label_(std::move(label)) {
  glGenBuffers(1, &id_);
  GL_CHECK("glGenBuffers");
}

Buffer::~Buffer() {
  if (id_) glDeleteBuffers(1, &id_);
}

Buffer::Buffer(Buffer&& o) noexcept
    : id_(std::exchange(o.id_, 0)), target_(o.target_), size_(std::exchange(o.size_, 0)), label_(std::move(o.label_)) {}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteBuffers(1, &id_);
    id_ = std::exchange(o.id_, 0);
    target_ = o.target_;
    size_ = std::exchange(o.size_, 0);
    label_ = std::move(o.label_);
  }
  return *this;
}

void Buffer::bind() const { glBindBuffer(target_, id_); }

bool Buffer::setData(const void* data, std::size_t bytes, GLenum usage) {
  glBindBuffer(target_, id_);
  // Only an allocation large enough to fail is checked. In a browser glGetError waits until the GPU
  // process has done everything queued before it (shader compiles included), and the start-up
  // uploads many small meshes while the programs compile.
  constexpr std::size_t kCheckedBytes = std::size_t(1) << 20;
  if (bytes < kCheckedBytes) {
    glBufferData(target_, static_cast<GLsizeiptr>(bytes), data, usage);
    GL_CHECK("glBufferData");
    size_ = bytes;
    return true;
  }
  while (glGetError() != GL_NO_ERROR) {}  // only this upload's error is of interest
  glBufferData(target_, static_cast<GLsizeiptr>(bytes), data, usage);
  if (GLenum err = glGetError(); err != GL_NO_ERROR) {
    std::fprintf(stderr, "[gl] buffer '%s': glBufferData of %zu bytes failed: %s\n", label_.c_str(), bytes,
                 glEnumName(err));
    size_ = 0;
    return false;
  }
  size_ = bytes;
  return true;
}

void Buffer::setSubData(std::size_t offset, const void* data, std::size_t bytes) {
  glBindBuffer(target_, id_);
  glBufferSubData(target_, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
  GL_CHECK("glBufferSubData");
}

}  // namespace gfx
