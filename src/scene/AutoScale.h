// renderScale=auto: a controller that steers the scene resolution so that frames hold a frame-time
// target as the view changes. It sees one frame time per frame and answers with the scale to draw
// the next frame at. Pure logic, no clock and no GL: App feeds it the wall time between frames, the
// unit tests a synthetic frame-cost model.
//
// Hysteresis keeps it from oscillating: the frame time is smoothed; the scale moves only after the
// smoothed time has stayed outside a band around the target for a while (12 frames, or 3 s where
// frames are slow); each move is a small factor, within the quality level's range, unless the
// frame is far over the target; after a move it skips the frames in flight and starts the smoothed
// time afresh from the median of the next few. Under vsync a frame never looks faster than the
// display's interval, so headroom cannot be seen: after a long quiet spell in the band it tries
// one step up, and if that overshoots it steps back and waits twice as long before trying again.
//
// Where even the range's lowest scale misses the target (a machine whose frame is mostly fixed
// cost, such as a software rasterizer), lowering the resolution would blur the picture and buy
// little: the controller fits the frame's cost to `fixed + perPixel * scale^2` by least squares
// through the settled frame times of the last three scales it left, and when that model says the
// target is out of reach (measured at the lowest scale, or predicted from scales at least twice the
// pixels apart), it aims instead for a frame at most `band` slower than the lowest scale's: the
// scale climbs back to where it still buys frame time. A cheaper view, seen as frames under that
// goal by twice the band (less is noise on such a machine), brings the real target back.
#pragma once

#include <cstdint>

namespace scene {

struct AutoScaleConfig {
  float targetMs = 1000.0f / 60.0f;  // the frame time to hold
  float minScale = 0.5f, maxScale = 1.0f;
  float band = 0.15f;                // within target x (1 +- band): leave the scale alone
  float smoothing = 0.1f;            // weight of each new frame in the smoothed frame time
  int settleFrames = 12;             // frames outside the band before the scale moves ...
  float settleSeconds = 3.0f;        // ... or this long (at least 3 frames), where frames are slow
  int coolDownFrames = 2;            // frames ignored after a move (the old scale's frames in flight)
  int warmFrames = 5;                // then frames whose median starts the smoothed time afresh
  float maxStepDown = 0.8f;          // the smallest factor of one move down (within 4x the goal;
                                     // further over, one move goes as far as the estimate says)
  float maxStepUp = 1.1f;            // the largest factor of one move up
  int probeUpFrames = 240;           // frames in the band (at less than maxScale) before trying a step up
  int maxProbeUpFrames = 3840;       // the longest wait between such tries, after repeated overshoots
};

class AutoScale {
 public:
  // Starts over at `scale` (clamped to the range); forgets the measured frame times.
  void reset(const AutoScaleConfig& config, float scale);
  // One frame's time in milliseconds; returns true when the scale changed.
  bool update(float frameMs);

  float scale() const { return scale_; }
  float smoothedMs() const { return smoothedMs_; }
  // The frame time being held: the target, or more where the model says no scale reaches it.
  float goalMs() const { return goalMs_; }
  const AutoScaleConfig& config() const { return config_; }
  std::uint64_t changes() const { return changes_; }  // moves since reset

 private:
  void move(float factor);
  // A settled frame time at the current scale: refits the cost model and the goal.
  void observe();
  // The scale the model predicts meets `ms`; the square-root rule where there is no model yet.
  float scaleFor(float ms) const;

  AutoScaleConfig config_;
  float scale_ = 1.0f;
  float smoothedMs_ = 0.0f;
  bool haveSample_ = false;
  float warm_[8] = {};
  int warmCount_ = 0;         // samples gathered towards the fresh start of the smoothed time
  int sinceWarm_ = 0;         // samples since it
  int over_ = 0, under_ = 0, inBand_ = 0;  // consecutive frames above, below, within the band
  int coolDown_ = 0;
  int probeWait_ = 0;          // the current wait before a step up that headroom did not ask for
  int sinceProbe_ = -1;        // frames since such a step (-1: none pending)
  std::uint64_t changes_ = 0;
  // The cost model, from the last settled points at different scales.
  struct Point {
    float pixels, ms;  // scale^2 and the smoothed frame time there
  };
  static constexpr int kPoints = 3;
  Point point_[kPoints] = {};
  int points_ = 0;
  bool haveModel_ = false;
  float spread_ = 1.0f;  // the largest over the smallest pixel count among the points
  float fixedMs_ = 0.0f, pixelMs_ = 0.0f;  // frame ms = fixedMs_ + pixelMs_ * scale^2
  float goalMs_ = 0.0f;
};

}  // namespace scene
