// Water where the ground dips below Settings::waterLevel: the waves that ripple its surface, and what
// it leaves of the grass. The waves are a handful of deep-water sine waves round the wind's heading,
// their slopes growing with the wind; render/WaterPass.cpp hands them to shaders/water.frag, which
// sums their slopes for the surface's normal and filters away those shorter than a pixel (their
// slope then roughens the surface instead, so the far water turns into a blurred mirror, not noise).
// Each wave's phase at the render origin is kept here in double, so the pattern stays put in the
// world when the origin steps (scene/WorldOrigin.h). No GL in here.
#pragma once

#include <glm/glm.hpp>

#include <array>

namespace scene {

inline constexpr int kWaveCount = 8;
// The shore: no blades below the water's surface plus kShoreBare, all of them from kShoreGrass up.
inline constexpr float kShoreBare = 0.05f;   // metres above the surface
inline constexpr float kShoreGrass = 0.35f;  // metres above the surface
// The wet band of ground above the surface (terrain.frag darkens and smooths it).
inline constexpr float kShoreWet = 0.6f;     // metres

struct Wave {
  glm::vec2 k{0.0f};    // wave vector (radians per metre) along the wave's travel
  float slope = 0.0f;   // amplitude times |k|: the steepest slope the wave gives the surface
  float phase = 0.0f;   // at the render origin, at this time, in [0, 2 pi)
};

// The waves at animation time `time` (seconds) for a wind blowing towards `heading` (a unit vector
// on the ground, scene::windHeading) at `windSpeed` m/s, with their phases at the render `origin`.
// Calm water keeps a faint ripple; the slopes' spread grows with the wind as the sea's does.
std::array<Wave, kWaveCount> waterWaves(const glm::dvec2& heading, float windSpeed, double time, const glm::dvec3& origin);

// The surface's slope (dh/dx, dh/dz) at world point (x, z): the sum the shader takes (unfiltered).
glm::vec2 waveSlopeAt(const std::array<Wave, kWaveCount>& waves, const glm::dvec3& origin, double x, double z);

// 0..1: the share of the meadow's blades that grow on ground at height `groundY` with water at
// `level` (shaders/land.glsl's water term): none under the water, all of them a hand's width above.
float shoreGrowth(bool water, float level, float groundY);

}  // namespace scene
