#include "scene/Clumps.h"

#include "scene/Hash.h"

#include <algorithm>
#include <cmath>

namespace scene {

namespace {
constexpr int kCells = static_cast<int>(kClumpMapMetres / kClumpCellMetres);  // per period

std::uint32_t cellHash(int i, int j, std::uint32_t seed) {
  const int wi = ((i % kCells) + kCells) % kCells, wj = ((j % kCells) + kCells) % kCells;  // the map tiles
  return hash32(static_cast<std::uint32_t>(wi) * 0x27D4EB2Fu ^ hash32(static_cast<std::uint32_t>(wj) * 0x165667B1u ^ seed ^ 0xC1u));
}

// The jittered centre of grid cell (i, j), in metres.
void cellCentre(int i, int j, std::uint32_t seed, float& x, float& z, std::uint32_t& h) {
  h = cellHash(i, j, seed);
  // Jitter within 80 % of the cell, so neighbouring centres never coincide.
  x = (static_cast<float>(i) + 0.1f + 0.8f * unitFloat(h)) * kClumpCellMetres;
  z = (static_cast<float>(j) + 0.1f + 0.8f * unitFloat(hash32(h))) * kClumpCellMetres;
}

float smooth(float t) { return t * t * (3.0f - 2.0f * t); }

// Value noise that tiles every `period` lattice cells.
float valueNoise(float x, float z, int period, std::uint32_t seed) {
  const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(z));
  const float fx = smooth(x - static_cast<float>(i)), fz = smooth(z - static_cast<float>(j));
  auto v = [&](int a, int b) {
    const int wa = ((a % period) + period) % period, wb = ((b % period) + period) % period;
    return unitFloat(hash32(static_cast<std::uint32_t>(wa) * 0x9E3779B1u ^ hash32(static_cast<std::uint32_t>(wb) ^ seed)));
  };
  const float a = v(i, j) + (v(i + 1, j) - v(i, j)) * fx;
  const float b = v(i, j + 1) + (v(i + 1, j + 1) - v(i, j + 1)) * fx;
  return a + (b - a) * fz;
}

std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v * 255.0f), 0l, 255l)); }
}  // namespace

void nearestClump(float x, float z, std::uint32_t seed, float& cx, float& cz, std::uint32_t& hash) {
  const int i = static_cast<int>(std::floor(x / kClumpCellMetres)), j = static_cast<int>(std::floor(z / kClumpCellMetres));
  float best = 1e30f;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      float px, pz;
      std::uint32_t h;
      cellCentre(i + di, j + dj, seed, px, pz, h);
      const float d = (px - x) * (px - x) + (pz - z) * (pz - z);
      if (d < best) {
        best = d;
        cx = px;
        cz = pz;
        hash = h;
      }
    }
}

MeadowMaps makeMeadowMaps(std::uint32_t seed) {
  MeadowMaps m;
  m.clumps.resize(static_cast<std::size_t>(kClumpMapTexels) * kClumpMapTexels * 4);
  const float texel = kClumpMapMetres / static_cast<float>(kClumpMapTexels);
  for (int y = 0; y < kClumpMapTexels; ++y)
    for (int x = 0; x < kClumpMapTexels; ++x) {
      const float wx = (static_cast<float>(x) + 0.5f) * texel, wz = (static_cast<float>(y) + 0.5f) * texel;
      float cx = 0, cz = 0;
      std::uint32_t h = 0;
      nearestClump(wx, wz, seed, cx, cz, h);
      std::uint8_t* p = &m.clumps[(static_cast<std::size_t>(y) * kClumpMapTexels + x) * 4];
      p[0] = toByte((cx - wx) / kClumpOffsetRange + 0.5f);
      p[1] = toByte((cz - wz) / kClumpOffsetRange + 0.5f);
      p[2] = static_cast<std::uint8_t>(h >> 24);
      p[3] = static_cast<std::uint8_t>(h >> 16);
    }
  m.patches.resize(static_cast<std::size_t>(kPatchMapTexels) * kPatchMapTexels * 4);
  const float ptexel = kPatchMapMetres / static_cast<float>(kPatchMapTexels);
  for (int y = 0; y < kPatchMapTexels; ++y)
    for (int x = 0; x < kPatchMapTexels; ++x) {
      const float wx = static_cast<float>(x) * ptexel, wz = static_cast<float>(y) * ptexel;
      // Lattices of 12 m and 32 m (32 and 12 cells per period: both divide it, so the map tiles).
      const float dry = valueNoise(wx / 12.0f, wz / 12.0f, 32, seed ^ 0xD2u);
      const float lush = valueNoise(wx / 32.0f, wz / 32.0f, 12, seed ^ 0x1Au);
      std::uint8_t* p = &m.patches[(static_cast<std::size_t>(y) * kPatchMapTexels + x) * 4];
      p[0] = toByte(dry);
      p[1] = toByte(lush);
      p[2] = 0;
      p[3] = 255;
    }
  return m;
}

}  // namespace scene
