// The quality levels: their order, that `high` is the defaults with more blades, that the setting applies a level and
// turns 'custom' when one of the level's settings is changed by hand.
#include "scene/Quality.h"

#include <gtest/gtest.h>

using namespace scene;

TEST(Quality, LevelsAreOrderedCheapestFirst) {
  const auto& levels = qualityLevels();
  ASSERT_EQ(levels.size(), 4u);
  EXPECT_STREQ(levels[0].name, "low");
  EXPECT_STREQ(levels[3].name, "ultra");
  for (std::size_t i = 1; i < levels.size(); ++i) {
    EXPECT_GE(levels[i].renderScale, levels[i - 1].renderScale) << levels[i].name;
    EXPECT_GE(levels[i].shadowMapSize, levels[i - 1].shadowMapSize) << levels[i].name;
    EXPECT_GE(levels[i].shadowCascades, levels[i - 1].shadowCascades) << levels[i].name;
    EXPECT_GE(static_cast<int>(levels[i].antiAliasing), static_cast<int>(levels[i - 1].antiAliasing)) << levels[i].name;
    EXPECT_GE(levels[i].bladeCount, levels[i - 1].bladeCount) << levels[i].name;
  }
  for (const auto& level : levels) {
    EXPECT_LE(level.minAutoScale, level.renderScale) << level.name;
    EXPECT_GE(level.minAutoScale, kMinRenderScale) << level.name;
    // A slow machine keeps a dense meadow: no level is sparser than the defaults.
    EXPECT_GE(level.bladeCount, Settings{}.bladeCount) << level.name;
  }
}

TEST(Quality, HighIsTheDefaultsWithADenserMeadow) {
  // The fixed defaults (tests, the benchmark) keep 250,000 blades, so they are no level.
  Settings s;
  EXPECT_EQ(qualityOf(s), Quality::Custom);
  applyQuality(s, Quality::High);
  EXPECT_GT(s.bladeCount, Settings{}.bladeCount);
  s.bladeCount = Settings{}.bladeCount;
  EXPECT_EQ(s, Settings{});
}

TEST(Quality, EachLevelIsRecognisedAlsoWithAutoScale) {
  for (const auto& level : qualityLevels()) {
    Settings s;
    applyQuality(s, level.id);
    EXPECT_EQ(qualityOf(s), level.id) << level.name;
    // renderScale=auto keeps to the level's range: the other settings alone tell the levels apart.
    s.renderScaleAuto = true;
    s.renderScale = 0.3f;
    EXPECT_EQ(qualityOf(s), level.id) << level.name;
  }
}

TEST(Quality, TheSettingAppliesALevelAndTurnsCustomByHand) {
  Settings s;
  std::string w;
  EXPECT_EQ(setSetting(s, "quality", "low", &w), SetResult::Applied);
  EXPECT_EQ(s.renderScale, qualityLevel(Quality::Low).renderScale);
  EXPECT_EQ(s.shadowMapSize, qualityLevel(Quality::Low).shadowMapSize);
  EXPECT_EQ(s.contactShadows, qualityLevel(Quality::Low).contactShadows);
  EXPECT_NE(toJson(s).find("\"quality\":\"low\""), std::string::npos) << toJson(s);
  EXPECT_EQ(setSetting(s, "shadowMapSize", "4096", &w), SetResult::Applied);
  EXPECT_EQ(qualityOf(s), Quality::Custom);
  EXPECT_NE(toJson(s).find("\"quality\":\"custom\""), std::string::npos);
  // 'custom' is accepted and changes nothing (a stored record or a link may hold it).
  Settings before = s;
  EXPECT_EQ(setSetting(s, "quality", "custom", &w), SetResult::Applied);
  EXPECT_EQ(s, before);
  EXPECT_EQ(setSetting(s, "quality", "extreme", &w), SetResult::Invalid);
  EXPECT_EQ(s, before);
  EXPECT_NE(w.find("quality"), std::string::npos);
  // The level first, then what was changed after it: the order toJson (and so a link) writes them.
  Settings t;
  EXPECT_TRUE(applySettings(t, "quality=ultra&bladeCount=300000", true).empty());
  EXPECT_EQ(t.shadowCascades, qualityLevel(Quality::Ultra).shadowCascades);
  EXPECT_EQ(t.bladeCount, 300000);
  EXPECT_EQ(settingNames().front(), "quality");
}

TEST(Quality, RenderScaleTakesAutoAndNumbersAsBefore) {
  Settings s;
  std::string w;
  EXPECT_EQ(setSetting(s, "renderScale", "auto", &w), SetResult::Applied);
  EXPECT_TRUE(s.renderScaleAuto);
  EXPECT_NE(toJson(s).find("\"renderScale\":\"auto\""), std::string::npos);
  // A level keeps auto on (within its range).
  EXPECT_EQ(setSetting(s, "quality", "medium", &w), SetResult::Applied);
  EXPECT_TRUE(s.renderScaleAuto);
  EXPECT_EQ(qualityOf(s), Quality::Medium);
  EXPECT_EQ(setSetting(s, "renderScale", "0.75", &w), SetResult::Applied);
  EXPECT_FALSE(s.renderScaleAuto);
  EXPECT_FLOAT_EQ(s.renderScale, 0.75f);
  EXPECT_NE(toJson(s).find("\"renderScale\":0.75"), std::string::npos);
  EXPECT_EQ(setSetting(s, "renderScale", "9", &w), SetResult::Clamped);
  EXPECT_FLOAT_EQ(s.renderScale, kMaxRenderScale);
  EXPECT_EQ(setSetting(s, "renderScale", "auto", &w), SetResult::Applied);
  EXPECT_EQ(setSetting(s, "renderScale", "big", &w), SetResult::Invalid);
  EXPECT_TRUE(s.renderScaleAuto) << "an invalid value leaves the setting";
  EXPECT_NE(w.find("expected a number or auto"), std::string::npos) << w;
  EXPECT_EQ(setSetting(s, "targetFrameMs", "5000", &w), SetResult::Clamped);
  EXPECT_FLOAT_EQ(s.targetFrameMs, kMaxTargetFrameMs);
}
