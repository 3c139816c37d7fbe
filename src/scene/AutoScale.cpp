#include "scene/AutoScale.h"

#include <algorithm>
#include <cmath>

namespace scene {

void AutoScale::reset(const AutoScaleConfig& config, float scale) {
  config_ = config;
  config_.minScale = std::min(config_.minScale, config_.maxScale);
  scale_ = std::clamp(scale, config_.minScale, config_.maxScale);
  config_.warmFrames = std::clamp(config_.warmFrames, 1, 8);
  smoothedMs_ = 0.0f;
  haveSample_ = false;
  warmCount_ = 0;
  over_ = under_ = inBand_ = 0;
  coolDown_ = 0;
  probeWait_ = config_.probeUpFrames;
  sinceProbe_ = -1;
  changes_ = 0;
  points_ = 0;
  haveModel_ = false;
  goalMs_ = config_.targetMs;
}

void AutoScale::move(float factor) {
  const float next = std::clamp(scale_ * factor, config_.minScale, config_.maxScale);
  over_ = under_ = inBand_ = 0;
  if (next == scale_) return;
  scale_ = next;
  ++changes_;
  coolDown_ = config_.coolDownFrames;
  warmCount_ = 0;  // the old scale's smoothed time says nothing of the new one
  haveSample_ = false;
}

void AutoScale::observe() {
  // The latest points at different scales (a point at the latest one's scale replaces it).
  const Point now{scale_ * scale_, smoothedMs_};
  if (points_ > 0 && std::abs(now.pixels - point_[points_ - 1].pixels) < 0.05f * std::max(now.pixels, point_[points_ - 1].pixels)) {
    point_[points_ - 1] = now;
  } else if (points_ < kPoints) {
    point_[points_++] = now;
  } else {
    std::copy(point_ + 1, point_ + kPoints, point_);
    point_[kPoints - 1] = now;
  }
  if (points_ < 2) return;
  // Least squares through the points.
  float sx = 0.0f, sy = 0.0f, sxx = 0.0f, sxy = 0.0f, lo = 1e30f, hi = 0.0f;
  for (int i = 0; i < points_; ++i) {
    const Point& p = point_[i];
    sx += p.pixels;
    sy += p.ms;
    sxx += p.pixels * p.pixels;
    sxy += p.pixels * p.ms;
    lo = std::min(lo, p.pixels);
    hi = std::max(hi, p.pixels);
  }
  const float n = static_cast<float>(points_);
  const float denom = n * sxx - sx * sx;
  if (!(denom > 0.0f)) return;
  // A frame that got slower at a lower scale is noise (or a heavier view): no pixel cost seen.
  pixelMs_ = std::max(0.0f, (n * sxy - sx * sy) / denom);
  fixedMs_ = std::max(0.0f, (sy - pixelMs_ * sx) / n);
  spread_ = hi / std::max(lo, 1e-6f);
  haveModel_ = true;
}

float AutoScale::scaleFor(float ms) const {
  if (!haveModel_) return scale_ * std::sqrt(ms / smoothedMs_);  // cost about the pixels, scale^2
  if (pixelMs_ <= 0.0f) return ms >= fixedMs_ ? config_.maxScale : config_.minScale;
  return std::sqrt(std::max(0.0f, ms - fixedMs_) / pixelMs_);
}

bool AutoScale::update(float frameMs) {
  if (!std::isfinite(frameMs) || frameMs <= 0.0f) return false;
  if (coolDown_ > 0) {  // frames drawn at the old scale, still in flight
    --coolDown_;
    return false;
  }
  if (!haveSample_) {
    // A fresh start of the smoothed time: the median of a few frames, so that neither one hitch
    // nor a slow ramp from an old value decides the first move.
    warm_[warmCount_++] = frameMs;
    if (warmCount_ < config_.warmFrames) return false;
    std::sort(warm_, warm_ + warmCount_);
    smoothedMs_ = warm_[warmCount_ / 2];
    haveSample_ = true;
    sinceWarm_ = 1;
    return false;
  }
  // One long hitch (a shader compiled, the tab was in the background) must not read as a slow view.
  frameMs = std::min(frameMs, 3.0f * smoothedMs_);
  // The mean of the frames since the fresh start (the median counting as one), until there are as
  // many as the smoothing weighs: a steadier estimate than a moving average seeded by one value.
  ++sinceWarm_;
  smoothedMs_ += (frameMs - smoothedMs_) * std::max(config_.smoothing, 1.0f / static_cast<float>(sinceWarm_));
  // Frames outside the band before a move: settleFrames, or fewer where frames are slow (a move
  // should not wait half a minute on a machine drawing two frames a second).
  const int settle = std::clamp(static_cast<int>(config_.settleSeconds * 1000.0f / smoothedMs_), std::min(3, config_.settleFrames),
                                config_.settleFrames);
  const float before = scale_;
  const float target = config_.targetMs;
  const bool raised = goalMs_ > target;
  if (sinceProbe_ >= 0) ++sinceProbe_;
  if (smoothedMs_ > goalMs_ * (1.0f + config_.band)) {
    under_ = inBand_ = 0;
    if (++over_ >= settle) {
      observe();
      if (scale_ > config_.minScale) {
        // A step up that headroom did not ask for overshot: wait twice as long before the next one.
        if (sinceProbe_ >= 0) probeWait_ = std::min(probeWait_ * 2, config_.maxProbeUpFrames);
        sinceProbe_ = -1;
        // Far over the goal (no display's interval explains four times the goal), the estimate is
        // followed all the way; near it, in small steps.
        const float lowest = smoothedMs_ > 4.0f * goalMs_ ? 0.0f : config_.maxStepDown;
        const float floorMs = fixedMs_ + pixelMs_ * config_.minScale * config_.minScale;
        if (haveModel_ && spread_ >= 2.0f && floorMs > goalMs_ * (1.0f + config_.band)) {
          // Scales at least twice the pixels apart say that even the lowest misses the goal: aim
          // at once for a frame at most `band` slower than the lowest scale's (as below, where the
          // lowest was measured). Twice the pixels: no display's interval hides that much work.
          goalMs_ = floorMs * (1.0f + config_.band);
          move(scaleFor(goalMs_) / scale_);
        } else {
          move(std::clamp(scaleFor(goalMs_) / scale_, lowest, 0.97f));
        }
      } else if (haveModel_) {
        // The lowest scale, settled, still misses the goal: no scale reaches it. Lowering the
        // resolution is worth it only while it buys frame time, so aim for a frame at most `band`
        // slower than this one, at the scale the model gives for that.
        goalMs_ = smoothedMs_ * (1.0f + config_.band);
        move(scaleFor(goalMs_) / scale_);
      } else {
        over_ = 0;
      }
    }
  } else if (smoothedMs_ < goalMs_ * (1.0f - config_.band)) {
    over_ = inBand_ = 0;
    if (++under_ >= settle) {
      if (raised && smoothedMs_ < goalMs_ * (1.0f - 2.0f * config_.band)) {
        // Far under a goal that was raised for lack of reach (twice the band): the view got
        // cheaper. The real target again, and a new model from what follows. Just under the band
        // is noise around a frame that hardly follows the scale: dropping the goal there would
        // start the climb down to the floor and the jump back up again.
        goalMs_ = target;
        haveModel_ = false;
        points_ = 0;
      }
      observe();
      if (scale_ < config_.maxScale) {
        probeWait_ = config_.probeUpFrames;  // headroom shows: no vsync hides it
        sinceProbe_ = -1;
        move(std::clamp(scaleFor(goalMs_) / scale_, 1.03f, config_.maxStepUp));
      } else {
        under_ = 0;
      }
    }
  } else {
    over_ = under_ = 0;
    ++inBand_;
    if (sinceProbe_ >= settle && smoothedMs_ > goalMs_) {
      // A step up that headroom did not ask for made the frame slower than the goal, though still
      // in the band: step back, and wait twice as long before the next try.
      probeWait_ = std::min(probeWait_ * 2, config_.maxProbeUpFrames);
      sinceProbe_ = -1;
      move(1.0f / config_.maxStepUp);
      return scale_ != before;
    }
    // A tried step up that held for a while is kept.
    if (sinceProbe_ > 4 * settle) sinceProbe_ = -1;
    // Not while the goal is raised: there the model chose the scale, and frames well over the
    // display's interval show any headroom.
    if (!raised && inBand_ >= probeWait_ && scale_ < config_.maxScale && sinceProbe_ < 0) {
      observe();  // a settled point in the band: the model sees the scale that meets the goal
      move(config_.maxStepUp);
      sinceProbe_ = 0;
    }
  }
  return scale_ != before;
}

}  // namespace scene
