// The settings (the library's public grass/Settings.h), under the names the scene code uses, and
// what the scene code derives from them in GLM. No GL in here.
#pragma once

#include <grass/Settings.h>

#include "scene/Heightmap.h"

#include <glm/glm.hpp>

#include <cmath>

namespace scene {

using grass::AntiAliasing;
using grass::Float2;
using grass::Float3;
using grass::HeightmapEdge;
using grass::LightType;
using grass::Quality;
using grass::SetResult;
using grass::Settings;
using grass::antiAliasingName;
using grass::applySettings;
using grass::formatColor;
using grass::parseColor;
using grass::setSetting;
using grass::settingNames;
using grass::toJson;
using grass::kMaxBlades;
using grass::kMinTerrainSize;
using grass::kMaxTerrainSize;
using grass::kMaxSeed;
using grass::kMinRenderScale;
using grass::kMaxRenderScale;
using grass::kMinTargetFrameMs;
using grass::kMaxTargetFrameMs;
using grass::kMaxDaySpeed;

// The public encoding names as the decoder's (scene/Heightmap.h keeps no dependency on the API).
inline HeightmapFormat toScene(grass::HeightmapFormat f) { return static_cast<HeightmapFormat>(static_cast<int>(f)); }
static_assert(static_cast<int>(grass::HeightmapFormat::Terrarium) == static_cast<int>(HeightmapFormat::Terrarium), "one order");

inline glm::vec3 toVec3(const Float3& v) { return {v.x, v.y, v.z}; }
inline Float3 toFloat3(const glm::vec3& v) { return {v.x, v.y, v.z}; }

// The way the wind blows along the ground (x, z), unit length: windDirection 0 blows towards -Z,
// 90 towards +X (the camera's yaw turns the same way). In double: the gusts' and the clouds' maps
// scroll by it over hours of wind.
inline glm::dvec2 windHeading(const Settings& s) {
  const double a = glm::radians(static_cast<double>(s.windDirection));
  return glm::dvec2(std::sin(a), -std::cos(a));
}

}  // namespace scene
