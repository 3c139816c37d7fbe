// Water (Settings::waterLevel): the setting's words and numbers; the waves keep their place in the
// world when the render origin steps and their slopes' spread follows the wind; and the library
// answers for it: no grass under the water (grassAt 0, fading in over the shore), the walker's
// surface on the water, the ground's height unchanged.
#include <grass/Meadow.h>

#include "scene/Water.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

TEST(Water, TheSettingTakesMetresOrOff) {
  grass::Settings s;
  EXPECT_FALSE(s.water);
  std::string why;
  EXPECT_EQ(grass::setSetting(s, "waterLevel", "-3.5", &why), grass::SetResult::Applied);
  EXPECT_TRUE(s.water);
  EXPECT_FLOAT_EQ(s.waterLevel, -3.5f);
  EXPECT_NE(grass::toJson(s).find("\"waterLevel\":-3.5"), std::string::npos) << grass::toJson(s);
  EXPECT_EQ(grass::setSetting(s, "waterLevel", "off", &why), grass::SetResult::Applied);
  EXPECT_FALSE(s.water);
  EXPECT_NE(grass::toJson(s).find("\"waterLevel\":\"off\""), std::string::npos) << grass::toJson(s);
  EXPECT_EQ(grass::setSetting(s, "waterLevel", "deep", &why), grass::SetResult::Invalid);
  EXPECT_NE(why.find("off"), std::string::npos) << why;
  EXPECT_FALSE(s.water);  // a bad value changes nothing
  EXPECT_EQ(grass::setSetting(s, "waterLevel", "20000", &why), grass::SetResult::Clamped);
  EXPECT_TRUE(s.water);
  EXPECT_FLOAT_EQ(s.waterLevel, 12000.0f);
  EXPECT_NE(why.find("clamped"), std::string::npos) << why;
  grass::Settings a, b;
  b.waterLevel = 5.0f;  // the level of water that is off still makes another record
  EXPECT_NE(a, b);
}

TEST(Water, TheWavesStayInTheWorldWhenTheOriginSteps) {
  const glm::dvec2 heading(0.6, 0.8);
  const glm::dvec3 o1(0.0), o2(320.0, 0.0, -640.0);
  const auto w1 = scene::waterWaves(heading, 5.0f, 123.4, o1);
  const auto w2 = scene::waterWaves(heading, 5.0f, 123.4, o2);
  for (double x : {1.0, 300.5, 517.25})
    for (double z : {-2.0, -600.75}) {
      const glm::vec2 a = scene::waveSlopeAt(w1, o1, x, z), b = scene::waveSlopeAt(w2, o2, x, z);
      EXPECT_NEAR(a.x, b.x, 2e-4f);
      EXPECT_NEAR(a.y, b.y, 2e-4f);
    }
  // Time moves them; the longest wave travels along the wind.
  const auto later = scene::waterWaves(heading, 5.0f, 124.4, o1);
  EXPECT_GT(glm::length(scene::waveSlopeAt(later, o1, 1.0, -2.0) - scene::waveSlopeAt(w1, o1, 1.0, -2.0)), 1e-3f);
  EXPECT_NEAR(glm::dot(glm::normalize(w1[0].k), glm::vec2(heading)), 1.0f, 1e-5f);
}

TEST(Water, TheSlopesSpreadWithTheWind) {
  // The mean square slope over a patch, against Cox and Munk's 0.00512 per m/s (plus calm's 0.0004).
  for (float wind : {0.0f, 4.0f, 12.0f}) {
    const auto waves = scene::waterWaves(glm::dvec2(1.0, 0.0), wind, 0.0, glm::dvec3(0.0));
    double sum = 0.0;
    int n = 0;
    for (int i = 0; i < 200; ++i)
      for (int j = 0; j < 200; ++j) {
        const glm::vec2 g = scene::waveSlopeAt(waves, glm::dvec3(0.0), i * 0.173, j * 0.191);
        sum += glm::dot(g, g);
        ++n;
      }
    const double expected = 0.0004 + 0.00512 * wind;
    EXPECT_NEAR(sum / n, expected, 0.15 * expected) << "wind " << wind;
  }
}

TEST(Water, NoGrassUnderTheWaterAndTheWalkerStandsOnIt) {
  grass::Meadow m;
  m.settings().heightmapSize = 200.0f;
  m.settings().heightmapEdge = grass::HeightmapEdge::Flat;
  m.settings().terrainDetail = 0.0f;
  // A ramp from 0 m in the west to 20 m in the east (column 0 is the west, at +x).
  const int n = 21;
  std::vector<float> ramp(static_cast<std::size_t>(n) * n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) ramp[static_cast<std::size_t>(r) * n + c] = static_cast<float>(c);
  ASSERT_EQ(m.setHeightmap(ramp.data(), n, n), "");
  // x = 100 - 10 * height: the ramp's height h lies at x = 100 - 10 h.
  const auto xAt = [](double h) { return 100.0 - 10.0 * h; };
  ASSERT_NEAR(m.heightAt(xAt(5.0), 0.0), 5.0f, 1e-3f);
  EXPECT_FLOAT_EQ(m.grassAt(xAt(5.0), 0.0).density, 1.0f);
  m.settings().waterLevel = 8.0f;
  EXPECT_FLOAT_EQ(m.grassAt(xAt(5.0), 0.0).density, 1.0f);  // off: the level alone does nothing
  m.settings().water = true;
  EXPECT_FLOAT_EQ(m.grassAt(xAt(5.0), 0.0).density, 0.0f);   // 3 m under
  EXPECT_FLOAT_EQ(m.grassAt(xAt(8.02), 0.0).density, 0.0f);  // 2 cm above: the bare shore
  const float mid = m.grassAt(xAt(8.2), 0.0).density;        // the shore's blades coming in
  EXPECT_GT(mid, 0.2f);
  EXPECT_LT(mid, 0.8f);
  EXPECT_FLOAT_EQ(m.grassAt(xAt(9.0), 0.0).density, 1.0f);
  EXPECT_FLOAT_EQ(m.grassAt(xAt(5.0), 0.0).height, 0.0f);
  // The ground stays where it is; where one stands is the surface over it.
  EXPECT_NEAR(m.heightAt(xAt(5.0), 0.0), 5.0f, 1e-3f);
  EXPECT_NEAR(m.surfaceAt(xAt(5.0), 0.0), 8.0f, 1e-4f);
  EXPECT_NEAR(m.surfaceAt(xAt(12.0), 0.0), 12.0f, 1e-3f);
  m.settings().water = false;
  EXPECT_NEAR(m.surfaceAt(xAt(5.0), 0.0), 5.0f, 1e-3f);
}

}  // namespace
