// Heightmap decoding: exact heights from 16-bit greyscale, Terrain-RGB and Terrarium PNGs (made here by a tiny
// encoder, so every sample is known), Auto's guesses and their warnings, shrinking by block means, and hostile
// bytes (empty, random, cut short, the wrong type for the setting) failing with a message instead of crashing.
#include "scene/Heightmap.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace scene;

namespace {

// --- A minimal PNG encoder: one IDAT of zlib "stored" (uncompressed) deflate blocks, filter 0 on every row. ---

std::uint32_t crc32(const std::uint8_t* p, std::size_t n, std::uint32_t crc = 0) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (std::size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xff] ^ (crc >> 8);
  return ~crc;
}

std::uint32_t adler32(const std::vector<std::uint8_t>& d) {
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t v : d) {
    a = (a + v) % 65521u;
    b = (b + a) % 65521u;
  }
  return (b << 16) | a;
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

void putChunk(std::vector<std::uint8_t>& out, const char* type, const std::vector<std::uint8_t>& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  put32(out, crc32(out.data() + start, out.size() - start));
}

int channelsOf(int colourType) {
  switch (colourType) {
    case 0: return 1;  // grey
    case 4: return 2;  // grey + alpha
    case 2: return 3;  // RGB
    case 6: return 4;  // RGBA
  }
  return 0;
}

// samples: width * height * channels values, row-major, row 0 at the top; 16-bit samples are written big-endian.
std::vector<std::uint8_t> encodePng(int width, int height, int bitDepth, int colourType,
                                    const std::vector<std::uint16_t>& samples) {
  const int channels = channelsOf(colourType);
  EXPECT_EQ(samples.size(), static_cast<std::size_t>(width) * height * channels);
  std::vector<std::uint8_t> raw;
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);  // filter: none
    for (int i = 0; i < width * channels; ++i) {
      const std::uint16_t v = samples[static_cast<std::size_t>(y) * width * channels + i];
      if (bitDepth == 16) raw.push_back(static_cast<std::uint8_t>(v >> 8));
      raw.push_back(static_cast<std::uint8_t>(v));
    }
  }
  std::vector<std::uint8_t> z = {0x78, 0x01};
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min<std::size_t>(raw.size() - pos, 65535);
    const bool last = pos + n == raw.size();
    z.push_back(last ? 1 : 0);  // BFINAL, BTYPE 00 (stored)
    z.push_back(static_cast<std::uint8_t>(n));
    z.push_back(static_cast<std::uint8_t>(n >> 8));
    z.push_back(static_cast<std::uint8_t>(~n));
    z.push_back(static_cast<std::uint8_t>(~n >> 8));
    const auto from = raw.begin() + static_cast<std::ptrdiff_t>(pos);
    z.insert(z.end(), from, from + static_cast<std::ptrdiff_t>(n));
    pos += n;
  } while (pos < raw.size());
  put32(z, adler32(raw));

  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
  std::vector<std::uint8_t> ihdr;
  put32(ihdr, static_cast<std::uint32_t>(width));
  put32(ihdr, static_cast<std::uint32_t>(height));
  ihdr.insert(ihdr.end(), {static_cast<std::uint8_t>(bitDepth), static_cast<std::uint8_t>(colourType), 0, 0, 0});
  putChunk(png, "IHDR", ihdr);
  putChunk(png, "IDAT", z);
  putChunk(png, "IEND", {});
  return png;
}

std::vector<std::uint8_t> gray16Png(int w, int h, const std::function<std::uint16_t(int, int)>& v) {
  std::vector<std::uint16_t> s;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) s.push_back(v(x, y));
  return encodePng(w, h, 16, 0, s);
}

std::vector<std::uint8_t> gray8Png(int w, int h, const std::function<std::uint8_t(int, int)>& v) {
  std::vector<std::uint16_t> s;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) s.push_back(v(x, y));
  return encodePng(w, h, 8, 0, s);
}

using Rgb = std::array<std::uint8_t, 3>;

