#include "render/WaterPass.h"

#include "render/AtmospherePass.h"
#include "render/GrassRenderer.h"
#include "scene/Water.h"

#include <cmath>

namespace render {

bool WaterPass::create(bool floatNormals, std::string& error) {
  std::vector<std::string> defines = GrassRenderer::lookDefines();
  if (!floatNormals) defines.push_back("NORMAL_8BIT");
  defines.push_back("WAVE_COUNT " + std::to_string(scene::kWaveCount));
  program_ = gfx::Program("water.vert", "water.frag", defines);
  if (!program_) {
    error = program_.error();
    return false;
  }
  return true;
}

void WaterPass::release() { program_ = gfx::Program(gfx::NoCreate); }

bool WaterPass::visible(const scene::Settings& s, const scene::Terrain& terrain) {
  return s.water && !s.reference && s.waterLevel > terrain.minHeight();
}

void WaterPass::listPrograms(const scene::Settings& s, gfx::ProgramList& out) const {
  if (s.water && !s.reference) out.push_back(&program_);
}

void WaterPass::render(FrameContext& ctx, const ClipmapTerrain& clipmap) const {
  if (!visible(ctx.settings, ctx.terrain)) return;
  const gfx::Program& p = program_;
  p.use();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  p.set("uInvViewProj", glm::inverse(ctx.viewProj));
  p.set("uViewProj", ctx.viewProj);
  p.set("uCameraPos", ctx.camera.position());
  p.set("uWaterLevel", static_cast<float>(ctx.settings.waterLevel - ctx.origin.y));
  // A pixel's angle, and the plane's extent: the far plane's distance (a perspective projection's
  // P[3][2] / (P[2][2] + 1)), nearly.
  const glm::mat4& P = ctx.projection;
  p.set("uPixelAngle", 2.0f / (P[1][1] * static_cast<float>(ctx.height)));
  p.set("uInvSize", glm::vec2(1.0f / static_cast<float>(ctx.width), 1.0f / static_cast<float>(ctx.height)));
  p.set("uExtent", 0.98f * P[3][2] / (P[2][2] + 1.0f));
  const auto waves = scene::waterWaves(scene::windHeading(ctx.settings), ctx.settings.windSpeed, ctx.time, ctx.origin);
  glm::vec4 packed[scene::kWaveCount];
  for (int i = 0; i < scene::kWaveCount; ++i) packed[i] = glm::vec4(waves[i].k, waves[i].slope, waves[i].phase);
  glUniform4fv(p.uniform("uWaves"), scene::kWaveCount, &packed[0].x);
  p.set("uRain", ctx.settings.rain);
  p.set("uWindSpeed", ctx.settings.windSpeed);
  AtmospherePass::setGustUniforms(p, ctx.settings, ctx.time, ctx.origin);
  clipmap.bind(p, 4, ctx.clipmap, ctx.origin);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  ctx.counters.add(1, 4);
}

}  // namespace render
