// Integer hashing shared by C++ and GLSL (shaders/common.glsl has the same function), so blade
// attributes computed on the GPU and on the CPU agree bit for bit.
#pragma once

#include <cstdint>

namespace scene {

// PCG-style 32-bit hash (Jarzynski and Olano, "Hash Functions for GPU Rendering", JCGT 2020).
constexpr std::uint32_t hash32(std::uint32_t v) {
  std::uint32_t state = v * 747796405u + 2891336453u;
  std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// [0, 1) from the top 24 bits (exactly representable in a float).
constexpr float unitFloat(std::uint32_t h) { return static_cast<float>(h >> 8) * (1.0f / 16777216.0f); }

}  // namespace scene
