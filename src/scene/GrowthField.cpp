#include "scene/GrowthField.h"

#include <algorithm>
#include <cmath>

namespace scene {

namespace {
double smooth(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Distance from p to the segment a-b.
double segmentDistance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 1e-12 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + ab * t));
}
}  // namespace

void GrowthField::setMap(std::shared_ptr<GrassMapData> map, double size, glm::dvec2 centre) {
  if (map_) changed({lo_, hi_});
  map_ = std::move(map);
  ++mapGeneration_;
  ++sharesGeneration_;
  mapChanges_ = SampleSpan{0, 0, 0, 0, true};
  if (map_) {
    const int w = std::max(map_->width, 2), h = std::max(map_->height, 2);
    spacing_ = size / static_cast<double>(w - 1);
    const glm::dvec2 half(0.5 * size, 0.5 * spacing_ * static_cast<double>(h - 1));
    lo_ = centre - half;
    hi_ = centre + half;
    changed({lo_, hi_});
  }
}

std::uint32_t GrowthField::add(const ClearingShape& shape) {
  const std::uint32_t id = nextId_++;
  shapes_[id] = shape;
  changed(bounds(shape));
  return id;
}

bool GrowthField::remove(std::uint32_t id) {
  const auto it = shapes_.find(id);
  if (it == shapes_.end()) return false;
  changed(bounds(it->second));
  shapes_.erase(it);
  return true;
}

bool GrowthField::move(std::uint32_t id, const ClearingShape& shape) {
  const auto it = shapes_.find(id);
  if (it == shapes_.end()) return false;
  changed(bounds(it->second));
  it->second = shape;
  changed(bounds(shape));
  return true;
}

void GrowthField::paint(double x, double z, double radius, float density, double extentSize, glm::dvec2 extentCentre,
                        double spacing) {
  if (!(radius > 0.0) || !std::isfinite(x) || !std::isfinite(z)) return;
  if (!map_) {
    auto m = std::make_shared<GrassMapData>();
    const int n = std::clamp(static_cast<int>(std::lround(extentSize / spacing)) + 1, 2, 4097);
    m->width = m->height = n;
    m->density.assign(static_cast<std::size_t>(n) * n, 1.0f);
    setMap(std::move(m), extentSize, extentCentre);
  }
  const double target = std::clamp(static_cast<double>(density), 0.0, 1.0);
  // Samples under the brush: column c at x = west - c * spacing (column 0 the west, +X).
  const int w = map_->width, h = map_->height;
  const int c0 = std::max(0, static_cast<int>(std::floor((hi_.x - (x + radius)) / spacing_)));
  const int c1 = std::min(w - 1, static_cast<int>(std::ceil((hi_.x - (x - radius)) / spacing_)));
  const int r0 = std::max(0, static_cast<int>(std::floor((hi_.y - (z + radius)) / spacing_)));
  const int r1 = std::min(h - 1, static_cast<int>(std::ceil((hi_.y - (z - radius)) / spacing_)));
  if (c0 > c1 || r0 > r1) return;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) {
      const double d = std::hypot(hi_.x - c * spacing_ - x, hi_.y - r * spacing_ - z);
      const double strength = 1.0 - smooth(0.5 * radius, radius, d);
      if (strength <= 0.0) continue;
      float& v = map_->density[static_cast<std::size_t>(r) * w + c];
      v = static_cast<float>(v + (target - v) * strength);
    }
  ++mapGeneration_;
  if (!mapChanges_.full) {
    const bool none = mapChanges_.x1 <= mapChanges_.x0;
    mapChanges_.x0 = none ? c0 : std::min(mapChanges_.x0, c0);
    mapChanges_.y0 = none ? r0 : std::min(mapChanges_.y0, r0);
    mapChanges_.x1 = none ? c1 + 1 : std::max(mapChanges_.x1, c1 + 1);
    mapChanges_.y1 = none ? r1 + 1 : std::max(mapChanges_.y1, r1 + 1);
  }
  changed({glm::dvec2(x - radius - spacing_, z - radius - spacing_), glm::dvec2(x + radius + spacing_, z + radius + spacing_)});
}

double GrowthField::sampleOf(const std::vector<float>& v, double x, double z) const {
  const double u = (hi_.x - x) / spacing_, t = (hi_.y - z) / spacing_;
  const int w = map_->width, h = map_->height;
  if (u < 0.0 || t < 0.0 || u > w - 1 || t > h - 1) return -1e9;
  const int c = std::min(static_cast<int>(u), w - 2), r = std::min(static_cast<int>(t), h - 2);
  const double fu = u - c, ft = t - r;
  const auto at = [&](int cc, int rr) { return static_cast<double>(v[static_cast<std::size_t>(rr) * w + cc]); };
  return (at(c, r) * (1 - fu) + at(c + 1, r) * fu) * (1 - ft) + (at(c, r + 1) * (1 - fu) + at(c + 1, r + 1) * fu) * ft;
}

