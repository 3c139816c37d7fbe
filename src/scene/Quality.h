// Quality levels: a short ordered list (low, medium, high, ultra), each fixing the settings that
// trade picture detail for frame time: the scene resolution, the shadow maps, anti-aliasing, contact
// shadows and the meadow's density. The setting `quality` applies one; changing one of those
// settings by hand makes it 'custom'. The start-up probe (web/app.js) picks a level, so a slow
// machine keeps a dense meadow and gives up resolution and shadow detail instead. Plain data, no GL.
#pragma once

#include "scene/Settings.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace scene {

struct QualityLevel {
  Quality id;
  const char* name;           // the setting's value: "low", "medium", ...
  float renderScale;          // the fixed scale, and the most renderScale=auto goes to
  float minAutoScale;         // the least renderScale=auto goes to
  std::int64_t shadowMapSize;
  std::int64_t shadowCascades;
  AntiAliasing antiAliasing;
  bool contactShadows;
  std::int64_t bladeCount;    // the meadow's density (blades per terrainSize square)
};

// The levels, cheapest first. The fixed defaults (Settings{}: 250,000 blades, what tests and the
// benchmark start from) are `high` but sparser, so they read as `custom`.
const std::vector<QualityLevel>& qualityLevels();
// The level of an id (not Custom).
const QualityLevel& qualityLevel(Quality q);
// Sets the level's settings. renderScale: the level's scale, unless renderScale is auto (which then
// keeps to the level's range).
void applyQuality(Settings& s, Quality q);
// The level whose settings `s` has (renderScale=auto matches every level), or Custom.
Quality qualityOf(const Settings& s);
// "low" ... "ultra", "custom"; parseQuality accepts those names.
const char* qualityName(Quality q);
std::optional<Quality> parseQuality(const std::string& name);
// The levels as a JSON array of objects with the settings' public names (window.grass.qualityLevels).
std::string qualityLevelsJson();

}  // namespace scene
