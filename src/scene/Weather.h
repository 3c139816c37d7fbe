// Rain and what it leaves (the rain setting; docs/WEATHER.md), as scene data, no GL: how far the sky
// has closed over, the grey light of the overcast, the falling drops, and the meadow's wetness,
// which follows the rain on the animation clock (wet within half a minute of a downpour, dry a few
// minutes after it stops). The sky (shaders/sky.glsl), the lighting, the blades (shaders/season.glsl)
// and the rain pass (render/RainPass.h) read what is worked out here.
#pragma once

#include "scene/Settings.h"
#include "scene/Sky.h"
#include "scene/Terrain.h"

#include <glm/glm.hpp>

namespace scene {

// The overcast rain brings: 0 (the clouds as cloudCover says) to 1 (a closed, grey sky), reached at
// rain 0.5; a drizzle already greys most of it.
float overcastOf(float rain);
// The share of the sky the cloud layer covers with the rain's overcast added.
float cloudCoverOf(const Settings& s);

// What the sky's light is under the overcast: a thick cloud deck lets through a share of the light
// that falls on it and spreads it out, brighter towards the zenith (the CIE overcast sky, L(h) =
// Lz (1 + 2 sin h) / 3, here a softer (1 + sin h) / 2 for the rain's haze near the horizon). The
// exposure follows the dimmer light as it follows any (scene::skyLight's meter), so rain greys and
// darkens the picture without blacking it out.
struct Overcast {
  float amount = 0.0f;             // overcastOf(rain)
  float cover = 0.0f;              // cloudCoverOf(s)
  float block = 0.8f;              // how much of the direct light a cloud stops (its thickness)
  glm::vec3 zenith{0.0f};          // the overcast sky's radiance at the zenith, exposed (a level surface gets 5/6 pi of it)
};
inline constexpr float kOvercastAdapt = 2.0f;  // the exposure's rise under an overcast against the meter's
Overcast overcastFor(const Settings& s, const SkyLight& sky);

// The falling drops: how many in the box of air that travels with the camera, the box's side, and
// their velocity (they fall at a large drop's terminal speed and drift with the wind).
inline constexpr int kMaxRainDrops = 16000;
inline constexpr float kRainBox = 24.0f;        // metres a side
inline constexpr float kRainFallSpeed = 6.5f;   // m/s, a drop about 2 mm across
inline constexpr float kRainStreak = 0.035f;    // seconds of a drop's fall one streak shows (the eye's blur)
inline constexpr float kRainHaze = 0.0025f;     // per metre at rain 1: the far hills fade (about 1.2 km visibility)
int rainDrops(float rain);
glm::vec3 rainVelocity(const Settings& s);

// The meadow's wetness (0 dry .. 1 soaked): where a rain of this strength takes it, and the step of
// `seconds` on the animation clock from `wet` towards it (wetting with kWettingSeconds, drying
// with kDryingSeconds).
inline constexpr float kWettingSeconds = 12.0f;
inline constexpr float kDryingSeconds = 75.0f;
float wetnessFor(float rain);
float wetnessAfter(float wet, float rain, double seconds);

// The height fog (shaders/fog.glsl) for a camera at `eye` (world metres): per metre at its base,
// the mist (the fog setting) and the haze (the fog's and the rain's), and the base's world height:
// in the valleys, on a land those near the camera.
struct HeightFog {
  float mist = 0.0f, haze = 0.0f;
  float base = 0.0f;
};
HeightFog heightFog(const Settings& s, const Terrain& terrain, const glm::dvec3& eye);

}  // namespace scene
