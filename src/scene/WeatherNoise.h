// The weather's noise: one square texture that tiles seamlessly, red the cloud layer's fBm (four
// octaves, clouds a few hundred metres to 2 km across), green the gusts' (four octaves), each from GLM's periodic Perlin noise and
// rank-equalised, so a value's share of the texels is uniform on [0, 1]: a threshold of 1 - c
// covers a share c of the sky (cloudCover means what it says). No GL.
#pragma once

#include <cstdint>
#include <vector>

namespace scene {

// size x size RG8 texels, row by row.
std::vector<std::uint8_t> weatherNoise(int size);

// The cloud layer as the sky shows it, in one read: the clouds' fBm (the red channel of `noise`, a
// weatherNoise of `size`) with a copy `scale` times finer laid over it for the edges,
// n + 0.22 (finer - 0.5), both read bilinearly and wrapping as a GPU reads them, on a map `scale`
// times as wide that tiles with the noise. R8 texels, row by row, holding
// (n + kCloudMapLow) / kCloudMapRange.
constexpr float kCloudMapLow = 0.11f, kCloudMapRange = 1.22f;
std::vector<std::uint8_t> cloudMap(const std::vector<std::uint8_t>& noise, int size, int scale);

}  // namespace scene
