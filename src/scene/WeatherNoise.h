// The weather's noise: one square texture that tiles seamlessly, red the cloud layer's fBm (six
// octaves), green the gusts' (four octaves), each from GLM's periodic Perlin noise and
// rank-equalised, so a value's share of the texels is uniform on [0, 1]: a threshold of 1 - c
// covers a share c of the sky (cloudCover means what it says). No GL.
#pragma once

#include <cstdint>
#include <vector>

namespace scene {

// size x size RG8 texels, row by row.
std::vector<std::uint8_t> weatherNoise(int size);

}  // namespace scene