// 8-bit RGB (alpha false) or RGBA (alpha true, alpha 0 on odd columns: it must not matter).
std::vector<std::uint8_t> rgbPng(int w, int h, const std::function<Rgb(int, int)>& v, bool alpha = false) {
  std::vector<std::uint16_t> s;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgb c = v(x, y);
      s.insert(s.end(), {c[0], c[1], c[2]});
      if (alpha) s.push_back(x % 2 ? 0 : 255);
    }
  return encodePng(w, h, 8, alpha ? 6 : 2, s);
}

HeightmapDecode decode(const std::vector<std::uint8_t>& png, HeightmapFormat f = HeightmapFormat::Auto,
                       float lo = 0.0f, float hi = 65535.0f, int maxSide = kMaxHeightmapSide) {
  return decodeHeightmapPng(png.data(), png.size(), f, lo, hi, maxSide);
}

// The Terrain-RGB pixel of a height (0.1 m steps from -10000 m).
Rgb terrainRgbOf(double metres) {
  const auto v = static_cast<std::uint32_t>(std::lround((metres + 10000.0) * 10.0));
  return {static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)};
}

// The Terrarium pixel of a height (1/256 m steps from -32768 m).
Rgb terrariumOf(double metres) {
  const auto v = static_cast<std::uint32_t>(std::lround((metres + 32768.0) * 256.0));
  return {static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)};
}

bool mentions(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void expectFailure(const HeightmapDecode& d, const char* what) {
  EXPECT_FALSE(d.ok) << what;
  EXPECT_FALSE(d.error.empty()) << what;
  EXPECT_NE(d.error.back(), '.') << what << ": errors are sentences without a trailing period: " << d.error;
}

}  // namespace

// --- The encodings ---

TEST(Heightmap, Gray16RampDecodesExactly) {
  const auto png = gray16Png(256, 3, [](int x, int) { return static_cast<std::uint16_t>(x * 257); });
  const HeightmapDecode d = decode(png, HeightmapFormat::Gray16, 0.0f, 65535.0f);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.format, HeightmapFormat::Gray16);
  EXPECT_TRUE(d.warnings.empty());
  ASSERT_EQ(d.grid.width, 256);
  ASSERT_EQ(d.grid.height, 3);
  ASSERT_EQ(d.grid.metres.size(), 256u * 3u);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 256; ++x) ASSERT_EQ(d.grid.at(x, y), static_cast<float>(x * 257)) << x << "," << y;
  EXPECT_EQ(d.grid.minHeight, 0.0f);
  EXPECT_EQ(d.grid.maxHeight, 65535.0f);
}

TEST(Heightmap, Gray16MapsBlackAndWhiteOntoTheRange) {
  const auto png =
      gray16Png(256, 3, [](int x, int y) { return static_cast<std::uint16_t>(std::min(65535, x * 257 + (y == 1))); });
  const HeightmapDecode d = decode(png, HeightmapFormat::Gray16, -100.0f, 900.0f);
  ASSERT_TRUE(d.ok) << d.error;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 256; ++x) {
      const int v = std::min(65535, x * 257 + (y == 1));
      ASSERT_NEAR(d.grid.at(x, y), -100.0 + v / 65535.0 * 1000.0, 1e-3) << x << "," << y;
    }
  EXPECT_EQ(d.grid.minHeight, -100.0f);
  EXPECT_EQ(d.grid.maxHeight, 900.0f);
}

TEST(Heightmap, RowZeroIsTheTopOfTheImage) {
  const auto png = gray16Png(2, 3, [](int x, int y) { return static_cast<std::uint16_t>(y * 1000 + x); });
  const HeightmapDecode d = decode(png);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.grid.at(0, 0), 0.0f);
  EXPECT_EQ(d.grid.at(1, 0), 1.0f);
  EXPECT_EQ(d.grid.at(0, 2), 2000.0f);
  EXPECT_EQ(d.grid.at(1, 2), 2001.0f);
}

