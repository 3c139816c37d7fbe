#include "render/LightingPass.h"

#include "scene/Sky.h"
#include "scene/Weather.h"

#include <algorithm>

namespace render {

bool LightingPass::create(bool floatNormals, std::string& error) {
  release();
  // Both triangles lie on the far plane (fullscreen.vert), where the depth test sorts them; the
  // atmosphere's ambient texel comes through the vertex shader.
  std::vector<std::string> base{"AT_FAR_PLANE", "SKY_AMBIENT_VARYING"};
  // Without float targets the atmosphere's LUTs hold encoded values (AtmospherePass.h).
  if (!floatNormals) base.push_back("ATMOSPHERE_8BIT");
  std::vector<std::string> lit = base;
  if (!floatNormals) lit.push_back("NORMAL_8BIT");
  const auto with = [](std::vector<std::string> d, int variant, const char* extra) {
    if (variant & kClouds) d.push_back("SKY_CLOUDS");
    if (variant & kStars) d.push_back("SKY_STARS");
    if (variant & kFog) d.push_back("FOG");
    if (extra) d.push_back(extra);
    return d;
  };
  for (int v = 0; v < kSkyVariants; ++v) {
    skySun_.emplace_back("fullscreen.vert", "sky.frag", with(base, v, nullptr));
    skyPoint_.emplace_back("fullscreen.vert", "sky.frag", with(base, v, "POINT_LIGHT"));
    sunLegacy_.emplace_back("fullscreen.vert", "lighting.frag", with(lit, v, "LEGACY_PASSES"));
    // (The point light's and the sun's lit programs take no stars: their variants with kStars are
    // never drawn, and never compiled, programs being built when first drawn or listed.)
    point_.emplace_back("fullscreen.vert", "lighting.frag", with(lit, v & ~kStars, "POINT_LIGHT"));
  }
  // The sun's lit programs, indexed by kClouds, kFog and kOneCascade (in kStars' place): with or
  // without the clouds and the fog, for one shadow map or for cascades.
  for (int v = 0; v < kLitVariants; ++v)
    sun_.emplace_back("fullscreen.vert", "lighting.frag", with(lit, v & (kClouds | kFog), (v & kOneCascade) ? "ONE_CASCADE" : nullptr));
  for (const auto* list : {&sun_, &sunLegacy_, &point_, &skySun_, &skyPoint_})
    for (const gfx::Program& p : *list)
      if (!p) {
        error = p.error();
        return false;
      }
  return true;
}

void LightingPass::release() {
  for (auto* list : {&sun_, &sunLegacy_, &point_, &skySun_, &skyPoint_}) list->clear();
}

int LightingPass::skyVariant(const scene::Settings& s) {
  int v = scene::cloudCoverOf(s) > 0.0f ? kClouds : 0;
  if (AtmospherePass::starsShow(s, scene::skyLight(s))) v |= kStars;
  if (s.fog > 0.0f || s.rain > 0.0f) v |= kFog;  // rain thickens the haze (scene::kRainHaze)
  return v;
}

const gfx::Program& LightingPass::program(const scene::Settings& s) const {
  const int v = skyVariant(s);
  if (s.lightType == scene::LightType::Point) return point_[v & ~kStars];
  if (s.legacyPasses) return sunLegacy_[v];
  return sun_[(v & (kClouds | kFog)) | (ShadowPass::cascadeCount(s) == 1 ? kOneCascade : 0)];
}

const gfx::Program& LightingPass::skyProgram(const scene::Settings& s) const {
  const int v = skyVariant(s);
  return s.lightType == scene::LightType::Point ? skyPoint_[v] : skySun_[v];
}

void LightingPass::listPrograms(const scene::Settings& s, gfx::ProgramList& out) const {
  out.push_back(&program(s));
  if (!s.legacyPasses) out.push_back(&skyProgram(s));
}

void LightingPass::render(FrameContext& ctx, const GBuffer& gbuffer, const ShadowMap& shadow,
                          const AtmospherePass& atmosphere, const gfx::Framebuffer& target, int width, int height) {
  const bool legacy = ctx.settings.legacyPasses;
  if (!legacy) gbuffer.copyDepthTo(target);
  target.bind();
  glViewport(0, 0, width, height);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  if (legacy) {
    glDisable(GL_DEPTH_TEST);
  } else {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);  // the far plane is behind every drawn pixel: geometry only
  }

  const bool point = ctx.light.type == scene::LightType::Point;
  const gfx::Program& p = program(ctx.settings);
  p.use();
  gbuffer.bindTextures(0);
  p.set("uAlbedo", 0);
  p.set("uNormal", 1);
  p.set("uMaterial", 2);
  p.set("uDepth", 3);
  shadow.sampled().bind(4);
  p.set(point ? "uShadowCube" : "uShadowMap", 4);

  p.set("uInvViewProj", glm::inverse(ctx.viewProj));
  p.set("uCameraPos", ctx.camera.position());
  p.set("uLightColor", ctx.light.radiance);
  atmosphere.setSkyUniforms(p, ctx);
  p.set("uAmbient", ctx.settings.ambientOcclusion);
  p.set("uShadows", ctx.settings.shadows ? 1 : 0);
  p.set("uWet", ctx.wetness);
  if (point) {
    p.set("uLightPos", ctx.light.position);
    p.set("uLightFar", ctx.light.range);
  } else {
    const int cascades = std::clamp(shadow.layers, 1, scene::kMaxCascades);
    p.setArray("uLightViewProj", shadow.viewProj, cascades);
    p.set("uCascadeCount", cascades);
    glm::vec4 end(1e30f), band(1.0f);
    for (int c = 0; c < cascades; ++c) {
      end[c] = std::min(shadow.splits[c + 1], 1e6f);
      if (c + 1 < cascades) band[c] = scene::cascadeBlendBand(shadow.splits[c], shadow.splits[c + 1]);
    }
    p.set("uCascadeEnd", end);
    p.set("uCascadeBand", band);
    p.set("uCameraForward", ctx.camera.forward());
    p.set("uShadowDebug", ctx.settings.shadowDebug ? 1 : 0);
    p.set("uLightDir", ctx.light.direction);
    p.set("uShadowTexel", glm::vec2(1.0f / static_cast<float>(std::max(shadow.resolution, 1))));
    p.set("uShadowCover", std::min(shadow.coverDistance, 1e6f));
    // Contact shadows find blades in the depth buffer: with none drawn there is nothing to find.
    p.set("uContactShadows", ctx.settings.contactShadows && (legacy || ctx.bladesDrawn > 0) ? 1 : 0);
    p.set("uViewProj", ctx.viewProj);
    p.set("uNearFar", glm::vec2(ctx.camera.nearPlane, ctx.camera.farPlane));
  }
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ctx.counters.add(0, 3);
  if (!legacy) drawSky(ctx, atmosphere);
  glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
}

void LightingPass::drawSky(FrameContext& ctx, const AtmospherePass& atmosphere) const {
  glDepthFunc(GL_LEQUAL);  // only where the depth is still the clear value 1.0
  const gfx::Program& p = skyProgram(ctx.settings);
  p.use();
  p.set("uInvViewProj", glm::inverse(ctx.viewProj));
  p.set("uCameraPos", ctx.camera.position());
  atmosphere.setSkyUniforms(p, ctx);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ctx.counters.add(0, 3);
}

}  // namespace render