float GrowthField::mapDensity(double x, double z) const {
  if (!map_) return 1.0f;
  const double d = sampleOf(map_->density, x, z);
  return d < -1e8 ? 1.0f : static_cast<float>(std::clamp(d, 0.0, 1.0));
}

Growth GrowthField::at(double x, double z) const {
  Growth g;
  if (map_) {
    const double d = sampleOf(map_->density, x, z);
    if (d > -1e8) {
      g.density = static_cast<float>(std::clamp(d, 0.0, 1.0));
      if (!map_->tall.empty()) g.tall = static_cast<float>(std::clamp(sampleOf(map_->tall, x, z), 0.0, 1.0));
      if (!map_->flowers.empty()) g.flowers = static_cast<float>(std::clamp(sampleOf(map_->flowers, x, z), 0.0, 1.0));
    }
  }
  for (const auto& [id, s] : shapes_) {
    const WorldRect b = bounds(s);
    if (x < b.lo.x || x > b.hi.x || z < b.lo.y || z > b.hi.y) continue;
    float earth = 0.0f;
    g.density *= clearingCover(s, x, z, &earth);
    g.earth = std::max(g.earth, earth);
  }
  return g;
}

WorldRect GrowthField::bounds(const ClearingShape& s) {
  const double m = std::max(s.margin, 0.0);
  if (s.kind == ClearingShape::Kind::Circle) {
    const double r = s.radius + m;
    return {s.centre - glm::dvec2(r), s.centre + glm::dvec2(r)};
  }
  if (s.kind == ClearingShape::Kind::Rect) {
    const double r = 0.5 * std::hypot(s.width, s.depth) + m;
    return {s.centre - glm::dvec2(r), s.centre + glm::dvec2(r)};
  }
  WorldRect b{glm::dvec2(1e300), glm::dvec2(-1e300)};
  for (const glm::dvec2& p : s.points) {
    b.lo = glm::min(b.lo, p);
    b.hi = glm::max(b.hi, p);
  }
  const double r = 0.5 * s.pathWidth + m;
  b.lo -= glm::dvec2(r);
  b.hi += glm::dvec2(r);
  return b;
}

float GrowthField::clearingCover(const ClearingShape& s, double x, double z, float* earth) {
  const glm::dvec2 p(x, z);
  const double m = std::max(s.margin, 1e-3);
  double outside = 0.0;  // metres outside the outline (negative inside)
  if (s.kind == ClearingShape::Kind::Circle) {
    outside = glm::length(p - s.centre) - s.radius;
  } else if (s.kind == ClearingShape::Kind::Rect) {
    // Into the rectangle's own axes: turned by -angle.
    const double a = glm::radians(s.angle);
    const glm::dvec2 d = p - s.centre;
    const glm::dvec2 q(d.x * std::cos(a) - d.y * std::sin(a), d.x * std::sin(a) + d.y * std::cos(a));
    const glm::dvec2 e = glm::abs(q) - glm::dvec2(0.5 * s.width, 0.5 * s.depth);
    outside = glm::length(glm::max(e, glm::dvec2(0.0))) + std::min(std::max(e.x, e.y), 0.0);
  } else {
    double d = 1e300;
    for (std::size_t i = 0; i + 1 < s.points.size(); ++i) d = std::min(d, segmentDistance(p, s.points[i], s.points[i + 1]));
    if (s.points.size() == 1) d = glm::length(p - s.points[0]);
    outside = d - 0.5 * s.pathWidth;
    // Trodden earth across the path, softening at its edges.
    if (earth) *earth = static_cast<float>(1.0 - smooth(-0.35 * s.pathWidth, 0.1 * s.pathWidth, outside));
  }
  return static_cast<float>(smooth(0.0, m, outside));
}

void GrowthField::changed(const WorldRect& r) {
  changes_.push_back(r);
  ++generation_;
}

GrowthField::SampleSpan GrowthField::takeMapChanges() {
  const SampleSpan s = mapChanges_;
  mapChanges_ = SampleSpan{};
  return s;
}

std::vector<WorldRect> GrowthField::takeChanges(bool* all) {
  if (all) *all = all_;
  all_ = false;
  std::vector<WorldRect> out;
  out.swap(changes_);
  return out;
}

}  // namespace scene
