#include "scene/Quality.h"

#include <cstdio>

namespace scene {

const std::vector<QualityLevel>& qualityLevels() {
  // Every level keeps the meadow dense: on a slow machine fewer blades leave bare ground in the
  // near view, which shows far more than a softer picture or coarser shadows. 750,000 blades: at
  // half resolution a blade thinner than a pixel is drawn faded by dithering, and faded blades that
  // overlap share the dither pattern, so a lower resolution needs more blades for the same cover.
  // Measured in the default view at 320x180 (tests/browser/quality.test.mjs), the share of the
  // near ground covered, against 1,000,000 blades at the same level: 250,000 blades 46 % at scale
  // 0.5 and 77 % at 1, 600,000 80 % at 0.5.
  static const std::vector<QualityLevel> levels = {
      {Quality::Low, "low", 0.5f, 0.25f, 1024, 1, AntiAliasing::Fxaa, false, 750000},
      {Quality::Medium, "medium", 0.75f, 0.4f, 1024, 1, AntiAliasing::Fxaa, true, 750000},
      {Quality::High, "high", 1.0f, 0.6f, 2048, 1, AntiAliasing::Fxaa, true, 750000},
      {Quality::Ultra, "ultra", 1.0f, 0.75f, 4096, 3, AntiAliasing::Taa, true, 1000000},
  };
  return levels;
}

const QualityLevel& qualityLevel(Quality q) {
  for (const auto& level : qualityLevels())
    if (level.id == q) return level;
  return qualityLevels()[2];  // Custom has no level of its own: the defaults'
}

void applyQuality(Settings& s, Quality q) {
  if (q == Quality::Custom) return;
  const QualityLevel& level = qualityLevel(q);
  s.renderScale = level.renderScale;
  s.shadowMapSize = level.shadowMapSize;
  s.shadowCascades = level.shadowCascades;
  s.antiAliasing = level.antiAliasing;
  s.contactShadows = level.contactShadows;
  s.bladeCount = level.bladeCount;
}

Quality qualityOf(const Settings& s) {
  for (const auto& level : qualityLevels()) {
    if ((s.renderScaleAuto || s.renderScale == level.renderScale) && s.shadowMapSize == level.shadowMapSize &&
        s.shadowCascades == level.shadowCascades && s.antiAliasing == level.antiAliasing &&
        s.contactShadows == level.contactShadows && s.bladeCount == level.bladeCount)
      return level.id;
  }
  return Quality::Custom;
}

const char* qualityName(Quality q) {
  if (q == Quality::Custom) return "custom";
  return qualityLevel(q).name;
}

std::optional<Quality> parseQuality(const std::string& name) {
  if (name == "custom") return Quality::Custom;
  for (const auto& level : qualityLevels())
    if (name == level.name) return level.id;
  return std::nullopt;
}

std::string qualityLevelsJson() {
  std::string out = "[";
  for (const auto& l : qualityLevels()) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "%s{\"name\":\"%s\",\"renderScale\":%g,\"minAutoScale\":%g,\"shadowMapSize\":%lld,"
                  "\"shadowCascades\":%lld,\"antiAliasing\":\"%s\",\"contactShadows\":%s,\"bladeCount\":%lld}",
                  out.size() > 1 ? "," : "", l.name, l.renderScale, l.minAutoScale,
                  static_cast<long long>(l.shadowMapSize), static_cast<long long>(l.shadowCascades),
                  antiAliasingName(l.antiAliasing), l.contactShadows ? "true" : "false",
                  static_cast<long long>(l.bladeCount));
    out += buf;
  }
  return out + "]";
}

}  // namespace scene
