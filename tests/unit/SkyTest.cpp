// The day and the air (scene/Sky.h): the sun's path at the equinox (east at six, due south and
// 90 - latitude high at noon, west at six in the evening), the settings that place it, the clock,
// the air's transmittance (a low sun reddens and dims), the exposure (night brighter exposed than
// day, yet darker on the screen), the moon taking over, and the weather noise's equalised values.
#include "scene/Light.h"
#include "scene/Settings.h"
#include "scene/Sky.h"
#include "scene/WeatherNoise.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace scene;

namespace {
constexpr float kEps = 1e-4f;
float redOverBlue(const glm::vec3& c) { return c.r / c.b; }
}  // namespace

TEST(SunPath, RisesEastPeaksSouthSetsWest) {
  const float lat = 52.5f;
  const glm::vec3 dawn = sunDirection(6.0f, lat), noon = sunDirection(12.0f, lat), dusk = sunDirection(18.0f, lat);
  // East is -X, south -Z, west +X; at the equinox the sun rises and sets on the horizon due east
  // and west.
  EXPECT_NEAR(dawn.y, 0.0f, kEps);
  EXPECT_NEAR(dawn.x, -1.0f, kEps);
  EXPECT_NEAR(dusk.y, 0.0f, kEps);
  EXPECT_NEAR(dusk.x, 1.0f, kEps);
  EXPECT_NEAR(noon.x, 0.0f, kEps);
  EXPECT_LT(noon.z, 0.0f);
  EXPECT_NEAR(pitchYawOf(noon).x, 90.0f - lat, 1e-3f);
  EXPECT_NEAR(pitchYawOf(noon).y, 0.0f, 1e-3f);
  // Morning sun in the south-east (yaw < 0), afternoon in the south-west, symmetric about noon.
  const glm::vec2 am = pitchYawOf(sunDirection(9.0f, lat)), pm = pitchYawOf(sunDirection(15.0f, lat));
  EXPECT_LT(am.y, 0.0f);
  EXPECT_NEAR(am.x, pm.x, 1e-3f);
  EXPECT_NEAR(am.y, -pm.y, 1e-3f);
  // Midnight: as far below the horizon as noon is above it; the full moon stands where the sun did.
  EXPECT_NEAR(pitchYawOf(sunDirection(0.0f, lat)).x, -(90.0f - lat), 1e-3f);
  EXPECT_NEAR(glm::distance(moonDirection(0.0f, lat), noon), 0.0f, kEps);
  // South of the equator the noon sun stands in the north.
  EXPECT_GT(sunDirection(12.0f, -30.0f).z, 0.0f);
}

TEST(SunPath, PitchYawRoundTripsThroughTheLightsDirection) {
  for (float h = 0.5f; h < 24.0f; h += 1.7f) {
    const glm::vec3 d = sunDirection(h, 40.0f);
    const glm::vec2 py = pitchYawOf(d);
    EXPECT_LT(glm::distance(directionFromAngles(py.y, py.x), d), 1e-4f) << h;
  }
}

TEST(SunPath, TheStarsTurnWithTheSun) {
  // AtmospherePass turns the stars by 15 degrees an hour about the pole: the same turn carries the
  // sun along its path.
  const float lat = 52.5f, phi = glm::radians(lat);
  const glm::vec3 pole(0.0f, std::sin(phi), std::cos(phi));
  for (float h : {7.0f, 11.0f, 15.5f, 23.0f}) {
    const glm::mat3 toStars(glm::rotate(glm::mat4(1.0f), glm::radians(15.0f * h), pole));
    const glm::vec3 a = toStars * sunDirection(h, lat), b = sunDirection(0.0f, lat);
    EXPECT_LT(glm::distance(a, b), 1e-4f) << h;
  }
}