TEST(Heightmap, Gray16WithAlphaIgnoresTheAlpha) {
  std::vector<std::uint16_t> s;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x)
      s.insert(s.end(), {static_cast<std::uint16_t>(x * 10000 + y), static_cast<std::uint16_t>(x % 2 ? 0 : 65535)});
  const HeightmapDecode d = decode(encodePng(4, 2, 16, 4, s), HeightmapFormat::Auto, 0.0f, 65535.0f);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.format, HeightmapFormat::Gray16);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(d.grid.at(x, y), static_cast<float>(x * 10000 + y));
}

TEST(Heightmap, FlatAndInvertedRanges) {
  const auto png = gray16Png(3, 3, [](int x, int y) { return static_cast<std::uint16_t>((x + 3 * y) * 8000); });
  const HeightmapDecode flat = decode(png, HeightmapFormat::Gray16, 12.5f, 12.5f);
  ASSERT_TRUE(flat.ok) << flat.error;
  for (float m : flat.grid.metres) EXPECT_EQ(m, 12.5f);
  EXPECT_EQ(flat.grid.minHeight, 12.5f);
  EXPECT_EQ(flat.grid.maxHeight, 12.5f);

  // Black high, white low: a range given the other way round is honoured, not swapped.
  const HeightmapDecode inv = decode(png, HeightmapFormat::Gray16, 100.0f, 0.0f);
  ASSERT_TRUE(inv.ok) << inv.error;
  EXPECT_EQ(inv.grid.at(0, 0), 100.0f);
  EXPECT_NEAR(inv.grid.at(2, 2), 100.0 - 64000.0 / 65535.0 * 100.0, 1e-4);
}

TEST(Heightmap, NonFiniteRangeFailsForGreyscale) {
  const auto png = gray16Png(3, 3, [](int, int) { return std::uint16_t{5}; });
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  expectFailure(decode(png, HeightmapFormat::Gray16, 0.0f, inf), "max inf");
  expectFailure(decode(png, HeightmapFormat::Auto, nan, 10.0f), "min NaN");
  EXPECT_TRUE(mentions(decode(png, HeightmapFormat::Gray16, -inf, 0.0f).error, "range"));
  // The extremes of float are finite: the span is worked out in double, so nothing overflows.
  const float big = std::numeric_limits<float>::max();
  const HeightmapDecode d = decode(gray16Png(2, 2, [](int x, int) { return static_cast<std::uint16_t>(x * 65535); }),
                                   HeightmapFormat::Gray16, -big, big);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.grid.at(0, 0), -big);
  EXPECT_EQ(d.grid.at(1, 0), big);
}

TEST(Heightmap, TerrainRgbKnownPixels) {
  // (1, 134, 160) is sea level: -10000 + (65536 + 34304 + 160) * 0.1 = 0.
  const std::vector<Rgb> pixels = {{1, 134, 160}, {0, 0, 0}, {1, 134, 170}, terrainRgbOf(8848.8), terrainRgbOf(-430.5),
                                   {255, 255, 255}};
  const std::vector<double> metres = {0.0, -10000.0, 1.0, 8848.8, -430.5, -10000.0 + 16777215 * 0.1};
  const auto png = rgbPng(3, 2, [&](int x, int y) { return pixels[static_cast<std::size_t>(y * 3 + x)]; });
  const HeightmapDecode d = decode(png, HeightmapFormat::TerrainRgb);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.format, HeightmapFormat::TerrainRgb);
  EXPECT_TRUE(d.warnings.empty());
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(d.grid.at(i % 3, i / 3), metres[static_cast<std::size_t>(i)], 1e-3) << i;
  EXPECT_NEAR(d.grid.minHeight, -10000.0, 1e-3);
  EXPECT_NEAR(d.grid.maxHeight, 1667721.5, 0.2);
}

