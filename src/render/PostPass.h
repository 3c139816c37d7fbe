// The post chain, after lighting: the lit scene is drawn into an offscreen RGBA8 target at the
// scene resolution (output size x renderScale), anti-aliased there, then presented (scaled with
// linear filtering) into the default framebuffer at the output size, under the UI.
//   off   scene target -> present
//   fxaa  scene target -> FXAA (fxaa.frag) -> post target -> present; at a render scale of 1,
//         scene target -> FXAA straight into the default framebuffer (one pass, no present;
//         with legacyPasses the two passes as before)
//   taa   scene target + history (reprojected by depth, clamped to the 3x3 neighbourhood)
//         -> resolve (taa.frag) into the other history target -> present; the two history
//         targets swap every frame (ping-pong)
// WebGL2 cannot sample multisampled textures, so anti-aliasing is a post process.
#pragma once

#include "gfx/Framebuffer.h"
#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "render/FrameContext.h"
#include "render/GBuffer.h"
#include "scene/Settings.h"

#include <glm/glm.hpp>

#include <string>

namespace render {

class PostPass {
 public:
  // Weight of the newest frame in the TAA history (an exponential average of about 10 frames).
  static constexpr float kTaaBlend = 0.1f;

  bool create(std::string& error);
  void release();
  // Adds the programs a frame with these settings draws with (Renderer::prepare builds them ahead).
  void listPrograms(const scene::Settings& s, gfx::ProgramList& out) const;
  // (Re)allocates the targets for a scene resolution; returns false with error() set on failure.
  bool resize(int width, int height);
  // Where the lighting pass draws: the scene target, width() x height(), with a depth attachment of
  // the G-buffer's format (DEPTH_COMPONENT24) that the lighting pass copies the G-buffer's depth into.
  const gfx::Framebuffer& sceneTarget() const { return sceneFbo_; }
  // Anti-aliases the scene target and presents it into the default framebuffer at the output size.
  void render(FrameContext& ctx, const GBuffer& gbuffer, int outWidth, int outHeight);

  int width() const { return width_; }
  int height() const { return height_; }
  bool historyValid() const { return historyValid_; }
  const std::string& error() const { return error_; }

 private:
  void present(const gfx::Texture& image, int outWidth, int outHeight);
  const gfx::Texture& resolveTaa(FrameContext& ctx, const GBuffer& gbuffer);
  gfx::TextureDesc targetDesc() const;  // a colour target at the scene resolution
  // Makes a colour target (the FXAA target, a TAA history) when first needed; false, with error()
  // set, if its framebuffer is incomplete.
  bool ensureTarget(gfx::Texture& tex, gfx::Framebuffer& fbo, const char* label);

  int width_ = 0, height_ = 0;
  // fxaaLegacy_: FXAA's longer edge search as it was, for legacyPasses' side-by-side runs.
  gfx::Program fxaa_{gfx::NoCreate}, fxaaLegacy_{gfx::NoCreate}, taa_{gfx::NoCreate}, present_{gfx::NoCreate};
  gfx::Texture sceneDepth_{gfx::NoCreate};
  gfx::Texture scene_{gfx::NoCreate}, post_{gfx::NoCreate}, history_[2] = {gfx::Texture(gfx::NoCreate), gfx::Texture(gfx::NoCreate)};
  gfx::Framebuffer sceneFbo_{gfx::NoCreate}, postFbo_{gfx::NoCreate};
  gfx::Framebuffer historyFbo_[2] = {gfx::Framebuffer(gfx::NoCreate), gfx::Framebuffer(gfx::NoCreate)};
  // TAA state: which history target holds the last resolve, and what it was rendered with.
  int current_ = 0;
  bool historyValid_ = false;
  glm::mat4 previousViewProj_{1.0f};  // unjittered
  glm::dvec3 previousOrigin_{0.0};    // the render origin it was in
  scene::Settings historySettings_;
  std::string error_;
};

}  // namespace render
