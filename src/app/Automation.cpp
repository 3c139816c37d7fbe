// The automation interface of App: what window.grass (web) and the command-line flags (native) call.
// Everything crosses as strings (name=value pairs in, JSON out) so both targets share one parser.
#include "app/App.h"
#include "app/Json.h"

#include <cmath>
#include <cstdio>

namespace app {

using json::coord;
using json::quoted;
const auto num = json::number;

std::vector<std::string> App::applySettings(const std::string& pairs, bool urlDecode) {
  std::vector<std::string> warnings = grass::applySettings(meadow_.settings(), pairs, urlDecode);
  for (const auto& w : warnings) std::fprintf(stderr, "[settings] %s\n", w.c_str());
  return warnings;
}

void App::resetSettings() { meadow_.settings() = grass::Settings{}; }

std::string App::cameraJson() const {
  const auto& p = camera_.pose;
  return "{\"x\":" + coord(p.x) + ",\"y\":" + coord(p.y) + ",\"z\":" + coord(p.z) + ",\"yaw\":" + num(p.yaw) +
         ",\"pitch\":" + num(p.pitch) + "}";
}

bool App::setCamera(const CameraPose& pose) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.z) || !std::isfinite(pose.yaw) || !std::isfinite(pose.pitch)) {
    std::fprintf(stderr, "[camera] ignored a pose with a value that is not a finite number\n");
    return false;
  }
  camera_.setPose(pose);
  camera_.settle(heights(), walkArea());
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

void App::requestCapture(bool withUi, bool coverage, bool anyFrame) {
  capture_.requested = true;
  capture_.anyFrame = anyFrame;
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

// The program's own figures (frames, its frame time, the panel, the camera, the window), then the
// meadow's (grass::Meadow::statsJson: what it drew, its caches, the sky, its programs) and the land
// (grass::Meadow::landJson).
std::string App::statsJson() const {
  const std::string meadow = meadow_.statsJson();
  return "{\"frame\":" + std::to_string(stats_.frame) + ",\"frameMs\":" + num(stats_.frameMs) +
         ",\"cpuMs\":" + num(stats_.cpuMs) + ",\"uiRedraws\":" + std::to_string(ui_.redraws()) +
         ",\"camera\":" + cameraJson() + ",\"width\":" + std::to_string(stats_.width) +
         ",\"height\":" + std::to_string(stats_.height) + ",\"land\":" + meadow_.landJson() + ",\"startLog\":" + meadow_.startLogJson() + "," + meadow.substr(1);
}

}  // namespace app
