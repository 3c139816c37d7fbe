// The ImGui settings panel: every setting of the report (light pitch/yaw/intensity/colour, ambient
// occlusion, blade count, sky colour, mouse sensitivity, shadows) plus wind and the light type, a
// reset button and the frame statistics, and the paint tool's controls (the mode, the brush, the
// grass map's download) with the brush drawn over the scene. It reads and writes Settings and the
// PaintTool; it makes no GL calls.
#pragma once

#include <grass/Settings.h>

#include <cstdint>

#include <string>
#include <vector>

namespace ui {

// The paint tool (app::App paints with it): while a mode is on, a drag over the scene paints the
// grass map (grass::Meadow::paintGrass) at the ground under the pointer instead of turning the view.
enum class PaintMode { Off, GrassIn, GrassOut };
inline constexpr float kMinBrushRadius = 0.5f, kMaxBrushRadius = 20.0f;  // metres
struct PaintTool {
  PaintMode mode = PaintMode::Off;
  float radius = 3.0f;   // metres: the brush fades out here, full strength within half of it
  float density = 1.0f;  // what Grass in paints (1 the meadow's full density); Grass out paints 0
};

struct PanelView {
  float frameMs = 0.0f;
  std::uint64_t bladesDrawn = 0;
  std::uint64_t verticesDrawn = 0;
  float gpuMs[4] = {-1, -1, -1, -1};  // shadow, gbuffer, lighting, post (grass::Stats)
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
  bool touch = false;       // the controls to name: a touch screen's
  bool gamepad = false;     // and a connected gamepad's
  float wetness = 0.0f;     // how wet the meadow is (grass::Meadow::wetness)
  bool grassMap = false;    // a grass map is in use (painted or loaded): it can be downloaded
  std::string paintMessage; // what the last download did, or why it failed
  bool paintMessageError = false;
};

// A point in the panel's pixels.
struct PanelPoint {
  float x = 0, y = 0;
};

// The brush under the pointer projected onto the screen (the panel's pixels): the ring where it
// fades out and the one within which it paints at full strength, each as runs of points (closed
// when whole: a ring partly behind the eye breaks into open runs).
struct BrushOutline {
  std::vector<std::vector<PanelPoint>> rim, core;
  bool rimClosed = false, coreClosed = false;
  PanelPoint centre;
  bool centreShown = false;
  PaintMode mode = PaintMode::GrassOut;
};

// Where a control of the panel was drawn last frame, in the panel's pixels (for automation: a test
// taps "Pitch" where it is).
struct PanelItem {
  std::string label;
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

enum class PanelAction { None, Reset, ReturnToStart, DownloadGrassMap };

class SettingsPanel {
 public:
  // Style sizes and the default font at `scale` (the device pixel ratio); starts from the base style
  // each time, so it can follow a window moving between screens. The font atlas must be rebuilt
  // on the GPU afterwards (ui::UiPass::fontsChanged).
  // `touch`: hit targets, spacing and text sized for fingers (a coarse pointer).
  static void applyStyle(float scale, bool touch = false);
  static float scale();  // the scale applyStyle was last given
  PanelAction draw(grass::Settings& s, PaintTool& paint, const PanelView& view);
  // Draws the brush over the scene and under the panel's windows (ImGui's background list), for
  // the frame being built.
  static void drawBrush(const BrushOutline& brush);

  // Folded, the panel is one "Settings" button; a tap (or click) opens it, its close button folds
  // it again. Until setFolded is called it starts folded on touch screens and in windows under
  // 640x400 interface pixels (the window's pixels over the interface scale), open elsewhere.
  void setFolded(bool folded) { folded_ = folded; foldDecided_ = true; }
  bool folded() const { return folded_; }
  const std::vector<PanelItem>& items() const { return items_; }

  // Whether a point (the panel's pixels) lies on any window the interface drew last frame, or any
  // popup is open (a tap anywhere then belongs to the interface: it closes the popup).
  static bool covers(float x, float y);
  // The interface's windows drawn last frame (named by their ImGui names), in the panel's pixels.
  static std::vector<PanelItem> windows();

 private:
  bool folded_ = false;
  bool foldDecided_ = false;
  std::vector<PanelItem> items_;
};

}  // namespace ui
