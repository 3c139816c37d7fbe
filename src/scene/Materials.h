// The project's own material textures, generated from periodic Perlin noise so the page needs no
// downloaded art: ground albedo, normal, roughness and ambient-occlusion maps that tile seamlessly,
// and the grass blade's albedo, roughness and AO along its length. Pure pixels; GL upload elsewhere.
#pragma once

#include <cstdint>
#include <vector>

namespace scene {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 first
  std::uint8_t* at(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* at(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

struct GroundMaterial {
  Image albedo;     // sRGB colour
  Image normal;     // tangent space, xyz * 0.5 + 0.5 (z up out of the surface)
  Image roughness;  // linear, in R
  Image occlusion;  // linear, in R
};

struct GrassMaterial {
  Image albedo;    // sRGB; u across the blade, v from root (0) to tip (1); alpha is the blade's outline
  Image material;  // R roughness, G ambient occlusion, B translucency (linear)
};

GroundMaterial makeGroundMaterial(int size);
GrassMaterial makeGrassMaterial(int width, int height);

}  // namespace scene
