// The G-buffer's depth outside the frame: read back at one pixel of the last frame
// (grass::Meadow::pick: a draw of one pixel that copies the texel into an RGBA8 target, then
// glReadPixels, a round trip to the GPU), and written into the caller's framebuffer's depth at the
// end of a frame (grass::Target::depth: DepthOut).
#pragma once

#include "gfx/Framebuffer.h"
#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "render/GBuffer.h"

#include <glm/glm.hpp>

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

// Writes the G-buffer's depth into the bound output framebuffer's depth (colour untouched), at the
// output's size; `jitterUV` undoes this frame's TAA jitter (0 without it).
class DepthOut {
 public:
  bool create(std::string& error);
  void release();
  void render(const GBuffer& gbuffer, int outWidth, int outHeight, const glm::vec2& jitterUV) const;

 private:
  gfx::Program program_{gfx::NoCreate};
};

}  // namespace render
