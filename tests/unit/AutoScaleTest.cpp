// renderScale=auto's controller against synthetic frame-cost models: it converges to the target,
// holds it, and does not oscillate (the number of scale changes stays bounded once converged).
#include "scene/AutoScale.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace scene;

namespace {

// A frame's cost: a fixed part (vertices, CPU) plus a part that grows with the pixels (scale^2),
// with a little deterministic jitter (+-5 %), as the frames of a busy machine have.
struct CostModel {
  float fixedMs, pixelMs;
  float operator()(float scale, int frame) const {
    const float jitter = 1.0f + 0.05f * std::sin(frame * 12.9898f) * std::cos(frame * 4.1414f);
    return (fixedMs + pixelMs * scale * scale) * jitter;
  }
};

struct RunResult {
  int withinBand = 0, frames = 0;
  std::uint64_t changes = 0;
};

// Runs `frames` frames from the current state; counts frames whose cost is within 20 % of the target.
RunResult run(AutoScale& a, const std::function<float(float, int)>& cost, int frames, int start = 0) {
  RunResult r;
  const std::uint64_t before = a.changes();
  for (int i = 0; i < frames; ++i) {
    const float ms = cost(a.scale(), start + i);
    if (std::abs(ms - a.config().targetMs) <= 0.2f * a.config().targetMs) ++r.withinBand;
    a.update(ms);
  }
  r.frames = frames;
  r.changes = a.changes() - before;
  return r;
}

AutoScaleConfig config(float target, float lo, float hi) {
  AutoScaleConfig c;
  c.targetMs = target;
  c.minScale = lo;
  c.maxScale = hi;
  return c;
}

}  // namespace

TEST(AutoScale, ConvergesDownToTheTargetAndHolds) {
  AutoScale a;
  a.reset(config(16.7f, 0.25f, 1.0f), 1.0f);
  const CostModel cost{4.0f, 40.0f};  // 44 ms at full scale; the target is met near scale 0.56
  run(a, cost, 600);
  const float want = std::sqrt((16.7f - 4.0f) / 40.0f);
  EXPECT_NEAR(a.scale(), want, 0.1f);
  const RunResult held = run(a, cost, 3000, 600);
  EXPECT_GE(held.withinBand, held.frames * 0.95) << "frames within 20 % of the target";
  // Converged: only the rare tries of a step up (each waiting twice as long as the last) move it.
  EXPECT_LE(held.changes, 8u);
}

TEST(AutoScale, RisesWhenThereIsHeadroomAndStopsAtTheRangeTop) {
  AutoScale a;
  a.reset(config(16.7f, 0.25f, 1.0f), 0.25f);
  const CostModel cost{2.0f, 8.0f};  // 10 ms at full scale: under the target everywhere
  run(a, cost, 600);
  EXPECT_FLOAT_EQ(a.scale(), 1.0f);
  EXPECT_EQ(run(a, cost, 2000, 600).changes, 0u);
}

TEST(AutoScale, OutOfReachItHoldsWhereALowerScaleStopsBuyingTime) {
  AutoScale a;
  a.reset(config(16.7f, 0.5f, 1.0f), 1.0f);
  const CostModel cost{30.0f, 20.0f};  // never below 35 ms (scale 0.5); 50 ms at full scale
  run(a, cost, 800);
  // Down to the range's floor, which misses the target too: then back up to the scale whose frame
  // is 15 % slower than the floor's, 40.25 ms, where 30 + 20 s^2 gives s = 0.72.
  EXPECT_NEAR(a.scale(), 0.72f, 0.08f);
  EXPECT_NEAR(a.goalMs(), 35.0f * 1.15f, 3.0f);
  const RunResult held = run(a, cost, 2000, 800);
  EXPECT_EQ(held.changes, 0u);
}

TEST(AutoScale, ASoftwareRasterizerKeepsItsResolution) {
  // Measured on llvmpipe (tests/browser bench, 640x360): about 267 ms at scale 1 and 218 ms at
  // 0.25, so almost all of the frame is fixed cost. Low's range is 0.25 to 0.5.
  AutoScale a;
  a.reset(config(16.7f, 0.25f, 0.5f), 0.5f);
  const CostModel cost{214.0f, 52.0f};
  run(a, cost, 600);
  EXPECT_FLOAT_EQ(a.scale(), 0.5f) << "a quarter of the pixels buys 4 % of the frame: not worth it";
  EXPECT_EQ(run(a, cost, 2000, 600).changes, 0u);
}

