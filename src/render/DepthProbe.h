// Reads back the G-buffer's depth at one pixel of the last frame (grass::Meadow::pick): a draw of one
// pixel that copies the texel into an RGBA8 target, then glReadPixels, a round trip to the GPU.
#pragma once

#include "gfx/Framebuffer.h"
#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "render/GBuffer.h"

#include <string>

namespace render {

class DepthProbe {
 public:
  bool create(std::string& error);
  void release();
  // The window depth (0..1; 1 on the sky) at texel (x, y) of the G-buffer, counted from its bottom
  // left; -1 where the texel lies outside it. Leaves the output framebuffer bound.
  double depthAt(const GBuffer& gbuffer, int x, int y) const;

 private:
  gfx::Program program_{gfx::NoCreate};
  gfx::Texture target_{gfx::NoCreate};
  gfx::Framebuffer fbo_{gfx::NoCreate};
};

}  // namespace render
