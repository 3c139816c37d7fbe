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
  const float* history = nullptr;  // frame times (ms), a ring of historyCount
  int historyCount = 0;
  int historyOffset = 0;           // index of the oldest entry
  std::string renderer;
  std::string error;
  double x = 0.0, z = 0.0;  // the walker's world position, metres
  bool endless = true;      // false in reference mode (the report's finite field)
  float sceneScale = 1.0f;  // the scene resolution's scale this frame (renderScale=auto's, when on)
};

enum class PanelAction { None, Reset, ReturnToStart };

class SettingsPanel {
 public:
  // Style sizes and the default font at `scale` (the device pixel ratio); starts from the base style
  // each time, so it can follow a window moving between screens. The font atlas must be rebuilt
  // on the GPU afterwards (render::UiPass::fontsChanged).
  static void applyStyle(float scale);
  static float scale();  // the scale applyStyle was last given
  PanelAction draw(scene::Settings& s, const PanelView& view);
};

}  // namespace ui
