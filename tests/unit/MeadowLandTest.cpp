// The land and the grass through the library's public door (grass::Meadow), without a GL context:
// a heightmap from an array answers heightAt at once and a bad one is refused with the land kept;
// grassAt follows clearings, a mesh's footprint (moved, hidden), painting, the height and slope rules
// and a land's rock; bad clearings are refused with a reason; the painted map comes back as a PNG.
#include <grass/Meadow.h>

#include "scene/Heightmap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

std::vector<float> flat(int w, int h, float metres) { return std::vector<float>(static_cast<std::size_t>(w) * h, metres); }

TEST(MeadowLand, AHeightmapFromAnArrayIsInUseAtOnceAndABadOneKeepsTheLand) {
  grass::Meadow m;
  m.settings().heightmapSize = 100.0f;
  m.settings().heightmapEdge = grass::HeightmapEdge::Flat;
  m.settings().terrainDetail = 0.0f;
  const auto ground = flat(5, 5, 420.0f);
  EXPECT_EQ(m.setHeightmap(ground.data(), 5, 5), "");
  EXPECT_TRUE(m.hasHeightmap());
  EXPECT_NEAR(m.heightAt(10.0, -20.0), 420.0f, 1e-3f);
  EXPECT_NEAR(m.heightAt(5000.0, 0.0), 420.0f, 1e-3f);  // the flat edge carries on
  EXPECT_DOUBLE_EQ(m.horizon(), 64.0 * 60.0);  // a small land: the hills' eight levels see across it
  m.settings().heightmapSize = 40000.0f;           // 40 km: eleven levels, 30.7 km
  EXPECT_DOUBLE_EQ(m.horizon(), 512.0 * 60.0);
  m.settings().heightmapSize = 100.0f;
  auto bad = ground;
  bad[7] = std::nanf("");
  const std::string error = m.setHeightmap(bad.data(), 5, 5);
  EXPECT_NE(error.find("row 1, column 2"), std::string::npos) << error;
  EXPECT_NE(error.find("the land stays as it was"), std::string::npos) << error;
  EXPECT_NEAR(m.heightAt(10.0, -20.0), 420.0f, 1e-3f);
  m.clearHeightmap();
  EXPECT_FALSE(m.hasHeightmap());
  EXPECT_LE(std::abs(m.heightAt(10.0, -20.0)), 9.5f);
  EXPECT_DOUBLE_EQ(m.horizon(), 64.0 * 60.0);
}

TEST(MeadowLand, GrassAtFollowsClearingsAndRefusesBadOnes) {
  grass::Meadow m;
  EXPECT_FLOAT_EQ(m.grassAt(3.0, 4.0).density, 1.0f);
  EXPECT_GT(m.grassAt(3.0, 4.0).height, 0.3f);
  grass::Clearing c;
  c.x = 3.0;
  c.z = 4.0;
  c.radius = 2.0f;
  std::string error;
  const grass::ClearingId id = m.addClearing(c, &error);
  ASSERT_NE(id, 0u) << error;
  EXPECT_FLOAT_EQ(m.grassAt(3.0, 4.0).density, 0.0f);
  EXPECT_FLOAT_EQ(m.grassAt(3.0, 5.9).density, 0.0f);
  EXPECT_FLOAT_EQ(m.grassAt(3.0, 6.2).density, 1.0f);
  EXPECT_FLOAT_EQ(m.grassAt(3.0, 4.0).height, 0.0f);
  EXPECT_TRUE(m.removeClearing(id));
  EXPECT_FALSE(m.removeClearing(id));
  EXPECT_FLOAT_EQ(m.grassAt(3.0, 4.0).density, 1.0f);

  grass::Clearing badCircle;
  badCircle.radius = 0.0f;
  EXPECT_EQ(m.addClearing(badCircle, &error), 0u);
  EXPECT_NE(error.find("radius"), std::string::npos);
  grass::Clearing badPath;
  badPath.shape = grass::Clearing::Shape::Path;
  badPath.points = {1.0, 2.0, 3.0};
  EXPECT_EQ(m.addClearing(badPath, &error), 0u);
  EXPECT_NE(error.find("pairs"), std::string::npos);
  grass::Clearing nanRect;
  nanRect.shape = grass::Clearing::Shape::Rect;
  nanRect.x = std::nan("");
  EXPECT_EQ(m.addClearing(nanRect, &error), 0u);
}

