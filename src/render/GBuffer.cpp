#include "render/GBuffer.h"

namespace render {

void GBuffer::release() {
  fbo_ = gfx::Framebuffer(gfx::NoCreate);
  depth_ = gfx::Texture(gfx::NoCreate);
  albedo_ = gfx::Texture(gfx::NoCreate);
  normal_ = gfx::Texture(gfx::NoCreate);
  material_ = gfx::Texture(gfx::NoCreate);
  width_ = height_ = 0;
}

bool GBuffer::resize(int width, int height, bool floatNormals) {
  if (width == width_ && height == height_ && floatNormals == floatNormals_ && fbo_.id()) return error_.empty();
  width_ = width;
  height_ = height;
  floatNormals_ = floatNormals;

  gfx::TextureDesc d;
  d.width = width;
  d.height = height;
  d.minFilter = d.magFilter = GL_NEAREST;

  gfx::TextureDesc depth = d;
  depth.internalFormat = GL_DEPTH_COMPONENT24;
  depth.format = GL_DEPTH_COMPONENT;
  depth.type = GL_UNSIGNED_INT;
  depth_ = gfx::Texture(depth, "gbuffer depth");

  albedo_ = gfx::Texture(d, "gbuffer albedo");

  gfx::TextureDesc normal = d;
  if (floatNormals) {
    normal.internalFormat = GL_RGBA16F;
    normal.type = GL_HALF_FLOAT;
  }
  normal_ = gfx::Texture(normal, floatNormals ? "gbuffer normal (RGBA16F)" : "gbuffer normal (RGBA8)");

  gfx::TextureDesc material = d;
  material.internalFormat = GL_RGB8;
  material.format = GL_RGB;
  material_ = gfx::Texture(material, "gbuffer material");

  fbo_ = gfx::Framebuffer("gbuffer");
  fbo_.attachColor(0, albedo_);
  fbo_.attachColor(1, normal_);
  fbo_.attachColor(2, material_);
  fbo_.attachDepth(depth_);
  fbo_.setDrawBuffers(3);
  error_.clear();
  if (!fbo_.check()) error_ = fbo_.error();
  gfx::Framebuffer::bindDefault();
  return error_.empty();
}

void GBuffer::bindForWriting() const {
  fbo_.bind();
  glViewport(0, 0, width_, height_);
}

void GBuffer::bindAlbedoForReading() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
}

void GBuffer::copyDepthTo(const gfx::Framebuffer& target) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.id());
  glDisable(GL_SCISSOR_TEST);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  target.bind();
}

void GBuffer::bindTextures(int firstUnit) const {
  albedo_.bind(firstUnit);
  normal_.bind(firstUnit + 1);
  material_.bind(firstUnit + 2);
  depth_.bind(firstUnit + 3);
}

}  // namespace render
