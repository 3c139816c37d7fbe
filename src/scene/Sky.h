// The sky and the day as scene data, no GL: where the sun and the moon stand at a time of day and a
// latitude, the atmosphere they shine through (Earth's air: Rayleigh, Mie and ozone, after Bruneton
// 2017 and Hillaire 2020), how much of their light reaches the ground, and the exposure that keeps
// every hour readable. The renderer's atmosphere pass (render/AtmospherePass.h) evaluates the same
// model per pixel; what the CPU needs of it (the lights' colours, the exposure) is computed here.
//
// Directions are in render space: +Y up, -Z south, +Z north, -X east, +X west (the start view looks
// south-south-west, towards the low morning sun of the default). lightYaw is an azimuth measured
// from south towards west.
#pragma once

#include "scene/Settings.h"
#include "scene/Terrain.h"

#include <glm/glm.hpp>

namespace scene {

// Earth's atmosphere, lengths in kilometres, coefficients per kilometre.
struct Atmosphere {
  float groundRadius = 6360.0f;
  float topRadius = 6460.0f;
  glm::vec3 rayleighScattering{5.802e-3f, 13.558e-3f, 33.1e-3f};  // at sea level
  float rayleighHeight = 8.0f;                                      // scale height
  float mieScattering = 3.996e-3f;
  float mieExtinction = 4.44e-3f;
  float mieHeight = 1.2f;
  float mieG = 0.8f;                                                // Cornette-Shanks asymmetry
  glm::vec3 ozoneAbsorption{0.650e-3f, 1.881e-3f, 0.085e-3f};       // at the layer's peak
  float ozoneCentre = 25.0f, ozoneHalfWidth = 15.0f;                // a tent from 10 to 40 km
  glm::vec3 groundAlbedo{0.12f, 0.16f, 0.06f};                     // the meadow, seen from above
};

// The skyColor setting's default: the atmosphere is Earth's as it is with this colour; another
// colour scales Rayleigh scattering channel by channel, so the zenith at noon shows about it.
inline constexpr glm::vec3 kDefaultSkyColor{0.45f, 0.64f, 0.90f};
Atmosphere atmosphereFor(const Settings& s);

// The day, in local solar time: the sun is highest at 12:00, due south in the northern hemisphere.
// `declination` (degrees) is the sun's on the day of the year (solarDeclination): 0 at the
// equinoxes (it rises at 6:00 due east and sets at 18:00 due west), +23.44 at the June solstice
// (at 52.5 degrees north: 61 degrees up at noon, a day of 16.6 hours), -23.44 at December's (14
// degrees, 7.4 hours). The moon is full: opposite the sun.
glm::vec3 sunDirection(float hours, float latitudeDegrees, float declination = 0.0f);   // towards the sun, unit
glm::vec3 moonDirection(float hours, float latitudeDegrees, float declination = 0.0f);  // towards the moon, unit
// The sun's declination (degrees) on day `dayOfYear` (1..365): a sine through the year, 0 on day
// 80 (20 March, the default: the equinox's picture), +23.44 on day 171, -23.44 on day 354.
float solarDeclination(float dayOfYear);
// When the sun's centre crosses the horizon (local solar hours): sunrise < 12 < sunset; in a polar
// day 0 and 24, in a polar night both 12.
struct Daylight {
  float sunrise = 6.0f, sunset = 18.0f;
  bool polarDay = false, polarNight = false;
};
Daylight daylight(float latitudeDegrees, float declination);

// The meadow through the year (docs/WEATHER.md): how far the grass has gone from spring's green to
// late summer's straw, autumn's gold and brown and winter's dull brown, and the wildflowers: the
// share in flower and how full their heads are. All 0 and bloom 1 at the default day (80, the
// March equinox: today's picture); the seasons turn half a year later south of the equator.
struct Season {
  float straw = 0.0f;   // 0..1: seed heads and dry leaves of late summer
  float autumn = 0.0f;  // 0..1: gold and brown
  float winter = 0.0f;  // 0..1: dull, dead brown
  float bloom = 1.0f;   // 0..1: the share of the wildflowers in flower (the rest gone to seed)
  float flush = 0.0f;   // 0..1: early summer's fullest flowering (bigger, more open heads)
};
Season seasonOf(float dayOfYear, float latitudeDegrees);
// lightPitch / lightYaw (degrees) of a direction, as scene::directionFromAngles reads them.
glm::vec2 pitchYawOf(const glm::vec3& dir);
// Puts the sun where timeOfDay and latitude say: sets lightPitch and lightYaw.
void placeSunOnPath(Settings& s);
// The clock after `seconds` of daySpeed (hours of the day per minute), wrapped to [0, 24).
float advanceClock(float hours, float daySpeed, float seconds);

// Transmittance of the air from a point `altitude` km above the ground towards `dir` (to space);
// zero where the ray meets the ground.
glm::vec3 transmittanceToSpace(const Atmosphere& a, float altitude, const glm::vec3& dir);
// The same from radius r (km from the planet's centre) with mu the cosine of the ray to the zenith.
glm::vec3 transmittanceAlong(const Atmosphere& a, float r, float mu);

inline constexpr float kMoonIlluminance = 1.0f / 400000.0f;       // of the sun's
inline constexpr glm::vec3 kMoonColor{0.55f, 0.72f, 1.0f};         // cooler than the sun (Purkinje)
inline constexpr float kAirglow = 4.0e-7f;                         // the night sky's own light floor

// The weather maps (scene/WeatherNoise.h): a cloud layer at kCloudHeight metres drifting with the
// wind, and gusts rolling through the meadow at the wind's speed, both read from one tiling noise
// texture (red: clouds, green: gusts) that repeats every kCloudMetres and kGustMetres.
inline constexpr float kCloudHeight = 1800.0f;
// Over a land, the layer stays at least 600 m above its highest summit (a 2D layer seen from below).
inline float cloudHeight(const Terrain& t) {
  return t.land() ? glm::max(kCloudHeight, t.land()->grid().maxHeight + t.land()->detailAmplitude() + 600.0f) : kCloudHeight;
}
inline constexpr double kCloudMetres = 9000.0;
inline constexpr double kGustMetres = 240.0;
inline constexpr double kCloudDrift = 3.0;  // clouds move at this many times the wind's speed
// The height fog (the fog setting; shaders/fog.glsl): at fog 1, kFogDensity per metre of mist at
// kFogBase metres (in the valleys; the hills lie within +-9.5 m), thinning by a factor e every
// 3 m higher, and kFogHaze per metre of haze (a visibility of about a kilometre) thinning every 120 m.
inline constexpr float kFogBase = -3.0f;
inline constexpr float kFogDensity = 0.06f;
inline constexpr float kFogHaze = 0.003f;
// Where a map stands: the render origin's place in its period, less the wind's travel since the
// clock started (a fraction of the period, worked out in double so it neither jumps nor drifts).
glm::vec2 mapOffset(const glm::dvec3& origin, const Settings& s, double time, double period, double drift);

// What the frame needs of the sky, derived from the settings each frame.
struct SkyLight {
  glm::vec3 sunDirection{0, 1, 0};   // the sun (from lightPitch / lightYaw), may be below the horizon
  glm::vec3 moonDirection{0, -1, 0};
  glm::vec3 sunTop{1.0f};            // the sun's colour above the air (lightColor, linear) * intensity
  glm::vec3 sunGround{1.0f};         // ... at the ground, after the air (its transmittance)
  glm::vec3 moonTop{0.0f}, moonGround{0.0f};
  glm::vec3 sunClouds{0.0f}, moonClouds{0.0f};  // ... at the cloud layer
  float skyIlluminance = 0.0f;       // the sky's light on a level surface (relative: sun above air = 1)
  float illuminance = 1.0f;          // all light on a level surface (sun, moon, sky, night floor)
  float horizonGlow = 0.0f;          // pi times the air's light just above the horizon below the sun
  float exposure = 1.0f;             // the multiplier of every radiance before tone mapping
  float twilightFill = 0.0f;         // the twilight sky's light on a level surface that skyIlluminance lacks (relative)
  bool moonLights = false;           // the moon, not the sun, is the shadow-casting light
};
SkyLight skyLight(const Settings& s);

}  // namespace scene
