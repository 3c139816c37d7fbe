// The TAA jitter: the Halton (2, 3) sequence and the projection it shifts.
#include "scene/Jitter.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <set>

using namespace scene;

TEST(Jitter, HaltonIsTheRadicalInverse) {
  EXPECT_FLOAT_EQ(halton(1, 2), 0.5f);
  EXPECT_FLOAT_EQ(halton(2, 2), 0.25f);
  EXPECT_FLOAT_EQ(halton(3, 2), 0.75f);
  EXPECT_FLOAT_EQ(halton(4, 2), 0.125f);
  EXPECT_FLOAT_EQ(halton(1, 3), 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(halton(2, 3), 2.0f / 3.0f);
  EXPECT_FLOAT_EQ(halton(3, 3), 1.0f / 9.0f);
  EXPECT_FLOAT_EQ(halton(5, 3), 7.0f / 9.0f);
}

TEST(Jitter, OffsetsStayInsideThePixelAndAverageNearItsCentre) {
  glm::vec2 sum(0.0f);
  std::set<std::pair<float, float>> distinct;
  for (std::uint64_t f = 0; f < kJitterCycle; ++f) {
    glm::vec2 j = jitterPixels(f);
    EXPECT_GT(j.x, -0.5f);
    EXPECT_LT(j.x, 0.5f);
    EXPECT_GT(j.y, -0.5f);
    EXPECT_LT(j.y, 0.5f);
    sum += j;
    distinct.insert({j.x, j.y});
  }
  EXPECT_EQ(distinct.size(), static_cast<std::size_t>(kJitterCycle));
  // Halton points are evenly spread: their mean is within a sixteenth of a pixel of the centre.
  EXPECT_LT(glm::length(sum / float(kJitterCycle)), 1.0f / 16.0f);
  EXPECT_EQ(jitterPixels(3), jitterPixels(3 + kJitterCycle));  // the cycle repeats
}

TEST(Jitter, ProjectionMovesPointsByTheOffsetInPixelsAtEveryDepth) {
  const int w = 320, h = 180;
  glm::mat4 p = glm::perspective(glm::radians(60.0f), float(w) / h, 0.05f, 600.0f);
  glm::mat4 j = jitteredProjection(p, {0.25f, -0.5f}, w, h);
  for (float z : {-0.2f, -3.0f, -80.0f}) {
    glm::vec4 a = p * glm::vec4(0.7f, -0.3f, z, 1.0f), b = j * glm::vec4(0.7f, -0.3f, z, 1.0f);
    glm::vec2 pa = (glm::vec2(a) / a.w * 0.5f + 0.5f) * glm::vec2(w, h);
    glm::vec2 pb = (glm::vec2(b) / b.w * 0.5f + 0.5f) * glm::vec2(w, h);
    EXPECT_NEAR(pb.x - pa.x, 0.25f, 1e-3f) << z;
    EXPECT_NEAR(pb.y - pa.y, -0.5f, 1e-3f) << z;
    EXPECT_NEAR(b.z / b.w, a.z / a.w, 1e-6f) << z;  // depth is untouched
  }
}
