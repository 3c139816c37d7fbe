#include "scene/AutoScale.h"

#include <algorithm>
#include <cmath>

namespace scene {

void AutoScale::reset(const AutoScaleConfig& config, float scale) {
  config_ = config;
  config_.minScale = std::min(config_.minScale, config_.maxScale);
  scale_ = std::clamp(scale, config_.minScale, config_.maxScale);
  smoothedMs_ = 0.0f;
  haveSample_ = false;
  over_ = under_ = inBand_ = 0;
  coolDown_ = 0;
  probeWait_ = config_.probeUpFrames;
  sinceProbe_ = -1;
  changes_ = 0;
}

void AutoScale::move(float factor) {
  const float next = std::clamp(scale_ * factor, config_.minScale, config_.maxScale);
  over_ = under_ = inBand_ = 0;
  if (next == scale_) return;
  scale_ = next;
  ++changes_;
  coolDown_ = config_.coolDownFrames;
}

bool AutoScale::update(float frameMs) {
  if (!std::isfinite(frameMs) || frameMs <= 0.0f) return false;
  // One long hitch (a shader compiled, the tab was in the background) must not read as a slow view.
  frameMs = std::min(frameMs, 3.0f * config_.targetMs);
  // Smoothed through the cool-down too: by its end the old scale's frames weigh little.
  smoothedMs_ = haveSample_ ? smoothedMs_ + (frameMs - smoothedMs_) * config_.smoothing : frameMs;
  haveSample_ = true;
  if (coolDown_ > 0) {
    --coolDown_;
    return false;
  }
  const float before = scale_;
  const float target = config_.targetMs;
  // The picture's cost grows about with its pixels, the square of the scale.
  const float ideal = std::sqrt(target / smoothedMs_);
  if (sinceProbe_ >= 0) ++sinceProbe_;
  if (smoothedMs_ > target * (1.0f + config_.band)) {
    under_ = inBand_ = 0;
    if (++over_ >= config_.settleFrames && scale_ > config_.minScale) {
      // A step up that headroom did not ask for overshot: wait twice as long before the next one.
      if (sinceProbe_ >= 0) probeWait_ = std::min(probeWait_ * 2, config_.maxProbeUpFrames);
      sinceProbe_ = -1;
      move(std::clamp(ideal, config_.maxStepDown, 0.97f));
    }
  } else if (smoothedMs_ < target * (1.0f - config_.band)) {
    over_ = inBand_ = 0;
    if (++under_ >= config_.settleFrames && scale_ < config_.maxScale) {
      probeWait_ = config_.probeUpFrames;  // headroom shows: no vsync hides it
      sinceProbe_ = -1;
      move(std::clamp(ideal, 1.03f, config_.maxStepUp));
    }
  } else {
    over_ = under_ = 0;
    ++inBand_;
    // A tried step up that held for a while is kept.
    if (sinceProbe_ > 4 * config_.settleFrames) sinceProbe_ = -1;
    if (inBand_ >= probeWait_ && scale_ < config_.maxScale && sinceProbe_ < 0) {
      move(config_.maxStepUp);
      sinceProbe_ = 0;
    }
  }
  return scale_ != before;
}

}  // namespace scene
