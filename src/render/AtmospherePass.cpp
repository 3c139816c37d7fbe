#include "render/AtmospherePass.h"

#include "scene/Sky.h"
#include "scene/Weather.h"
#include "scene/WeatherNoise.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace render {

namespace {
constexpr int kTransmittanceW = 256, kTransmittanceH = 64;
constexpr int kMultiScatterSize = 32;
constexpr int kSkyViewW = 192, kSkyViewH = 108;
// The stars' radiance (relative to the sun above the air): they show once the exposure of dusk
// lifts them over the sky's own light.
constexpr float kStarRadiance = 1.2e-5f;
// A star's radiance, exposed; below kStarsShow even the brightest (12.3 times it) is hidden
// (sky.glsl's stars()).
float starGlow(const scene::Settings& s, const scene::SkyLight& sky) { return kStarRadiance * s.lightIntensity * sky.exposure; }
constexpr float kStarsShow = 2e-4f;
}  // namespace

bool AtmospherePass::starsShow(const scene::Settings& s, const scene::SkyLight& sky) { return starGlow(s, sky) >= kStarsShow; }

bool AtmospherePass::create(bool floatTargets, std::string& error) {
  float_ = floatTargets;
  std::vector<std::string> defines;
  if (!float_) defines.push_back("ATMOSPHERE_8BIT");
  transmittance_ = gfx::Program("fullscreen.vert", "atmosphere_transmittance.frag", defines);
  multiScatter_ = gfx::Program("fullscreen.vert", "atmosphere_multiscatter.frag", defines);
  skyView_ = gfx::Program("fullscreen.vert", "atmosphere_skyview.frag", defines);
  ambient_ = gfx::Program("fullscreen.vert", "atmosphere_ambient.frag", defines);
  for (const gfx::Program* p : {&transmittance_, &multiScatter_, &skyView_, &ambient_})
    if (!*p) {
      error = p->error();
      return false;
    }

  gfx::TextureDesc d;
  d.internalFormat = float_ ? GL_RGBA16F : GL_RGBA8;
  d.type = float_ ? GL_HALF_FLOAT : GL_UNSIGNED_BYTE;
  auto make = [&](gfx::Texture& tex, gfx::Framebuffer& target, int w, int h, const char* name) {
    d.width = w;
    d.height = h;
    tex = gfx::Texture(d, name);
    target = gfx::Framebuffer(name);
    target.bind();
    target.attachColor(0, tex);
    target.setDrawBuffers(1);
    const bool ok = target.check();
    gfx::Framebuffer::bindDefault();
    if (!ok) error = target.error();
    return ok;
  };
  if (!make(transmittanceLut_, transmittanceTarget_, kTransmittanceW, kTransmittanceH, "transmittance LUT") ||
      !make(multiScatterLut_, multiScatterTarget_, kMultiScatterSize, kMultiScatterSize, "multiple scattering LUT") ||
      !make(skyViewLut_, skyViewTarget_, kSkyViewW, kSkyViewH, "sky-view LUT") ||
      !make(ambientLut_, ambientTarget_, 1, 1, "sky ambient"))
    return false;

  // The weather's noise tiles: repeat, filtered, mipmapped (far clouds and the far meadow read it
  // minified).
  const std::vector<std::uint8_t> noise = scene::weatherNoise(kWeatherSize);
  gfx::TextureDesc w;
  w.width = w.height = kWeatherSize;
  w.internalFormat = GL_RG8;
  w.format = GL_RG;
  w.wrap = GL_REPEAT;
  w.minFilter = GL_LINEAR_MIPMAP_LINEAR;
  w.mipmaps = true;
  weather_ = gfx::Texture(w, "weather noise", noise.data());
  // The sky's clouds, detail and all, in one read (scene::cloudMap).
  const std::vector<std::uint8_t> clouds = scene::cloudMap(noise, kWeatherSize, kCloudMapScale);
  w.width = w.height = kWeatherSize * kCloudMapScale;
  w.internalFormat = GL_R8;
  w.format = GL_RED;
  clouds_ = gfx::Texture(w, "cloud map", clouds.data());
  empty_ = gfx::VertexArray("atmosphere");
  airKey_ = glm::vec3(-1.0f);
  haveSky_ = false;
  return true;
}

void AtmospherePass::release() {
  for (gfx::Program* p : {&transmittance_, &multiScatter_, &skyView_, &ambient_}) *p = gfx::Program(gfx::NoCreate);
  for (gfx::Texture* t : {&transmittanceLut_, &multiScatterLut_, &skyViewLut_, &ambientLut_, &weather_, &clouds_})
    *t = gfx::Texture(gfx::NoCreate);
  for (gfx::Framebuffer* f : {&transmittanceTarget_, &multiScatterTarget_, &skyViewTarget_, &ambientTarget_})
    *f = gfx::Framebuffer(gfx::NoCreate);
  empty_ = gfx::VertexArray(gfx::NoCreate);
}

void AtmospherePass::listPrograms(const scene::Settings&, gfx::ProgramList& out) const {
  out.push_back(&transmittance_);
  out.push_back(&multiScatter_);
  out.push_back(&skyView_);
  out.push_back(&ambient_);
}

