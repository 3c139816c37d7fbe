// Settings parsing and clamping: the one parser behind URL parameters, window.grass.set and --set.
#include "scene/Settings.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scene;

TEST(Settings, AppliesValidValues) {
  Settings s;
  std::string w;
  EXPECT_EQ(setSetting(s, "lightPitch", "45", &w), SetResult::Applied);
  EXPECT_FLOAT_EQ(s.lightPitch, 45.0f);
  EXPECT_EQ(setSetting(s, "bladeCount", "200000", &w), SetResult::Applied);
  EXPECT_EQ(s.bladeCount, 200000);
  EXPECT_EQ(setSetting(s, "shadows", "false", &w), SetResult::Applied);
  EXPECT_FALSE(s.shadows);
  EXPECT_EQ(setSetting(s, "lightColor", "#ff8000", &w), SetResult::Applied);
  EXPECT_FLOAT_EQ(s.lightColor.x, 1.0f);
  EXPECT_NEAR(s.lightColor.y, 128.0f / 255.0f, 1e-6);
  EXPECT_FLOAT_EQ(s.lightColor.z, 0.0f);
  EXPECT_EQ(setSetting(s, "lightType", "point", &w), SetResult::Applied);
  EXPECT_EQ(s.lightType, LightType::Point);
  EXPECT_EQ(setSetting(s, "pointLightPosition", "1,2,3", &w), SetResult::Applied);
  EXPECT_EQ(s.pointLightPosition, (grass::Float3{1, 2, 3}));
}

TEST(Settings, ClampsOutOfRange) {
  Settings s;
  std::string w;
  EXPECT_EQ(setSetting(s, "ambientOcclusion", "7", &w), SetResult::Clamped);
  EXPECT_FLOAT_EQ(s.ambientOcclusion, 1.0f);
  EXPECT_NE(w.find("ambientOcclusion"), std::string::npos);
  EXPECT_EQ(setSetting(s, "bladeCount", "1e12", &w), SetResult::Clamped);
  EXPECT_EQ(s.bladeCount, kMaxBlades);
  EXPECT_EQ(setSetting(s, "bladeCount", "-5", &w), SetResult::Clamped);
  EXPECT_EQ(s.bladeCount, 0);
  EXPECT_EQ(setSetting(s, "lightPitch", "-1e300", &w), SetResult::Clamped);
  EXPECT_FLOAT_EQ(s.lightPitch, -90.0f);  // below the horizon: the sun at night
}

TEST(Settings, InvalidValuesLeaveTheSettingUnchanged) {
  Settings s;
  const Settings before = s;
  std::string w;
  for (const char* bad : {"", "abc", "NaN", "Infinity", "-inf", "1.5.2", "12px", "0x", " "}) {
    EXPECT_EQ(setSetting(s, "lightIntensity", bad, &w), SetResult::Invalid) << bad;
    EXPECT_FALSE(w.empty());
  }
  EXPECT_EQ(setSetting(s, "bladeCount", "2.5", &w), SetResult::Invalid);
  EXPECT_EQ(setSetting(s, "shadows", "maybe", &w), SetResult::Invalid);
  EXPECT_EQ(setSetting(s, "skyColor", "#12345", &w), SetResult::Invalid);
  EXPECT_EQ(setSetting(s, "skyColor", "#gg0000", &w), SetResult::Invalid);
  EXPECT_EQ(setSetting(s, "lightType", "laser", &w), SetResult::Invalid);
  EXPECT_EQ(setSetting(s, "pointLightPosition", "1,2", &w), SetResult::Invalid);
  EXPECT_EQ(setSetting(s, "seed", std::string(1000, '9'), &w), SetResult::Invalid);
  EXPECT_EQ(s, before);
}

TEST(Settings, UnknownNamesAreReported) {
  Settings s;
  std::string w;
  EXPECT_EQ(setSetting(s, "bladeCnt", "5", &w), SetResult::Unknown);
  EXPECT_NE(w.find("bladeCnt"), std::string::npos);
  EXPECT_EQ(s, Settings{});
}

TEST(Settings, AppliesUrlQueries) {
  Settings s;
  auto warnings = applySettings(s, "bladeCount=1000&skyColor=%23102030&shadows=off&nope=1", true);
  EXPECT_EQ(s.bladeCount, 1000);
  EXPECT_EQ(formatColor(s.skyColor), "#102030");
  EXPECT_FALSE(s.shadows);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("nope"), std::string::npos);
}

TEST(Settings, JsonListsEverySettingAndRoundTrips) {
  Settings s;
  s.lightColor = {1.0f, 0.5f, 0.25f};
  std::string json = toJson(s);
  for (const auto& name : settingNames()) EXPECT_NE(json.find("\"" + name + "\":"), std::string::npos) << name;
  EXPECT_NE(json.find("\"lightColor\":\"#ff8040\""), std::string::npos);
  EXPECT_NE(json.find("\"shadows\":true"), std::string::npos);
}

TEST(Settings, ColorsParseWithOrWithoutHash) {
  grass::Float3 c;
  EXPECT_TRUE(parseColor("#a0b0c0", c));
  EXPECT_EQ(formatColor(c), "#a0b0c0");
  EXPECT_TRUE(parseColor("A0B0C0", c));
  EXPECT_EQ(formatColor(c), "#a0b0c0");
  EXPECT_FALSE(parseColor("#a0b0c", c));
  EXPECT_FALSE(parseColor("red", c));
}

