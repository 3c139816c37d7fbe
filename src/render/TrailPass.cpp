#include "render/TrailPass.h"

#include "scene/Trail.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace render {

bool TrailPass::create(bool floatTargets, std::string& error) {
  release();
  if (!floatTargets) {
    std::printf("[renderer] EXT_color_buffer_float missing: no trampling trail\n");
    return true;
  }
  program_ = gfx::Program("fullscreen.vert", "trail.frag");
  if (!program_) {
    error = program_.error();
    return false;
  }
  gfx::TextureDesc d;
  d.width = d.height = scene::kTrailTexels;
  d.internalFormat = GL_RGBA16F;
  d.format = GL_RGBA;
  d.type = GL_HALF_FLOAT;
  for (int i = 0; i < 2; ++i) {
    textures_[i] = gfx::Texture(d, "trampling trail " + std::to_string(i));
    targets_[i] = gfx::Framebuffer("trampling trail " + std::to_string(i));
    targets_[i].attachColor(0, textures_[i]);
    targets_[i].setDrawBuffers(1);
    if (!targets_[i].check()) {
      error = targets_[i].error();
      return false;
    }
  }
  gfx::Framebuffer::bindDefault();
  return true;
}

void TrailPass::release() {
  program_ = gfx::Program(gfx::NoCreate);
  for (int i = 0; i < 2; ++i) {
    targets_[i] = gfx::Framebuffer(gfx::NoCreate);
    textures_[i] = gfx::Texture(gfx::NoCreate);
  }
  active_ = false;
}

void TrailPass::render(FrameContext& ctx) {
  // With no blades nothing reads the trail.
  if (!ctx.settings.trampling || !program_ || ctx.layout.count == 0) {
    active_ = false;
    return;
  }
  // World positions in double (the trail stays put in the world when the render origin steps);
  // the shader gets them relative to this frame's origin.
  const glm::dvec3 eye = glm::dvec3(ctx.camera.position()) + ctx.origin;
  const glm::dvec2 origin = scene::trailOriginWorld(eye);
  const bool fresh = !active_;
  // The window moved by whole texels.
  const glm::dvec2 moved = glm::round((origin - origin_) / static_cast<double>(scene::kTrailTexel));
  const glm::ivec2 shift = glm::abs(moved.x) > 1e6 || glm::abs(moved.y) > 1e6 ? glm::ivec2(1 << 20) : glm::ivec2(moved);
  const glm::dvec2 o2(ctx.origin.x, ctx.origin.z);
  // The stamps in render space (small and exact near the camera).
  glm::vec2 from[kMaxStamps], to[kMaxStamps];
  float radius[kMaxStamps];
  const int stamps = static_cast<int>(std::min<std::size_t>(ctx.stamps.size(), kMaxStamps));
  for (int i = 0; i < stamps; ++i) {
    from[i] = glm::vec2(ctx.stamps[i].from - o2);
    to[i] = glm::vec2(ctx.stamps[i].to - o2);
    radius[i] = ctx.stamps[i].radius;
  }

  const int next = 1 - current_;
  targets_[next].bind();
  glViewport(0, 0, scene::kTrailTexels, scene::kTrailTexels);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  program_.use();
  textures_[current_].bind(0);
  program_.set("uPrevious", 0);
  // A fresh trail reads nothing: the shift puts every source texel outside the texture.
  const glm::ivec2 s = fresh ? glm::ivec2(scene::kTrailTexels * 2) : shift;
  glUniform2i(program_.uniform("uShift"), s.x, s.y);
  program_.set("uDecay", scene::trailDecay(ctx.dt));
  program_.set("uOrigin", glm::vec2(origin - o2));
  program_.set("uTexel", scene::kTrailTexel);
  program_.set("uStampCount", stamps);
  if (stamps > 0) {
    glUniform2fv(program_.uniform("uFootFrom"), stamps, &from[0].x);
    glUniform2fv(program_.uniform("uFootTo"), stamps, &to[0].x);
    glUniform1fv(program_.uniform("uRadius"), stamps, radius);
  }
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ctx.counters.add(0, 3);
  glDepthMask(GL_TRUE);
  gfx::Framebuffer::bindDefault();

  current_ = next;
  origin_ = origin;
  renderOrigin_ = glm::vec2(origin - o2);
  active_ = true;
}

}  // namespace render
