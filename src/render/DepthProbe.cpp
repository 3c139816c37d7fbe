#include "render/DepthProbe.h"

namespace render {

bool DepthProbe::create(std::string& error) {
  program_ = gfx::Program("fullscreen.vert", "depth_probe.frag", {});
  if (!program_) {
    error = program_.error();
    return false;
  }
  gfx::TextureDesc d;
  d.minFilter = d.magFilter = GL_NEAREST;
  target_ = gfx::Texture(d, "depth probe");
  fbo_ = gfx::Framebuffer("depth probe");
  fbo_.attachColor(0, target_);
  fbo_.setDrawBuffers(1);
  if (!fbo_.check()) {
    error = fbo_.error();
    release();
    return false;
  }
  gfx::Framebuffer::bindDefault();
  return true;
}

void DepthProbe::release() {
  program_ = gfx::Program(gfx::NoCreate);
  fbo_ = gfx::Framebuffer(gfx::NoCreate);
  target_ = gfx::Texture(gfx::NoCreate);
}

double DepthProbe::depthAt(const GBuffer& gbuffer, int x, int y) const {
  if (x < 0 || y < 0 || x >= gbuffer.width() || y >= gbuffer.height() || !program_) return -1.0;
  fbo_.bind();
  glViewport(0, 0, 1, 1);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  program_.use();
  gbuffer.bindTextures(0);
  program_.set("uDepth", 3);
  glUniform2i(program_.uniform("uTexel"), x, y);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  std::uint8_t px[4] = {0, 0, 0, 0};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glUseProgram(0);
  gfx::Framebuffer::bindDefault();
  return (px[0] * 65536.0 + px[1] * 256.0 + px[2]) / 16777215.0;
}

bool DepthOut::create(std::string& error) {
  program_ = gfx::Program("fullscreen.vert", "depth_out.frag", {});
  if (!program_) {
    error = program_.error();
    return false;
  }
  return true;
}

void DepthOut::release() { program_ = gfx::Program(gfx::NoCreate); }

void DepthOut::render(const GBuffer& gbuffer, int outWidth, int outHeight, const glm::vec2& jitterUV) const {
  if (!program_) return;
  gfx::Framebuffer::bindDefault();
  glViewport(0, 0, outWidth, outHeight);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_TRUE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  program_.use();
  gbuffer.bindTextures(0);
  program_.set("uDepth", 3);
  program_.set("uJitterUV", jitterUV);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthFunc(GL_LESS);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace render
