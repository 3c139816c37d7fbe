// The application: a walker in the meadow. It owns the walker's camera, the settings panel and the
// automation interface (window.grass on the web, command-line flags natively), and draws the meadow
// through the library's public API (grass::Meadow, include/grass/), as any program that embeds it
// does; it exposes one frame() that the platform loop calls.
#pragma once

#include <grass/Meadow.h>

#include "app/Controls.h"
#include "app/GroundPick.h"
#include "app/Walker.h"
#include "ui/SettingsPanel.h"
#include "ui/UiPass.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace app {

// The pointer over the scene, for the paint tool: framebuffer pixels, row 0 at the top. `present`
// while there is one to show the brush at (a mouse over the window, a finger down); `down` while a
// button or finger that went down on the scene (not on the panel) is held.
struct ScenePointer {
  bool present = false, down = false;
  float x = 0.0f, y = 0.0f;
};

struct FrameInput {
  int width = 1, height = 1;  // framebuffer pixels
  double seconds = 0.0;       // monotonic wall clock
  // Every device's state this frame, as the platform translated it; app::mapControls decides
  // what it means. Mouse motion counts only while the cursor is locked (or dragging).
  DeviceInput devices;
  bool cursorLocked = false;
  ScenePointer pointer;
};

// Hands a file the program made (the painted grass map) to the host: the page downloads it, the
// desktop writes it into the current directory. Returns false where it could not; *message says
// what happened, for the panel.
using FileSaver = std::function<bool(const std::string& name, const std::vector<std::uint8_t>& bytes, std::string* message)>;

struct FrameStats {
  int width = 0, height = 0;  // the output (window) size of the last frame
  std::uint64_t frame = 0;
  float frameMs = 0.0f;        // wall time between the last two frames (smoothed)
  float cpuMs = 0.0f;          // time spent in frame() (smoothed)
};

// A read-back of a frame (the meadow's own, or with the panel over it): RGBA8, row 0 at the top.
struct Capture {
  bool requested = false;
  bool withUi = false;
  bool coverage = false;
  bool anyFrame = false;
  bool ready = false;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

class App {
 public:
  // The starting view: on a slope looking across the meadow, the sun from the side.
  static constexpr CameraPose kStartPose{-8.0, 0.0, 22.0, 20.0f, -6.0f};

  App();
  ~App();

  // After the GL context exists (and again after it was lost and restored).
  bool initGraphics(std::string& error);
  void releaseGraphics();
  // The context is gone (WebGL context loss): drops every GL object; frame() draws nothing until
  // initGraphics() succeeds on the restored context.
  void loseGraphics();
  bool graphicsReady() const { return graphicsReady_; }
  // The meadow, as the library draws it.
  grass::Meadow& meadow() { return meadow_; }
  // Interface scale (device pixel ratio): style sizes and the font atlas follow it.
  void setUiScale(float scale);
  // The interface sized for fingers (ui::SettingsPanel::applyStyle's touch style); before the first
  // frame, the panel also starts folded.
  void setTouchUi(bool touch);
  // Whether a point (interface pixels) is on the interface drawn last frame (a tap there is the
  // panel's, not a look or a walk); the interface's windows and controls as JSON in CSS pixels.
  bool uiCovers(float x, float y) const;
  // {"windows":[{name,x,y,w,h}],"folded":bool,"items":[{label,x,y,w,h}]}, `pixelsPerCss`
  // interface pixels to a CSS pixel.
  std::string uiLayoutJson(float pixelsPerCss) const;
  // Whether the panel is folded to its button, or hidden (ui=false).
  bool panelFolded() const { return !settings().ui || panel_.folded(); }
  // Counts the frames at which the settings changed (the panel, the automation, a reset): the page
  // stores them when it moves.
  std::uint64_t settingsVersion() const { return settingsVersion_; }
  int maxFramebufferSize() const { return meadow_.maxFramebufferSize(); }

  // The paint tool (the panel's "Paint grass"): while a mode is on and the interface is shown, a
  // drag over the scene (FrameInput::pointer) paints instead of turning the view; platforms ask
  // this before they treat a press on the scene as a look (no pointer lock while painting).
  bool paintActive() const { return paint_.mode != ui::PaintMode::Off && settings().ui; }
  const ui::PaintTool& paintTool() const { return paint_; }
  // Where the brush is on the ground this frame (none: the pointer is over the sky, too far, or
  // the tool is off).
  const std::optional<glm::dvec3>& brushPoint() const { return brushAt_; }
  // Where the panel's "Download grass map" goes (the platform's; without one the panel says so).
  void setFileSaver(FileSaver saver) { fileSaver_ = std::move(saver); }
  // The grass map as grass-map.png through the file saver; false, with the reason in the panel,
  // when there is no map or it could not be saved.
  bool saveGrassMap();

  // Draws a frame; false when nothing was drawn (the context is lost, or the first frame's shader
  // programs are still compiling in the background): the platform then neither presents nor counts it.
  bool frame(const FrameInput& in);

