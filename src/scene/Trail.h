// Trampling, the pure part (after Jahrmann and Wimmer, "Responsive Real-Time Grass Rendering for
// General 3D Scenes", I3D 2017, whose force texture this follows): a square trail texture around
// the camera stores, per texel, how far and which way the blades there are pushed over. It moves
// with the camera in whole texels, so a texel always covers the same patch of ground; each frame
// the old pushes relax towards zero (blades spring back) and the camera's feet stamp the stretch
// they walked since the last frame. The GPU side is render/TrailPass. No GL in here.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace scene {

inline constexpr int kTrailTexels = 128;           // per side
inline constexpr float kTrailSize = 20.0f;         // metres per side, centred on the camera
inline constexpr float kTrailTexel = kTrailSize / kTrailTexels;
inline constexpr float kTrailRadius = 0.6f;        // metres around the feet that are pushed over
inline constexpr float kTrailSpringTime = 0.45f;   // seconds: e-folding time of the spring back
inline constexpr float kTrailMaxBend = 1.25f;      // radians a fully pushed blade bends
inline constexpr float kTrailTeleport = 3.0f;      // a jump longer than this in one frame stamps no segment
inline constexpr float kTrailMaxDt = 0.25f;        // seconds: longer frames count as this (the app's clamp)

// The world (x, z) of the trail texture's corner texel for a camera at `eye`: whole texels only.
inline glm::vec2 trailOrigin(const glm::vec3& eye) {
  return glm::floor(glm::vec2(eye.x, eye.z) / kTrailTexel) * kTrailTexel - glm::vec2(kTrailSize * 0.5f);
}
// ... in double, for a camera anywhere in the world.
inline glm::dvec2 trailOriginWorld(const glm::dvec3& eye) {
  const double texel = static_cast<double>(kTrailTexel);
  return glm::floor(glm::dvec2(eye.x, eye.z) / texel) * texel - glm::dvec2(kTrailSize * 0.5);
}

// What is left of a push after `dt` seconds of the animation clock: exp(-dt / kTrailSpringTime), so any
// frame rate springs back alike (two frames of dt/2 equal one of dt).
inline float trailDecay(float dt) { return std::exp(-std::clamp(dt, 0.0f, kTrailMaxDt) / kTrailSpringTime); }

}  // namespace scene
