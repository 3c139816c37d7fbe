#include "scene/Sky.h"

#include "scene/Light.h"

#include <algorithm>
#include <cmath>

namespace scene {

namespace {

constexpr float kPi = 3.14159265358979f;

float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// Distance along a ray from radius r (km from the planet's centre) with cosine mu to the zenith to
// the sphere of radius R, or -1 where it misses.
float toSphere(float r, float mu, float R) {
  const float disc = r * r * (mu * mu - 1.0f) + R * R;
  if (disc < 0.0f) return -1.0f;
  const float s = std::sqrt(disc);
  const float near = -r * mu - s, far = -r * mu + s;
  return near > 0.0f ? near : far;
}

bool hitsGround(const Atmosphere& a, float r, float mu) {
  return mu < 0.0f && r * r * (mu * mu - 1.0f) + a.groundRadius * a.groundRadius >= 0.0f;
}


// Extinction per km at altitude h (km).
glm::vec3 extinctionAt(const Atmosphere& a, float h) {
  const float rayleigh = std::exp(-h / a.rayleighHeight);
  const float mie = std::exp(-h / a.mieHeight);
  const float ozone = std::max(0.0f, 1.0f - std::abs(h - a.ozoneCentre) / a.ozoneHalfWidth);
  return a.rayleighScattering * rayleigh + glm::vec3(a.mieExtinction * mie) + a.ozoneAbsorption * ozone;
}

float rayleighPhase(float c) { return 3.0f / (16.0f * kPi) * (1.0f + c * c); }
float miePhase(float c, float g) {
  const float g2 = g * g;
  const float k = 3.0f / (8.0f * kPi) * (1.0f - g2) / (2.0f + g2);
  return k * (1.0f + c * c) / std::pow(std::max(1.0f + g2 - 2.0f * g * c, 1e-4f), 1.5f);
}

// The air's own light (single scattering, 10 steps) seen from the ground in direction `dir` for a
// unit sun in `sun`.
glm::vec3 skyRadianceOf(const Atmosphere& a, const glm::vec3& dir, const glm::vec3& sun) {
  constexpr int kSteps = 10;
  const float r0 = a.groundRadius + 0.05f;
  const float len = std::min(toSphere(r0, dir.y, a.topRadius), 300.0f);
  const float ds = len / kSteps;
  const float c = glm::dot(dir, sun);
  glm::vec3 depth(0.0f), radiance(0.0f);
  for (int i = 0; i < kSteps; ++i) {
    const float t = (static_cast<float>(i) + 0.5f) * ds;
    const glm::vec3 p = glm::vec3(0.0f, r0, 0.0f) + dir * t;
    const float r = glm::length(p);
    const float h = r - a.groundRadius;
    const glm::vec3 ext = extinctionAt(a, h);
    depth += ext * (0.5f * ds);
    const glm::vec3 up = p / r;
    const glm::vec3 toSun = transmittanceAlong(a, r, glm::dot(up, sun));
    const glm::vec3 scatter = a.rayleighScattering * std::exp(-h / a.rayleighHeight) * rayleighPhase(c) +
                              glm::vec3(a.mieScattering * std::exp(-h / a.mieHeight) * miePhase(c, a.mieG));
    radiance += glm::exp(-depth) * toSun * scatter * ds;
    depth += ext * (0.5f * ds);
  }
  return radiance;
}

// The share multiple scattering adds to single scattering at this sun (about 30 %, more in
// twilight; Hillaire's multiple-scattering LUT gives it per pixel on the GPU).
float multipleScattering(const glm::vec3& sun) { return 1.3f + 0.5f * glm::smoothstep(0.1f, -0.1f, sun.y); }

// The sky's light on a level surface at the ground for a unit sun in `sun`: single scattering over
// the upper hemisphere (6 x 8 directions), raised by multiple scattering's share.
float skyIlluminanceOf(const Atmosphere& a, const glm::vec3& sun) {
  float sum = 0.0f;
  constexpr int kEl = 6, kAz = 8;
  for (int e = 0; e < kEl; ++e) {
    const float cosEl = (static_cast<float>(e) + 0.5f) / kEl;  // uniform in cos: cosine-weighted below
    const float sinEl = std::sqrt(1.0f - cosEl * cosEl);
    for (int z = 0; z < kAz; ++z) {
      const float az = (static_cast<float>(z) + 0.5f) / kAz * 2.0f * kPi;
      const glm::vec3 dir(sinEl * std::cos(az), cosEl, sinEl * std::sin(az));
      // Uniform in cos(elevation from zenith) = cosine-weighted with pdf cos/pi: E = pi * mean(L).
      sum += luminance(skyRadianceOf(a, dir, sun)) * cosEl;
    }
  }
  const float single = 2.0f * kPi * sum / (kEl * kAz);
  return single * multipleScattering(sun);
}

}  // namespace

Atmosphere atmosphereFor(const Settings& s) {
  Atmosphere a;
  // Colours are picked in sRGB: the tint is the ratio of the linear colours, kept in a sane range
  // so a black or pure colour still gives a sky.
  const glm::vec3 want = glm::pow(glm::max(toVec3(s.skyColor), glm::vec3(0.02f)), glm::vec3(2.2f));
  const glm::vec3 base = glm::pow(kDefaultSkyColor, glm::vec3(2.2f));
  a.rayleighScattering *= glm::clamp(want / base, glm::vec3(0.02f), glm::vec3(8.0f));
  return a;
}

glm::vec3 sunDirection(float hours, float latitudeDegrees, float declination) {
  // Hour angle H (15 degrees an hour from solar noon), declination delta, latitude phi:
  // east = -cos delta sin H, north = cos phi sin delta - sin phi cos delta cos H,
  // up = sin phi sin delta + cos phi cos delta cos H (at delta 0 exactly the equinox's path).
  const float H = glm::radians(15.0f * (hours - 12.0f));
  const float phi = glm::radians(latitudeDegrees), delta = glm::radians(declination);
  const float cd = std::cos(delta), sd = std::sin(delta);
  const float east = -cd * std::sin(H);
  const float north = std::cos(phi) * sd - std::sin(phi) * cd * std::cos(H);
  const float up = std::sin(phi) * sd + std::cos(phi) * cd * std::cos(H);
  return glm::normalize(glm::vec3(-east, up, north));
}

glm::vec3 moonDirection(float hours, float latitudeDegrees, float declination) {
  return sunDirection(hours + 12.0f, latitudeDegrees, -declination);
}

float solarDeclination(float dayOfYear) {
  return 23.44f * std::sin(2.0f * kPi * (dayOfYear - 80.0f) / 365.0f);
}

Daylight daylight(float latitudeDegrees, float declination) {
  // The hour angle at which the sun's centre meets the horizon: cos H0 = -tan phi tan delta.
  const double c = -std::tan(glm::radians(static_cast<double>(latitudeDegrees))) *
                   std::tan(glm::radians(static_cast<double>(declination)));
  Daylight d;
  if (c <= -1.0) {
    d.polarDay = true;
    d.sunrise = 0.0f;
    d.sunset = 24.0f;
  } else if (c >= 1.0) {
    d.polarNight = true;
    d.sunrise = d.sunset = 12.0f;
  } else {
    const float h0 = static_cast<float>(glm::degrees(std::acos(c)) / 15.0);
    d.sunrise = 12.0f - h0;
    d.sunset = 12.0f + h0;
  }
  return d;
}

Season seasonOf(float dayOfYear, float latitudeDegrees) {
  // The northern year's calendar; south of the equator the same half a year later.
  float d = dayOfYear;
  if (latitudeDegrees < 0.0f) d = std::fmod(d + 182.0f, 365.0f);
  // A ramp up over [a, b] and down over [c, e] (days), wrapping over the new year where e < a.
  const auto hump = [d](float a, float b, float c, float e) {
    float x = d;
    if (e < a) {  // over the new year: count on into the next one
      if (x < a) x += 365.0f;
      if (c < a) c += 365.0f;
      e += 365.0f;
    }
    return glm::smoothstep(a, b, x) * (1.0f - glm::smoothstep(c, e, x));
  };
  Season s;
  s.straw = hump(185.0f, 225.0f, 255.0f, 285.0f);                   // July to September
  s.autumn = hump(255.0f, 290.0f, 320.0f, 345.0f);                  // October, November
  s.winter = hump(320.0f, 345.0f, 45.0f, 78.0f);                    // December to March
  s.bloom = 1.0f - hump(205.0f, 240.0f, 45.0f, 78.0f);              // gone to seed from August to March
  s.flush = hump(120.0f, 150.0f, 180.0f, 205.0f);                   // May to mid-July
  return s;
}

glm::vec2 pitchYawOf(const glm::vec3& dir) {
  const glm::vec3 d = glm::normalize(dir);
  const float pitch = glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f)));
  const float yaw = std::abs(d.x) + std::abs(d.z) < 1e-6f ? 0.0f : glm::degrees(std::atan2(d.x, -d.z));
  return {pitch, yaw};
}