TEST(Heightmap, TerrariumKnownPixels) {
  const std::vector<Rgb> pixels = {{128, 0, 0}, {129, 44, 128}, {127, 255, 0}, {0, 0, 0}, terrariumOf(8848.25),
                                   terrariumOf(-10994.5)};
  const std::vector<double> metres = {0.0, 300.5, -1.0, -32768.0, 8848.25, -10994.5};
  for (bool alpha : {false, true}) {
    const auto png = rgbPng(3, 2, [&](int x, int y) { return pixels[static_cast<std::size_t>(y * 3 + x)]; }, alpha);
    const HeightmapDecode d = decode(png, HeightmapFormat::Terrarium);
    ASSERT_TRUE(d.ok) << d.error;
    EXPECT_EQ(d.format, HeightmapFormat::Terrarium);
    for (int i = 0; i < 6; ++i)
      EXPECT_EQ(d.grid.at(i % 3, i / 3), static_cast<float>(metres[static_cast<std::size_t>(i)]))
          << i << " alpha " << alpha;
    EXPECT_EQ(d.grid.minHeight, -32768.0f);
    EXPECT_EQ(d.grid.maxHeight, 8848.25f);
  }
}

// --- Auto ---

TEST(Heightmap, AutoReads16BitGreyAsGray16WithoutAWarning) {
  const auto png = gray16Png(4, 4, [](int x, int y) { return static_cast<std::uint16_t>(x * 4000 + y); });
  const HeightmapDecode d = decode(png, HeightmapFormat::Auto, 0.0f, 65535.0f);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.format, HeightmapFormat::Gray16);
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_EQ(d.grid.at(3, 2), 12002.0f);
}

TEST(Heightmap, AutoReads8BitGreyAs256LevelsWithAWarning) {
  const auto png = gray8Png(16, 16, [](int x, int y) { return static_cast<std::uint8_t>(y * 16 + x); });
  const HeightmapDecode d = decode(png, HeightmapFormat::Auto, 0.0f, 510.0f);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.format, HeightmapFormat::Gray16);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_TRUE(mentions(d.warnings[0], "256")) << d.warnings[0];
  EXPECT_TRUE(mentions(d.warnings[0], "steps of 2 m")) << d.warnings[0];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) ASSERT_FLOAT_EQ(d.grid.at(x, y), 2.0f * (y * 16 + x));
  EXPECT_EQ(d.grid.maxHeight, 510.0f);
}

TEST(Heightmap, AutoGuessesTerrainRgbFromALowRedChannel) {
  // Heights 0..700 m: red stays 1 or 2, as it does for every height on Earth in Terrain-RGB.
  const auto png = rgbPng(8, 8, [](int x, int y) { return terrainRgbOf(x * 100.0 + y * 0.5); });
  const HeightmapDecode d = decode(png);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.format, HeightmapFormat::TerrainRgb);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_TRUE(mentions(d.warnings[0], "Terrain-RGB")) << d.warnings[0];
  EXPECT_TRUE(mentions(d.warnings[0], "heightmapFormat")) << d.warnings[0];
  EXPECT_NEAR(d.grid.at(7, 3), 701.5, 1e-3);
}

TEST(Heightmap, AutoGuessesTerrariumFromARedChannelNear128) {
  const auto png = rgbPng(8, 8, [](int x, int y) { return terrariumOf(x * 100.0 - y * 50.0); }, true);
  const HeightmapDecode d = decode(png);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.format, HeightmapFormat::Terrarium);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_TRUE(mentions(d.warnings[0], "Terrarium")) << d.warnings[0];
  EXPECT_TRUE(mentions(d.warnings[0], "heightmapFormat")) << d.warnings[0];
  EXPECT_EQ(d.grid.at(7, 3), 550.0f);
  EXPECT_EQ(d.grid.minHeight, -350.0f);
  EXPECT_EQ(d.grid.maxHeight, 700.0f);
}

TEST(Heightmap, AutoRejects16BitColour) {
  std::vector<std::uint16_t> s(4 * 4 * 3, 1000);
  const HeightmapDecode d = decode(encodePng(4, 4, 16, 2, s));
  expectFailure(d, "16-bit RGB");
  EXPECT_TRUE(mentions(d.error, "16-bit colour")) << d.error;
}

