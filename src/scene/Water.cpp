#include "scene/Water.h"

#include <algorithm>
#include <cmath>

namespace scene {

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kGravity = 9.81;
// Wavelengths (metres), each one's turn off the wind's heading (radians) and its share of the slope.
constexpr double kLength[kWaveCount] = {5.1, 3.1, 1.9, 1.17, 0.72, 0.44, 0.27, 0.17};
constexpr double kTurn[kWaveCount] = {0.0, 0.71, -0.55, 1.23, -1.37, 0.31, -0.93, 1.61};
constexpr float kShare[kWaveCount] = {0.16f, 0.16f, 0.15f, 0.14f, 0.12f, 0.10f, 0.09f, 0.08f};
constexpr double kSeedPhase[kWaveCount] = {0.0, 2.1, 4.4, 1.3, 5.2, 3.3, 0.7, 2.9};
}  // namespace

std::array<Wave, kWaveCount> waterWaves(const glm::dvec2& heading, float windSpeed, double time, const glm::dvec3& origin) {
  // The slopes' spread follows Cox and Munk's measurements of the sea in wind (their variance
  // 0.00512 per m/s of wind), from a nearly glassy 0.02 on calm water: the waves' summed slope
  // variance, sum(slope^2) / 2, is made that.
  float shares = 0.0f;
  for (float w : kShare) shares += w * w;
  const float variance = 0.0004f + 0.00512f * std::clamp(windSpeed, 0.0f, 20.0f);
  const float total = std::sqrt(variance / (0.5f * shares));
  std::array<Wave, kWaveCount> out;
  const double len = std::hypot(heading.x, heading.y);
  const glm::dvec2 h = len > 1e-9 ? heading / len : glm::dvec2(1.0, 0.0);
  for (int i = 0; i < kWaveCount; ++i) {
    const double c = std::cos(kTurn[i]), s = std::sin(kTurn[i]);
    const glm::dvec2 dir(h.x * c - h.y * s, h.x * s + h.y * c);
    const double k = kTwoPi / kLength[i];
    const double omega = std::sqrt(kGravity * k);  // deep water
    const double phase = k * (dir.x * origin.x + dir.y * origin.z) - omega * time + kSeedPhase[i];
    double wrapped = std::fmod(phase, kTwoPi);
    if (wrapped < 0.0) wrapped += kTwoPi;
    out[i].k = glm::vec2(dir * k);
    out[i].slope = total * kShare[i];
    out[i].phase = static_cast<float>(wrapped);
  }
  return out;
}

glm::vec2 waveSlopeAt(const std::array<Wave, kWaveCount>& waves, const glm::dvec3& origin, double x, double z) {
  glm::vec2 g(0.0f);
  const float rx = static_cast<float>(x - origin.x), rz = static_cast<float>(z - origin.z);
  for (const Wave& w : waves) {
    const float kl = std::hypot(w.k.x, w.k.y);
    const float c = std::cos(w.k.x * rx + w.k.y * rz + w.phase);
    g += w.k / kl * (w.slope * c);
  }
  return g;
}

float shoreGrowth(bool water, float level, float groundY) {
  if (!water) return 1.0f;
  const float t = std::clamp((groundY - level - kShoreBare) / (kShoreGrass - kShoreBare), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace scene
