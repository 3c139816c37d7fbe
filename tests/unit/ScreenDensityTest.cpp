// Bounded cost: the caps of scene/ScreenDensity.h leave ordinary meadows as the distance rule draws
// them and stop the drawn blades growing with bladeCount past what the screen can show.
#include "scene/ScreenDensity.h"


#include "scene/GrassField.h"
#include "scene/Meadow.h"
#include "scene/Settings.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace scene;

namespace {
// Instances planned for the camera's whole circle at the start (every tile within the grass distance).
std::int64_t drawnAround(std::int64_t bladeCount, float fieldSize, int sceneHeight) {
  Terrain terrain(1);
  GrassLayout layout(bladeCount, fieldSize, 1);
  Meadow meadow;
  const glm::dvec3 origin(0.0);
  const auto& tiles = meadow.around(terrain, 0.0, 0.0, kGrassDistance, origin, -1);
  const glm::mat4 everything = glm::ortho(-200.0f, 200.0f, -200.0f, 200.0f, -200.0f, 200.0f);
  const glm::vec3 eye(0, terrain.heightAt(0, 0) + kEyeHeight, 0);
  const ScreenDensity screen = ScreenDensity::forScreen(layout.density(), sceneHeight, 60.0f);
  std::int64_t drawn = 0;
  for (const auto& d : planTiles(layout, tiles, origin, Frustum(everything), eye, kGrassDistance, -1, screen)) drawn += d.count;
  return drawn;
}
}  // namespace

TEST(ScreenDensity, TheDefaultMeadowIsNotCapped) {
  // 250,000 blades in 100 m x 100 m at 720 lines: the distance rule alone, out to the grass distance.
  const ScreenDensity s = ScreenDensity::forScreen(25.0, 720, 60.0f);
  for (float d = 0.0f; d <= kGrassDistance; d += 0.25f) ASSERT_FLOAT_EQ(s.fraction(d), densityAt(d)) << d;
}

TEST(ScreenDensity, CapsFollowTheirFormulas) {
  const double rho = 1677.7216;  // 16,777,216 blades in 100 m x 100 m
  const ScreenDensity s = ScreenDensity::forScreen(rho, 720, 60.0f);
  // The canopy: kCanopyLayers blades along a view ray from eye height.
  EXPECT_NEAR(s.fraction(5.0f) * rho * kBladeSideArea * 5.0 / kEyeHeight, kCanopyLayers, 1e-3);
  // The pixel cap: kBladesPerPixel blades in a pixel's ground footprint at 80 m (720 lines, 60 degrees).
  const double d = 80.0, pixel = d * 2.0 * std::tan(glm::radians(30.0)) / 720.0;
  EXPECT_NEAR(s.fraction(80.0f) * rho * pixel * pixel * d / kEyeHeight, kBladesPerPixel, 1e-3);
  // Monotonic, never above the distance rule, and a lower resolution draws fewer far blades.
  const ScreenDensity low = ScreenDensity::forScreen(rho, 360, 60.0f);
  for (float x = 0.5f; x < 120.0f; x += 0.5f) {
    ASSERT_LE(s.fraction(x + 0.5f), s.fraction(x)) << x;
    ASSERT_LE(s.fraction(x), densityAt(x)) << x;
    ASSERT_LE(low.fraction(x), s.fraction(x)) << x;
  }
  EXPECT_LT(low.fraction(80.0f), s.fraction(80.0f));
  // No blades: nothing to cap (and no division by zero).
  EXPECT_FLOAT_EQ(ScreenDensity::forScreen(0.0, 720, 60.0f).fraction(50.0f), densityAt(50.0f));
}

TEST(ScreenDensity, DrawnBladesStopGrowingPastTheCap) {
  const std::int64_t m1 = drawnAround(1000000, 100.0f, 720);
  const std::int64_t m4 = drawnAround(4000000, 100.0f, 720);
  const std::int64_t m16 = drawnAround(kMaxBlades, 100.0f, 720);
  const std::int64_t densest = drawnAround(kMaxBlades, kMinTerrainSize, 720);  // 42,000 blades a square metre
  std::printf("drawn around the camera at 720 lines: 1M %lld, 4M %lld, 16.7M %lld, 16.7M in 20 m %lld\n",
              static_cast<long long>(m1), static_cast<long long>(m4), static_cast<long long>(m16),
              static_cast<long long>(densest));
  EXPECT_LT(m16, m1 * 2);       // 16.8 times the blades, less than twice the instances
  EXPECT_LT(m16, m4 * 1.3);     // past the cap the count hardly grows
  EXPECT_LT(densest, m16 * 1.1);
  EXPECT_GT(m4, m1);            // below the cap more blades are still more blades
}
