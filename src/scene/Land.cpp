#include "scene/Land.h"

#include <glm/gtc/noise.hpp>

#include <algorithm>
#include <cmath>

namespace scene {

namespace {
// The detail's octaves: from about one and a half map spacings (at most 64 m) down to 2 m, each
// half the wavelength and half the height of the one before; its first octave's amplitude is this
// share of its wavelength at terrainDetail 1 (a slope of a few degrees either way).
constexpr double kDetailSlope = 0.035;
constexpr double kDetailMinWavelength = 2.0;
// Maps finer than this many metres a sample get no detail: they have their own.
constexpr double kDetailFrom = 1.0, kDetailFull = 4.0;

double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Catmull-Rom weights at t in [0, 1] for samples -1, 0, 1, 2: they reproduce a linear ramp exactly.
void catmullRom(double t, double w[4]) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2.0 * t2 - t);
  w[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
  w[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
}
}  // namespace

Land::Land(std::shared_ptr<const HeightGridData> grid, const LandPlacement& placement)
    : grid_(std::move(grid)), placement_(placement) {
  const int w = std::max(grid_->width, 2), h = std::max(grid_->height, 2);
  spacing_ = placement_.size / static_cast<double>(w - 1);
  const glm::dvec2 half(0.5 * placement_.size, 0.5 * spacing_ * static_cast<double>(h - 1));
  lo_ = placement_.center - half;
  hi_ = placement_.center + half;
  // The hills come in over a tenth of the map's side, at least 200 m and at most 2 km.
  margin_ = std::clamp(0.1 * std::max(hi_.x - lo_.x, hi_.y - lo_.y), 200.0, 2000.0);

  const double detail = std::clamp(static_cast<double>(placement_.detail), 0.0, 1.0) * smoothstep(kDetailFrom, kDetailFull, spacing_);
  detailWavelength_ = std::clamp(1.5 * spacing_, 4.0, 64.0);
  detailOctaves_ = 0;
  detailFirst_ = detail * kDetailSlope * detailWavelength_;
  double amp = 0.0, a = detailFirst_;
  for (double l = detailWavelength_; l >= kDetailMinWavelength && a > 0.0; l *= 0.5, a *= 0.5) {
    amp += a;
    ++detailOctaves_;
  }
  detailAmp_ = static_cast<float>(amp);
  // Catmull-Rom overshoots a step: its weights' magnitudes sum to at most 1.25 an axis (1.5625 for
  // both), and the slope carried past an edge adds at most 0.075 an axis of up to twice the range.
  const float overshoot = 0.9f * (grid_->maxHeight - grid_->minHeight);
  minHeight_ = grid_->minHeight - overshoot - detailAmp_;
  maxHeight_ = grid_->maxHeight + overshoot + detailAmp_;
}

double Land::sample(double u, double v) const {
  const int w = grid_->width, h = grid_->height;
  u = std::clamp(u, 0.0, static_cast<double>(w - 1));
  v = std::clamp(v, 0.0, static_cast<double>(h - 1));
  const double fu = std::floor(u), fv = std::floor(v);
  const int iu = static_cast<int>(fu), iv = static_cast<int>(fv);
  double wu[4], wv[4];
  catmullRom(u - fu, wu);
  catmullRom(v - fv, wv);
  // One sample past an edge is the edge's slope carried on (2 s0 - s1), so a ramp stays a ramp to
  // its last sample.
  const auto at = [&](int x, int y) -> double {
    const auto in = [&](int xx, int yy) { return static_cast<double>(grid_->at(std::clamp(xx, 0, w - 1), std::clamp(yy, 0, h - 1))); };
    const int ex = x < 0 ? -1 : x >= w ? 1 : 0, ey = y < 0 ? -1 : y >= h ? 1 : 0;
    const int cx = std::clamp(x, 0, w - 1), cy = std::clamp(y, 0, h - 1);
    double v = in(cx, cy);
    if (ex != 0) v += v - in(cx - ex, cy);
    if (ey != 0) v += in(cx, cy) - in(cx, cy - ey);
    return v;
  };
  double out = 0.0;
  for (int j = 0; j < 4; ++j) {
    double row = 0.0;
    for (int i = 0; i < 4; ++i) row += wu[i] * at(iu - 1 + i, iv - 1 + j);
    out += wv[j] * row;
  }
  return out;
}

double Land::detailAt(double x, double z) const {
  double sum = 0.0, a = detailFirst_, l = detailWavelength_;
  for (int o = 0; o < detailOctaves_; ++o, l *= 0.5, a *= 0.5)
    sum += a * glm::perlin(glm::dvec2(x, z) / l + glm::dvec2(31.7 * (o + 1), 17.3 * (o + 1)));
  return sum;
}

double Land::outside(double x, double z) const {
  const double dx = std::max({lo_.x - x, x - hi_.x, 0.0}), dz = std::max({lo_.y - z, z - hi_.y, 0.0});
  return std::sqrt(dx * dx + dz * dz);
}

double Land::hillsWeight(double x, double z) const {
  if (placement_.edge == LandEdge::Flat) return 0.0;
  return smoothstep(0.0, margin_, outside(x, z));
}

double Land::mapHeight(double x, double z) const {
  // Column 0 is the west edge (+X, the largest x), row 0 the north edge (+Z, the largest z).
  const double u = (hi_.x - x) / spacing_, v = (hi_.y - z) / spacing_;
  return sample(u, v) + detailAt(x, z);
}

}  // namespace scene
