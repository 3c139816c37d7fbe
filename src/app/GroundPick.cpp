#include "app/GroundPick.h"

#include <algorithm>
#include <cmath>

namespace app {

namespace {
glm::dmat4 viewMatrix(const grass::View& v) {
  glm::dmat4 m(1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = v.view[c * 4 + r];
  return m;
}
glm::dmat4 projectionMatrix(const grass::View& v) {
  glm::dmat4 m(1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = static_cast<double>(v.projection[c * 4 + r]);
  return m;
}
}  // namespace

Ray pixelRay(const grass::View& view, double px, double py, int width, int height) {
  const double w = std::max(width, 1), h = std::max(height, 1);
  const double nx = 2.0 * (px + 0.5) / w - 1.0;
  const double ny = 1.0 - 2.0 * (py + 0.5) / h;
  // Two points on the pixel's line of sight (the near and the far plane), in eye space, then the
  // direction between them turned into the world; the ray starts at the eye.
  const glm::dmat4 invP = glm::inverse(projectionMatrix(view));
  glm::dvec4 a = invP * glm::dvec4(nx, ny, -1.0, 1.0), b = invP * glm::dvec4(nx, ny, 1.0, 1.0);
  const glm::dvec3 eyeDir = glm::dvec3(b) / b.w - glm::dvec3(a) / a.w;
  const glm::dmat4 invV = glm::inverse(viewMatrix(view));
  Ray r;
  r.origin = glm::dvec3(invV[3]);
  r.direction = glm::normalize(glm::dmat3(invV) * eyeDir);
  return r;
}

std::optional<glm::dvec3> groundHit(const Ray& ray, const HeightAt& height, double maxDistance) {
  if (!height || !std::isfinite(maxDistance) || !(maxDistance > 0.0)) return std::nullopt;
  const glm::dvec3 d = glm::normalize(ray.direction);
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) return std::nullopt;
  const auto above = [&](double t) {
    const glm::dvec3 p = ray.origin + d * t;
    return p.y - static_cast<double>(height(p.x, p.z));
  };
  double t0 = 0.0, gap0 = above(0.0);
  if (!std::isfinite(gap0)) return std::nullopt;
  if (gap0 <= 0.0) return ray.origin;  // starting on (or under) the ground
  while (t0 < maxDistance) {
    // Half the height above the ground: a slope climbing under the ray at up to about 60 degrees
    // cannot rise that far within the step. At least 1 % of the way walked (a ray grazing flat
    // ground would otherwise creep), at most 5 m.
    const double step = std::clamp(0.5 * gap0, std::max(0.02, 0.01 * t0), 5.0);
    const double t1 = std::min(t0 + step, maxDistance);
    const double gap1 = above(t1);
    if (!std::isfinite(gap1)) return std::nullopt;
    if (gap1 <= 0.0) {
      // Bisection: [t0, t1] holds the crossing (above at t0, at or below at t1).
      double lo = t0, hi = t1;
      for (int i = 0; i < 40 && hi - lo > 1e-4; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (above(mid) > 0.0) lo = mid;
        else hi = mid;
      }
      return ray.origin + d * (0.5 * (lo + hi));
    }
    t0 = t1;
    gap0 = gap1;
  }
  return std::nullopt;
}

std::optional<glm::dvec2> projectToScreen(const grass::View& view, const glm::dvec3& world, int width, int height) {
  const glm::dvec4 eye = viewMatrix(view) * glm::dvec4(world, 1.0);
  const glm::dvec4 clip = projectionMatrix(view) * eye;
  if (!(clip.w > 1e-6)) return std::nullopt;
  const double nx = clip.x / clip.w, ny = clip.y / clip.w;
  return glm::dvec2((nx + 1.0) * 0.5 * width - 0.5, (1.0 - ny) * 0.5 * height - 0.5);
}

std::vector<glm::dvec2> BrushStroke::moveTo(glm::dvec2 point, double spacing) {
  std::vector<glm::dvec2> stamps;
  if (!std::isfinite(point.x) || !std::isfinite(point.y)) return stamps;
  spacing = std::isfinite(spacing) ? std::max(spacing, 0.01) : 0.01;
  if (!active_) {
    active_ = true;
    last_ = point;
    stamps.push_back(point);
    return stamps;
  }
  const double length = glm::distance(last_, point);
  // A jump of kilometres (the camera set from outside) would be thousands of stamps: it starts
  // again where the pointer is instead.
  if (length > 2000.0 * spacing) {
    last_ = point;
    stamps.push_back(point);
    return stamps;
  }
  const glm::dvec2 dir = length > 0.0 ? (point - last_) / length : glm::dvec2(0.0);
  const int n = static_cast<int>(std::floor(length / spacing));
  for (int i = 1; i <= n; ++i) stamps.push_back(last_ + dir * (spacing * i));
  if (n > 0) last_ = stamps.back();
  return stamps;
}

}  // namespace app
