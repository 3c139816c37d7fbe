#include "scene/Cascades.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace scene {

std::vector<float> cascadeSplits(float nearDist, float farDist, int count, float lambda) {
  count = std::clamp(count, 1, kMaxCascades);
  nearDist = std::max(nearDist, 1e-3f);
  farDist = std::max(farDist, nearDist * 1.001f);
  lambda = std::clamp(lambda, 0.0f, 1.0f);
  std::vector<float> s(static_cast<std::size_t>(count) + 1);
  for (int i = 0; i <= count; ++i) {
    const float f = static_cast<float>(i) / static_cast<float>(count);
    const float logSplit = nearDist * std::pow(farDist / nearDist, f);
    const float uniSplit = nearDist + (farDist - nearDist) * f;
    s[static_cast<std::size_t>(i)] = lambda * logSplit + (1.0f - lambda) * uniSplit;
  }
  s.front() = nearDist;  // exact ends, whatever pow() rounds to
  s.back() = farDist;
  return s;
}

float cascadeFar(float terrainSize) { return std::clamp(terrainSize * 1.4142f, 70.0f, 300.0f); }

SliceSphere sliceSphere(float n, float f, float tanX, float tanY) {
  // A corner at distance d along the axis is sqrt((d - c)^2 + d^2 k) from a centre c on the axis;
  // the near and far corners are equally far at c = (n + f)(1 + k) / 2.
  const float k = tanX * tanX + tanY * tanY;
  const float c = std::min(0.5f * (n + f) * (1.0f + k), f);
  const float rFar = std::sqrt((f - c) * (f - c) + f * f * k);
  const float rNear = std::sqrt((c - n) * (c - n) + n * n * k);
  return {c, std::max(rFar, rNear)};
}

glm::vec2 snapToTexel(const glm::vec2& centre, float texel) {
  if (!(texel > 0.0f)) return centre;
  return {std::floor(centre.x / texel) * texel, std::floor(centre.y / texel) * texel};
}

glm::mat4 sunView(const glm::vec3& lightDir, float back) {
  const glm::vec3 up = std::abs(lightDir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  return glm::lookAt(lightDir * back, glm::vec3(0.0f), up);
}

namespace {
// The smallest and largest view-space z of the box's corners.
glm::vec2 depthRange(const glm::mat4& view, const Aabb& box) {
  float zMin = 1e30f, zMax = -1e30f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 p((i & 1) ? box.hi.x : box.lo.x, (i & 2) ? box.hi.y : box.lo.y, (i & 4) ? box.hi.z : box.lo.z);
    const float z = (view * glm::vec4(p, 1.0f)).z;
    zMin = std::min(zMin, z);
    zMax = std::max(zMax, z);
  }
  return {zMin, zMax};
}
}  // namespace

glm::mat4 fitSunToSlice(const glm::vec3& lightDir, const glm::vec3& eye, const glm::vec3& forward, float tanX, float tanY,
                        float nearDist, float farDist, const Aabb& field, int resolution, const glm::dvec3& origin) {
  // The slice's bounding sphere: its size does not change as the camera turns, so snapping keeps
  // the shadow still.
  const SliceSphere sphere = sliceSphere(nearDist, farDist, tanX, tanY);
  const glm::vec3 centre = eye + forward * sphere.centre;
  const float radius = sphere.radius;
  const float back = 2.0f * std::max(field.hi.x - field.lo.x, field.hi.z - field.lo.z);
  const glm::mat4 view = sunView(lightDir, back);
  const glm::vec3 cv = glm::vec3(view * glm::vec4(centre, 1.0f));
  const float texel = 2.0f * radius / static_cast<float>(std::max(resolution, 1));
  // Snap on the world's grid: the origin's light-space offset (rotation only) in double.
  const glm::dvec3 ro = glm::dmat3(glm::dmat4(view)) * origin;
  const double texelD = static_cast<double>(texel);
  const glm::dvec2 world = glm::dvec2(cv) + glm::dvec2(ro);
  const glm::vec2 c = glm::vec2(glm::floor(world / texelD) * texelD - glm::dvec2(ro));
  // Depth: the whole field, so casters between the sun and the slice are in.
  const glm::vec2 z = depthRange(view, field);
  return glm::ortho(c.x - radius, c.x + radius, c.y - radius, c.y + radius, -z.y - 1.0f, -z.x + 1.0f) * view;
}

glm::mat4 fitSunAroundEye(const glm::vec3& lightDir, const glm::vec3& eye, float reach, float yMin, float yMax,
                          const glm::dvec3& origin) {
  // Rounded to the nearest step, the eye is at most half a step (radius / 16) from the centre, so a
  // half-side of reach * 16 / 15 holds the disc of `reach` around it (a sphere seen along the light).
  const double radius = static_cast<double>(reach) * 16.0 / 15.0;
  const double step = radius / 8.0;  // resolution / 16 texels
  const glm::mat4 view = sunView(lightDir, 4.0f * reach);
  const glm::dmat3 rot = glm::dmat3(glm::dmat4(view));
  // The window's centre on the light's grid of steps (world space, in double).
  const glm::dvec3 originLs = rot * origin;
  const glm::dvec2 centreWorld = glm::floor(glm::dvec2(rot * (glm::dvec3(eye) + origin)) / step + 0.5) * step;
  const glm::vec2 c = glm::vec2(centreWorld - glm::dvec2(originLs));
  // Depth: the window's column between the heights yMin and yMax. Whatever casts into the window
  // lies in it (a caster and its shadow share their light-space x and y), and it depends on the
  // window alone, so the matrix changes only when the window steps. At a point (x, y) of the light's
  // plane, the world height is linear in the light-space depth z: h = rot[1][0] x + rot[1][1] y +
  // rot[1][2] z. A sun at the horizon would make the column endless: it is cut as if the sun stood
  // 3 degrees up.
  double dz = static_cast<double>(rot[1][2]);
  const double kFlattest = 0.05;
  if (std::abs(dz) < kFlattest) dz = dz < 0.0 ? -kFlattest : kFlattest;
  double zMin = 1e300, zMax = -1e300;
  for (int i = 0; i < 8; ++i) {
    const double x = centreWorld.x + ((i & 1) ? radius : -radius);
    const double y = centreWorld.y + ((i & 2) ? radius : -radius);
    const double h = (i & 4) ? static_cast<double>(yMax) : static_cast<double>(yMin);
    const double z = (h - static_cast<double>(rot[1][0]) * x - static_cast<double>(rot[1][1]) * y) / dz;
    zMin = std::min(zMin, z);
    zMax = std::max(zMax, z);
  }
  // From the world's light space to this view's: the origin's offset and the view's own translation.
  const double shift = static_cast<double>(view[3][2]) - originLs.z;
  const float nearZ = static_cast<float>(zMax + shift), farZ = static_cast<float>(zMin + shift);
  const float r = static_cast<float>(radius);
  return glm::ortho(c.x - r, c.x + r, c.y - r, c.y + r, -nearZ - 1.0f, -farZ + 1.0f) * view;
}

}  // namespace scene