  // --- automation ---------------------------------------------------------------------------------
  // Applies "name=value" pairs (newline- or &-separated); logs and returns one warning per rejected
  // or clamped pair.
  std::vector<std::string> applySettings(const std::string& pairs, bool urlDecode);
  void resetSettings();
  std::string settingsJson() const { return grass::toJson(meadow_.settings()); }
  std::string defaultsJson() const { return grass::toJson(grass::Settings{}); }
  std::string cameraJson() const;
  // "x,y,z,yaw,pitch" or a JSON-like object; y is ignored (the camera stands on the ground).
  bool setCamera(const CameraPose& pose);
  void freeze(std::optional<float> t);
  std::string bladeCacheJson() const { return meadow_.bladeCacheJson(); }
  std::string skyJson() const { return meadow_.skyJson(); }
  std::string statsJson() const;
  // What the panel and stats().error show: a shader that failed to build, else the grass's error.
  const std::string& errorText() const { return meadow_.error(); }
  // The first shader program that failed to build (empty if none). A failure in the first frame
  // stops the program as a failed start would (the platforms say so); a later one is shown.
  const std::string& shaderError() const { return meadow_.shaderError(); }
  // Wall-clock milliseconds between the starts of the frames since the last call (at most 4096),
  // as a JSON array; then forgets them.
  std::string takeFrameTimesJson();
  // The benchmark's camera paths: a slow circle (app::benchmarkPose) or a straight run east
  // (app::walkingPose); at most one is followed.
  enum class CameraPath { None, Circle, Walk };
  void setCameraPath(CameraPath path) { cameraPath_ = path; pathFrame_ = 0; }
  // Build every shader program when the renderer is created (for comparison and tests) instead of
  // when first drawn with.
  void setEagerShaders(bool eager) { grass::Meadow::setEagerShaders(eager); }
  float heightAt(double x, double z) const { return meadow_.heightAt(x, z); }
  // Where the walker may go: the reference field, or the whole world.
  WalkArea walkArea() const;
  // From the first frame of the full meadow, or with `anyFrame` the next frame drawn.
  void requestCapture(bool withUi, bool coverage = false, bool anyFrame = false);
  const Capture& capture() const { return capture_; }

  const grass::Settings& settings() const { return meadow_.settings(); }
  grass::Settings& settings() { return meadow_.settings(); }
  const FrameStats& stats() const { return stats_; }
  const Walker& camera() const { return camera_; }

 private:
  HeightAt heights() const {
    return [this](double x, double z) { return meadow_.surfaceAt(x, z); };
  }
  // Keeps the walker on the ground of a new field (seed, size or mode changed).
  void settleOnNewField();
  void readBackWithUi(int width, int height);
  // The paint tool's frame: the ground under the pointer, and the stamps of a drag along it.
  void paintFrame(const ScenePointer& pointer, int width, int height);
  // The brush ring over the scene, in the interface's pixels (`toUi` framebuffer pixels to them).
  void drawBrush(int width, int height, float toUi) const;

  grass::Meadow meadow_;
  Walker camera_;
  ui::SettingsPanel panel_;
  ui::UiPass ui_;
  Capture capture_;
  FrameStats stats_;
  bool graphicsReady_ = false;
  bool panelShown_ = false;  // the panel came with the first full meadow and stays
  int panelFrames_ = 0;      // frames in a row the panel was drawn
  std::optional<float> frozenTime_;
  double startSeconds_ = -1.0, lastSeconds_ = -1.0;
  float time_ = 0.0f;
  // The field the walker was last settled on.
  std::int64_t fieldSeed_ = -1;
  float fieldSize_ = 0.0f;
  bool fieldReference_ = false;
  CameraPath cameraPath_ = CameraPath::None;
  std::uint64_t pathFrame_ = 0;
  std::vector<float> frameTimes_;
  // The panel's frame-time graph: the last kHistory frame times, oldest at historyNext_.
  static constexpr int kHistory = 120;
  float history_[kHistory] = {};
  int historyNext_ = 0;
  // The panel's readout (frame time and its graph, GPU times, counts) as last shown: refreshed
  // every kReadoutSeconds, and no more often than every kReadoutFrames frames (a slow machine would
  // otherwise refresh it every frame), so that in between the panel's picture stays the same and its
  // cached image (ui/UiCache.h) is reused; the first frame time shows as soon as there is one.
  // legacyPasses refreshes every frame.
  static constexpr double kReadoutSeconds = 0.5;
  static constexpr std::uint64_t kReadoutFrames = 8;
  ui::PanelView readout_;
  float readoutHistory_[kHistory] = {};
  double readoutSeconds_ = -1.0e30;
  std::uint64_t readoutFrame_ = 0;
  float uiScale_ = 0.0f;
  bool touchUi_ = false;
  std::uint64_t settingsVersion_ = 0;
  ui::PaintTool paint_;
  BrushStroke stroke_;
  std::optional<glm::dvec3> brushAt_;
  grass::View paintView_;  // the view the brush point was found from
  bool painted_ = false;   // the panel's brush has painted since the start
  std::string paintMessage_;
  bool paintMessageError_ = false;
  FileSaver fileSaver_;
  grass::Settings versioned_;  // the settings when settingsVersion_ last moved
};

}  // namespace app
