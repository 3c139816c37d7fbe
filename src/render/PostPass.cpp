#include "render/PostPass.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace render {

namespace {
// The settings that change the picture: all but the panel's visibility and the mouse.
scene::Settings pictureSettings(scene::Settings s) {
  s.ui = false;
  s.mouseSensitivity = 0.0f;
  return s;
}
}  // namespace

bool PostPass::create(std::string& error) {
  fxaa_ = gfx::Program("fullscreen.vert", "fxaa.frag");
  fxaaLegacy_ = gfx::Program("fullscreen.vert", "fxaa.frag", {"LEGACY_PASSES"});
  taa_ = gfx::Program("fullscreen.vert", "taa.frag");
  present_ = gfx::Program("fullscreen.vert", "present.frag");
  for (const gfx::Program* p : {&fxaa_, &fxaaLegacy_, &taa_, &present_})
    if (!*p) {
      error = p->error();
      return false;
    }
  return true;
}

void PostPass::release() {
  fxaa_ = gfx::Program(gfx::NoCreate);
  fxaaLegacy_ = gfx::Program(gfx::NoCreate);
  taa_ = gfx::Program(gfx::NoCreate);
  present_ = gfx::Program(gfx::NoCreate);
  sceneFbo_ = gfx::Framebuffer(gfx::NoCreate);
  sceneDepth_ = gfx::Texture(gfx::NoCreate);
  postFbo_ = gfx::Framebuffer(gfx::NoCreate);
  scene_ = gfx::Texture(gfx::NoCreate);
  post_ = gfx::Texture(gfx::NoCreate);
  for (int i = 0; i < 2; ++i) {
    historyFbo_[i] = gfx::Framebuffer(gfx::NoCreate);
    history_[i] = gfx::Texture(gfx::NoCreate);
  }
  width_ = height_ = 0;
  historyValid_ = false;
}

gfx::TextureDesc PostPass::targetDesc() const {
  // Linear filtering: FXAA samples between texels, TAA reads the history at reprojected positions,
  // and the present pass scales to the output size.
  gfx::TextureDesc d;
  d.width = width_;
  d.height = height_;
  d.minFilter = d.magFilter = GL_LINEAR;
  return d;
}

bool PostPass::ensureTarget(gfx::Texture& tex, gfx::Framebuffer& fbo, const char* label) {
  if (fbo.id()) return true;
  if (!error_.empty()) return false;  // a target failed at this size: not tried again until resize()
  tex = gfx::Texture(targetDesc(), label);
  fbo = gfx::Framebuffer(label);
  fbo.attachColor(0, tex);
  fbo.setDrawBuffers(1);
  gfx::Framebuffer::bindDefault();
  if (fbo.check()) return true;
  if (error_.empty()) error_ = fbo.error();
  tex = gfx::Texture(gfx::NoCreate);
  fbo = gfx::Framebuffer(gfx::NoCreate);
  return false;
}

bool PostPass::resize(int width, int height) {
  if (width == width_ && height == height_ && sceneFbo_.id()) return error_.empty();
  width_ = width;
  height_ = height;
  historyValid_ = false;
  error_.clear();

  // The scene target's depth: never sampled, only tested against (render/LightingPass.h).
  gfx::TextureDesc depth = targetDesc();
  depth.internalFormat = GL_DEPTH_COMPONENT24;
  depth.format = GL_DEPTH_COMPONENT;
  depth.type = GL_UNSIGNED_INT;
  depth.minFilter = depth.magFilter = GL_NEAREST;
  sceneDepth_ = gfx::Texture(depth, "scene depth (the G-buffer's, copied)");
  scene_ = gfx::Texture(targetDesc(), "scene colour");
  sceneFbo_ = gfx::Framebuffer("scene colour");
  sceneFbo_.attachColor(0, scene_);
  sceneFbo_.attachDepth(sceneDepth_);
  sceneFbo_.setDrawBuffers(1);
  if (!sceneFbo_.check()) error_ = sceneFbo_.error();
  // The FXAA target and the TAA history are made when first drawn into (ensureTarget): at a render
  // scale of 1 FXAA writes the window, and only TAA reads a history.
  post_ = gfx::Texture(gfx::NoCreate);
  postFbo_ = gfx::Framebuffer(gfx::NoCreate);
  for (int i = 0; i < 2; ++i) {
    history_[i] = gfx::Texture(gfx::NoCreate);
    historyFbo_[i] = gfx::Framebuffer(gfx::NoCreate);
  }
  gfx::Framebuffer::bindDefault();
  return error_.empty();
}

