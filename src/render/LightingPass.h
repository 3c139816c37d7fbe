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
  // Adds the programs a frame with these settings draws with (Renderer::prepare builds them ahead).
  void listPrograms(const scene::Settings& s, gfx::ProgramList& out) const { out.push_back(&program(s)); }
  void render(FrameContext& ctx, const GBuffer& gbuffer, const ShadowMap& shadow, const gfx::Framebuffer& target,
              int width, int height);

 private:
  const gfx::Program& program(const scene::Settings& s) const {
    return s.lightType == scene::LightType::Point ? point_ : sun_;
  }

  gfx::Program sun_{gfx::NoCreate}, point_{gfx::NoCreate};
};

}  // namespace render