TEST(AutoScale, AFrameThatHardlyFollowsTheScaleDoesNotCycleOnASwayingMachine) {
  // A software rasterizer on a shared machine: the frame is mostly fixed cost (135 ms, 150 at full
  // scale) and the machine's speed sways by 12 % over 300 frames. The target (118 ms) is out of
  // reach, so the goal is raised and the scale kept high; the sway must not read as a cheaper view
  // each time it dips (that dropped the goal, sent the scale down to the floor and back up).
  AutoScale a;
  a.reset(config(118.0f, 0.25f, 1.0f), 1.0f);
  const CostModel base{135.0f, 15.0f};
  const auto swaying = [&](float scale, int frame) {
    return base(scale, frame) * (1.0f + 0.12f * std::sin(6.2831853f * static_cast<float>(frame) / 300.0f));
  };
  run(a, swaying, 900);
  EXPECT_GT(a.goalMs(), 118.0f);
  const RunResult held = run(a, swaying, 1800, 900);
  EXPECT_LE(held.changes, 2u) << "scale " << a.scale() << ", goal " << a.goalMs();
}

TEST(AutoScale, ASlowMachineIsBackAtItsResolutionWithinSeconds) {
  // Two frames a second (the page's low level on this machine: about 500 ms at 480x270), almost
  // all of it fixed cost. The visitor must not watch a blurred meadow for half a minute.
  AutoScale a;
  a.reset(config(16.7f, 0.25f, 0.5f), 0.5f);
  const CostModel cost{480.0f, 40.0f};
  int belowTop = 0;
  for (int i = 0; i < 30; ++i) {
    if (a.scale() < 0.5f) ++belowTop;
    a.update(cost(a.scale(), i));
  }
  EXPECT_FLOAT_EQ(a.scale(), 0.5f);
  EXPECT_LE(belowTop, 14) << "frames drawn below the top of the range (7 s at 2 frames a second)";
  EXPECT_EQ(run(a, cost, 200, 30).changes, 0u);
}

TEST(AutoScale, AHitchOnTheFirstFrameDecidesNothing) {
  AutoScale a;
  a.reset(config(16.7f, 0.25f, 1.0f), 1.0f);
  a.update(2500.0f);  // the first frame after a change compiled its programs
  for (int i = 0; i < 300; ++i) a.update(15.0f);
  EXPECT_EQ(a.changes(), 0u);
  EXPECT_NEAR(a.smoothedMs(), 15.0f, 0.01f);
}

TEST(AutoScale, TheTargetComesBackWhenTheViewGetsCheap) {
  AutoScale a;
  a.reset(config(16.7f, 0.25f, 1.0f), 1.0f);
  run(a, CostModel{200.0f, 20.0f}, 600);  // out of reach: the goal is raised, the scale kept high
  EXPECT_GT(a.goalMs(), 200.0f);
  EXPECT_GT(a.scale(), 0.9f);
  run(a, CostModel{4.0f, 20.0f}, 800, 600);  // now the target is in reach at s = 0.8
  EXPECT_FLOAT_EQ(a.goalMs(), 16.7f);
  EXPECT_NEAR(a.scale(), std::sqrt(12.7f / 20.0f), 0.1f);
}

TEST(AutoScale, FollowsAHeavierViewAndBack) {
  AutoScale a;
  a.reset(config(20.0f, 0.25f, 1.0f), 1.0f);
  run(a, CostModel{4.0f, 12.0f}, 400);  // light view: 16 ms at full scale
  EXPECT_FLOAT_EQ(a.scale(), 1.0f);
  run(a, CostModel{4.0f, 48.0f}, 600, 400);  // heavier view: the scale comes down
  EXPECT_LT(a.scale(), 0.75f);
  run(a, CostModel{4.0f, 12.0f}, 600, 1000);  // and goes back up
  EXPECT_FLOAT_EQ(a.scale(), 1.0f);
}

TEST(AutoScale, UnderVsyncItHoldsAndTriesUpRarely) {
  // A 60 Hz display: a frame takes a whole number of 16.7 ms intervals, so headroom never shows.
  AutoScale a;
  a.reset(config(16.7f, 0.25f, 1.0f), 1.0f);
  const auto vsync = [](float scale, int frame) {
    const float ms = CostModel{3.0f, 30.0f}(scale, frame);  // fits one interval below scale ~0.67
    return std::ceil(ms / 16.67f) * 16.67f;
  };
  run(a, vsync, 600);
  EXPECT_LT(a.scale(), 0.7f);
  const RunResult held = run(a, vsync, 6000, 600);
  EXPECT_GE(held.withinBand, held.frames * 0.9);
  EXPECT_LE(held.changes, 12u) << "steps up that overshoot come ever more rarely";
}

TEST(AutoScale, IgnoresOneLongHitch) {
  AutoScale a;
  a.reset(config(16.7f, 0.25f, 1.0f), 1.0f);
  for (int i = 0; i < 100; ++i) a.update(15.0f);
  a.update(2000.0f);  // a shader compiled
  for (int i = 0; i < 100; ++i) a.update(15.0f);
  EXPECT_EQ(a.changes(), 0u);
  EXPECT_FALSE(a.update(std::nanf("")));
}
