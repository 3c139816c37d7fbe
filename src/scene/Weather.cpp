#include "scene/Weather.h"

#include <algorithm>
#include <cmath>

namespace scene {

namespace {
float smooth(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}
}  // namespace

float overcastOf(float rain) { return smooth(0.0f, 0.5f, std::clamp(rain, 0.0f, 1.0f)); }

float cloudCoverOf(const Settings& s) {
  const float cover = std::clamp(s.cloudCover, 0.0f, 1.0f);
  return cover + (1.0f - cover) * overcastOf(s.rain);
}

Overcast overcastFor(const Settings& s, const SkyLight& sky) {
  Overcast o;
  o.amount = overcastOf(s.rain);
  o.cover = cloudCoverOf(s);
  const float rain = std::clamp(s.rain, 0.0f, 1.0f);
  o.block = 0.8f + 0.17f * o.amount;
  // A rain deck passes a fifth to a half of the light above it, but the eye adapts to an overcast
  // within minutes. The meter (Sky.cpp) reads the light on a level surface; under a clear sky most
  // of what the picture shows is lit by the sun directly, under the overcast only by the sky, which
  // the blades shade from each other (their occlusion): an eye, or a camera's averaging meter, opens
  // up by about twice as much as that reading says. A downpour keeps a fifth less than a drizzle.
  const float seen = kOvercastAdapt * (1.0f - 0.2f * rain);
  // On a level surface the overcast sky (sky.glsl: L = Lz (1 + sin h) / 2) gives E = 5/6 pi Lz:
  // Lz from the light the deck lets through.
  const float level = sky.exposure * sky.illuminance * seen;
  o.zenith = glm::vec3(0.93f, 0.97f, 1.0f) * (level * 6.0f / (5.0f * 3.14159265f));
  return o;
}

int rainDrops(float rain) {
  const float r = std::clamp(rain, 0.0f, 1.0f);
  return static_cast<int>(std::lround(r * kMaxRainDrops));
}

glm::vec3 rainVelocity(const Settings& s) {
  const glm::dvec2 heading = windHeading(s);
  const float wind = std::max(s.windSpeed, 0.0f);
  return glm::vec3(static_cast<float>(heading.x) * wind, -kRainFallSpeed, static_cast<float>(heading.y) * wind);
}

float wetnessFor(float rain) { return std::clamp(rain / 0.3f, 0.0f, 1.0f); }

float wetnessAfter(float wet, float rain, double seconds) {
  if (!(seconds > 0.0)) return std::clamp(wet, 0.0f, 1.0f);  // a clock held still changes nothing
  const float target = wetnessFor(rain);
  const double t = seconds;
  const float tau = target > wet ? kWettingSeconds : kDryingSeconds;
  const float keep = static_cast<float>(std::exp(-t / tau));
  return std::clamp(target + (wet - target) * keep, 0.0f, 1.0f);
}

HeightFog heightFog(const Settings& s, const Terrain& terrain, const glm::dvec3& eye) {
  const float fog = std::clamp(s.fog, 0.0f, 1.0f);
  HeightFog f;
  f.mist = kFogDensity * fog;
  // Rain thickens the haze.
  f.haze = kFogHaze * fog + kRainHaze * std::clamp(s.rain, 0.0f, 1.0f);
  f.base = terrain.land() ? terrain.rangeAround(eye.x, eye.z, 1500.0).x + 1.0f : kFogBase;
  return f;
}

}  // namespace scene