TEST(MeadowLand, AMeshClearsItsFootprintWhereverItStandsUnlessTold) {
  grass::Meadow m;
  // A box 4 m along x by 2 m along z by 3 m high, its base at y 0 (only the corners matter).
  std::vector<float> pos, nrm;
  for (int i = 0; i < 8; ++i) {
    pos.insert(pos.end(), {(i & 1) ? 2.0f : -2.0f, (i & 2) ? 3.0f : 0.0f, (i & 4) ? 1.0f : -1.0f});
    nrm.insert(nrm.end(), {0.0f, 1.0f, 0.0f});
  }
  std::vector<std::uint32_t> idx = {0, 1, 2, 1, 3, 2, 4, 6, 5, 5, 6, 7};
  grass::MeshDesc box;
  box.positions = pos.data();
  box.normals = nrm.data();
  box.vertexCount = 8;
  box.indices = idx.data();
  box.indexCount = static_cast<int>(idx.size());
  std::string error;
  const grass::MeshId id = m.addMesh(box, &error);
  ASSERT_NE(id, 0u) << error;
  EXPECT_FLOAT_EQ(m.grassAt(1.9, 0.0).density, 0.0f);
  EXPECT_FLOAT_EQ(m.grassAt(0.0, 1.5).density, 1.0f);
  // Turned 90 degrees about y (x onto -z) and moved to (20, 0, 10): its long side runs along z.
  const double turned[16] = {0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 20, 0, 10, 1};
  m.setMeshTransform(id, turned);
  EXPECT_FLOAT_EQ(m.grassAt(1.9, 0.0).density, 1.0f);
  EXPECT_FLOAT_EQ(m.grassAt(20.0, 11.8).density, 0.0f);
  EXPECT_FLOAT_EQ(m.grassAt(21.8, 10.0).density, 1.0f);
  m.setMeshVisible(id, false);
  EXPECT_FLOAT_EQ(m.grassAt(20.0, 10.0).density, 1.0f);
  m.setMeshVisible(id, true);
  EXPECT_FLOAT_EQ(m.grassAt(20.0, 10.0).density, 0.0f);
  m.removeMesh(id);
  EXPECT_FLOAT_EQ(m.grassAt(20.0, 10.0).density, 1.0f);
  box.clearsGrass = false;
  m.addMesh(box, &error);
  EXPECT_FLOAT_EQ(m.grassAt(0.0, 0.0).density, 1.0f);
}

TEST(MeadowLand, PaintingMowsAndTheMapComesBackAsAPng) {
  grass::Meadow m;
  EXPECT_TRUE(m.grassMapPng().empty());
  m.paintGrass(50.0, 50.0, 2.0f, 0.0f);
  EXPECT_NEAR(m.grassAt(50.0, 50.0).density, 0.0f, 1e-4f);
  EXPECT_NEAR(m.grassAt(50.0, 53.0).density, 1.0f, 1e-4f);
  const std::vector<std::uint8_t> png = m.grassMapPng();
  ASSERT_GT(png.size(), 8u);
  const scene::PngChannels back = scene::decodePngChannels(png.data(), png.size());
  ASSERT_TRUE(back.ok) << back.error;
  EXPECT_EQ(back.channels, 1);
  EXPECT_EQ(back.width, 2049);  // 512 m at 0.25 m a sample, round the first stroke
  // The same map given back: the mown patch is still mown.
  grass::Meadow again;
  again.settings().grassMapSize = 512.0f;
  again.settings().grassMapCenter = grass::Float2{50.0f, 50.0f};
  EXPECT_EQ(again.setGrassMapPng(png.data(), png.size(), "painted.png"), "");
  EXPECT_NEAR(again.grassAt(50.0, 50.0).density, 0.0f, 0.01f);
  EXPECT_NEAR(again.grassAt(50.0, 53.0).density, 1.0f, 0.01f);
  EXPECT_EQ(again.settings().grassMap, "painted.png");
  const std::uint8_t notPng[] = {'G', 'I', 'F', '8'};
  const std::string error = again.setGrassMapPng(notPng, sizeof notPng, "x.gif");
  EXPECT_NE(error.find("not a PNG"), std::string::npos) << error;
  EXPECT_NEAR(again.grassAt(50.0, 50.0).density, 0.0f, 0.01f);  // the map stays
}

