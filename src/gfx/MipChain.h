// A texture's mip levels computed on the CPU: each level a 2x2 box filter of the one above, down to
// 1x1. glGenerateMipmap does the same on the GPU, but a software rasterizer (llvmpipe, and the
// browsers' GL on it) builds a blit program for each format on the first call: natively, about
// 0.2 s for the ground's 256x256 maps at start-up, before the first frame. Pure CPU, no GL, so the
// unit tests check it.
#pragma once

#include <cstdint>
#include <vector>

namespace gfx {

struct MipLevel {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

// Levels 1..n of an RGBA8 image (level 0 is the image itself). With `srgb` the colour channels are
// averaged in linear light, as GL does for GL_SRGB8_ALPHA8; alpha is always linear.
std::vector<MipLevel> mipChain(const std::uint8_t* rgba, int width, int height, bool srgb);

}  // namespace gfx
