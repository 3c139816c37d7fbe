// A clearing from the plain numbers the web's doors pass (the element's gm_add_clearing and the
// page's grass_add_clearing): shape 0 circle, 1 rect, 2 path of `count` x, z pairs at `points`.
#pragma once

#include <grass/Meadow.h>

namespace app {

inline grass::Clearing clearingOf(int shape, double x, double z, double radius, double width, double depth, double angle,
                                  double pathWidth, double margin, const double* points, int count) {
  grass::Clearing c;
  c.shape = shape == 1 ? grass::Clearing::Shape::Rect : shape == 2 ? grass::Clearing::Shape::Path : grass::Clearing::Shape::Circle;
  c.x = x;
  c.z = z;
  c.radius = static_cast<float>(radius);
  c.width = static_cast<float>(width);
  c.depth = static_cast<float>(depth);
  c.angle = static_cast<float>(angle);
  c.pathWidth = static_cast<float>(pathWidth);
  c.margin = static_cast<float>(margin);
  if (points && count > 0) c.points.assign(points, points + 2 * count);
  return c;
}

}  // namespace app