void AtmospherePass::setAirUniforms(const gfx::Program& p, const scene::Atmosphere& a) const {
  p.set("uRayleigh", a.rayleighScattering);
  p.set("uMie", glm::vec2(a.mieScattering, a.mieExtinction));
  p.set("uOzone", a.ozoneAbsorption);
  p.set("uHeights", glm::vec4(a.rayleighHeight, a.mieHeight, a.ozoneCentre, a.ozoneHalfWidth));
  p.set("uRadii", glm::vec2(a.groundRadius, a.topRadius));
  p.set("uMieG", a.mieG);
  p.set("uGroundAlbedo", a.groundAlbedo);
}

void AtmospherePass::draw(const gfx::Program& p, const gfx::Framebuffer& target, int width, int height) const {
  (void)p;
  target.bind();
  glViewport(0, 0, width, height);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void AtmospherePass::render(FrameContext& ctx) {
  const scene::Settings& s = ctx.settings;
  const scene::SkyLight& sky = ctx.light.sky;
  const scene::Atmosphere air = scene::atmosphereFor(s);
  const bool airChanged = air.rayleighScattering != airKey_;
  // The sky-view LUT depends on the sun and the moon (direction, exposed colour) and the air.
  const glm::vec4 key[3] = {glm::vec4(sky.sunDirection, sky.exposure), glm::vec4(sky.sunTop, 0.0f),
                            glm::vec4(sky.moonTop, 0.0f)};
  const bool skyChanged = airChanged || !haveSky_ || key[0] != skyKey_[0] || key[1] != skyKey_[1] || key[2] != skyKey_[2];

  if (airChanged || skyChanged) {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glDepthMask(GL_FALSE);
    empty_.bind();
    if (airChanged) {
      transmittance_.use();
      setAirUniforms(transmittance_, air);
      draw(transmittance_, transmittanceTarget_, kTransmittanceW, kTransmittanceH);
      multiScatter_.use();
      setAirUniforms(multiScatter_, air);
      transmittanceLut_.bind(0);
      multiScatter_.set("uTransmittance", 0);
      draw(multiScatter_, multiScatterTarget_, kMultiScatterSize, kMultiScatterSize);
      airKey_ = air.rayleighScattering;
      counts_.air += 1;
      ctx.counters.add(0, 6);
    }
    skyView_.use();
    setAirUniforms(skyView_, air);
    transmittanceLut_.bind(0);
    multiScatterLut_.bind(1);
    skyView_.set("uTransmittance", 0);
    skyView_.set("uMultiScatter", 1);
    skyView_.set("uSunDir", sky.sunDirection);
    skyView_.set("uSunTop", sky.sunTop * sky.exposure);
    skyView_.set("uMoonDir", sky.moonDirection);
    skyView_.set("uMoonTop", sky.moonTop * sky.exposure);
    skyView_.set("uNightGlow", glm::vec3(0.35f, 0.45f, 0.9f) * (scene::kAirglow * s.lightIntensity * sky.exposure));
    draw(skyView_, skyViewTarget_, kSkyViewW, kSkyViewH);
    ambient_.use();
    setAirUniforms(ambient_, air);
    skyViewLut_.bind(0);
    ambient_.set("uSkyView", 0);
    draw(ambient_, ambientTarget_, 1, 1);
    for (int i = 0; i < 3; ++i) skyKey_[i] = key[i];
    haveSky_ = true;
    counts_.sky += 1;
    ctx.counters.add(0, 6);
    gfx::VertexArray::unbind();
    gfx::Framebuffer::bindDefault();
    glDepthMask(GL_TRUE);
    ambientStale_ = true;
  }
  // The ambient texel read back for readAmbient(): only when asked for, once the sky has changed,
  // at most twice a second (a clock set back reads at once).
  if (ambientWanted_ && ambientStale_ &&
      (!haveAmbient_ || ctx.time - ambientReadAt_ >= 0.5f || ctx.time < ambientReadAt_)) {
    ambientTarget_.bind();
    glm::vec3 v(0.0f);
    if (float_) {
      float px[4] = {0, 0, 0, 0};
      glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
      v = glm::vec3(px[0], px[1], px[2]);
    } else {
      // RGBA8, encoded as atmosphere.glsl's encodeLut (sqrt(x / (1 + x))).
      std::uint8_t px[4] = {0, 0, 0, 0};
      glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
      for (int i = 0; i < 3; ++i) {
        const float q = (px[i] / 255.0f) * (px[i] / 255.0f);
        v[i] = q / std::max(1.0f - q, 1e-4f);
      }
    }
    gfx::Framebuffer::bindDefault();
    ambientRead_ = v;
    haveAmbient_ = true;
    ambientStale_ = false;
    ambientReadAt_ = ctx.time;
  }
  weather_.bind(kWeatherUnit);
  clouds_.bind(kCloudUnit);
  skyViewLut_.bind(kSkyViewUnit);
  ambientLut_.bind(kAmbientUnit);
}

void AtmospherePass::setSkyUniforms(const gfx::Program& p, const FrameContext& ctx) const {
  const scene::Settings& s = ctx.settings;
  const scene::SkyLight& sky = ctx.light.sky;
  const scene::Atmosphere air = scene::atmosphereFor(s);
  setAirUniforms(p, air);
  p.set("uSkyView", kSkyViewUnit);
  p.set("uSkyAmbient", kAmbientUnit);
  p.set("uWeather", kWeatherUnit);
  p.set("uClouds", kCloudUnit);
  p.set("uSunDir", sky.sunDirection);
  // With the sun straight up every azimuth sees the same sky: any will do.
  const glm::vec2 along(sky.sunDirection.x, sky.sunDirection.z);
  p.set("uSunAzimuth", glm::length(along) > 1e-6f ? glm::normalize(along) : glm::vec2(1.0f, 0.0f));
  p.set("uMoonDir", sky.moonDirection);
  // The discs: far brighter than anything else in the sky, as they are.
  p.set("uSunDisc", sky.sunGround * (sky.exposure * 40.0f));
  p.set("uMoonDisc", sky.moonGround * (sky.exposure * 900.0f));
  p.set("uStarGlow", starGlow(s, sky));
  // Twilight: the sky near a sun less than 18 degrees down is brighter than the air's own light
  // says (the eye's contrast, not the picture's exposure): about 5 magnitudes between the end of
  // civil twilight (-6 degrees) and the start of night (-18), as a twilight sky brightens. The same
  // for the whole sky, so worked out here rather than per star pixel (sky.glsl's stars()).
  const float depression = -glm::degrees(std::asin(std::clamp(sky.sunDirection.y, -1.0f, 1.0f)));
  p.set("uStarTwilight", std::pow(10.0f, -2.0f * std::clamp((18.0f - depression) / 12.0f, 0.0f, 1.0f)));
  // The stars turn about the celestial pole (north, at the latitude's height) 15 degrees an hour.
  const float phi = glm::radians(s.latitude);
  const glm::vec3 pole(0.0f, std::sin(phi), std::cos(phi));
  p.set("uStarTurn", glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(15.0f * s.timeOfDay), pole)));
  const scene::Overcast overcast = scene::overcastFor(s, sky);
  p.set("uCloudCover", overcast.cover);
  p.set("uCloudBlock", overcast.block);
  p.set("uOvercast", glm::vec4(overcast.zenith, overcast.amount));
  // The twilight sky's light the LUT's level light lacks (scene::SkyLight::twilightFill), as an
  // ambient (E / pi) of the twilight's deep blue (unit luminance times the fill).
  p.set("uAmbientFill", glm::vec3(0.80f, 1.01f, 1.45f) * (sky.twilightFill * sky.exposure / 3.14159265f));
  p.set("uCloudOffset", scene::mapOffset(ctx.origin, s, ctx.time, scene::kCloudMetres, scene::kCloudDrift));
  p.set("uCloudLight", (sky.sunClouds + sky.moonClouds) * sky.exposure);
  p.set("uCloudHeight", scene::cloudHeight(ctx.terrain) - static_cast<float>(ctx.origin.y));
  // The air between the camera and the ground (lighting.frag's airTransmittance): how much hazier
  // than the clear air it is at its base, where the last of the terrain fades into it, and how
  // fast it thins with height. Over the hills: thick low summer haze, gone by 3.7 km where they
  // end. Over a land: the haze of a clear day in the mountains (some 80 km to see across),
  // thinning with height above the land's low ground round the camera, so summits stand clearer
  // than the valley's floor.
  const double horizon = ctx.clipmap.horizon();
  const glm::vec3 eyeWorld = ctx.camera.position() + glm::vec3(ctx.origin);
  if (!ctx.terrain.land()) {
    p.set("uAir", glm::vec4(8.0f, 2900.0f, 3700.0f, 0.0f));
  } else {
    p.set("uAir", glm::vec4(2.0f, static_cast<float>(horizon * 0.8), static_cast<float>(horizon * 0.97), 1500.0f));
  }
  const float airBase = ctx.terrain.land() ? ctx.terrain.rangeAround(eyeWorld.x, eyeWorld.z, 4000.0).x : 0.0f;
  p.set("uAirBase", airBase - static_cast<float>(ctx.origin.y));
  // The height fog (fog.glsl): the mist's and the haze's densities at the base, and the base;
  // under the rain's overcast the light's glow through the fog goes.
  const scene::HeightFog fog = scene::heightFog(s, ctx.terrain, glm::dvec3(eyeWorld));
  p.set("uFog", glm::vec3(fog.mist, fog.haze, fog.base - static_cast<float>(ctx.origin.y)));
  p.set("uFogLight", ctx.light.radiance * (1.0f - overcast.block * overcast.amount));
  p.set("uFogLightDir", ctx.light.direction);
}

void AtmospherePass::setGustUniforms(const gfx::Program& p, const scene::Settings& s, float time,
                                     const glm::dvec3& origin) {
  p.set("uWeather", kWeatherUnit);
  p.set("uGustiness", s.gustiness);
  p.set("uGustOffset", scene::mapOffset(origin, s, time, scene::kGustMetres, 1.0));
}

}  // namespace render
