// The sun's cascade maths: splits, slice spheres and texel snapping.
#include "scene/Cascades.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace scene;

TEST(Cascades, SplitsAreMonotonicAndCoverNearToFar) {
  for (int n = 1; n <= kMaxCascades; ++n) {
    auto s = cascadeSplits(0.05f, 140.0f, n);
    ASSERT_EQ(s.size(), static_cast<std::size_t>(n + 1));
    EXPECT_FLOAT_EQ(s.front(), 0.05f);
    EXPECT_FLOAT_EQ(s.back(), 140.0f);
    for (int i = 0; i < n; ++i) EXPECT_LT(s[i], s[i + 1]) << "cascades " << n << " split " << i;
  }
}

TEST(Cascades, LambdaBlendsUniformAndLogarithmic) {
  auto uni = cascadeSplits(1.0f, 101.0f, 4, 0.0f);
  EXPECT_NEAR(uni[1], 26.0f, 1e-4);
  EXPECT_NEAR(uni[2], 51.0f, 1e-4);
  auto lg = cascadeSplits(1.0f, 100.0f, 4, 1.0f);
  EXPECT_NEAR(lg[2], 10.0f, 1e-4);  // geometric: sqrt(1 * 100)
  auto practical = cascadeSplits(1.0f, 100.0f, 4, 0.7f);
  EXPECT_NEAR(practical[2], 0.7f * 10.0f + 0.3f * 50.5f, 1e-3);
  // The near cascade is much shorter than a uniform quarter: near shadows get the texels.
  EXPECT_LT(practical[1], 0.5f * (100.0f - 1.0f) / 4.0f);
}

TEST(Cascades, CountIsClamped) {
  EXPECT_EQ(cascadeSplits(0.1f, 50.0f, 0).size(), 2u);
  EXPECT_EQ(cascadeSplits(0.1f, 50.0f, 9).size(), static_cast<std::size_t>(kMaxCascades + 1));
}

TEST(Cascades, FarLimitFollowsTheFieldWithinBounds) {
  EXPECT_FLOAT_EQ(cascadeFar(20.0f), 70.0f);
  EXPECT_NEAR(cascadeFar(100.0f), 141.42f, 0.01f);
  EXPECT_FLOAT_EQ(cascadeFar(1000.0f), 300.0f);
}

TEST(Cascades, SliceSphereHoldsEveryCornerAndIsTight) {
  const float tanY = std::tan(glm::radians(30.0f)), tanX = tanY * 16.0f / 9.0f;
  for (auto [n, f] : {std::pair{0.05f, 8.0f}, {8.0f, 30.0f}, {30.0f, 140.0f}}) {
    SliceSphere s = sliceSphere(n, f, tanX, tanY);
    for (float d : {n, f})
      for (float sx : {-1.0f, 1.0f})
        for (float sy : {-1.0f, 1.0f}) {
          glm::vec3 corner(sx * d * tanX, sy * d * tanY, d);
          EXPECT_LE(glm::length(corner - glm::vec3(0, 0, s.centre)), s.radius * 1.0001f);
        }
    // Tight: the far corners touch it.
    glm::vec3 farCorner(f * tanX, f * tanY, f);
    EXPECT_NEAR(glm::length(farCorner - glm::vec3(0, 0, s.centre)), s.radius, s.radius * 1e-4f);
    // No larger than the slice's diagonal-based bound.
    EXPECT_LE(s.radius, glm::length(farCorner - glm::vec3(-n * tanX, -n * tanY, n)));
  }
}

TEST(Cascades, SnappedOriginMovesByWholeTexels) {
  const float texel = 40.0f / 1024.0f;
  glm::vec2 prev = snapToTexel({3.1234f, -7.77f}, texel);
  for (int i = 1; i < 200; ++i) {
    // A slow walk: 1.3 cm per step.
    glm::vec2 c(3.1234f + 0.013f * i, -7.77f + 0.004f * i);
    glm::vec2 s = snapToTexel(c, texel);
    glm::vec2 steps = (s - prev) / texel;
    EXPECT_NEAR(steps.x, std::round(steps.x), 1e-3f);
    EXPECT_NEAR(steps.y, std::round(steps.y), 1e-3f);
    // The window stays within a texel of where it should be.
    EXPECT_LE(c.x - s.x, texel * 1.0001f);
    EXPECT_GE(c.x - s.x, -1e-5f);
    prev = s;
  }
  // Moves smaller than a texel leave it where it was.
  glm::vec2 a = snapToTexel({10.0f * texel + 0.1f * texel, 0.5f * texel}, texel);
  glm::vec2 b = snapToTexel({10.0f * texel + 0.8f * texel, 0.9f * texel}, texel);
  EXPECT_EQ(a, b);
}