// --- The setting and the image disagree ---

TEST(Heightmap, Gray16OfAn8BitImageFailsNamingTheSetting) {
  const HeightmapDecode d = decode(gray8Png(4, 4, [](int x, int) { return static_cast<std::uint8_t>(x); }),
                                   HeightmapFormat::Gray16);
  expectFailure(d, "gray16 of 8-bit");
  EXPECT_TRUE(mentions(d.error, "8 bits")) << d.error;
  EXPECT_TRUE(mentions(d.error, "gray16")) << d.error;
}

TEST(Heightmap, Gray16OfAColourImageFails) {
  const HeightmapDecode d = decode(rgbPng(4, 4, [](int, int) { return Rgb{128, 0, 0}; }), HeightmapFormat::Gray16);
  expectFailure(d, "gray16 of RGB");
  EXPECT_TRUE(mentions(d.error, "colour")) << d.error;
}

TEST(Heightmap, TerrainEncodingsOfGreyscaleOr16BitImagesFail) {
  const auto grey = gray16Png(4, 4, [](int, int) { return std::uint16_t{7}; });
  for (HeightmapFormat f : {HeightmapFormat::TerrainRgb, HeightmapFormat::Terrarium}) {
    const HeightmapDecode d = decode(grey, f);
    expectFailure(d, heightmapFormatName(f));
    EXPECT_TRUE(mentions(d.error, heightmapFormatName(f))) << d.error;
    EXPECT_TRUE(mentions(d.error, "greyscale")) << d.error;
  }
  std::vector<std::uint16_t> s(4 * 4 * 3, 1000);
  const HeightmapDecode d = decode(encodePng(4, 4, 16, 2, s), HeightmapFormat::TerrainRgb);
  expectFailure(d, "terrain-rgb of 16-bit RGB");
  EXPECT_TRUE(mentions(d.error, "16 bits")) << d.error;
}

TEST(Heightmap, TheRangeIsNotCheckedWhereItIsNotUsed) {
  const auto png = rgbPng(2, 2, [](int, int) { return Rgb{128, 0, 0}; });
  const HeightmapDecode d = decode(png, HeightmapFormat::Terrarium, std::numeric_limits<float>::quiet_NaN(), 0.0f);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.grid.at(1, 1), 0.0f);
}

TEST(Heightmap, AFormatOutsideTheEnumFails) {
  const auto png = gray16Png(2, 2, [](int, int) { return std::uint16_t{0}; });
  expectFailure(decode(png, static_cast<HeightmapFormat>(7)), "format 7");
}

// --- Hostile bytes ---

TEST(Heightmap, EmptyAndNullFail) {
  const std::uint8_t one = 0x89;
  const HeightmapDecode a = decodeHeightmapPng(nullptr, 100, HeightmapFormat::Auto, 0, 1);
  const HeightmapDecode b = decodeHeightmapPng(&one, 0, HeightmapFormat::Auto, 0, 1);
  expectFailure(a, "null");
  expectFailure(b, "size 0");
  EXPECT_TRUE(mentions(a.error, "empty")) << a.error;
  EXPECT_TRUE(mentions(b.error, "empty")) << b.error;
  const HeightmapDecode c = decodeHeightmapPng(&one, 1, HeightmapFormat::Auto, 0, 1);
  expectFailure(c, "one byte of the signature");
}

TEST(Heightmap, NotAPngSaysHowTheFileStarts) {
  const std::string html = "<!DOCTYPE html><html>404</html>";
  const HeightmapDecode a = decodeHeightmapPng(reinterpret_cast<const std::uint8_t*>(html.data()), html.size(),
                                               HeightmapFormat::Auto, 0, 1);
  expectFailure(a, "html");
  EXPECT_TRUE(mentions(a.error, "not a PNG")) << a.error;
  EXPECT_TRUE(mentions(a.error, "\"<!DOCTYP\"")) << a.error;

  const std::vector<std::uint8_t> jpeg = {0xff, 0xd8, 0xff, 0xe0, 0x00, 0x10, 'J', 'F', 'I', 'F', 0};
  const HeightmapDecode b = decode(jpeg);
  expectFailure(b, "jpeg");
  EXPECT_TRUE(mentions(b.error, "ff d8 ff e0 00 10 4a 46")) << b.error;
  EXPECT_TRUE(mentions(b.error, "JPEG")) << b.error;
}