TEST(MeadowLand, TheHeightAndSlopeRulesAndALandsRockLeaveNoGrass) {
  grass::Meadow m;
  m.settings().heightmapSize = 400.0f;
  m.settings().heightmapEdge = grass::HeightmapEdge::Flat;
  m.settings().terrainDetail = 0.0f;
  // A ramp rising 1.73 m a metre towards the east (-x): 60 degrees, rock (40 to 50 degrees turn to it).
  std::vector<float> ramp(41 * 3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 41; ++c) ramp[r * 41 + c] = static_cast<float>(c) * 17.32f;
  ASSERT_EQ(m.setHeightmap(ramp.data(), 41, 3), "");
  EXPECT_FLOAT_EQ(m.grassAt(0.0, 0.0).density, 0.0f);  // 60 degrees: rock
  const auto gentle = flat(3, 3, 100.0f);
  ASSERT_EQ(m.setHeightmap(gentle.data(), 3, 3), "");
  EXPECT_FLOAT_EQ(m.grassAt(0.0, 0.0).density, 1.0f);
  m.settings().grassHeightRange = grass::Float2{150.0f, 900.0f};
  EXPECT_FLOAT_EQ(m.grassAt(0.0, 0.0).density, 0.0f);  // 100 m is below the range
  m.settings().grassHeightRange = grass::Float2{-100.0f, 900.0f};
  EXPECT_FLOAT_EQ(m.grassAt(0.0, 0.0).density, 1.0f);
  m.settings().bladeCount = 0;
  EXPECT_FLOAT_EQ(m.grassAt(0.0, 0.0).density, 0.0f);
}

}  // namespace

namespace {

TEST(MeadowLand, TheLandsSettingsParseCheckAndRoundTrip) {
  grass::Settings s;
  std::string w;
  EXPECT_EQ(grass::setSetting(s, "heightmapRange", "-50,2150", &w), grass::SetResult::Applied);
  EXPECT_EQ(s.heightmapRange, (grass::Float2{-50.0f, 2150.0f}));
  EXPECT_EQ(grass::setSetting(s, "heightmapRange", "900,100", &w), grass::SetResult::Invalid);
  EXPECT_NE(w.find("minimum is above the maximum"), std::string::npos) << w;
  EXPECT_EQ(s.heightmapRange, (grass::Float2{-50.0f, 2150.0f}));
  EXPECT_EQ(grass::setSetting(s, "heightmapRange", "0,20000", &w), grass::SetResult::Clamped);
  EXPECT_EQ(s.heightmapRange.y, grass::kMaxLandHeight);
  EXPECT_EQ(grass::setSetting(s, "heightmapSize", "0", &w), grass::SetResult::Invalid);
  EXPECT_NE(w.find("more than 0 metres"), std::string::npos) << w;
  EXPECT_EQ(grass::setSetting(s, "heightmapSize", "-5", &w), grass::SetResult::Invalid);
  EXPECT_FLOAT_EQ(s.heightmapSize, 2000.0f);
  EXPECT_EQ(grass::setSetting(s, "heightmapCenter", "120,-3e7", &w), grass::SetResult::Clamped);
  EXPECT_EQ(s.heightmapCenter, (grass::Float2{120.0f, -1000000.0f}));
  EXPECT_EQ(grass::setSetting(s, "heightmapCenter", "1,2,3", &w), grass::SetResult::Invalid);
  EXPECT_EQ(grass::setSetting(s, "heightmapFormat", "terrarium", &w), grass::SetResult::Applied);
  EXPECT_EQ(s.heightmapFormat, grass::HeightmapFormat::Terrarium);
  EXPECT_EQ(grass::setSetting(s, "heightmapFormat", "png", &w), grass::SetResult::Invalid);
  EXPECT_EQ(grass::setSetting(s, "heightmapEdge", "flat", &w), grass::SetResult::Applied);
  EXPECT_EQ(grass::setSetting(s, "grassMaxSlope", "120", &w), grass::SetResult::Clamped);
  EXPECT_FLOAT_EQ(s.grassMaxSlope, 90.0f);
  EXPECT_EQ(grass::setSetting(s, "heightmap", "https://maps.example/tile \"7\".png", &w), grass::SetResult::Applied);
  // Every setting comes back through the JSON as it went in (a URL with quotes included).
  const std::string json = grass::toJson(s);
  EXPECT_NE(json.find("\"heightmap\":\"https://maps.example/tile \\\"7\\\".png\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"heightmapRange\":\"0,12000\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"heightmapFormat\":\"terrarium\""), std::string::npos) << json;
  grass::Settings back;
  for (const std::string& name : grass::settingNames()) EXPECT_FALSE(name.empty());
  EXPECT_EQ(grass::applySettings(back, "heightmapRange=0,12000&heightmapCenter=120,-1000000&heightmapFormat=terrarium"
                                       "&heightmapEdge=flat&grassMaxSlope=90&heightmapSize=2000", true).size(), 0u);
  EXPECT_EQ(back.heightmapRange, s.heightmapRange);
  EXPECT_EQ(back.heightmapCenter, s.heightmapCenter);
  EXPECT_EQ(back.heightmapEdge, grass::HeightmapEdge::Flat);
}

}  // namespace
