// Heightmaps in the formats people bring, decoded into metres: 16-bit greyscale PNG (black and white
// stand for the two ends of a range), Mapbox Terrain-RGB (-10000 + (R * 65536 + G * 256 + B) * 0.1 m),
// Terrarium (R * 256 + G + B / 256 - 32768 m), 8-bit greyscale (accepted with a warning: 256 levels),
// and an array of heights in metres. Leaf code: PNG bytes in (through stb_image, which reads 16 bits
// a channel; a browser's canvas would give 8), a grid of floats out, or an error that says what is
// wrong with the file. Row 0 of the grid is the image's top row (the north). No GL in here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace scene {

enum class HeightmapFormat : int { Auto = 0, Gray16 = 1, TerrainRgb = 2, Terrarium = 3 };

// "auto", "gray16", "terrain-rgb", "terrarium".
const char* heightmapFormatName(HeightmapFormat f);
bool parseHeightmapFormat(const std::string& text, HeightmapFormat& out);

// The largest side a heightmap keeps: larger maps are shrunk by a whole factor (each output sample
// the mean of a block of input samples) with a warning. 8192^2 floats are 256 MiB.
inline constexpr int kMaxHeightmapSide = 8192;
// The smallest: a map needs two samples a side to span anything.
inline constexpr int kMinHeightmapSide = 2;

struct HeightGridData {
  int width = 0, height = 0;
  std::vector<float> metres;  // width * height, row-major, row 0 at the top (north)
  float minHeight = 0.0f, maxHeight = 0.0f;
  float at(int x, int y) const { return metres[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
};

struct HeightmapDecode {
  bool ok = false;
  std::string error;                  // why it failed, when !ok
  std::vector<std::string> warnings;  // what was accepted with a caveat (8 bits, shrunk, a guessed encoding)
  HeightmapFormat format = HeightmapFormat::Auto;  // the encoding that was read
  HeightGridData grid;
};

// Decodes a PNG file's bytes. `format` Auto reads a 16-bit greyscale PNG as gray16, an 8-bit
// greyscale one as 256 levels (with a warning) and an 8-bit colour one as Terrain-RGB or Terrarium,
// told apart by its red channel (with a warning naming the guess). Greyscale maps black to
// rangeMin and white to rangeMax metres. Fails (ok false) for bytes that are not a PNG, a PNG stb
// cannot decode, an encoding the image's type cannot hold (gray16 of an 8-bit image, terrain-rgb of
// a greyscale one), a side under kMinHeightmapSide, or heights that come out not finite.
HeightmapDecode decodeHeightmapPng(const std::uint8_t* bytes, std::size_t size, HeightmapFormat format, float rangeMin,
                                   float rangeMax, int maxSide = kMaxHeightmapSide);

// A PNG's samples as they are, each channel 0..1 (16-bit channels kept at 16 bits), for maps that
// are not heights (a grass map): grey (and grey with alpha) give one channel, RGB and RGBA three
// (alpha dropped). Fails as decodeHeightmapPng does for bytes that are no usable PNG, and for a
// side over maxSide.
struct PngChannels {
  bool ok = false;
  std::string error;
  int width = 0, height = 0, channels = 0;
  std::vector<float> values;  // width * height * channels, row 0 at the top
};
PngChannels decodePngChannels(const std::uint8_t* bytes, std::size_t size, int maxSide = kMaxHeightmapSide);

// 8-bit pixels (1 grey, 2 grey and alpha, 3 RGB or 4 RGBA channels, row 0 at the top) as a PNG
// file's bytes; empty for a size the pixels do not fill.
std::vector<std::uint8_t> encodePng(int width, int height, int channels, const std::vector<std::uint8_t>& pixels);

// Heights in metres from code (row 0 the north). Fails for a null pointer, a side under
// kMinHeightmapSide, or a value that is not finite (the error names its row and column).
HeightmapDecode heightmapFromArray(const float* heights, int width, int height, int maxSide = kMaxHeightmapSide);

}  // namespace scene
