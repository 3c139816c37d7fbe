#include "app/App.h"

#include "scene/Jitter.h"
#include "scene/Light.h"
#include "scene/Quality.h"
#include "scene/Sky.h"
#include "scene/Trail.h"
#include "scene/WorldOrigin.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace app {

namespace {
double nowSeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

App::App() {
  terrain_ = std::make_unique<scene::Terrain>(static_cast<std::uint32_t>(settings_.seed));
  camera_.pose = kStartPose;
  camera_.settle(*terrain_, walkArea());
}

scene::WalkArea App::walkArea() const {
  if (!settings_.reference) return {};
  // The field's border, less half a metre.
  return {layout_.fieldMin() + 0.5, layout_.fieldMin() + layout_.fieldSide() - 0.5};
}

App::~App() { releaseGraphics(); }

bool App::initGraphics(std::string& error) {
  if (!renderer_.create(settings_, error)) {
    renderer_.release();
    return false;
  }
  graphicsReady_ = true;
  sceneBuilt_ = false;
  syncScene();
  return true;
}

void App::releaseGraphics() {
  if (!graphicsReady_) return;
  renderer_.release();
  graphicsReady_ = false;
  sceneBuilt_ = false;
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
  renderer_.uiFontsChanged();
}

void App::setTouchUi(bool touch) {
  if (touch == touchUi_) return;
  touchUi_ = touch;
  if (uiScale_ > 0.0f && ImGui::GetCurrentContext()) {
    ui::SettingsPanel::applyStyle(uiScale_, touchUi_);
    renderer_.uiFontsChanged();
  }
}

bool App::uiCovers(float x, float y) const { return settings_.ui && ui::SettingsPanel::covers(x, y); }

void App::syncScene() {
  const bool seedChanged = settings_.seed != built_.seed;
  const bool fieldChanged = seedChanged || settings_.terrainSize != built_.terrainSize ||
                            settings_.reference != built_.reference;
  if (!terrain_ || terrain_->seed() != static_cast<std::uint32_t>(settings_.seed)) {
    terrain_ = std::make_unique<scene::Terrain>(static_cast<std::uint32_t>(settings_.seed));
    meadow_.reset();
    clipmap_ = scene::Clipmap();  // every level refilled on the next frame
  }
  layout_ = scene::GrassLayout(settings_.bladeCount, settings_.terrainSize, static_cast<std::uint32_t>(settings_.seed));
  if (!sceneBuilt_ || fieldChanged) {
    if (settings_.reference) {
      field_ = std::make_unique<scene::HeightGrid>(*terrain_, layout_.fieldMin(), layout_.fieldSide());
      fieldTiles_ = scene::fieldTiles(layout_, *field_);
    } else {
      field_.reset();
      fieldTiles_.clear();
    }
    camera_.settle(*terrain_, walkArea());
    if (graphicsReady_) renderer_.setField(field_.get());
  }
  if (!sceneBuilt_) clipmap_ = scene::Clipmap();  // new GL objects: refill the heights
  if (graphicsReady_) renderer_.setMeadowSeed(static_cast<std::uint32_t>(settings_.seed));
  // The optimized path needs only the new count (a uniform); the reference path rebuilds its buffer.
  const bool grassChanged = fieldChanged || settings_.bladeCount != built_.bladeCount;
  if (graphicsReady_ && (!sceneBuilt_ || grassChanged)) {
    if (!renderer_.setGrass(layout_, *terrain_, settings_.reference)) {
      grassError_ = renderer_.error();
      std::fprintf(stderr, "[grass] %s\n", grassError_.c_str());
    } else {
      grassError_.clear();
    }
  }
  if (graphicsReady_) {
    built_ = settings_;
    sceneBuilt_ = true;
  }
}

const std::string& App::errorText() const {
  return renderer_.shaderError().empty() ? grassError_ : renderer_.shaderError();
}

const std::vector<scene::MeadowTile>& App::followWalker() {
  // Render space: the world relative to an origin near the walker (the finite field keeps the
  // world's origin). The endless terrain and the meadow follow the walker.
  const glm::dvec3 eye = camera_.worldPosition();
  origin_ = settings_.reference ? glm::dvec3(0.0) : scene::renderOrigin(eye.x, eye.z);
  // The clipmap's heights follow the walker in both modes: the grass reads the lie of the land there.
  dirty_.clear();
  clipmap_.update(eye.x, eye.z, dirty_);
  renderer_.updateClipmap(*terrain_, clipmap_, dirty_);
  const std::vector<scene::MeadowTile>& tiles =
      settings_.reference ? fieldTiles_ : meadow_.around(*terrain_, eye.x, eye.z, scene::kGrassDistance + scene::kBladeReach, origin_);
  tileCount_ = tiles.size();
  return tiles;
}

float App::sceneScale(float frameMs) {
  if (!settings_.renderScaleAuto) {
    autoScaleOn_ = false;
    return std::clamp(settings_.renderScale, scene::kMinRenderScale, scene::kMaxRenderScale);
  }
  // The range is the quality level's; a custom mix may go as low as any renderScale, up to 1.
  scene::AutoScaleConfig config;
  const scene::Quality q = scene::qualityOf(settings_);
  if (q == scene::Quality::Custom) {
    config.minScale = scene::kMinRenderScale;
    config.maxScale = 1.0f;
  } else {
    config.minScale = scene::qualityLevel(q).minAutoScale;
    config.maxScale = scene::qualityLevel(q).renderScale;
  }
  config.targetMs = settings_.targetFrameMs;
  const auto& had = autoScale_.config();
  if (!autoScaleOn_ || had.minScale != config.minScale || had.maxScale != config.maxScale ||
      had.targetMs != config.targetMs) {
    // Turned on, or a new level or target: start from the top of the range and adapt down.
    autoScale_.reset(config, config.maxScale);
    autoScaleOn_ = true;
  } else if (frameMs > 0.0f) {
    autoScale_.update(frameMs);
  }
  return autoScale_.scale();
}

bool App::frame(const FrameInput& in) {
  // Before the first frame: while the programs it draws with still compile in the background, the
  // terrain and the meadow around the walker are made ready and nothing is drawn, so the page stays
  // responsive and shows its progress. Where programs do not compile in the background, render()
  // waits for them instead.
  if (graphicsReady_ && stats_.frame == 0 && gfx::Program::compilesInBackground() && !renderer_.prepare(settings_)) {
    followWalker();
    return false;
  }
  const double t0 = nowSeconds();
  if (startSeconds_ < 0.0) startSeconds_ = lastSeconds_ = in.seconds;
  const float dt = static_cast<float>(std::clamp(in.seconds - lastSeconds_, 0.0, 0.25));
  float lastFrameMs = 0.0f;
  if (stats_.frame > 0) {
    float ms = static_cast<float>((in.seconds - lastSeconds_) * 1000.0);
    lastFrameMs = ms;
    stats_.frameMs = stats_.frame == 1 ? ms : stats_.frameMs * 0.9f + ms * 0.1f;
    if (frameTimes_.size() < 4096) frameTimes_.push_back(ms);
    history_[historyNext_] = ms;
    historyNext_ = (historyNext_ + 1) % kHistory;
  }
  lastSeconds_ = in.seconds;
  time_ = frozenTime_ ? *frozenTime_ : static_cast<float>(in.seconds - startSeconds_);
  // The trail springs back on the animation clock, like everything else that moves: a frozen clock
  // holds it, and a clock stepped by hand ages it by exactly the steps (what the tests rely on).
  const float clockDt = frameTime_ ? std::clamp(time_ - *frameTime_, 0.0f, scene::kTrailMaxDt) : 0.0f;
  frameTime_ = time_;

  if (!graphicsReady_) return false;  // the context is lost: nothing to draw with until it is restored

  // Input: every device meets in one mapping (scene/Controls.h), then the camera turns and walks.
  scene::DeviceInput devices = in.devices;
  if (!in.cursorLocked) devices.mouseDx = devices.mouseDy = 0.0f;
  const scene::ControlOutput control = scene::mapControls(devices, dt, settings_.mouseSensitivity);
  camera_.turn(control.yawDegrees, control.pitchDegrees);
  camera_.walk(control.move, dt, *terrain_, walkArea());
  if (cameraPath_ == CameraPath::Circle) camera_.setPose(scene::benchmarkPose(pathFrame_++, *terrain_));
  if (cameraPath_ == CameraPath::Walk) camera_.setPose(scene::walkingPose(pathFrame_++, *terrain_));

  // The day passes on the animation clock (a frozen clock stops it). The clock moving the sun is
  // not a change of settings: nothing is stored or rebuilt for it.
  if (settings_.daySpeed > 0.0f && !frozenTime_) {
    settings_.timeOfDay = scene::advanceClock(settings_.timeOfDay, settings_.daySpeed, dt);
    scene::placeSunOnPath(settings_);
    versioned_.timeOfDay = settings_.timeOfDay;
    versioned_.lightPitch = settings_.lightPitch;
    versioned_.lightYaw = settings_.lightYaw;
  }

  // The settings panel edits settings_ directly; what it changed is rebuilt below.
  renderer_.beginUiFrame();
  ImGui::NewFrame();
  if (settings_.ui) {
    // The first readout with a frame time in it comes at once, not a refresh later.
    const bool first = readout_.frameMs <= 0.0f && stats_.frameMs > 0.0f;
    const bool due = first || (in.seconds - readoutSeconds_ >= kReadoutSeconds &&
                               (stats_.frame >= readoutFrame_ + kReadoutFrames || readoutSeconds_ < -1.0e29));
    if (settings_.legacyPasses || due) {
      readoutSeconds_ = in.seconds;
      readoutFrame_ = stats_.frame;
      readout_.frameMs = stats_.frameMs;
      readout_.bladesDrawn = stats_.bladesDrawn;
      readout_.verticesDrawn = stats_.counters.vertices;
      std::copy(history_, history_ + kHistory, readoutHistory_);
      readout_.history = readoutHistory_;
      readout_.historyCount = kHistory;
      readout_.historyOffset = historyNext_;
      for (int p = 0; p < render::kPassCount; ++p) readout_.gpuMs[p] = renderer_.timer().ms(p);
      readout_.gpuTimers = renderer_.timer().available();
    }
    ui::PanelView view = readout_;
    view.renderer = renderer_.rendererName();
    view.error = errorText();
    view.cursorLocked = in.cursorLocked;
    view.touch = touchUi_;
    view.gamepad = in.devices.gamepad.connected;
    view.x = camera_.pose.x;
    view.z = camera_.pose.z;
    view.endless = !settings_.reference;
    view.sceneScale = sceneScale_;
    const ui::PanelAction action = panel_.draw(settings_, view);
    if (action == ui::PanelAction::Reset) resetSettings();
    if (action == ui::PanelAction::ReturnToStart) {
      camera_.pose = kStartPose;
      camera_.settle(*terrain_, walkArea());
    }
  }
  syncScene();
  // What the settings were when the first frame was drawn (defaults, stored and URL settings) is
  // the starting point; changes from then on move the version.
  if (stats_.frame == 0) versioned_ = settings_;
  if (!(settings_ == versioned_)) {
    versioned_ = settings_;
    ++settingsVersion_;
  }

  const int w = std::max(in.width, 1), h = std::max(in.height, 1);
  // The scene resolution: the output size x renderScale (or the auto scale), within what a texture
  // may be.
  const float scale = sceneScale(lastFrameMs);
  sceneScale_ = scale;
  const int sw = std::clamp(static_cast<int>(std::lround(w * scale)), 1, renderer_.maxFramebufferSize());
  const int sh = std::clamp(static_cast<int>(std::lround(h * scale)), 1, renderer_.maxFramebufferSize());
  const std::vector<scene::MeadowTile>& tiles = followWalker();
  const scene::Camera view = camera_.relativeTo(origin_);
  render::FrameContext ctx{settings_, view, *terrain_, layout_, tiles, clipmap_, origin_,
                           scene::makeLight(settings_, *terrain_, origin_), {}, {}, {}, sw, sh, time_, {}};
  ctx.dt = clockDt;
  ctx.screenDensity = scene::ScreenDensity::forScreen(layout_.density(), sh, scene::Camera::kFovY);
  ctx.view = view.view();
  ctx.projection = view.projection(static_cast<float>(w) / static_cast<float>(h));
  ctx.unjitteredViewProj = ctx.projection * ctx.view;
  ctx.frameIndex = stats_.frame;
  if (settings_.antiAliasing == scene::AntiAliasing::Taa)
    ctx.projection = scene::jitteredProjection(ctx.projection, scene::jitterPixels(stats_.frame), sw, sh);
  ctx.viewProj = ctx.projection * ctx.view;
  sceneWidth_ = sw;
  sceneHeight_ = sh;
  renderer_.render(ctx, w, h, &capture_);

  stats_.counters = ctx.counters;
  stats_.bladesDrawn = ctx.bladesDrawn;
  stats_.multiDraw = ctx.multiDraw;
  stats_.width = w;
  stats_.height = h;
  stats_.frame += 1;
  float cpu = static_cast<float>((nowSeconds() - t0) * 1000.0);
  stats_.cpuMs = stats_.frame == 1 ? cpu : stats_.cpuMs * 0.9f + cpu * 0.1f;
  return true;
}

}  // namespace app
