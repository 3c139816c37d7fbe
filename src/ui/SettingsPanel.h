// The ImGui settings panel: every setting of the report (light pitch/yaw/intensity/colour, ambient
// occlusion, blade count, sky colour, mouse sensitivity, shadows) plus wind and the light type, a
// reset button and the frame statistics. It reads and writes Settings; it makes no GL calls.
#pragma once

#include "scene/Settings.h"

#include <string>

namespace ui {

struct PanelView {
  float frameMs = 0.0f;
  std::uint64_t bladesDrawn = 0;
  std::uint64_t verticesDrawn = 0;
  float gpuMs[5] = {-1, -1, -1, -1, -1};  // shadow, gbuffer, lighting, ui, post
  bool gpuTimers = false;
  bool cursorLocked = false;
  std::string renderer;
  std::string error;
};

enum class PanelAction { None, Reset };

class SettingsPanel {
 public:
  static void applyStyle(float scale);
  PanelAction draw(scene::Settings& s, const PanelView& view);
};

}  // namespace ui