TEST(SunPath, SettingsPlaceTheSun) {
  Settings s;
  // The defaults are the path's point at the default time and latitude.
  Settings placed = s;
  placeSunOnPath(placed);
  EXPECT_NEAR(placed.lightPitch, s.lightPitch, 1e-3f);
  EXPECT_NEAR(placed.lightYaw, s.lightYaw, 1e-3f);
  // Setting the time moves the sun; pitch and yaw set afterwards move it off the path.
  ASSERT_EQ(setSetting(s, "timeOfDay", "12", nullptr), SetResult::Applied);
  EXPECT_NEAR(s.lightPitch, 90.0f - s.latitude, 1e-3f);
  ASSERT_EQ(setSetting(s, "latitude", "30", nullptr), SetResult::Applied);
  EXPECT_NEAR(s.lightPitch, 60.0f, 1e-3f);
  ASSERT_EQ(setSetting(s, "lightPitch", "-45", nullptr), SetResult::Applied);
  EXPECT_EQ(s.lightPitch, -45.0f);
  EXPECT_EQ(s.timeOfDay, 12.0f);
  // A stored record applies the clock first, then the hand-set sun over it: it round-trips.
  Settings copy;
  std::string json = toJson(s);
  for (char& c : json)
    if (c == ',' ) c = '\n';
  std::string pairs;
  for (std::size_t i = 0; i < json.size(); ++i)
    if (json[i] != '"' && json[i] != '{' && json[i] != '}') pairs += json[i] == ':' ? '=' : json[i];
  applySettings(copy, pairs, false);
  EXPECT_EQ(copy.lightPitch, -45.0f);
  EXPECT_EQ(copy.timeOfDay, 12.0f);
  EXPECT_EQ(copy.latitude, 30.0f);
  // Out of range: clamped, with a message.
  std::string why;
  EXPECT_EQ(setSetting(s, "timeOfDay", "30", &why), SetResult::Clamped);
  EXPECT_EQ(s.timeOfDay, 24.0f);
  EXPECT_NE(why.find("timeOfDay"), std::string::npos);
  EXPECT_EQ(setSetting(s, "daySpeed", "fast", &why), SetResult::Invalid);
  EXPECT_EQ(setSetting(s, "cloudCover", "2", &why), SetResult::Clamped);
  EXPECT_EQ(s.cloudCover, 1.0f);
  EXPECT_EQ(setSetting(s, "gustiness", "-1", &why), SetResult::Clamped);
  EXPECT_EQ(s.gustiness, 0.0f);
}

TEST(SunPath, TheClockAdvancesAndWraps) {
  EXPECT_NEAR(advanceClock(10.0f, 0.0f, 100.0f), 10.0f, kEps);
  EXPECT_NEAR(advanceClock(10.0f, 1.0f, 60.0f), 11.0f, kEps);   // an hour a minute
  EXPECT_NEAR(advanceClock(23.5f, 60.0f, 1.0f), 0.5f, kEps);    // past midnight
  EXPECT_GE(advanceClock(0.0f, 60.0f, 24.0f * 60.0f), 0.0f);
  EXPECT_LT(advanceClock(0.0f, 60.0f, 24.0f * 60.0f - 0.01f), 24.0f);
}

TEST(Air, ALowSunIsRedderAndDimmer) {
  const Atmosphere a;
  const glm::vec3 zenith = transmittanceToSpace(a, 0.05f, glm::vec3(0, 1, 0));
  const glm::vec3 low = transmittanceToSpace(a, 0.05f, directionFromAngles(0.0f, 3.0f));
  // Straight up: most of the light gets through, blue least (Rayleigh), ozone takes some green.
  EXPECT_GT(zenith.r, 0.9f);
  EXPECT_GT(zenith.b, 0.6f);
  EXPECT_LT(zenith.b, zenith.r);
  EXPECT_LT(glm::length(low), 0.5f * glm::length(zenith));
  EXPECT_GT(redOverBlue(low), 3.0f * redOverBlue(zenith));
  // Below the horizon the ground is in the way.
  EXPECT_EQ(transmittanceToSpace(a, 0.05f, directionFromAngles(0.0f, -5.0f)), glm::vec3(0.0f));
}

