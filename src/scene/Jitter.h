// Sub-pixel camera jitter for temporal anti-aliasing: each frame the projection moves by a
// different fraction of a pixel, following the Halton (2, 3) sequence, so that over a few frames
// the samples cover every pixel evenly; the TAA resolve accumulates them into an anti-aliased
// picture. Pure maths, no GL.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace scene {

// Frames in one jitter cycle (Halton indices 1..kJitterCycle).
inline constexpr int kJitterCycle = 8;

// The radical inverse of `index` (>= 1) in `base`: 1/2, 1/4, 3/4, 1/8, ... for base 2.
inline float halton(std::uint32_t index, std::uint32_t base) {
  float f = 1.0f, r = 0.0f;
  while (index > 0) {
    f /= static_cast<float>(base);
    r += f * static_cast<float>(index % base);
    index /= base;
  }
  return r;
}

// The jitter of frame `frame`, in pixels, each component in (-0.5, 0.5).
inline glm::vec2 jitterPixels(std::uint64_t frame) {
  const auto i = static_cast<std::uint32_t>(frame % kJitterCycle) + 1u;
  return {halton(i, 2) - 0.5f, halton(i, 3) - 0.5f};
}

// `projection` moved on screen by `pixels` of a width x height target: a translation in clip space
// by 2 * pixels / size, applied after the projection, so depth is unchanged.
inline glm::mat4 jitteredProjection(const glm::mat4& projection, glm::vec2 pixels, int width, int height) {
  // clip.xy += offset * clip.w: the same pixel offset at every depth.
  glm::mat4 shift(1.0f);
  shift[3][0] = 2.0f * pixels.x / static_cast<float>(width > 0 ? width : 1);
  shift[3][1] = 2.0f * pixels.y / static_cast<float>(height > 0 ? height : 1);
  return shift * projection;
}

}  // namespace scene