TEST(Heightmap, RandomBytesFail) {
  std::mt19937 rng(1234);
  for (int i = 0; i < 200; ++i) {
    std::vector<std::uint8_t> bytes(1 + rng() % 300);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    expectFailure(decode(bytes), "random bytes");
  }
}

TEST(Heightmap, ASignatureFollowedByGarbageFails) {
  std::mt19937 rng(99);
  for (int i = 0; i < 200; ++i) {
    std::vector<std::uint8_t> bytes = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
    const std::size_t extra = rng() % 200;
    for (std::size_t k = 0; k < extra; ++k) bytes.push_back(static_cast<std::uint8_t>(rng()));
    const HeightmapDecode d = decode(bytes);
    expectFailure(d, "signature + garbage");
  }
}

TEST(Heightmap, ATruncatedPngFailsWhereverItIsCut) {
  const auto png = gray16Png(40, 30, [](int x, int y) { return static_cast<std::uint16_t>(x * 1000 + y); });
  ASSERT_TRUE(decode(png).ok);
  const std::vector<std::uint8_t> half(png.begin(), png.begin() + static_cast<std::ptrdiff_t>(png.size() / 2));
  const HeightmapDecode d = decode(half);
  expectFailure(d, "cut in half");
  // stb stops at IEND's type and never reads its CRC, so only the last 4 bytes may go missing unnoticed.
  for (std::size_t cut = 0; cut + 4 < png.size(); ++cut) {
    const HeightmapDecode c = decodeHeightmapPng(png.data(), cut, HeightmapFormat::Auto, 0, 1);
    ASSERT_FALSE(c.ok) << "cut at " << cut << " of " << png.size();
    ASSERT_FALSE(c.error.empty()) << "cut at " << cut;
  }
}

TEST(Heightmap, CorruptedBytesNeverCrash) {
  // Flip bytes after the header (the IDAT's block lengths, filter bytes, samples): stb ignores CRCs, so some
  // corruptions still decode; those must still give a whole, finite grid.
  const auto png = rgbPng(24, 20, [](int x, int y) { return terrariumOf(x * 3.0 + y); });
  std::mt19937 rng(7);
  for (int i = 0; i < 400; ++i) {
    std::vector<std::uint8_t> bytes = png;
    for (int k = 0, n = 1 + static_cast<int>(rng() % 4); k < n; ++k)
      bytes[33 + rng() % (bytes.size() - 33)] = static_cast<std::uint8_t>(rng());
    const HeightmapDecode d = decode(bytes);
    if (!d.ok) {
      EXPECT_FALSE(d.error.empty());
      continue;
    }
    ASSERT_EQ(d.grid.metres.size(), static_cast<std::size_t>(d.grid.width) * d.grid.height);
    for (float m : d.grid.metres) ASSERT_TRUE(std::isfinite(m));
  }
}

TEST(Heightmap, TooFewSamplesASideFail) {
  const HeightmapDecode one = decode(gray16Png(1, 1, [](int, int) { return std::uint16_t{1}; }));
  expectFailure(one, "1 x 1");
  EXPECT_TRUE(mentions(one.error, "1 x 1")) << one.error;
  expectFailure(decode(gray16Png(1, 50, [](int, int) { return std::uint16_t{1}; })), "1 x 50");
  expectFailure(decode(rgbPng(50, 1, [](int, int) { return Rgb{1, 2, 3}; })), "50 x 1");
}

