#include "render/RainPass.h"

#include "scene/Weather.h"

#include <cmath>

namespace render {

bool RainPass::create(std::string& error) {
  program_ = gfx::Program("rain.vert", "rain.frag");
  if (!program_) {
    error = program_.error();
    return false;
  }
  return true;
}

void RainPass::release() {
  program_ = gfx::Program(gfx::NoCreate);
  drawn_ = 0;
}

void RainPass::listPrograms(const scene::Settings& s, gfx::ProgramList& out) const {
  if (scene::rainDrops(s.rain) > 0) out.push_back(&program_);
}

void RainPass::render(FrameContext& ctx, const GBuffer& gbuffer, const AtmospherePass& atmosphere,
                      const gfx::Framebuffer& target, int width, int height) {
  drawn_ = scene::rainDrops(ctx.settings.rain);
  if (drawn_ == 0) return;
  if (ctx.settings.legacyPasses) gbuffer.copyDepthTo(target);  // the lighting pass did not
  target.bind();
  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied (rain.frag)

  const glm::vec3 velocity = scene::rainVelocity(ctx.settings);
  // Where the box's drops stand: their fall since the clock's start less the camera's place in the
  // world, wrapped to the box (in double: the clock runs for hours, the camera walks for kilometres).
  const double box = scene::kRainBox;
  const glm::dvec3 eye = ctx.origin + glm::dvec3(ctx.camera.position());
  glm::vec3 shift;
  for (int i = 0; i < 3; ++i) {
    const double v = static_cast<double>(velocity[i]) * static_cast<double>(ctx.time) - eye[i];
    shift[i] = static_cast<float>(v - box * std::floor(v / box));
  }
  program_.use();
  atmosphere.setSkyUniforms(program_, ctx);
  program_.set("uViewProj", ctx.viewProj);
  program_.set("uCameraPos", ctx.camera.position());
  program_.set("uBoxShift", shift);
  program_.set("uBox", scene::kRainBox);
  program_.set("uVelocity", velocity);
  program_.set("uStreak", scene::kRainStreak);
  program_.set("uViewport", glm::vec2(static_cast<float>(width), static_cast<float>(height)));
  // The angle a pixel takes of the view, vertically: a drop's width in pixels from its distance.
  program_.set("uPixelAngle", 2.0f * std::tan(0.5f * glm::radians(ctx.camera.fovY)) / static_cast<float>(height));
  glDrawArrays(GL_TRIANGLES, 0, drawn_ * 6);
  ctx.counters.add(0, static_cast<std::uint64_t>(drawn_) * 6);

  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
}

}  // namespace render
