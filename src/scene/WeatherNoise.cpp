#include "scene/WeatherNoise.h"

#include <glm/glm.hpp>
#include <glm/gtc/noise.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace scene {

namespace {

// fBm of periodic Perlin noise over a square of `size` texels whose lowest octave repeats once.
std::vector<float> fbm(int size, int octaves, float lowest, float seed) {
  std::vector<float> v(static_cast<std::size_t>(size) * size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      float sum = 0.0f, amp = 1.0f;
      float period = lowest;
      for (int o = 0; o < octaves; ++o) {
        const glm::vec2 p = glm::vec2(x, y) / static_cast<float>(size) * period + glm::vec2(seed + 17.0f * o);
        sum += amp * glm::perlin(p, glm::vec2(period));
        amp *= 0.5f;
        period *= 2.0f;
      }
      v[static_cast<std::size_t>(y) * size + x] = sum;
    }
  return v;
}

// Each value replaced by its rank, scaled to a byte.
void equalise(const std::vector<float>& v, std::vector<std::uint8_t>& out, int channel) {
  std::vector<std::uint32_t> order(v.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return v[a] < v[b]; });
  for (std::size_t rank = 0; rank < order.size(); ++rank)
    out[order[rank] * 2 + channel] = static_cast<std::uint8_t>(rank * 256 / order.size());
}

}  // namespace

std::vector<std::uint8_t> weatherNoise(int size) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(size) * size * 2);
  // The clouds: fair-weather cumulus, a few hundred metres to about 2 km across with gaps between
  // them: the lowest octave repeats 8 times a map (1.1 km over kCloudMetres), the finest 64 times
  // (140 m). Neighbouring texels' correlation falls to a half about 300 m apart (tests/unit/SkyTest).
  equalise(fbm(size, 3, 12.0f, 3.1f), out, 0);
  equalise(fbm(size, 4, 4.0f, 41.7f), out, 1);
  return out;
}

std::vector<std::uint8_t> cloudMap(const std::vector<std::uint8_t>& noise, int size, int scale) {
  // The red channel at uv (texture coordinates), filtered as GL_LINEAR with GL_REPEAT.
  const auto red = [&](float u, float v) {
    const float x = u * static_cast<float>(size) - 0.5f, y = v * static_cast<float>(size) - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
    const auto at = [&](int i, int j) {
      i = ((i % size) + size) % size;
      j = ((j % size) + size) % size;
      return noise[(static_cast<std::size_t>(j) * size + i) * 2] / 255.0f;
    };
    const float ax = x - fx, ay = y - fy;
    return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), ax), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), ax), ay);
  };
  const int n = size * scale;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float u = (static_cast<float>(i) + 0.5f) / static_cast<float>(n);
      const float v = (static_cast<float>(j) + 0.5f) / static_cast<float>(n);
      const float c = red(u, v) + 0.22f * (red(u * scale + 0.37f, v * scale + 0.61f) - 0.5f);
      const float q = std::clamp((c + kCloudMapLow) / kCloudMapRange, 0.0f, 1.0f);
      out[static_cast<std::size_t>(j) * n + i] = static_cast<std::uint8_t>(std::lround(q * 255.0f));
    }
  return out;
}

}  // namespace scene
