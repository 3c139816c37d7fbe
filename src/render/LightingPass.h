// The deferred lighting pass: a full-screen triangle that shades the G-buffer with the light and its
// shadow map, and draws the sky, into the scene target (render/PostPass.h).
#pragma once

#include "gfx/Program.h"
#include "render/FrameContext.h"
#include "render/GBuffer.h"
#include "render/ShadowPass.h"

#include <string>

namespace render {

class LightingPass {
 public:
  bool create(bool floatNormals, std::string& error);
  void release();
  void render(FrameContext& ctx, const GBuffer& gbuffer, const ShadowMap& shadow, const gfx::Framebuffer& target,
              int width, int height);

 private:
  gfx::Program sun_{gfx::NoCreate}, point_{gfx::NoCreate};
};

}  // namespace render
