// The trampling trail on the GPU (scene/Trail.h): two RGBA16F textures, kTrailTexels square,
// ping-ponged (each frame reads one and writes the other, never the same texture), updated by one
// small full-screen pass before the shadow pass. The grass vertex shader reads the written one
// (GrassRenderer::setTrailUniforms) and bends the blades there away from the feet.
#pragma once

#include "gfx/Framebuffer.h"
#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "render/FrameContext.h"

#include <string>

namespace render {

class TrailPass {
 public:
  static constexpr int kMaxStamps = 8;  // tramplers stamped a frame (trail.frag)
  // Needs float colour rendering (EXT_color_buffer_float); without it trampling stays off.
  bool create(bool floatTargets, std::string& error);
  void release();
  // Updates the trail for this frame's camera (the window follows it), its stamps and its
  // animation-clock dt; forgets it when trampling is off.
  // Adds the programs a frame with these settings draws with (Renderer::prepare builds them ahead).
  void listPrograms(const scene::Settings& s, gfx::ProgramList& out) const {
    if (s.trampling && program_) out.push_back(&program_);
  }
  void render(FrameContext& ctx);
  // The trail this frame's grass reads, or nullptr when there is none.
  const gfx::Texture* current() const { return active_ ? &textures_[current_] : nullptr; }
  // The trail's corner relative to this frame's render origin.
  glm::vec2 origin() const { return renderOrigin_; }

 private:
  gfx::Program program_{gfx::NoCreate};
  gfx::Texture textures_[2] = {gfx::Texture(gfx::NoCreate), gfx::Texture(gfx::NoCreate)};
  gfx::Framebuffer targets_[2] = {gfx::Framebuffer(gfx::NoCreate), gfx::Framebuffer(gfx::NoCreate)};
  int current_ = 0;
  bool active_ = false;      // the current texture holds a trail
  glm::dvec2 origin_{0.0};   // of the current texture, world
  glm::vec2 renderOrigin_{0.0f};
};

}  // namespace render