TEST(Heightmap, AHeaderClaimingAHugeImageFailsBeforeDecoding) {
  // 60000 x 60000 RGBA claimed by a few hundred bytes: refused from the header, not by running out of memory.
  auto png = rgbPng(4, 4, [](int, int) { return Rgb{1, 2, 3}; }, true);
  for (int i : {16, 20}) {
    png[static_cast<std::size_t>(i)] = 0;
    png[static_cast<std::size_t>(i) + 1] = 0;
    png[static_cast<std::size_t>(i) + 2] = 0xea;
    png[static_cast<std::size_t>(i) + 3] = 0x60;
  }
  expectFailure(decode(png), "huge header");
}

// --- Shrinking ---

TEST(Heightmap, LargeMapsShrinkByAWholeFactorToBlockMeans) {
  // 20 x 10 over at most 8 a side: factor 3 (ceil(20 / 8)), giving ceil(20 / 3) x ceil(10 / 3) = 7 x 4.
  const auto png = gray16Png(20, 10, [](int x, int y) { return static_cast<std::uint16_t>(x * 1000 + y * 10); });
  const HeightmapDecode d = decode(png, HeightmapFormat::Gray16, 0.0f, 65535.0f, 8);
  ASSERT_TRUE(d.ok) << d.error;
  ASSERT_EQ(d.grid.width, 7);
  ASSERT_EQ(d.grid.height, 4);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_TRUE(mentions(d.warnings[0], "20 x 10")) << d.warnings[0];
  EXPECT_TRUE(mentions(d.warnings[0], "shrunk by 3 to 7 x 4")) << d.warnings[0];
  // A whole block: columns 0..2, rows 0..2 -> mean x 1, mean y 1.
  EXPECT_FLOAT_EQ(d.grid.at(0, 0), 1010.0f);
  // Columns 9..11, rows 3..5.
  EXPECT_FLOAT_EQ(d.grid.at(3, 1), 10040.0f);
  // The corner block is partial: columns 18..19 and row 9 only -> mean x 18.5, y 9.
  EXPECT_FLOAT_EQ(d.grid.at(6, 3), 18590.0f);
  EXPECT_FLOAT_EQ(d.grid.minHeight, 1010.0f);
  EXPECT_FLOAT_EQ(d.grid.maxHeight, 18590.0f);
}

TEST(Heightmap, AMapAtTheLimitIsKeptWhole) {
  const auto png = gray16Png(8, 5, [](int x, int y) { return static_cast<std::uint16_t>(x + 8 * y); });
  const HeightmapDecode d = decode(png, HeightmapFormat::Gray16, 0.0f, 65535.0f, 8);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.grid.width, 8);
  EXPECT_EQ(d.grid.height, 5);
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_EQ(d.grid.at(7, 4), 39.0f);
}

TEST(Heightmap, ShrinkingAThinStripBelowTwoSamplesFails) {
  // 100 x 2 within 8 a side would need factor 13 and leave 8 x 1.
  const auto png = gray16Png(100, 2, [](int x, int) { return static_cast<std::uint16_t>(x); });
  expectFailure(decode(png, HeightmapFormat::Gray16, 0.0f, 1.0f, 8), "100 x 2 into 8");
  expectFailure(decode(png, HeightmapFormat::Gray16, 0.0f, 1.0f, 1), "maxSide 1");
}

// --- Arrays ---

TEST(HeightmapArray, RoundTripsWithMinAndMax) {
  const float h[] = {1.5f, -2.0f, 3.0f, 4.0f, 5.0f, 60.25f};  // 3 wide, 2 high
  const HeightmapDecode d = heightmapFromArray(h, 3, 2);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_TRUE(d.warnings.empty());
  ASSERT_EQ(d.grid.width, 3);
  ASSERT_EQ(d.grid.height, 2);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(d.grid.at(i % 3, i / 3), h[i]);
  EXPECT_EQ(d.grid.minHeight, -2.0f);
  EXPECT_EQ(d.grid.maxHeight, 60.25f);
}

