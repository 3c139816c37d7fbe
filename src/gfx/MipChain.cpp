#include "gfx/MipChain.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace gfx {

namespace {

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
float linearToSrgb(float c) { return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f; }

const std::array<float, 256>& decodeTable() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[static_cast<std::size_t>(i)] = srgbToLinear(static_cast<float>(i) / 255.0f);
    return t;
  }();
  return table;
}

std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

std::vector<MipLevel> mipChain(const std::uint8_t* rgba, int width, int height, bool srgb) {
  std::vector<MipLevel> levels;
  if (!rgba || width <= 0 || height <= 0) return levels;
  const auto& decode = decodeTable();
  const std::uint8_t* src = rgba;
  int w = width, h = height;
  while (w > 1 || h > 1) {
    MipLevel next;
    next.width = std::max(1, w / 2);
    next.height = std::max(1, h / 2);
    next.rgba.resize(static_cast<std::size_t>(next.width) * next.height * 4);
    for (int y = 0; y < next.height; ++y)
      for (int x = 0; x < next.width; ++x) {
        // The 2x2 texels above (one row or column where that side is a single texel).
        const int x0 = std::min(2 * x, w - 1), x1 = std::min(2 * x + 1, w - 1);
        const int y0 = std::min(2 * y, h - 1), y1 = std::min(2 * y + 1, h - 1);
        const std::uint8_t* t[4] = {src + (static_cast<std::size_t>(y0) * w + x0) * 4, src + (static_cast<std::size_t>(y0) * w + x1) * 4,
                                    src + (static_cast<std::size_t>(y1) * w + x0) * 4, src + (static_cast<std::size_t>(y1) * w + x1) * 4};
        std::uint8_t* out = next.rgba.data() + (static_cast<std::size_t>(y) * next.width + x) * 4;
        for (int c = 0; c < 4; ++c) {
          if (srgb && c < 3) {
            float sum = 0.0f;
            for (const std::uint8_t* p : t) sum += decode[p[c]];
            out[c] = toByte(linearToSrgb(0.25f * sum));
          } else {
            const int sum = t[0][c] + t[1][c] + t[2][c] + t[3][c];
            out[c] = static_cast<std::uint8_t>((sum + 2) / 4);
          }
        }
      }
    levels.push_back(std::move(next));
    src = levels.back().rgba.data();
    w = levels.back().width;
    h = levels.back().height;
  }
  return levels;
}

}  // namespace gfx