TEST(Settings, ImageQualitySettings) {
  Settings s;
  std::string w;
  EXPECT_EQ(s.antiAliasing, AntiAliasing::Fxaa);
  EXPECT_TRUE(s.bladeTransparency);
  EXPECT_FLOAT_EQ(s.renderScale, 1.0f);
  EXPECT_EQ(setSetting(s, "antiAliasing", "taa", &w), SetResult::Applied);
  EXPECT_EQ(s.antiAliasing, AntiAliasing::Taa);
  EXPECT_EQ(setSetting(s, "antiAliasing", "off", &w), SetResult::Applied);
  EXPECT_EQ(s.antiAliasing, AntiAliasing::Off);
  EXPECT_EQ(setSetting(s, "antiAliasing", "msaa", &w), SetResult::Invalid);
  EXPECT_NE(w.find("antiAliasing"), std::string::npos);
  EXPECT_EQ(s.antiAliasing, AntiAliasing::Off);
  EXPECT_EQ(setSetting(s, "bladeTransparency", "off", &w), SetResult::Applied);
  EXPECT_FALSE(s.bladeTransparency);
  EXPECT_EQ(setSetting(s, "bladeTransparency", "half", &w), SetResult::Invalid);
  EXPECT_EQ(setSetting(s, "renderScale", "0.5", &w), SetResult::Applied);
  EXPECT_FLOAT_EQ(s.renderScale, 0.5f);
  EXPECT_EQ(setSetting(s, "renderScale", "0.1", &w), SetResult::Clamped);
  EXPECT_FLOAT_EQ(s.renderScale, kMinRenderScale);
  EXPECT_EQ(setSetting(s, "renderScale", "3", &w), SetResult::Clamped);
  EXPECT_FLOAT_EQ(s.renderScale, kMaxRenderScale);
  EXPECT_NE(w.find("renderScale"), std::string::npos);
  EXPECT_EQ(setSetting(s, "renderScale", "big", &w), SetResult::Invalid);
  EXPECT_FLOAT_EQ(s.renderScale, kMaxRenderScale);
  // Through the query parser (URL, window.grass.set and --set all use it), one warning per bad value.
  Settings q;
  auto warnings = applySettings(q, "antiAliasing=taa&bladeTransparency=false&renderScale=9", true);
  EXPECT_EQ(q.antiAliasing, AntiAliasing::Taa);
  EXPECT_FALSE(q.bladeTransparency);
  EXPECT_FLOAT_EQ(q.renderScale, kMaxRenderScale);
  ASSERT_EQ(warnings.size(), 1u);
  std::string json = toJson(q);
  EXPECT_NE(json.find("\"antiAliasing\":\"taa\""), std::string::npos);
  EXPECT_NE(json.find("\"bladeTransparency\":false"), std::string::npos);
  EXPECT_NE(json.find("\"renderScale\":2"), std::string::npos);
}

TEST(Settings, CascadesDebugAndTrampling) {
  Settings s;
  std::string w;
  EXPECT_GE(s.shadowCascades, 1);
  EXPECT_LE(s.shadowCascades, 4);
  EXPECT_FALSE(s.shadowDebug);
  EXPECT_TRUE(s.trampling);
  EXPECT_EQ(setSetting(s, "shadowCascades", "1", &w), SetResult::Applied);
  EXPECT_EQ(s.shadowCascades, 1);
  EXPECT_EQ(setSetting(s, "shadowCascades", "9", &w), SetResult::Clamped);
  EXPECT_EQ(s.shadowCascades, 4);
  EXPECT_NE(w.find("shadowCascades"), std::string::npos);
  EXPECT_EQ(setSetting(s, "shadowCascades", "0", &w), SetResult::Clamped);
  EXPECT_EQ(s.shadowCascades, 1);
  EXPECT_EQ(setSetting(s, "shadowCascades", "2.5", &w), SetResult::Invalid);
  EXPECT_EQ(s.shadowCascades, 1);
  EXPECT_EQ(setSetting(s, "shadowDebug", "on", &w), SetResult::Applied);
  EXPECT_TRUE(s.shadowDebug);
  EXPECT_EQ(setSetting(s, "trampling", "false", &w), SetResult::Applied);
  EXPECT_FALSE(s.trampling);
  EXPECT_EQ(setSetting(s, "trampling", "sometimes", &w), SetResult::Invalid);
  EXPECT_FALSE(s.trampling);
  Settings d;
  EXPECT_NE(s, d);
  auto warnings = applySettings(d, "shadowCascades=3&shadowDebug=true&trampling=off", true);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(d.shadowCascades, 3);
  EXPECT_TRUE(d.shadowDebug);
  EXPECT_FALSE(d.trampling);
}

TEST(Settings, LegacyPasses) {
  Settings s;
  std::string w;
  EXPECT_FALSE(s.legacyPasses);
  EXPECT_EQ(setSetting(s, "legacyPasses", "true", &w), SetResult::Applied);
  EXPECT_TRUE(s.legacyPasses);
  EXPECT_NE(s, Settings());
  EXPECT_EQ(setSetting(s, "legacyPasses", "maybe", &w), SetResult::Invalid);
  EXPECT_TRUE(s.legacyPasses);
  EXPECT_NE(toJson(s).find("\"legacyPasses\":true"), std::string::npos);
}