namespace {
// The light-space (NDC) position of the world's origin: how far the window has moved.
glm::vec2 originNdc(const glm::mat4& m) { return glm::vec2(m * glm::vec4(0, 0, 0, 1)); }
}  // namespace

TEST(Cascades, FittedWindowMovesByWholeTexelsAsTheCameraWalksAndTurns) {
  const glm::vec3 sun = glm::normalize(glm::vec3(0.5f, 0.35f, -0.6f));
  const Aabb field{{-50, -4, -50}, {50, 6, 50}};
  const float tanY = std::tan(glm::radians(30.0f)), tanX = tanY * 16.0f / 9.0f;
  const int res = 1024;
  auto splits = cascadeSplits(0.05f, cascadeFar(100.0f), 3);
  for (int c = 0; c < 3; ++c) {
    glm::mat4 first = fitSunToSlice(sun, {0, 1.65f, 0}, {0, 0, -1}, tanX, tanY, splits[c], splits[c + 1], field, res);
    glm::mat4 prev = first;
    int moved = 0;
    for (int i = 1; i <= 300; ++i) {
      // 1.5 cm a step while turning 0.2 degrees a step.
      const float yaw = glm::radians(0.2f * i);
      glm::vec3 eye(0.015f * i, 1.65f, -0.004f * i);
      glm::vec3 fwd(std::sin(yaw), -0.1f, -std::cos(yaw));
      glm::mat4 m = fitSunToSlice(sun, eye, glm::normalize(fwd), tanX, tanY, splits[c], splits[c + 1], field, res);
      // The window's size never changes...
      EXPECT_FLOAT_EQ(m[0][0], first[0][0]);
      EXPECT_FLOAT_EQ(m[1][1], first[1][1]);
      // ... and it moves in whole texels (NDC spans 2 over `res` texels).
      glm::vec2 steps = (originNdc(m) - originNdc(prev)) * (res * 0.5f);
      EXPECT_NEAR(steps.x, std::round(steps.x), 2e-2f) << "cascade " << c << " step " << i;
      EXPECT_NEAR(steps.y, std::round(steps.y), 2e-2f) << "cascade " << c << " step " << i;
      if (steps != glm::vec2(0.0f)) ++moved;
      prev = m;
    }
    EXPECT_GT(moved, 0) << "the window follows the camera";
  }
}