TEST(HeightmapArray, ANonFiniteValueIsNamedByRowAndColumn) {
  std::vector<float> h(4 * 3, 1.0f);  // 4 wide, 3 high
  h[1 * 4 + 2] = std::numeric_limits<float>::quiet_NaN();
  const HeightmapDecode d = heightmapFromArray(h.data(), 4, 3);
  expectFailure(d, "NaN");
  EXPECT_TRUE(mentions(d.error, "row 1")) << d.error;
  EXPECT_TRUE(mentions(d.error, "column 2")) << d.error;
  EXPECT_TRUE(mentions(d.error, "NaN")) << d.error;

  h[1 * 4 + 2] = 1.0f;
  h[2 * 4 + 0] = -std::numeric_limits<float>::infinity();
  const HeightmapDecode e = heightmapFromArray(h.data(), 4, 3);
  expectFailure(e, "-inf");
  EXPECT_TRUE(mentions(e.error, "heights[row 2, column 0] is -inf")) << e.error;
}

TEST(HeightmapArray, NullAndThinArraysFail) {
  const float h[5] = {1, 2, 3, 4, 5};
  expectFailure(heightmapFromArray(nullptr, 4, 4), "null");
  const HeightmapDecode thin = heightmapFromArray(h, 1, 5);
  expectFailure(thin, "1 x 5");
  EXPECT_TRUE(mentions(thin.error, "1 x 5")) << thin.error;
  expectFailure(heightmapFromArray(h, 5, 1), "5 x 1");
  expectFailure(heightmapFromArray(h, -2, 2), "negative width");
}

TEST(HeightmapArray, ShrinksLikeAnImage) {
  std::vector<float> h;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) h.push_back(static_cast<float>(x * 10 + y));
  const HeightmapDecode d = heightmapFromArray(h.data(), 5, 4, 2);  // factor 3 -> 2 x 2
  ASSERT_TRUE(d.ok) << d.error;
  ASSERT_EQ(d.grid.width, 2);
  ASSERT_EQ(d.grid.height, 2);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_FLOAT_EQ(d.grid.at(0, 0), 11.0f);  // columns 0..2, rows 0..2
  EXPECT_FLOAT_EQ(d.grid.at(1, 1), 38.0f);  // columns 3..4, row 3: mean x 3.5, y 3
}

// --- The setting's names ---

TEST(HeightmapFormatNames, RoundTrip) {
  for (HeightmapFormat f : {HeightmapFormat::Auto, HeightmapFormat::Gray16, HeightmapFormat::TerrainRgb,
                            HeightmapFormat::Terrarium}) {
    HeightmapFormat back = f == HeightmapFormat::Auto ? HeightmapFormat::Terrarium : HeightmapFormat::Auto;
    ASSERT_TRUE(parseHeightmapFormat(heightmapFormatName(f), back)) << heightmapFormatName(f);
    EXPECT_EQ(back, f);
  }
  EXPECT_STREQ(heightmapFormatName(HeightmapFormat::TerrainRgb), "terrain-rgb");
  EXPECT_STREQ(heightmapFormatName(HeightmapFormat::Gray16), "gray16");
}

TEST(HeightmapFormatNames, TrimsAndIgnoresCaseButRejectsOtherWords) {
  HeightmapFormat f = HeightmapFormat::Auto;
  EXPECT_TRUE(parseHeightmapFormat("  Terrain-RGB ", f));
  EXPECT_EQ(f, HeightmapFormat::TerrainRgb);
  EXPECT_TRUE(parseHeightmapFormat("GRAY16", f));
  EXPECT_EQ(f, HeightmapFormat::Gray16);
  f = HeightmapFormat::Terrarium;
  for (const char* bad : {"png", "", "  ", "gray", "terrain rgb", "auto2"}) {
    EXPECT_FALSE(parseHeightmapFormat(bad, f)) << bad;
    EXPECT_EQ(f, HeightmapFormat::Terrarium) << "a rejected name leaves the value alone: " << bad;
  }
}
