// Render space: what the GPU sees is the world minus an origin near the camera, so that every float
// the shaders get is small and exact however far the walker goes (single precision resolves 6 cm at
// 1,000,000 m; relative to an origin within 226 m it resolves a few micrometres). The origin moves
// in steps of kOriginStep, a multiple of every grid the renderer keeps aligned to the world (the
// 10 m grass tiles, each terrain level's spacing up to 64 m, the trampling trail's texels), so a
// step of the origin moves none of them relative to the world: the picture does not change when it
// steps. The CPU keeps world positions in double. No GL in here.
#pragma once

#include <glm/glm.hpp>

#include <cmath>

namespace scene {

inline constexpr double kOriginStep = 320.0;  // metres; 32 tiles, 5 cells of the coarsest terrain level

// The origin for a camera at world (x, z): the nearest multiple of kOriginStep (y stays 0).
inline glm::dvec3 renderOrigin(double x, double z) {
  return {std::round(x / kOriginStep) * kOriginStep, 0.0, std::round(z / kOriginStep) * kOriginStep};
}

}  // namespace scene