void PostPass::render(FrameContext& ctx, const GBuffer& gbuffer, int outWidth, int outHeight) {
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);

  const scene::AntiAliasing aa = ctx.settings.antiAliasing;
  if (aa != scene::AntiAliasing::Taa) historyValid_ = false;
  const gfx::Texture* image = &scene_;
  // At a render scale of 1 the present would be an exact copy: FXAA writes the window instead.
  const bool direct = !ctx.settings.legacyPasses && width_ == outWidth && height_ == outHeight;
  if (aa == scene::AntiAliasing::Fxaa && (direct || ensureTarget(post_, postFbo_, "post colour (FXAA)"))) {
    if (direct) gfx::Framebuffer::bindDefault();
    else postFbo_.bind();
    glViewport(0, 0, width_, height_);
    const gfx::Program& fxaa = ctx.settings.legacyPasses ? fxaaLegacy_ : fxaa_;
    fxaa.use();
    scene_.bind(0);
    fxaa.set("uImage", 0);
    fxaa.set("uTexel", glm::vec2(1.0f / static_cast<float>(width_), 1.0f / static_cast<float>(height_)));
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ctx.counters.add(0, 3);
    if (direct) {
      glDepthMask(GL_TRUE);
      return;
    }
    image = &post_;
  } else if (aa == scene::AntiAliasing::Taa && ensureTarget(history_[0], historyFbo_[0], "TAA history 0") &&
             ensureTarget(history_[1], historyFbo_[1], "TAA history 1")) {
    image = &resolveTaa(ctx, gbuffer);
  }
  present(*image, outWidth, outHeight);
  ctx.counters.add(0, 3);
  glDepthMask(GL_TRUE);
}

void PostPass::listPrograms(const scene::Settings& s, gfx::ProgramList& out) const {
  if (s.antiAliasing == scene::AntiAliasing::Fxaa) out.push_back(s.legacyPasses ? &fxaaLegacy_ : &fxaa_);
  if (s.antiAliasing == scene::AntiAliasing::Taa) out.push_back(&taa_);
  out.push_back(&present_);
}

const gfx::Texture& PostPass::resolveTaa(FrameContext& ctx, const GBuffer& gbuffer) {
  // A new size (resize() cleared it), other settings or the first TAA frame: start the history over.
  const scene::Settings now = pictureSettings(ctx.settings);
  if (historyValid_ && now != historySettings_) historyValid_ = false;
  const int next = 1 - current_;
  historyFbo_[next].bind();
  glViewport(0, 0, width_, height_);
  taa_.use();
  scene_.bind(0);
  history_[current_].bind(1);
  gbuffer.bindTextures(2);  // albedo, normal, material, depth on 2..5
  taa_.set("uCurrent", 0);
  taa_.set("uHistory", 1);
  taa_.set("uDepth", 5);
  // Current pixel (unjittered) and depth -> render space -> where the previous frame's camera saw it
  // (through the previous frame's render space, should the origin have stepped in between).
  const glm::vec3 step = glm::vec3(ctx.origin - previousOrigin_);
  taa_.set("uReproject", previousViewProj_ * glm::translate(glm::mat4(1.0f), step) * glm::inverse(ctx.unjitteredViewProj));
  taa_.set("uBlend", historyValid_ ? kTaaBlend : 1.0f);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ctx.counters.add(0, 3);

  current_ = next;
  historyValid_ = true;
  historySettings_ = now;
  previousViewProj_ = ctx.unjitteredViewProj;
  previousOrigin_ = ctx.origin;
  return history_[current_];
}

void PostPass::present(const gfx::Texture& image, int outWidth, int outHeight) {
  gfx::Framebuffer::bindDefault();
  glViewport(0, 0, outWidth, outHeight);
  present_.use();
  image.bind(0);
  present_.set("uImage", 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace render
