// The scene's light as the renderer needs it, derived from the settings each frame: the sun (a
// direction; at night the moon) or a point light (a position above the ground), with its colour and
// shadow resolution, and the sky's state (scene/Sky.h) the atmosphere pass draws.
#pragma once

#include "scene/Settings.h"
#include "scene/Sky.h"
#include "scene/Terrain.h"

#include <glm/glm.hpp>

#include <cmath>

namespace scene {

struct Light {
  LightType type = LightType::Sun;
  glm::vec3 direction{0, 1, 0};  // towards the shadow-casting light: the sun, or the moon at night
  glm::vec3 position{0, 5, 0};   // position (point), render space
  glm::vec3 radiance{1, 1, 1};   // its colour * intensity at the ground, exposed (SkyLight::exposure)
  SkyLight sky;                  // the sun and the moon, the sky's light, the exposure
  float range = 40.0f;           // point light: distance where it fades out; shadow far plane
  int shadowResolution = 2048;   // texels per side (per cube face for a point light)
};

inline glm::vec3 directionFromAngles(float yawDeg, float pitchDeg) {
  float y = glm::radians(yawDeg), p = glm::radians(pitchDeg);
  return {std::cos(p) * std::sin(y), std::sin(p), -std::cos(p) * std::cos(y)};
}

// The light for these settings, positioned in render space (world minus `origin`).
inline Light makeLight(const Settings& s, const Terrain& terrain, const glm::dvec3& origin = glm::dvec3(0.0)) {
  Light l;
  l.type = s.lightType;
  l.sky = skyLight(s);
  l.direction = l.sky.moonLights ? l.sky.moonDirection : l.sky.sunDirection;
  const glm::vec3 p = toVec3(s.pointLightPosition);
  l.position = glm::vec3(static_cast<float>(p.x - origin.x), terrain.heightAt(p.x, p.z) + p.y,
                         static_cast<float>(p.z - origin.z));
  if (s.lightType == LightType::Point) {
    // A lamp: as bright on the screen at any hour (the exposure follows the sky, not the lamp).
    l.radiance = glm::pow(toVec3(s.lightColor), glm::vec3(2.2f)) * s.lightIntensity;  // sRGB colour -> linear
  } else {
    l.radiance = (l.sky.moonLights ? l.sky.moonGround : l.sky.sunGround) * l.sky.exposure;
  }
  l.shadowResolution = static_cast<int>(s.lightType == LightType::Point ? s.shadowMapSize / 2 : s.shadowMapSize);
  return l;
}

}  // namespace scene
