// The trampling trail's window and spring back (scene/Trail.h).
#include "scene/Trail.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scene;

TEST(Trail, WindowFollowsTheCameraInWholeTexels) {
  glm::vec2 prev = trailOrigin({0.013f, 1.65f, -0.02f});
  for (int i = 1; i < 500; ++i) {
    glm::vec3 eye(0.013f + 0.037f * i, 1.65f, -0.02f - 0.011f * i);
    glm::vec2 o = trailOrigin(eye);
    glm::vec2 steps = (o - prev) / kTrailTexel;
    EXPECT_NEAR(steps.x, std::round(steps.x), 1e-3f);
    EXPECT_NEAR(steps.y, std::round(steps.y), 1e-3f);
    // The camera stays within a texel of the window's centre.
    glm::vec2 centre = o + glm::vec2(kTrailSize * 0.5f);
    EXPECT_LE(std::abs(eye.x - centre.x), kTrailTexel * 1.001f);
    EXPECT_LE(std::abs(eye.z - centre.y), kTrailTexel * 1.001f);
    prev = o;
  }
}

TEST(Trail, SpringBackIsFrameRateIndependent) {
  // 1.5 s at 60 Hz, 30 Hz and 10 Hz leave the same push.
  for (int hz : {60, 30, 10}) {
    float v = 1.0f;
    for (int f = 0; f < hz * 3 / 2; ++f) v *= trailDecay(1.0f / hz);
    EXPECT_NEAR(v, std::exp(-1.5f / kTrailSpringTime), 1e-4f) << hz << " Hz";
    EXPECT_LT(v, 0.05f) << "mostly sprung back after 1.5 s";
  }
  EXPECT_FLOAT_EQ(trailDecay(0.0f), 1.0f);
  EXPECT_FLOAT_EQ(trailDecay(10.0f), trailDecay(kTrailMaxDt));  // a stall counts as one long frame
}
