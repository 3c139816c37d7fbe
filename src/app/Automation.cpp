// The automation interface of App: what window.grass (web) and the command-line flags (native) call.
// Everything crosses as strings (name=value pairs in, JSON out) so both targets share one parser.
#include "app/App.h"

#include "scene/Sky.h"

#include <cmath>
#include <cstdio>

namespace app {

namespace {
std::string num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", std::isfinite(v) ? v : 0.0);
  return buf;
}
// A JSON string literal of `s`.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') out += std::string("\\") + ch;
    else if (ch == '\n') out += "\\n";
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += ch;
  }
  return out + "\"";
}
// Positions: centimetres anywhere in the +-1,000,000 m world.
std::string coord(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.10g", std::isfinite(v) ? v : 0.0);
  return buf;
}
}  // namespace

std::vector<std::string> App::applySettings(const std::string& pairs, bool urlDecode) {
  std::vector<std::string> warnings = scene::applySettings(settings_, pairs, urlDecode);
  for (const auto& w : warnings) std::fprintf(stderr, "[settings] %s\n", w.c_str());
  return warnings;
}

void App::resetSettings() { settings_ = scene::Settings{}; }

std::string App::cameraJson() const {
  const auto& p = camera_.pose;
  return "{\"x\":" + coord(p.x) + ",\"y\":" + coord(p.y) + ",\"z\":" + coord(p.z) + ",\"yaw\":" + num(p.yaw) +
         ",\"pitch\":" + num(p.pitch) + "}";
}

bool App::setCamera(const scene::CameraPose& pose) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.z) || !std::isfinite(pose.yaw) || !std::isfinite(pose.pitch)) {
    std::fprintf(stderr, "[camera] ignored a pose with a value that is not a finite number\n");
    return false;
  }
  camera_.setPose(pose);
  camera_.settle(*terrain_, walkArea());
  return true;
}

void App::freeze(std::optional<float> t) {
  if (t && !std::isfinite(*t)) {
    std::fprintf(stderr, "[clock] ignored freeze time that is not a finite number\n");
    return;
  }
  frozenTime_ = t;
  if (t) time_ = *t;
}

void App::requestCapture(bool withUi, bool coverage) {
  capture_.requested = true;
  capture_.withUi = withUi && !coverage;
  capture_.coverage = coverage;
  capture_.ready = false;
}

std::string App::takeFrameTimesJson() {
  std::string out = "[";
  for (std::size_t i = 0; i < frameTimes_.size(); ++i) out += (i ? "," : "") + num(frameTimes_[i]);
  frameTimes_.clear();
  return out + "]";
}

std::string App::uiLayoutJson(float pixelsPerCss) const {
  const double k = pixelsPerCss > 0.0f ? 1.0 / pixelsPerCss : 1.0;
  auto list = [k](const std::vector<ui::PanelItem>& items, const char* key) {
    std::string out = "[";
    for (const ui::PanelItem& it : items) {
      out += (out.size() > 1 ? ",{\"" : "{\"") + std::string(key) + "\":" + quoted(it.label) + ",\"x\":" + num(it.x0 * k) +
             ",\"y\":" + num(it.y0 * k) + ",\"w\":" + num((it.x1 - it.x0) * k) + ",\"h\":" + num((it.y1 - it.y0) * k) + "}";
    }
    return out + "]";
  };
  return "{\"windows\":" + list(ui::SettingsPanel::windows(), "name") + ",\"folded\":" +
         (panel_.folded() ? "true" : "false") + ",\"items\":" + list(panel_.items(), "label") + "}";
}

// The blade cache (render/BladeCache.h): its pool, what this frame built and drew from it.
std::string App::bladeCacheJson() const {
  const render::BladeCache& c = renderer_.grass().cache();
  const auto& pool = c.poolStats();
  const auto& f = c.frameStats();
  const auto u = [](std::uint64_t v) { return std::to_string(v); };
  return std::string("{\"on\":") + (settings_.bladeCache && !settings_.reference && c.error().empty() ? "true" : "false") +
         ",\"budgetBytes\":" + u(render::BladeCache::kBudgetBytes) + ",\"bytesUsed\":" + u(c.bytesUsed()) +
         ",\"tiles\":" + u(pool.tiles) + ",\"builds\":" + u(pool.builds) + ",\"recordsBuilt\":" + u(pool.built) +
         ",\"evictions\":" + u(pool.evictions) + ",\"frameBuilds\":" + u(f.builds) + ",\"frameRecordsBuilt\":" + u(f.built) +
         ",\"cachedDraws\":" + u(f.cachedDraws) + ",\"directDraws\":" + u(f.directDraws) +
         ",\"tilesWanted\":" + u(f.tilesWanted) + ",\"tilesHeld\":" + u(f.tilesHeld) + "}";
}