void placeSunOnPath(Settings& s) {
  const glm::vec2 py = pitchYawOf(sunDirection(s.timeOfDay, s.latitude, solarDeclination(static_cast<float>(s.dayOfYear))));
  s.lightPitch = py.x;
  s.lightYaw = py.y;
}

float advanceClock(float hours, float daySpeed, float seconds) {
  const double h = static_cast<double>(hours) + static_cast<double>(daySpeed) * seconds / 60.0;
  const double wrapped = std::fmod(h, 24.0);
  return static_cast<float>(wrapped < 0.0 ? wrapped + 24.0 : wrapped);
}

glm::vec3 transmittanceToSpace(const Atmosphere& a, float altitude, const glm::vec3& dir) {
  return transmittanceAlong(a, a.groundRadius + std::max(altitude, 0.0f), glm::normalize(dir).y);
}

glm::vec3 transmittanceAlong(const Atmosphere& a, float r, float mu) {
  if (hitsGround(a, r, mu)) return glm::vec3(0.0f);
  const float len = toSphere(r, mu, a.topRadius);
  if (len <= 0.0f) return glm::vec3(1.0f);
  constexpr int kSteps = 24;
  glm::vec3 depth(0.0f);
  for (int i = 0; i < kSteps; ++i) {
    // Steps crowd near the start, where the air is densest.
    const float t0 = len * std::pow(static_cast<float>(i) / kSteps, 2.0f);
    const float t1 = len * std::pow(static_cast<float>(i + 1) / kSteps, 2.0f);
    const float t = 0.5f * (t0 + t1);
    const float h = std::sqrt(r * r + t * t + 2.0f * r * mu * t) - a.groundRadius;
    depth += extinctionAt(a, h) * (t1 - t0);
  }
  return glm::exp(-depth);
}

