// The paint tool's geometry: the ray through a pixel of the walker's view, where it meets the ground
// (marched with the terrain's height, then refined by bisection), a world point back onto the
// screen (the brush ring), and the stamps a drag leaves at even spacing so that a fast stroke has no
// gaps. Pure maths on grass::View and a height function: no GL, no ImGui; unit-tested natively.
#pragma once

#include "app/Walker.h"

#include <grass/Meadow.h>

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace app {

struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};  // unit length
};

// The ray from the eye through the centre of pixel (px, py) of a width x height image (pixels, row
// 0 at the top), for the view and projection the meadow is drawn with.
Ray pixelRay(const grass::View& view, double px, double py, int width, int height);

// How far along a ray the ground is looked for, metres.
inline constexpr double kMaxPickDistance = 500.0;

// Where the ray first meets the ground (y = height(x, z)), or nothing within `maxDistance`
// metres (the sky, or a point too far to paint). The march steps by a share of the height above
// the ground (at most 5 m, at least 1 % of the distance walked), so it neither steps through
// ordinary hills nor costs more than a few hundred height samples; bisection then places the point
// within a millimetre along the ray.
std::optional<glm::dvec3> groundHit(const Ray& ray, const HeightAt& height, double maxDistance = kMaxPickDistance);

// A world point on the screen: pixels (row 0 at the top) of a width x height image, or nothing
// when it lies behind the eye.
std::optional<glm::dvec2> projectToScreen(const grass::View& view, const glm::dvec3& world, int width, int height);

// One drag's stamps on the ground (x, z): the first point is stamped, then one stamp every
// `spacing` metres along the straight line to each new point, the rest carried to the next, so a
// drag that moves metres between two frames is stamped along the whole way.
class BrushStroke {
 public:
  // The stamps from the last one towards `point` (the first call: the point itself).
  std::vector<glm::dvec2> moveTo(glm::dvec2 point, double spacing);
  // The button or finger lifted (or the ground was lost): the next point starts a new stroke.
  void end() { active_ = false; }
  bool active() const { return active_; }

 private:
  bool active_ = false;
  glm::dvec2 last_{0.0};
};

}  // namespace app
