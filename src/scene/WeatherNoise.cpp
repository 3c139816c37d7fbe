#include "scene/WeatherNoise.h"

#include <glm/glm.hpp>
#include <glm/gtc/noise.hpp>

#include <algorithm>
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
  equalise(fbm(size, 6, 4.0f, 3.1f), out, 0);
  equalise(fbm(size, 4, 4.0f, 41.7f), out, 1);
  return out;
}

}  // namespace scene