glm::vec2 mapOffset(const glm::dvec3& origin, const Settings& s, double time, double period, double drift) {
  const glm::dvec2 wind = windHeading(s);
  const glm::dvec2 p = (glm::dvec2(origin.x, origin.z) - wind * (static_cast<double>(s.windSpeed) * drift * time)) / period;
  return glm::vec2(p - glm::floor(p));
}

SkyLight skyLight(const Settings& s) {
  // The same settings give the same light: the sky's illuminance (a few thousand samples) is only
  // worked out again when the sun, its colour or the air changed.
  static Settings last;
  static SkyLight cached;
  static bool have = false;
  if (have && last.lightPitch == s.lightPitch && last.lightYaw == s.lightYaw && last.lightColor == s.lightColor &&
      last.lightIntensity == s.lightIntensity && last.skyColor == s.skyColor && last.timeOfDay == s.timeOfDay &&
      last.latitude == s.latitude)
    return cached;

  const Atmosphere a = atmosphereFor(s);
  SkyLight l;
  l.sunDirection = directionFromAngles(s.lightYaw, s.lightPitch);
  l.moonDirection = -l.sunDirection;
  const float groundAltitude = 0.05f;
  // A camera's daylight white balance, fixed: the light above the air is scaled so that the sun
  // 45 degrees up reaches the ground white. Lower suns still redden, the sky stays blue.
  const glm::vec3 noonish = transmittanceToSpace(a, groundAltitude, directionFromAngles(0.0f, 45.0f));
  const glm::vec3 balance = glm::vec3(luminance(noonish)) / glm::max(noonish, glm::vec3(1e-3f));
  l.sunTop = glm::pow(toVec3(s.lightColor), glm::vec3(2.2f)) * s.lightIntensity * balance;
  l.sunGround = l.sunTop * transmittanceToSpace(a, groundAltitude, l.sunDirection);
  l.moonTop = kMoonColor * (kMoonIlluminance * s.lightIntensity) * balance;
  l.moonGround = l.moonTop * transmittanceToSpace(a, groundAltitude, l.moonDirection);
  const float cloudAltitude = kCloudHeight / 1000.0f;
  l.sunClouds = l.sunTop * transmittanceToSpace(a, cloudAltitude, l.sunDirection);
  l.moonClouds = l.moonTop * transmittanceToSpace(a, cloudAltitude, l.moonDirection);
  const float unit = std::max(s.lightIntensity, 1e-4f);
  l.skyIlluminance = skyIlluminanceOf(a, l.sunDirection) + kMoonIlluminance * skyIlluminanceOf(a, l.moonDirection);
  // The moon takes over as the shadow-casting light once the sun is well below the horizon, when
  // the sun's own light on the ground is gone.
  l.moonLights = l.sunDirection.y < -0.06f;
  const float sunOnGround = luminance(l.sunGround) / unit * std::max(l.sunDirection.y, 0.0f);
  const float moonOnGround = luminance(l.moonGround) / unit * std::max(l.moonDirection.y, 0.0f);
  l.illuminance = sunOnGround + moonOnGround + l.skyIlluminance + kAirglow;
  // The brightest of the sky a view takes in: the air just above the horizon below the sun (its
  // glow at sunset and in the afterglow), as radiance times pi, for the meter below.
  const glm::vec2 along(l.sunDirection.x, l.sunDirection.z);
  const glm::vec2 h = glm::length(along) > 1e-6f ? glm::normalize(along) : glm::vec2(1.0f, 0.0f);
  const glm::vec3 towardsSun = glm::normalize(glm::vec3(h.x, 0.035f, h.y));
  l.horizonGlow = kPi * luminance(skyRadianceOf(a, towardsSun, l.sunDirection)) * multipleScattering(l.sunDirection);
  // Exposure: the eye adapts, but not all the way: the picture's brightness follows the light
  // level to the power 0.15, so night stays darker than day and dusk reads as dusk. 1 at a sun
  // about 35 degrees up.
  // The meter takes in the sky as a view across the land does, not only the light on a level
  // surface: near sunset the glow above the horizon below the sun is many times brighter than the
  // ground's light, and metered on the ground alone it burns out to a pale yellow-white (the
  // sunset sky's orange lost in the tone map's shoulder). A quarter of the glow's pi * radiance is
  // a floor under the level illuminance: through the day it stays below it (at 10:00 0.08 against
  // 0.46) and changes nothing; with the sun under 10 degrees it takes over.
  // In twilight the meter also has a floor the air's single scattering above does not give: the
  // light of the twilight sky (multiply scattered; the GPU's multiple-scattering LUT draws it),
  // which falls about tenfold every 2.9 degrees of the sun's depression (about 400 lux at sunset,
  // 3 at the end of civil twilight, 0.01 at the end of nautical), from the level illuminance at
  // sunset (0.011 for this air). Without it the exposure leapt 136-fold between 18:30 and 19:00
  // and burnt the afterglow above the western hills out to white.
  constexpr float kReference = 0.62f, kGlowMeter = 0.25f, kSunsetIlluminance = 0.011f;
  const float depression = -glm::degrees(std::asin(std::clamp(l.sunDirection.y, -1.0f, 1.0f)));
  const float twilight = depression > 0.0f && depression < 18.0f ? kSunsetIlluminance * std::pow(10.0f, -depression / 2.9f) : 0.0f;
  l.exposure = std::pow(kReference / std::max({l.illuminance, kGlowMeter * l.horizonGlow, twilight}), 0.85f);
  // The same twilight light falls on the meadow: where the level illuminance above (single
  // scattering) is less than the twilight sky's, the rest comes as a fill of the sky's blue light
  // (AtmospherePass: added to the meadow's indirect light, not to the sky's clouds). Without it the meadow under the 19:00 sky
  // was exposed for the twilight's light but lit only by the single-scattered part: a black
  // silhouette, darker on the screen than the moonlit night an hour later.
  l.twilightFill = std::max(twilight - l.illuminance, 0.0f);
  last = s;
  cached = l;
  have = true;
  return l;
}

}  // namespace scene
