#include "app/App.h"

#include <GLES3/gl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace app {

namespace {
double nowSeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

App::App() {
  camera_.pose = kStartPose;
  settleOnNewField();
}

WalkArea App::walkArea() const {
  double lo = 0.0, hi = 0.0;
  if (!meadow_.fieldBounds(&lo, &hi)) return {};
  // The field's border, less half a metre.
  return {lo + 0.5, hi - 0.5};
}

void App::settleOnNewField() {
  const grass::Settings& s = meadow_.settings();
  fieldSeed_ = s.seed;
  fieldSize_ = s.terrainSize;
  fieldReference_ = s.reference;
  camera_.settle(heights(), walkArea());
}

App::~App() { releaseGraphics(); }

bool App::initGraphics(std::string& error) {
  if (!meadow_.create(&error)) return false;
  if (!ui_.create()) {
    error = "Dear ImGui's OpenGL ES 3 backend failed to initialise";
    meadow_.destroy();
    return false;
  }
  graphicsReady_ = true;
  return true;
}

void App::releaseGraphics() {
  if (!graphicsReady_) return;
  ui_.release();
  meadow_.destroy();
  graphicsReady_ = false;
}

void App::loseGraphics() {
  // Deleting objects of a lost WebGL context is a no-op; this forgets them so that nothing of the
  // old context is used again.
  releaseGraphics();
}

void App::setUiScale(float scale) {
  scale = std::clamp(scale, 0.5f, 4.0f);
  if (scale == uiScale_) return;
  uiScale_ = scale;
  ui::SettingsPanel::applyStyle(scale, touchUi_);
  ui_.fontsChanged();
}

void App::setTouchUi(bool touch) {
  if (touch == touchUi_) return;
  touchUi_ = touch;
  if (uiScale_ > 0.0f && ImGui::GetCurrentContext()) {
    ui::SettingsPanel::applyStyle(uiScale_, touchUi_);
    ui_.fontsChanged();
  }
}

bool App::uiCovers(float x, float y) const { return settings().ui && ui::SettingsPanel::covers(x, y); }

void App::readBackWithUi(int w, int h) {
  Capture& c = capture_;
  c.width = w;
  c.height = h;
  c.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, c.rgba.data());
  // GL's rows start at the bottom; images start at the top.
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < h / 2; ++y) {
    std::uint8_t* a = c.rgba.data() + y * row;
    std::uint8_t* b = c.rgba.data() + (h - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  c.ready = true;
  c.requested = false;
}

void App::paintFrame(const ScenePointer& pointer, int width, int height) {
  brushAt_.reset();
  if (!paintActive() || !pointer.present) {
    stroke_.end();
    return;
  }
  // Hovering over the panel shows no brush (a drag that started on the scene goes on under it).
  const float toUi = ImGui::GetIO().DisplaySize.x / static_cast<float>(width);
  if (!pointer.down && uiCovers(pointer.x * toUi, pointer.y * toUi)) {
    stroke_.end();
    return;
  }
  paintView_ = camera_.view(static_cast<float>(width) / static_cast<float>(height), meadow_.horizon());
  // The pointer is a point; pixelRay takes a pixel's index and aims at its centre.
  brushAt_ = groundHit(pixelRay(paintView_, pointer.x - 0.5, pointer.y - 0.5, width, height), heights());
  if (!pointer.down || !brushAt_) {
    stroke_.end();
    return;
  }
  // Stamps a quarter of the radius apart: the full-strength core (half the radius) overlaps
  // from one to the next, so the stroke paints evenly however fast it moves.
  const float radius = std::clamp(paint_.radius, ui::kMinBrushRadius, ui::kMaxBrushRadius);
  const float density = paint_.mode == ui::PaintMode::GrassIn ? std::clamp(paint_.density, 0.0f, 1.0f) : 0.0f;
  for (const glm::dvec2& p : stroke_.moveTo({brushAt_->x, brushAt_->z}, 0.25 * radius)) {
    meadow_.paintGrass(p.x, p.y, radius, density);
    painted_ = true;
  }
}

void App::drawBrush(int width, int height, float toUi) const {
  if (!brushAt_) return;
  ui::BrushOutline b;
  b.mode = paint_.mode;
  const float radius = std::clamp(paint_.radius, ui::kMinBrushRadius, ui::kMaxBrushRadius);
  // A ring on the ground (a few centimetres above it, following the hills), projected: runs of
  // the points in front of the eye.
  auto ring = [&](double r, std::vector<std::vector<ui::PanelPoint>>& runs, bool& closed) {
    constexpr int kSteps = 64;
    runs.emplace_back();
    bool broken = false;
    for (int i = 0; i < kSteps; ++i) {
      const double a = 6.283185307179586 * i / kSteps;
      const double x = brushAt_->x + r * std::cos(a), z = brushAt_->z + r * std::sin(a);
      const auto s = projectToScreen(paintView_, {x, meadow_.heightAt(x, z) + 0.03, z}, width, height);
      if (!s) {
        broken = true;
        if (!runs.back().empty()) runs.emplace_back();
        continue;
      }
      runs.back().push_back({static_cast<float>(s->x + 0.5) * toUi, static_cast<float>(s->y + 0.5) * toUi});
    }
    closed = !broken;
  };
  ring(radius, b.rim, b.rimClosed);
  ring(0.5 * radius, b.core, b.coreClosed);
  if (const auto c = projectToScreen(paintView_, *brushAt_, width, height)) {
    b.centre = {static_cast<float>(c->x + 0.5) * toUi, static_cast<float>(c->y + 0.5) * toUi};
    b.centreShown = true;
  }
  ui::SettingsPanel::drawBrush(b);
}

bool App::saveGrassMap() {
  const std::vector<std::uint8_t> png = meadow_.grassMapPng();
  paintMessageError_ = true;
  if (png.empty()) {
    paintMessage_ = "There is no grass map to download yet: paint some grass in or out first";
  } else if (!fileSaver_) {
    paintMessage_ = "This program cannot save files here";
  } else {
    paintMessageError_ = !fileSaver_("grass-map.png", png, &paintMessage_);
  }
  if (paintMessageError_) std::fprintf(stderr, "grass: %s\n", paintMessage_.c_str());
  return !paintMessageError_;
}

bool App::frame(const FrameInput& in) {
  // Before the first frame: while the programs it draws with still compile in the background, the
  // terrain and the meadow round the walker are made ready and nothing is drawn, so the page stays
  // responsive and shows its progress. Where programs do not compile in the background, the
  // meadow's render() waits for them instead.
  if (graphicsReady_ && stats_.frame == 0) {
    const grass::View first = camera_.view(static_cast<float>(std::max(in.width, 1)) / static_cast<float>(std::max(in.height, 1)), meadow_.horizon());
    if (!meadow_.ready(&first)) return false;
  }
  const double t0 = nowSeconds();
  if (startSeconds_ < 0.0) startSeconds_ = lastSeconds_ = in.seconds;
  const float dt = static_cast<float>(std::clamp(in.seconds - lastSeconds_, 0.0, 0.25));
  if (stats_.frame > 0) {
    float ms = static_cast<float>((in.seconds - lastSeconds_) * 1000.0);
    stats_.frameMs = stats_.frame == 1 ? ms : stats_.frameMs * 0.9f + ms * 0.1f;
    if (frameTimes_.size() < 4096) frameTimes_.push_back(ms);
    history_[historyNext_] = ms;
    historyNext_ = (historyNext_ + 1) % kHistory;
  }
  lastSeconds_ = in.seconds;
  // The animation clock the meadow follows (the wind, the clouds, the trail springing back, the
  // day passing): the wall clock since the start, or the frozen time (freeze(), time=t).
  time_ = frozenTime_ ? *frozenTime_ : static_cast<float>(in.seconds - startSeconds_);

  if (!graphicsReady_) return false;  // the context is lost: nothing to draw with until it is restored

  grass::Settings& settings_ = meadow_.settings();
  // Input: every device meets in one mapping (app/Controls.h), then the camera turns and walks.
  DeviceInput devices = in.devices;
  if (!in.cursorLocked) devices.mouseDx = devices.mouseDy = 0.0f;
  const ControlOutput control = mapControls(devices, dt, settings_.mouseSensitivity);
  camera_.turn(control.yawDegrees, control.pitchDegrees);
  camera_.setReach(meadow_.horizon());
  camera_.walk(control.move, dt, heights(), walkArea());
  if (cameraPath_ == CameraPath::Circle) camera_.setPose(benchmarkPose(pathFrame_++, heights()));
  if (cameraPath_ == CameraPath::Walk) camera_.setPose(walkingPose(pathFrame_++, heights()));
  paintFrame(in.pointer, std::max(in.width, 1), std::max(in.height, 1));

  // The settings panel edits the meadow's settings directly; the meadow rebuilds what changed.
  ui_.newFrame();
  ImGui::NewFrame();
  // The panel comes with the meadow's own frames (the start's picture stands alone; it is laid out
  // while the blades grow in), and stays from then on (a context restored starts the meadow over,
  // not the panel).
  if (meadow_.stats().meadowDrawn) panelShown_ = true;
  panelFrames_ = settings_.ui && panelShown_ ? panelFrames_ + 1 : 0;
  if (settings_.ui && panelShown_) {
    // The first readout with a frame time in it comes at once, not a refresh later.
    const bool first = readout_.frameMs <= 0.0f && stats_.frameMs > 0.0f;
    const bool due = first || (in.seconds - readoutSeconds_ >= kReadoutSeconds &&
                               (stats_.frame >= readoutFrame_ + kReadoutFrames || readoutSeconds_ < -1.0e29));
    if (settings_.legacyPasses || due) {
      readoutSeconds_ = in.seconds;
      readoutFrame_ = stats_.frame;
      readout_.frameMs = stats_.frameMs;
      readout_.bladesDrawn = meadow_.stats().bladesDrawn;
      readout_.verticesDrawn = meadow_.stats().vertices;
      std::copy(history_, history_ + kHistory, readoutHistory_);
      readout_.history = readoutHistory_;
      readout_.historyCount = kHistory;
      readout_.historyOffset = historyNext_;
      const grass::Stats& ms = meadow_.stats();
      std::copy(ms.gpuMs, ms.gpuMs + 4, readout_.gpuMs);
      readout_.gpuTimers = ms.gpuTimers;
    }
    ui::PanelView view = readout_;
    view.renderer = meadow_.rendererName();
    view.error = errorText();
    view.cursorLocked = in.cursorLocked;
    view.touch = touchUi_;
    view.gamepad = in.devices.gamepad.connected;
    view.x = camera_.pose.x;
    view.z = camera_.pose.z;
    view.endless = !settings_.reference;
    view.sceneScale = meadow_.stats().renderScale;
    view.wetness = meadow_.wetness();
    // A map painted here, loaded (grassMap=), or made by a script's paintGrass (which places it:
    // grassMapSize); the download says so if there is none after all.
    view.grassMap = painted_ || !settings_.grassMap.empty() || settings_.grassMapSize > 0.0f;
    view.paintMessage = paintMessage_;
    view.paintMessageError = paintMessageError_;
    drawBrush(std::max(in.width, 1), std::max(in.height, 1),
              ImGui::GetIO().DisplaySize.x / static_cast<float>(std::max(in.width, 1)));
    const ui::PanelAction action = panel_.draw(settings_, paint_, view);
    if (action == ui::PanelAction::Reset) resetSettings();
    if (action == ui::PanelAction::DownloadGrassMap) saveGrassMap();
    if (action == ui::PanelAction::ReturnToStart) {
      camera_.pose = kStartPose;
      camera_.settle(heights(), walkArea());
    }
  }
  if (settings_.seed != fieldSeed_ || settings_.terrainSize != fieldSize_ || settings_.reference != fieldReference_)
    settleOnNewField();
  // What the settings were when the first frame was drawn (defaults, stored and URL settings) is
  // the starting point; changes from then on move the version.
  if (stats_.frame == 0) versioned_ = settings_;
  if (!(settings_ == versioned_)) {
    versioned_ = settings_;
    ++settingsVersion_;
  }

  const int w = std::max(in.width, 1), h = std::max(in.height, 1);
  // The walker's feet trample the grass; the meadow draws the frame from the walker's eyes.
  const grass::Trampler feet{0, camera_.pose.x, camera_.pose.z, 0.6f};
  meadow_.setTramplers(&feet, 1);
  if (capture_.requested && !capture_.withUi) meadow_.requestCapture(capture_.coverage, capture_.anyFrame);
  const float daySpeed = settings_.daySpeed;
  meadow_.render(camera_.view(static_cast<float>(w) / static_cast<float>(h), meadow_.horizon()), {0, w, h}, time_);
  // The clock moving the sun (daySpeed) is not a change of settings: nothing is stored for it.
  if (daySpeed > 0.0f) {
    versioned_.timeOfDay = settings_.timeOfDay;
    versioned_.lightPitch = settings_.lightPitch;
    versioned_.lightYaw = settings_.lightYaw;
  }
  if (capture_.requested && !capture_.withUi) {
    grass::Capture c;
    if (meadow_.takeCapture(&c)) {
      capture_.width = c.width;
      capture_.height = c.height;
      capture_.rgba = std::move(c.rgba);  // the only copy: the page reads it from here
      capture_.ready = true;
      capture_.requested = false;
    }
  }

  // The settings panel over the meadow (from its cache, redrawn only when it changed).
  ui_.render(!settings_.legacyPasses, w, h);
  // With the panel: once it has been laid out (ImGui shows a new window from its second frame).
  if (capture_.requested && capture_.withUi && ((meadow_.stats().meadowReady && (!settings_.ui || panelFrames_ >= 2)) || capture_.anyFrame))
    readBackWithUi(w, h);

  stats_.width = w;
  stats_.height = h;
  stats_.frame += 1;
  float cpu = static_cast<float>((nowSeconds() - t0) * 1000.0);
  stats_.cpuMs = stats_.frame == 1 ? cpu : stats_.cpuMs * 0.9f + cpu * 0.1f;
  return true;
}

}  // namespace app