// The sky (scene/Sky.h, render/AtmospherePass.h): where the sun stands, the light and exposure the
// frame used, and how often the atmosphere's LUTs were drawn.
std::string App::skyJson() const {
  const scene::SkyLight sky = scene::skyLight(settings_);
  const glm::vec2 sun = scene::pitchYawOf(sky.sunDirection);
  const auto& counts = renderer_.atmosphere().counts();
  return "{\"timeOfDay\":" + num(settings_.timeOfDay) + ",\"sunPitch\":" + num(sun.x) + ",\"sunYaw\":" + num(sun.y) +
         ",\"exposure\":" + num(sky.exposure) + ",\"illuminance\":" + num(sky.illuminance) +
         ",\"moonLights\":" + (sky.moonLights ? "true" : "false") + ",\"airLuts\":" + std::to_string(counts.air) +
         ",\"skyLuts\":" + std::to_string(counts.sky) + "}";
}

std::string App::statsJson() const {
  const auto& c = stats_.counters;
  std::string gpu = "null";
  if (renderer_.timer().available()) {
    gpu = "{";
    for (int p = 0; p < render::kPassCount; ++p) {
      if (p) gpu += ",";
      float ms = renderer_.timer().ms(p);
      gpu += "\"" + renderer_.timer().names()[p] + "\":" + (ms < 0 ? std::string("null") : num(ms));
    }
    gpu += "}";
  }
  std::string renderer;
  for (char ch : renderer_.rendererName())
    if (ch != '"' && ch != '\\' && static_cast<unsigned char>(ch) >= 0x20) renderer += ch;
  return "{\"frame\":" + std::to_string(stats_.frame) + ",\"frameMs\":" + num(stats_.frameMs) +
         ",\"cpuMs\":" + num(stats_.cpuMs) + ",\"instancesDrawn\":" + std::to_string(c.instances) +
         ",\"verticesDrawn\":" + std::to_string(c.vertices) + ",\"drawCalls\":" + std::to_string(c.drawCalls) +
         ",\"bladeCount\":" + std::to_string(layout_.count) + ",\"bladesDrawn\":" + std::to_string(stats_.bladesDrawn) +
         ",\"mode\":\"" + (settings_.reference ? "reference" : "optimized") + "\"" +
         ",\"terrainSize\":" + num(settings_.terrainSize) + ",\"tiles\":" + std::to_string(tileCount_) +
         ",\"bytesPerBlade\":" + std::to_string(settings_.reference ? renderer_.grass().referenceBytesPerBlade() : 0) +
         ",\"lodInstances\":[" + std::to_string(c.lodInstances[0]) + "," + std::to_string(c.lodInstances[1]) + "," +
         std::to_string(c.lodInstances[2]) + "]" +
         ",\"multiDraw\":" + (stats_.multiDraw ? "true" : "false") + ",\"floatNormals\":" + (renderer_.floatNormals() ? "true" : "false") + ",\"gpuMs\":" + gpu +
         ",\"bladeCache\":" + bladeCacheJson() + ",\"sky\":" + skyJson() +
         ",\"uiRedraws\":" + std::to_string(renderer_.uiRedraws()) +
         ",\"shadowTerrainRenders\":" + std::to_string(renderer_.shadowTerrainRenders()) +
         ",\"camera\":" + cameraJson() + ",\"width\":" + std::to_string(stats_.width) + ",\"height\":" + std::to_string(stats_.height) +
         ",\"sceneWidth\":" + std::to_string(sceneWidth_) + ",\"sceneHeight\":" + std::to_string(sceneHeight_) +
         ",\"renderScale\":" + num(sceneScale_) + ",\"autoScale\":" + (autoScaleOn_ ? "true" : "false") +
         ",\"autoScaleChanges\":" + std::to_string(autoScaleOn_ ? autoScale_.changes() : 0) +
         ",\"autoScaleRange\":" +
         (autoScaleOn_ ? "[" + num(autoScale_.config().minScale) + "," + num(autoScale_.config().maxScale) + "]"
                       : std::string("null")) +
         ",\"autoScaleGoalMs\":" + (autoScaleOn_ ? num(autoScale_.goalMs()) : std::string("null")) +
         ",\"targetFrameMs\":" + num(settings_.targetFrameMs) +
         ",\"time\":" + num(time_) + ",\"renderer\":\"" + renderer + "\"" +
         ",\"programsCompiled\":" + std::to_string(gfx::Program::compiledCount()) +
         ",\"shaders\":\"" + (gfx::Program::eager() ? "eager" : "lazy") + "\"" +
         ",\"parallelShaderCompile\":" + (gfx::Program::compilesInBackground() ? "true" : "false") +
         ",\"error\":" + (errorText().empty() ? "null" : quoted(errorText())) + "}";
}

}  // namespace app