TEST(Air, SkyColorTintsRayleigh) {
  Settings s;
  EXPECT_LT(glm::distance(atmosphereFor(s).rayleighScattering, Atmosphere().rayleighScattering), 1e-7f);
  s.skyColor = {1.0f, 0.0f, 0.0f};
  const glm::vec3 red = atmosphereFor(s).rayleighScattering;
  EXPECT_GT(red.r, red.g * 50.0f);
  EXPECT_GT(red.r, red.b * 10.0f);
}

TEST(Light, ExposureKeepsEveryHourReadable) {
  Settings s;
  float dayExposure = 0.0f, nightExposure = 0.0f, dayLevel = 0.0f, nightLevel = 0.0f;
  for (int h = 0; h < 24; ++h) {
    s.timeOfDay = static_cast<float>(h);
    placeSunOnPath(s);
    const SkyLight l = skyLight(s);
    EXPECT_GT(l.exposure, 0.0f) << h;
    EXPECT_TRUE(std::isfinite(l.exposure)) << h;
    if (h == 12) dayExposure = l.exposure, dayLevel = l.illuminance * l.exposure;
    if (h == 0) nightExposure = l.exposure, nightLevel = l.illuminance * l.exposure;
    EXPECT_EQ(l.moonLights, l.sunDirection.y < -0.06f) << h;
  }
  // Night is exposed up, but not all the way: darker on the screen than noon, not black.
  EXPECT_GT(nightExposure, 1000.0f * dayExposure);
  EXPECT_LT(nightLevel, 0.5f * dayLevel);
  EXPECT_GT(nightLevel, 0.02f * dayLevel);
  // The shadow-casting light at midnight is the moon, high in the south.
  s.timeOfDay = 0.0f;
  placeSunOnPath(s);
  const Terrain terrain(1337u);
  const Light light = makeLight(s, terrain);
  EXPECT_GT(light.direction.y, 0.5f);
  EXPECT_LT(light.direction.z, 0.0f);
  EXPECT_GT(light.radiance.b, light.radiance.r);  // the moon's light is cool
}

TEST(Weather, NoiseIsEqualisedAndTiles) {
  const int n = 64;
  const auto noise = weatherNoise(n);
  ASSERT_EQ(noise.size(), static_cast<std::size_t>(n * n * 2));
  for (int c = 0; c < 2; ++c) {
    int above = 0;
    double edgeStep = 0.0, innerStep = 0.0;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const int v = noise[(y * n + x) * 2 + c];
        above += v >= 192;
        const int right = noise[(y * n + (x + 1) % n) * 2 + c];
        (x == n - 1 ? edgeStep : innerStep) += std::abs(right - v);
      }
    // A quarter of the texels lie in the top quarter of the values: cloudCover 0.25 covers 25 %.
    EXPECT_NEAR(above / static_cast<double>(n * n), 0.25, 0.01) << c;
    // The wrap from the last column to the first is no bigger a step than any other.
    EXPECT_LT(edgeStep / n, 2.5 * innerStep / (n * (n - 1))) << c;
  }
}

TEST(Weather, CloudsAreHundredsOfMetresAcross) {
  // The cloud layer's patches (and so its shadows) are fair-weather cumulus, not kilometre-wide
  // sheets: along the map the clouds' values decorrelate to a half within 150 to 600 m (with the
  // lowest octave once a map, as before, that took about 700 m, and a view over the hills lay in
  // one shadow or none).
  const int n = 256;  // render::AtmospherePass::kWeatherSize
  const auto noise = weatherNoise(n);
  double mean = 0.0, var = 0.0;
  for (int i = 0; i < n * n; ++i) mean += noise[i * 2];
  mean /= n * n;
  for (int i = 0; i < n * n; ++i) var += (noise[i * 2] - mean) * (noise[i * 2] - mean);
  double halfAt = -1.0;
  for (int lag = 1; lag < n / 2 && halfAt < 0.0; ++lag) {
    double c = 0.0;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) c += (noise[(y * n + x) * 2] - mean) * (noise[(y * n + (x + lag) % n) * 2] - mean);
    if (c / var < 0.5) halfAt = lag * kCloudMetres / n;
  }
  EXPECT_GT(halfAt, 150.0);
  EXPECT_LT(halfAt, 600.0);
}

