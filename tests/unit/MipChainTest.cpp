// The CPU mip chain: level sizes down to 1x1 (square and not), the box filter's averages, and sRGB
// colour averaged in linear light.
#include "gfx/MipChain.h"

#include <gtest/gtest.h>

using gfx::mipChain;

namespace {
std::vector<std::uint8_t> checker(int w, int h, std::uint8_t a, std::uint8_t b) {
  std::vector<std::uint8_t> img(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t v = ((x + y) & 1) ? b : a;
      std::uint8_t* p = img.data() + (static_cast<std::size_t>(y) * w + x) * 4;
      p[0] = p[1] = p[2] = v;
      p[3] = static_cast<std::uint8_t>(x < w / 2 ? 0 : 255);
    }
  return img;
}
}  // namespace

TEST(MipChain, LevelSizesGoDownToOneTexel) {
  const auto img = checker(16, 64, 0, 255);
  const auto levels = mipChain(img.data(), 16, 64, false);
  ASSERT_EQ(levels.size(), 6u);  // 8x32, 4x16, 2x8, 1x4, 1x2, 1x1
  EXPECT_EQ(levels[0].width, 8);
  EXPECT_EQ(levels[0].height, 32);
  EXPECT_EQ(levels[3].width, 1);
  EXPECT_EQ(levels[3].height, 4);
  EXPECT_EQ(levels.back().width, 1);
  EXPECT_EQ(levels.back().height, 1);
  for (const auto& l : levels) EXPECT_EQ(l.rgba.size(), static_cast<std::size_t>(l.width) * l.height * 4);
  EXPECT_TRUE(mipChain(img.data(), 1, 1, false).empty());
}

TEST(MipChain, BoxFilterAveragesLinearBytes) {
  const auto img = checker(8, 8, 0, 255);
  const auto levels = mipChain(img.data(), 8, 8, false);
  // A checkerboard averages to mid grey at once; alpha (0 on the left half, 255 on the right) keeps
  // its halves until the last level, which averages them.
  EXPECT_EQ(levels[0].rgba[0], 128);
  EXPECT_EQ(levels[0].rgba[3], 0);
  EXPECT_EQ(levels[0].rgba[(4 * 1 + 3) * 4 + 3], 255);
  EXPECT_EQ(levels.back().rgba[0], 128);
  EXPECT_EQ(levels.back().rgba[3], 128);
}

TEST(MipChain, SrgbColourIsAveragedInLinearLight) {
  const auto img = checker(4, 4, 0, 255);
  const auto levels = mipChain(img.data(), 4, 4, true);
  // Half of full intensity in linear light is 188 in sRGB, not 128; alpha stays linear.
  EXPECT_NEAR(levels[0].rgba[0], 188, 1);
  EXPECT_EQ(levels.back().rgba[3], 128);
}
