// Bounded cost: the meadow never draws more blades than the screen can show, whatever bladeCount
// asks for. The distance rule of GrassLod.h (full density to kFullDensityDistance, then falling
// with the square of the distance) thins a meadow of any density by the same fractions, so without
// a cap a meadow 16 times denser costs 16 times more while the picture hardly changes. Two caps on
// the drawn density (blades per square metre) bound it:
//  - The canopy cap. Seen from eye height h, a pixel at distance d looks at a strip of ground that
//    the view crosses at a grazing angle: a view ray passes about rho * A * d / h blades before it
//    reaches the ground (A: a blade's side area). Past kCanopyLayers of them only e^-layers of the
//    rays get through to the ground or the blades behind (under 1 % for 5), so more changes nothing:
//      rho <= kCanopyLayers * h / (A * d).
//    The canopy the survivors leave is still kCanopyLayers deep: nothing needs to widen.
//  - The pixel cap. A pixel of a screen H pixels tall (vertical field of view fovy) spans
//    s = d * 2 tan(fovy / 2) / H metres at distance d and its footprint on the ground is about
//    s^2 * d / h square metres; past kBladesPerPixel blades in it they only alias:
//      rho <= kBladesPerPixel * h * (H / (2 tan(fovy / 2)))^2 / d^3.
//    The survivors are still at least MIN_BLADE_PIXELS wide on screen (grass.vert), so the pixels
//    stay covered.
// The drawn fraction of a tile is the least of the distance rule and the two caps over the
// meadow's density. The CPU plans each tile's instance count with it and grass.vert applies it
// per blade with the same numbers (uDensityCap), so the blades the caps drop shrink away smoothly.
// Lower resolutions (renderScale, small windows) draw fewer far blades. No GL in here.
#pragma once

#include "scene/GrassField.h"
#include "scene/GrassLod.h"

#include <algorithm>
#include <cstdint>

namespace scene {

inline constexpr float kCanopyLayers = 5.0f;    // blades a view ray may cross (e^-5: under 1 % see past them)
inline constexpr float kBladesPerPixel = 4.0f;  // blades in one pixel's ground footprint before it thins them
inline constexpr float kEyeHeight = 1.7f;       // metres: the walker's eyes above the ground
// A blade's mean side area: root width x base height x the mean height multiplier (1.0) x the
// blade's outline (its width narrows towards the tip: about 0.6 of the rectangle).
inline constexpr float kBladeSideArea = kBladeBaseWidth * kBladeBaseHeight * 0.6f;

struct ScreenDensity {
  // The caps as fractions of the meadow's density: canopy / max(d, 1) and pixel / max(d, 1)^3.
  float canopy = 1e30f;
  float pixel = 1e30f;

  // The caps for a meadow of `density` blades per square metre seen on a scene `sceneHeight`
  // pixels tall with a vertical field of view of `fovYDegrees`.
  static ScreenDensity forScreen(double density, int sceneHeight, float fovYDegrees);

  // The fraction of a tile's blades drawn at distance d (horizontal metres from the camera).
  float fraction(float d) const {
    const float e = std::max(d, 1.0f);
    return std::min({densityAt(d), canopy / e, pixel / (e * e * e)});
  }
};

// Instances to draw from a tile of n blades whose nearest point is d metres away: all that can be
// visible anywhere in it (those at the far side shrink themselves away over the fade band).
inline std::int64_t bladesToDraw(std::int64_t n, float nearestDistance, const ScreenDensity& screen) {
  double want = static_cast<double>(n) * screen.fraction(nearestDistance) * (1.0 + kFadeBand);
  std::int64_t c = static_cast<std::int64_t>(want + 0.999);
  return c < n ? c : n;
}

}  // namespace scene
