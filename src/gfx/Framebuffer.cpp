#include "gfx/Framebuffer.h"

#include <cstdio>
#include <utility>

namespace gfx {

Framebuffer::Framebuffer(std::string label) : label_(std::move(label)) { glGenFramebuffers(1, &id_); }

Framebuffer::~Framebuffer() {
  if (id_) glDeleteFramebuffers(1, &id_);
}

Framebuffer::Framebuffer(Framebuffer&& o) noexcept
    : id_(std::exchange(o.id_, 0)), label_(std::move(o.label_)), error_(std::move(o.error_)) {}

Framebuffer& Framebuffer::operator=(Framebuffer&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteFramebuffers(1, &id_);
    id_ = std::exchange(o.id_, 0);
    label_ = std::move(o.label_);
    error_ = std::move(o.error_);
  }
  return *this;
}

void Framebuffer::attachColor(int index, const Texture& tex, GLenum faceTarget) {
  glBindFramebuffer(GL_FRAMEBUFFER, id_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + index, faceTarget, tex.id(), 0);
}

void Framebuffer::attachDepth(const Texture& tex, GLenum faceTarget) {
  glBindFramebuffer(GL_FRAMEBUFFER, id_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, faceTarget, tex.id(), 0);
}

void Framebuffer::attachDepthLayer(const Texture& tex, int layer) {
  glBindFramebuffer(GL_FRAMEBUFFER, id_);
  glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, tex.id(), 0, layer);
}

void Framebuffer::setDrawBuffers(int colorCount) {
  glBindFramebuffer(GL_FRAMEBUFFER, id_);
  GLenum bufs[8];
  if (colorCount == 0) {
    bufs[0] = GL_NONE;
    glDrawBuffers(1, bufs);
    glReadBuffer(GL_NONE);
    return;
  }
  for (int i = 0; i < colorCount && i < 8; ++i) bufs[i] = GL_COLOR_ATTACHMENT0 + i;
  glDrawBuffers(colorCount, bufs);
}

bool Framebuffer::check() {
  glBindFramebuffer(GL_FRAMEBUFFER, id_);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  bindDefault();
  if (status == GL_FRAMEBUFFER_COMPLETE) {
    error_.clear();
    return true;
  }
  error_ = "framebuffer '" + label_ + "' incomplete: " + glEnumName(status);
  std::fprintf(stderr, "[gl] %s\n", error_.c_str());
  return false;
}

}  // namespace gfx