TEST(Weather, CloudMapKeepsTheCoverAndTiles) {
  const int n = 64, scale = 4, m = n * scale;
  const auto noise = weatherNoise(n);
  const auto map = cloudMap(noise, n, scale);
  ASSERT_EQ(map.size(), static_cast<std::size_t>(m * m));
  const auto at = [&](int x, int y) { return map[static_cast<std::size_t>(y) * m + x] / 255.0 * kCloudMapRange - kCloudMapLow; };
  // The detail moves a value by at most 0.11 either way and averages out: thresholds still cover
  // the share they did (sky.glsl's clouds start at 1 - cloudCover).
  for (const double cover : {0.2, 0.35, 0.6}) {
    int above = 0;
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) above += at(x, y) >= 1.0 - cover;
    EXPECT_NEAR(above / static_cast<double>(m * m), cover, 0.04) << cover;
  }
  // Each texel lies within the detail's reach of the noise beneath it.
  for (int y = 0; y < m; y += 7)
    for (int x = 0; x < m; x += 5) {
      const int nx = x / scale, ny = y / scale;
      double lo = 1.0, hi = 0.0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const double v = noise[(((ny + dy + n) % n) * n + (nx + dx + n) % n) * 2] / 255.0;
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      EXPECT_GE(at(x, y), lo - 0.11 - 0.01) << x << "," << y;
      EXPECT_LE(at(x, y), hi + 0.11 + 0.01) << x << "," << y;
    }
  // The wrap from the last column to the first is no bigger a step than any other.
  double edgeStep = 0.0, innerStep = 0.0;
  for (int y = 0; y < m; ++y)
    for (int x = 0; x < m; ++x) (x == m - 1 ? edgeStep : innerStep) += std::abs(at((x + 1) % m, y) - at(x, y));
  EXPECT_LT(edgeStep / m, 2.5 * innerStep / (m * (m - 1)));
}

TEST(Year, DeclinationMovesTheNoonSun) {
  // Day 80 is the equinox exactly (the default: today's picture), the solstices +-23.44 degrees.
  EXPECT_EQ(solarDeclination(80.0f), 0.0f);
  EXPECT_NEAR(solarDeclination(171.0f), 23.44f, 0.01f);
  EXPECT_NEAR(solarDeclination(354.0f), -23.44f, 0.02f);
  // At declination 0 the path is the equinox's, bit for bit.
  for (float h : {6.0f, 9.5f, 12.0f, 17.7f, 23.0f}) {
    const glm::vec3 a = sunDirection(h, 52.5f), b = sunDirection(h, 52.5f, solarDeclination(80.0f));
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.z, b.z);
  }
  // The noon sun at 52.5 degrees north: 90 - 52.5 + declination.
  EXPECT_NEAR(pitchYawOf(sunDirection(12.0f, 52.5f, solarDeclination(172.0f))).x, 60.94f, 0.05f);
  EXPECT_NEAR(pitchYawOf(sunDirection(12.0f, 52.5f, solarDeclination(355.0f))).x, 14.07f, 0.05f);
  // In June the sun rises north of east (render space: +Z north, -X east).
  const glm::vec3 rise = sunDirection(scene::daylight(52.5f, 23.44f).sunrise, 52.5f, 23.44f);
  EXPECT_NEAR(rise.y, 0.0f, 1e-3f);
  EXPECT_GT(rise.z, 0.3f);
  EXPECT_LT(rise.x, 0.0f);
}

