#include "render/PreviewPass.h"

#include "render/GBufferPass.h"
#include "scene/Weather.h"

#include <algorithm>
#include <cmath>

namespace render {

void PreviewPass::create() {
  sky_ = gfx::Program("fullscreen.vert", "preview_sky.frag");
  ground_ = gfx::Program("clipmap.vert", "preview_ground.frag", ClipmapTerrain::defines());
  empty_ = gfx::VertexArray("preview");
  width_ = height_ = 0;
  error_.clear();
}

void PreviewPass::release() {
  askedAny_ = false;
  sky_ = gfx::Program(gfx::NoCreate);
  ground_ = gfx::Program(gfx::NoCreate);
  empty_ = gfx::VertexArray(gfx::NoCreate);
  dropTarget();
}

void PreviewPass::dropTarget() {
  target_ = gfx::Framebuffer(gfx::NoCreate);
  color_ = gfx::Texture(gfx::NoCreate);
  depth_ = gfx::Texture(gfx::NoCreate);
  width_ = height_ = 0;
}

bool PreviewPass::prepare() const {
  sky_.request();
  ground_.request();
  return sky_.ready() && ground_.ready();
}

bool PreviewPass::canDrawToOutput() {
  const GLuint output = gfx::Framebuffer::output();
  if (askedAny_ && output == askedOutput_) return outputOk_;
  gfx::Framebuffer::bindDefault();
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);
  askedAny_ = true;
  askedOutput_ = output;
  outputOk_ = samples == 0;
  return outputOk_;
}

bool PreviewPass::resize(int w, int h) {
  if (w == width_ && h == height_ && target_.id() != 0) return true;
  gfx::TextureDesc c;
  c.width = w;
  c.height = h;
  color_ = gfx::Texture(c, "start colour");
  gfx::TextureDesc d = c;
  d.internalFormat = GL_DEPTH_COMPONENT16;
  d.format = GL_DEPTH_COMPONENT;
  d.type = GL_UNSIGNED_SHORT;
  d.minFilter = d.magFilter = GL_NEAREST;
  depth_ = gfx::Texture(d, "start depth");
  target_ = gfx::Framebuffer("start");
  target_.bind();
  target_.attachColor(0, color_);
  target_.attachDepth(depth_);
  target_.setDrawBuffers(1);
  if (!target_.check()) {
    error_ = target_.error();
    dropTarget();
    return false;
  }
  width_ = w;
  height_ = h;
  return true;
}

bool PreviewPass::render(const FrameContext& ctx, const ClipmapTerrain& clipmap, int outWidth, int outHeight) {
  const int w = std::max(1, (outWidth + 1) / 2), h = std::max(1, (outHeight + 1) / 2);
  if (!resize(w, h)) return false;
  const scene::Settings& s = ctx.settings;
  const scene::SkyLight& sky = ctx.light.sky;
  // The sky's light as grass::Meadow::lighting() estimates it before the GPU's is read back: the
  // clear sky's blue, greyer under the rain's overcast.
  const float overcast = scene::overcastOf(s.rain);
  const glm::vec3 tint = glm::mix(glm::vec3(0.78f, 0.92f, 1.3f), glm::vec3(1.0f), overcast);
  const glm::vec3 ambient = tint * ((sky.skyIlluminance + sky.twilightFill) * sky.exposure * s.lightIntensity / 3.14159265f);
  const glm::vec3 zenith = ambient * glm::mix(glm::vec3(0.45f, 1.25f, 3.1f), glm::vec3(1.2f), overcast);
  const glm::vec3 horizon = ambient * glm::mix(glm::vec3(2.9f, 3.1f, 3.3f), glm::vec3(1.0f), overcast);
  const bool up = ctx.light.direction.y > -0.02f;
  const glm::vec3 light = ctx.light.type == scene::LightType::Sun ? ctx.light.radiance : glm::vec3(0.0f);

  target_.bind();
  glViewport(0, 0, w, h);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearDepthf(1.0f);
  glClear(GL_DEPTH_BUFFER_BIT);

  // The sky over every pixel first, then the ground over it.
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  sky_.use();
  sky_.set("uInvViewProj", glm::inverse(ctx.viewProj));
  sky_.set("uEye", ctx.camera.position());
  sky_.set("uZenith", zenith);
  sky_.set("uHorizon", horizon);
  sky_.set("uGlow", up ? light * (1.0f - overcast) : glm::vec3(0.0f));
  sky_.set("uSunDir", ctx.light.direction);
  sky_.set("uSunDisc", up && !sky.moonLights ? sky.sunTop * sky.exposure * 400.0f * (1.0f - overcast) : glm::vec3(0.0f));
  empty_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  ground_.use();
  ground_.set("uViewProj", ctx.viewProj);
  ground_.set("uCameraPos", ctx.camera.position());
  ground_.set("uEye", ctx.camera.position());
  ground_.set("uSun", light);
  ground_.set("uSunDir", ctx.light.direction);
  ground_.set("uSky", ambient);
  ground_.set("uHorizon", horizon);
  const bool land = ctx.terrain.land() != nullptr;
  // The air as the atmosphere pass has it (AtmospherePass::setSkyUniforms: uAir): over the hills a
  // thick summer haze that hides their end at 3.7 km, over a land a clear day's.
  const double reach = ctx.clipmap.horizon();
  const glm::dvec3 eyeWorld = glm::dvec3(ctx.camera.position()) + ctx.origin;
  const scene::HeightFog fog = scene::heightFog(s, ctx.terrain, eyeWorld);
  const double h0 = eyeWorld.y - fog.base;
  const float fogRate = static_cast<float>(fog.mist * std::exp(std::clamp(-h0 / 3.0, -60.0, 10.0)) +
                                           fog.haze * std::exp(std::clamp(-h0 / 120.0, -60.0, 10.0)));
  ground_.set("uAir", glm::vec2(land ? 4.0e-5f : 0.8e-4f, fogRate));
  ground_.set("uFade", land ? glm::vec2(static_cast<float>(reach * 0.8), static_cast<float>(reach * 0.97)) : glm::vec2(2900.0f, 3700.0f));
  const float grassTint = GBufferPass::grassTint(s);
  ground_.set("uCover", grassTint > 0.0f ? std::clamp(s.groundCover, 0.0f, 1.0f) : 0.0f);
  ground_.set("uTint", grassTint);
  ground_.set("uRock", land ? 1.0f : 0.0f);
  ground_.set("uAmbient", s.ambientOcclusion);
  clipmap.bind(ground_, 4, ctx.clipmap, ctx.origin);
  DrawCounters counters;
  clipmap.draw(ground_, ctx.clipmap, ctx.origin, scene::Frustum(ctx.viewProj), counters);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);

  // Stretched over the output.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target_.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gfx::Framebuffer::output());
  glBlitFramebuffer(0, 0, w, h, 0, 0, outWidth, outHeight, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  gfx::Framebuffer::bindDefault();
  glBindVertexArray(0);
  return true;
}

}  // namespace render