TEST(Cascades, FittedWindowHoldsItsSlice) {
  const glm::vec3 sun = glm::normalize(glm::vec3(-0.3f, 0.5f, 0.7f));
  const Aabb field{{-50, -4, -50}, {50, 6, 50}};
  const float tanY = std::tan(glm::radians(30.0f)), tanX = tanY * 16.0f / 9.0f;
  const glm::vec3 eye(3, 1.65f, 4), fwd = glm::normalize(glm::vec3(0.3f, -0.2f, -1.0f));
  const glm::vec3 right = glm::normalize(glm::cross(fwd, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, fwd);
  auto splits = cascadeSplits(0.05f, 141.0f, 4);
  for (int c = 0; c < 4; ++c) {
    glm::mat4 m = fitSunToSlice(sun, eye, fwd, tanX, tanY, splits[c], splits[c + 1], field, 1024);
    for (float d : {splits[c], splits[c + 1]})
      for (float sx : {-1.0f, 1.0f})
        for (float sy : {-1.0f, 1.0f}) {
          glm::vec3 p = eye + fwd * d + right * (sx * d * tanX) + up * (sy * d * tanY);
          glm::vec4 ndc = m * glm::vec4(p, 1.0f);
          EXPECT_LE(std::abs(ndc.x), 1.0f);
          EXPECT_LE(std::abs(ndc.y), 1.0f);
          // Depth covers the field's box (corners high in the sky hold nothing to shade).
          if (p.y >= field.lo.y && p.y <= field.hi.y && std::abs(p.x) <= 50 && std::abs(p.z) <= 50)
            EXPECT_LE(std::abs(ndc.z), 1.0f);
        }
  }
}

TEST(Cascades, WindowAroundTheEyeHoldsEverythingWithinReach) {
  const float reach = 70.0f, yMin = -4.0f, yMax = 8.0f;
  for (const glm::vec3 sun : {glm::normalize(glm::vec3(0.5f, 0.35f, -0.6f)), glm::normalize(glm::vec3(-0.2f, 0.9f, 0.1f)),
                              glm::normalize(glm::vec3(0.0f, 0.08f, 1.0f))})
    for (const glm::vec3 eye : {glm::vec3(0, 1.7f, 0), glm::vec3(4.3f, 2.0f, -9.1f), glm::vec3(-37.5f, 5.0f, 61.25f)}) {
      const glm::mat4 m = fitSunAroundEye(sun, eye, reach, yMin, yMax);
      for (int a = 0; a < 36; ++a)
        for (float elevation : {-0.2f, 0.0f, 0.3f}) {
          // Points at the reach in every direction, and the ground on the way to them.
          const float yaw = glm::radians(10.0f * a);
          const glm::vec3 dir = glm::normalize(glm::vec3(std::cos(yaw), elevation, std::sin(yaw)));
          for (float d : {0.5f * reach, reach}) {
            const glm::vec3 p = eye + dir * d;
            const glm::vec4 ndc = m * glm::vec4(p, 1.0f);
            EXPECT_LE(std::abs(ndc.x), 1.0f) << "point at " << d << " m, yaw " << 10 * a;
            EXPECT_LE(std::abs(ndc.y), 1.0f) << "point at " << d << " m, yaw " << 10 * a;
            if (p.y < yMin || p.y > yMax) continue;
            EXPECT_LE(std::abs(ndc.z), 1.0f);
            // The highest caster that can shade it: up the ray towards the sun, as high as yMax
            // (a hill 2 to 21 m up: 25 to 250 m away at these suns).
            const glm::vec3 caster = p + sun * ((yMax - p.y) / sun.y);
            EXPECT_LE(std::abs((m * glm::vec4(caster, 1.0f)).z), 1.0f) << "caster " << glm::length(caster - p) << " m away";
          }
        }
    }
}

TEST(Cascades, WindowAroundTheEyeStaysPutWithinAStepAndMovesByWholeTexels) {
  const glm::vec3 sun = glm::normalize(glm::vec3(0.5f, 0.35f, -0.6f));
  const int res = 2048;
  glm::mat4 prev = fitSunAroundEye(sun, {0, 1.7f, 0}, 70.0f, -4.0f, 8.0f);
  int changes = 0;
  // 60 m in 1 cm steps: the window (149 m wide) steps every 9.3 m along each light axis.
  for (int i = 1; i <= 6000; ++i) {
    const glm::vec3 eye(0.008f * i, 1.7f + 0.3f * std::sin(0.01f * i), -0.006f * i);
    const glm::mat4 m = fitSunAroundEye(sun, eye, 70.0f, -4.0f, 8.0f);
    if (m == prev) continue;
    ++changes;
    EXPECT_FLOAT_EQ(m[0][0], prev[0][0]);  // the same size
    const glm::vec2 steps = (originNdc(m) - originNdc(prev)) * (res * 0.5f);
    EXPECT_NEAR(steps.x, std::round(steps.x), 2e-2f) << "step " << i;
    EXPECT_NEAR(steps.y, std::round(steps.y), 2e-2f) << "step " << i;
    // The depth range belongs to the window: the matrix changes only when the window steps.
    EXPECT_GE(std::abs(std::round(steps.x)) + std::abs(std::round(steps.y)), 128.0f) << "step " << i;
    prev = m;
  }
  // The walk crosses about 2.5 steps of the window's grid (it runs mostly along the light's y).
  EXPECT_GE(changes, 2) << "the window follows the walker";
  EXPECT_LE(changes, 5) << "... but only step by step, so the terrain's map can be kept";
}

TEST(Cascades, WindowAroundTheEyeIsTheSameInTheWorldWhateverTheOrigin) {
  const glm::vec3 sun = glm::normalize(glm::vec3(-0.3f, 0.5f, 0.7f));
  const glm::dvec3 eyeWorld(10234.6, 3.1, -5521.2);
  const glm::dvec3 worldPoint(10260.0, 1.0, -5500.0);
  glm::vec4 first(0.0f);
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 origin = k == 0 ? glm::dvec3(10240.0, 0.0, -5504.0) : k == 1 ? glm::dvec3(10176.0, 0.0, -5568.0)
                                                                          : glm::dvec3(10304.0, 0.0, -5440.0);
    const glm::mat4 m = fitSunAroundEye(sun, glm::vec3(eyeWorld - origin), 70.0f, -4.0f, 8.0f, origin);
    const glm::vec4 ndc = m * glm::vec4(glm::vec3(worldPoint - origin), 1.0f);
    if (k == 0) first = ndc;
    EXPECT_NEAR(ndc.x, first.x, 1e-4f) << "origin " << k;
    EXPECT_NEAR(ndc.y, first.y, 1e-4f) << "origin " << k;
  }
}