TEST(Year, SunriseAndSunset) {
  const scene::Daylight equinox = scene::daylight(52.5f, 0.0f);
  EXPECT_NEAR(equinox.sunrise, 6.0f, 1e-4f);
  EXPECT_NEAR(equinox.sunset, 18.0f, 1e-4f);
  // 52.5 degrees north: 16.6 hours of day at midsummer, 7.4 at midwinter (the sun's centre, no refraction).
  const scene::Daylight june = scene::daylight(52.5f, 23.44f), december = scene::daylight(52.5f, -23.44f);
  EXPECT_NEAR(june.sunset - june.sunrise, 16.59f, 0.02f);
  EXPECT_NEAR(december.sunset - december.sunrise, 7.41f, 0.02f);
  EXPECT_NEAR(june.sunrise + june.sunset, 24.0f, 1e-4f);
  // Past the polar circle: a day that never ends, and one that never comes.
  EXPECT_TRUE(scene::daylight(80.0f, 23.44f).polarDay);
  EXPECT_TRUE(scene::daylight(80.0f, -23.44f).polarNight);
  EXPECT_FALSE(scene::daylight(60.0f, 23.44f).polarDay);
}

TEST(Year, SeasonsTurnTheMeadow) {
  // The default day: spring's green, every flower in bloom, nothing else (today's picture).
  const scene::Season spring = seasonOf(80.0f, 52.5f);
  EXPECT_EQ(spring.straw, 0.0f);
  EXPECT_EQ(spring.autumn, 0.0f);
  EXPECT_EQ(spring.winter, 0.0f);
  EXPECT_EQ(spring.bloom, 1.0f);
  EXPECT_EQ(spring.flush, 0.0f);
  EXPECT_GT(seasonOf(165.0f, 52.5f).flush, 0.9f);   // mid-June: the fullest flowering
  EXPECT_GT(seasonOf(235.0f, 52.5f).straw, 0.9f);   // late August: straw
  EXPECT_LT(seasonOf(235.0f, 52.5f).bloom, 0.2f);
  EXPECT_GT(seasonOf(300.0f, 52.5f).autumn, 0.9f);  // late October: gold and brown
  EXPECT_GT(seasonOf(10.0f, 52.5f).winter, 0.9f);   // January: dull brown
  EXPECT_EQ(seasonOf(10.0f, 52.5f).bloom, 0.0f);
  // South of the equator the seasons turn half a year later: January is summer there.
  EXPECT_LT(seasonOf(10.0f, -35.0f).winter, 0.1f);
  EXPECT_GT(seasonOf(10.0f + 182.0f, -35.0f).winter, 0.9f);
  // Every weight within 0..1 all year.
  for (int d = 1; d <= 365; ++d) {
    const scene::Season s = seasonOf(static_cast<float>(d), 52.5f);
    for (float w : {s.straw, s.autumn, s.winter, s.bloom, s.flush}) {
      EXPECT_GE(w, 0.0f) << d;
      EXPECT_LE(w, 1.0f) << d;
    }
  }
}

TEST(Year, DayOfYearIsASettingThatPlacesTheSun) {
  grass::Settings s;
  std::string why;
  EXPECT_EQ(setSetting(s, "timeOfDay", "12", &why), SetResult::Applied);
  EXPECT_EQ(setSetting(s, "dayOfYear", "172", &why), SetResult::Applied);
  EXPECT_NEAR(s.lightPitch, 60.94f, 0.05f);
  EXPECT_EQ(setSetting(s, "dayOfYear", "400", &why), SetResult::Clamped);
  EXPECT_EQ(s.dayOfYear, 365);
  EXPECT_EQ(setSetting(s, "dayOfYear", "spring", &why), SetResult::Invalid);
  EXPECT_EQ(s.dayOfYear, 365);
  EXPECT_EQ(setSetting(s, "fog", "-1", &why), SetResult::Clamped);
  EXPECT_EQ(s.fog, 0.0f);
}
