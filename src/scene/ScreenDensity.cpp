#include "scene/ScreenDensity.h"

#include <cmath>

namespace scene {

ScreenDensity ScreenDensity::forScreen(double density, int sceneHeight, float fovYDegrees) {
  ScreenDensity s;
  if (!(density > 0.0)) return s;  // no blades: nothing to cap
  const double h = kEyeHeight;
  const double pixelsPerRadian = std::max(sceneHeight, 1) / (2.0 * std::tan(0.5 * fovYDegrees * 3.14159265358979 / 180.0));
  const double canopy = kCanopyLayers * h / kBladeSideArea;                           // blades/m^2 x m
  const double pixel = kBladesPerPixel * h * pixelsPerRadian * pixelsPerRadian;       // blades/m^2 x m^3
  s.canopy = static_cast<float>(std::min(canopy / density, 1e30));
  s.pixel = static_cast<float>(std::min(pixel / density, 1e30));
  return s;
}

}  // namespace scene
