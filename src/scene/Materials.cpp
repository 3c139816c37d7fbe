#include "scene/Materials.h"

#include "scene/Hash.h"

#include <glm/glm.hpp>
#include <glm/gtc/noise.hpp>

#include <algorithm>
#include <cmath>

namespace scene {

namespace {

std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// Fractal periodic noise on the unit square, period 1 in both axes at every octave (so it tiles).
float tilingFbm(glm::vec2 uv, int baseFreq, int octaves) {
  float sum = 0.0f, amp = 0.5f, norm = 0.0f;
  int freq = baseFreq;
  for (int o = 0; o < octaves; ++o) {
    glm::vec2 p = uv * static_cast<float>(freq);
    sum += amp * glm::perlin(p, glm::vec2(static_cast<float>(freq)));
    norm += amp;
    amp *= 0.5f;
    freq *= 2;
  }
  return sum / norm;  // about [-1, 1]
}

Image blank(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(static_cast<std::size_t>(w) * h * 4, 255);
  return img;
}

}  // namespace

GroundMaterial makeGroundMaterial(int size) {
  // A meadow floor: dark soil and moss under a litter of dead grass (thatch: short straw-coloured
  // strokes lying every way), with a little grit. The tile is 3 m across (terrain.frag).
  GroundMaterial m{blank(size, size), blank(size, size), blank(size, size), blank(size, size)};
  std::vector<float> height(static_cast<std::size_t>(size) * size);
  std::vector<glm::vec3> colour(static_cast<std::size_t>(size) * size);
  std::vector<float> thatch(static_cast<std::size_t>(size) * size, 0.0f);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      glm::vec2 uv((x + 0.5f) / size, (y + 0.5f) / size);
      float soil = tilingFbm(uv, 4, 5);          // large patches of moss and bare soil
      float grit = tilingFbm(uv + 0.37f, 32, 3);  // clods
      height[static_cast<std::size_t>(y) * size + x] = 0.25f * grit + 0.4f * soil;
      float moss = glm::smoothstep(-0.35f, 0.15f, soil);
      glm::vec3 dirt(0.24f, 0.18f, 0.11f), mossy(0.19f, 0.27f, 0.09f);
      colour[static_cast<std::size_t>(y) * size + x] = glm::mix(dirt, mossy, moss) * (0.9f + 0.2f * grit);
    }
  // Thatch: strokes 9 to 28 cm long, wrapping at the borders.
  const int strokes = size * size / 40;
  for (int i = 0; i < strokes; ++i) {
    const std::uint32_t h = hash32(static_cast<std::uint32_t>(i) * 0x9E3779B9u + 0x51ED27u);
    const float cx = unitFloat(h) * size, cy = unitFloat(hash32(h)) * size;
    const float angle = unitFloat(hash32(h ^ 0xA5A5u)) * 6.2831853f;
    const float length = (0.03f + 0.06f * unitFloat(hash32(h ^ 0x5A5Au))) * size;
    const float shade = unitFloat(hash32(h ^ 0x3C3Cu));
    const glm::vec3 straw = glm::mix(glm::vec3(0.40f, 0.33f, 0.19f), glm::vec3(0.58f, 0.50f, 0.31f), shade);
    const int steps = static_cast<int>(length * 2.0f) + 1;
    for (int k = 0; k <= steps; ++k) {
      const float f = static_cast<float>(k) / static_cast<float>(steps) - 0.5f;
      const int x = static_cast<int>(std::floor(cx + std::cos(angle) * length * f));
      const int y = static_cast<int>(std::floor(cy + std::sin(angle) * length * f));
      const std::size_t at = static_cast<std::size_t>(((y % size) + size) % size) * size + ((x % size) + size) % size;
      colour[at] = glm::mix(colour[at], straw, 0.85f);
      thatch[at] = 1.0f;
      height[at] += 0.06f;
    }
  }
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const std::size_t at = static_cast<std::size_t>(y) * size + x;
      const glm::vec3 c = colour[at];
      std::uint8_t* a = m.albedo.at(x, y);
      a[0] = toByte(c.r); a[1] = toByte(c.g); a[2] = toByte(c.b); a[3] = 255;
      float rough = thatch[at] > 0.0f ? 0.7f : 0.88f;
      std::uint8_t* r = m.roughness.at(x, y);
      r[0] = r[1] = r[2] = toByte(rough);
    }
  // Normals and AO from the detail height, wrapping at the borders so the tile stays seamless.
  auto h = [&](int x, int y) { return height[static_cast<std::size_t>((y + size) % size) * size + (x + size) % size]; };
  const float bump = 3.0f;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      float dx = (h(x + 1, y) - h(x - 1, y)) * bump, dy = (h(x, y + 1) - h(x, y - 1)) * bump;
      glm::vec3 n = glm::normalize(glm::vec3(-dx, -dy, 1.0f));
      std::uint8_t* p = m.normal.at(x, y);
      p[0] = toByte(n.x * 0.5f + 0.5f); p[1] = toByte(n.y * 0.5f + 0.5f); p[2] = toByte(n.z * 0.5f + 0.5f);
      // Crevices (below the local average) are occluded.
      float avg = 0.0f;
      for (int j = -2; j <= 2; ++j)
        for (int i = -2; i <= 2; ++i) avg += h(x + i, y + j);
      avg /= 25.0f;
      float ao = std::clamp(1.0f - 2.5f * std::max(0.0f, avg - h(x, y)), 0.3f, 1.0f);
      std::uint8_t* o = m.occlusion.at(x, y);
      o[0] = o[1] = o[2] = toByte(ao);
    }
  return m;
}

GrassMaterial makeGrassMaterial(int w, int h) {
  GrassMaterial m{blank(w, h), blank(w, h)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float u = (x + 0.5f) / w, v = (y + 0.5f) / h;  // v: 0 at the root, 1 at the tip
      float across = std::abs(u - 0.5f) * 2.0f;     // 0 on the midrib, 1 at the edge
      glm::vec3 root(0.10f, 0.20f, 0.04f), middle(0.22f, 0.42f, 0.08f), tip(0.55f, 0.62f, 0.22f);
      glm::vec3 c = v < 0.6f ? glm::mix(root, middle, v / 0.6f) : glm::mix(middle, tip, (v - 0.6f) / 0.4f);
      c *= 1.0f + 0.12f * (1.0f - across);                        // lighter midrib
      c *= 0.94f + 0.06f * std::sin(u * 40.0f + v * 3.0f);         // fine veins
      std::uint8_t* a = m.albedo.at(x, y);
      a[0] = toByte(c.r); a[1] = toByte(c.g); a[2] = toByte(c.b);
      a[3] = toByte(1.0f - glm::smoothstep(0.92f, 1.0f, v) * across);  // the tip tapers
      float ao = 0.25f + 0.75f * glm::smoothstep(0.0f, 0.7f, v);  // dense roots are occluded
      float rough = 0.55f - 0.15f * (1.0f - across);
      float translucency = 0.35f + 0.45f * v;                     // thinner towards the tip
      std::uint8_t* p = m.material.at(x, y);
      p[0] = toByte(rough); p[1] = toByte(ao); p[2] = toByte(translucency); p[3] = 255;
    }
  return m;
}

}  // namespace scene
