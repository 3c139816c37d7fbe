// Rain and what it leaves (scene/Weather.h): the overcast it brings, the grey sky's light against
// the clear day's, the drops' count and velocity, and the meadow's wetness over the clock (wet
// within half a minute of a downpour, dry a few minutes after it stops).
#include "scene/Settings.h"
#include "scene/Sky.h"
#include "scene/Weather.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scene;

TEST(Rain, OvercastClosesTheSky) {
  Settings s;
  EXPECT_EQ(overcastOf(0.0f), 0.0f);
  EXPECT_EQ(cloudCoverOf(s), s.cloudCover);  // no rain: the cover as set, bit for bit
  s.rain = 0.1f;
  EXPECT_GT(overcastOf(s.rain), 0.0f);
  EXPECT_GT(cloudCoverOf(s), s.cloudCover);
  s.rain = 0.5f;
  EXPECT_EQ(overcastOf(s.rain), 1.0f);
  EXPECT_EQ(cloudCoverOf(s), 1.0f);
  s.cloudCover = 0.0f;
  EXPECT_EQ(cloudCoverOf(s), 1.0f);  // a clear sky closes over too
  for (float r = 0.0f; r < 1.0f; r += 0.05f) EXPECT_LE(overcastOf(r), overcastOf(r + 0.05f)) << r;
}

TEST(Rain, TheOvercastIsGreyAndDimmerInADownpour) {
  Settings drizzle, downpour;
  drizzle.rain = 0.5f;
  downpour.rain = 1.0f;
  const SkyLight sky = skyLight(drizzle);
  const Overcast a = overcastFor(drizzle, sky), b = overcastFor(downpour, sky);
  EXPECT_EQ(a.amount, 1.0f);
  // Grey: within 10 % between the channels, a touch blue.
  EXPECT_GT(a.zenith.b, a.zenith.r);
  EXPECT_LT(a.zenith.b / a.zenith.r, 1.1f);
  EXPECT_LT(b.zenith.g, a.zenith.g);
  // A level surface under it (5/6 pi Lz) gets kOvercastAdapt times the clear day's metered light
  // less the downpour's fifth, all of it diffuse.
  const float level = 5.0f / 6.0f * 3.14159265f * b.zenith.g / 0.97f;
  EXPECT_NEAR(level / (sky.exposure * sky.illuminance), kOvercastAdapt * 0.8f, 1e-3f);
  // Clouds under rain stop more of the sun than fair-weather cumulus.
  EXPECT_GT(b.block, overcastFor(Settings{}, sky).block);
  EXPECT_LT(b.block, 1.0f);
}

TEST(Rain, DropsFallAndDriftWithTheWind) {
  Settings s;
  EXPECT_EQ(rainDrops(0.0f), 0);
  EXPECT_EQ(rainDrops(1.0f), kMaxRainDrops);
  EXPECT_EQ(rainDrops(0.5f), kMaxRainDrops / 2);
  EXPECT_EQ(rainDrops(7.0f), kMaxRainDrops);  // clamped
  s.windSpeed = 4.0f;
  s.windDirection = 90.0f;  // towards +X
  glm::vec3 v = rainVelocity(s);
  EXPECT_NEAR(v.x, 4.0f, 1e-5f);
  EXPECT_NEAR(v.z, 0.0f, 1e-5f);
  EXPECT_EQ(v.y, -kRainFallSpeed);
  s.windDirection = -90.0f;
  EXPECT_NEAR(rainVelocity(s).x, -4.0f, 1e-5f);
  s.windSpeed = 0.0f;
  v = rainVelocity(s);
  EXPECT_EQ(glm::length(glm::vec2(v.x, v.z)), 0.0f);
}

TEST(Rain, TheMeadowWetsAndDries) {
  EXPECT_EQ(wetnessFor(0.0f), 0.0f);
  EXPECT_EQ(wetnessFor(1.0f), 1.0f);
  EXPECT_NEAR(wetnessFor(0.15f), 0.5f, 1e-6f);  // a drizzle wets it half
  // A downpour soaks a dry meadow within half a minute.
  EXPECT_GT(wetnessAfter(0.0f, 1.0f, 30.0), 0.9f);
  EXPECT_LT(wetnessAfter(0.0f, 1.0f, 5.0), 0.5f);
  // It dries over minutes: about half after one, under a tenth after four.
  const float oneMinute = wetnessAfter(1.0f, 0.0f, 60.0);
  EXPECT_NEAR(oneMinute, std::exp(-60.0f / kDryingSeconds), 1e-6f);
  EXPECT_GT(oneMinute, 0.3f);
  EXPECT_LT(wetnessAfter(1.0f, 0.0f, 240.0), 0.1f);
  // Steps add up: four minutes in 0.25 s frames dry it as far as one step of four minutes.
  float w = 1.0f;
  for (int i = 0; i < 960; ++i) w = wetnessAfter(w, 0.0f, 0.25);
  EXPECT_NEAR(w, wetnessAfter(1.0f, 0.0f, 240.0), 1e-4f);
  // A clock held still (or stepped back) changes nothing.
  EXPECT_EQ(wetnessAfter(0.4f, 0.0f, 0.0), 0.4f);
  EXPECT_EQ(wetnessAfter(0.4f, 1.0f, -5.0), 0.4f);
}

TEST(Rain, RainIsASetting) {
  grass::Settings s;
  std::string why;
  EXPECT_EQ(s.rain, 0.0f);
  EXPECT_EQ(setSetting(s, "rain", "0.6", &why), SetResult::Applied);
  EXPECT_EQ(s.rain, 0.6f);
  EXPECT_EQ(setSetting(s, "rain", "2", &why), SetResult::Clamped);
  EXPECT_EQ(s.rain, 1.0f);
  EXPECT_EQ(setSetting(s, "rain", "heavy", &why), SetResult::Invalid);
  EXPECT_EQ(s.rain, 1.0f);
  EXPECT_NE(toJson(s).find("\"rain\":1"), std::string::npos);
}
