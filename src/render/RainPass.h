// The falling rain (the rain setting; scene/Weather.h): streaks of drops in a box of air that
// travels with the camera, drawn over the lit scene before anti-aliasing. Each drop is a hashed point
// of the box, moved by the rain's velocity (the fall and the wind) on the animation clock and
// wrapped into the box, so the drops stay put in the world as the camera walks and fall through it
// as the clock runs; held still, the clock holds them still. A drop is drawn as its path over
// scene::kRainStreak seconds (the eye's blur), as wide as a drop at its distance and at least a
// pixel, its coverage fading instead below that; depth-tested against the scene, so the grass in
// front hides it, and lit by the sky's ambient light. No vertex buffer: the drop and its corner
// come from gl_VertexID, six vertices a drop, one draw.
#pragma once

#include "gfx/Framebuffer.h"
#include "gfx/Program.h"
#include "render/AtmospherePass.h"
#include "render/FrameContext.h"
#include "render/GBuffer.h"

#include <string>

namespace render {

class RainPass {
 public:
  bool create(std::string& error);
  void release();
  void listPrograms(const scene::Settings& s, gfx::ProgramList& out) const;
  // Draws this frame's drops into `target` (the scene colour, holding a copy of the G-buffer's
  // depth unless legacyPasses, when it is copied here).
  void render(FrameContext& ctx, const GBuffer& gbuffer, const AtmospherePass& atmosphere, const gfx::Framebuffer& target,
              int width, int height);
  // Drops drawn in the last frame (0 without rain).
  int dropsDrawn() const { return drawn_; }

 private:
  gfx::Program program_{gfx::NoCreate};
  int drawn_ = 0;
};

}  // namespace render
