#include "scene/Heightmap.h"

// stb_image is implemented here and only here (platform/ImageWriter.cpp implements its own stb_image_write). Static, PNG
// only, and from memory only: the caller reads the file, so this stays leaf code that tests can feed bytes.
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#define STB_IMAGE_IMPLEMENTATION
// The build includes stb as a system header, but a plain -I must stay quiet under -Wall -Wextra too (GCC and clang).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#include <stb/stb_image.h>
// ... and a static copy of stb_image_write, for the grass map's PNG (the program's ImageWriter has its own).
#define STB_IMAGE_WRITE_STATIC
#define STBI_WRITE_NO_STDIO
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

namespace scene {

namespace {

constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};

// What stb_image may allocate for the decoded pixels (it needs about as much again for the inflated rows). A
// 16384^2 RGBA or a 23170^2 16-bit greyscale map fits; a few-byte file that claims 100000^2 samples is refused
// before anything is allocated.
constexpr std::uint64_t kMaxDecodedBytes = std::uint64_t{1} << 30;

// Terrain-RGB keeps red under 64 for every height below 409 km (64 * 65536 * 0.1 - 10000 m); Terrarium's red is
// 128 at sea level and 85..163 for every height on Earth. So the median red tells the two apart.
constexpr int kTerrariumRedThreshold = 64;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string sizeText(int w, int h) { return std::to_string(w) + " x " + std::to_string(h); }

// The first bytes of a file that is not a PNG, as text where they are all printable (an HTML error page, a CSV)
// and as hex otherwise, plus a name for the formats people most often bring instead.
std::string describeStart(const std::uint8_t* b, std::size_t size) {
  const std::size_t n = std::min<std::size_t>(size, 8);
  bool printable = true;
  for (std::size_t i = 0; i < n; ++i) printable = printable && b[i] >= 0x20 && b[i] < 0x7f;
  std::string s;
  if (printable) {
    s = "\"" + std::string(reinterpret_cast<const char*>(b), n) + "\"";
  } else {
    char hex[4];
    for (std::size_t i = 0; i < n; ++i) {
      std::snprintf(hex, sizeof hex, "%02x", b[i]);
      if (i) s += ' ';
      s += hex;
    }
  }
  const bool jpeg = n >= 3 && b[0] == 0xff && b[1] == 0xd8 && b[2] == 0xff;
  const bool tiff = n >= 4 && ((b[0] == 'I' && b[1] == 'I' && b[2] == 42 && b[3] == 0) ||
                               (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && b[3] == 42));
  if (jpeg) s += ": a JPEG, whose 8 bits and lossy blocks make poor heights";
  if (tiff)
    s += ": a TIFF, which this does not read; save it as a 16-bit greyscale PNG";
  return s;
}

// The bit depth from the IHDR chunk, which the PNG spec puts first: stb scales 1/2/4-bit greyscale to 0..255 and
// does not say how many levels there were. 8 where the header is not where it should be (stb then fails anyway).
int ihdrBitDepth(const std::uint8_t* b, std::size_t size) {
  if (size < 29 || std::memcmp(b + 12, "IHDR", 4) != 0) return 8;
  return b[24];
}

std::string imageKind(int channels, bool is16) {
  static const char* const kNames[] = {"", "greyscale", "greyscale with alpha", "RGB", "RGBA"};
  const char* name = channels >= 1 && channels <= 4 ? kNames[channels] : "an unknown layout";
  return std::string(name) + ", " + (is16 ? "16" : "8") + " bits a channel";
}

struct StbFree {
  void operator()(void* p) const { stbi_image_free(p); }
};
using StbPixels = std::unique_ptr<void, StbFree>;

HeightmapDecode fail(HeightmapDecode& out, std::string error) {
  out.ok = false;
  out.error = std::move(error);
  out.grid = HeightGridData{};
  return std::move(out);
}

// Fills out.grid from sample(x, y) (metres at input column x, row y), shrinking by the smallest whole factor
// that brings both sides within maxSide. One row of sums at the output's width is the only other buffer, so a
// large map never exists as a full-size float copy next to stb's pixels.
template <class Sample>
bool fillGrid(int w, int h, int maxSide, const Sample& sample, HeightmapDecode& out) {
  if (maxSide < kMinHeightmapSide) {
    out.error = "maxSide " + std::to_string(maxSide) + " is under the " + std::to_string(kMinHeightmapSide) +
                " samples a side a heightmap needs";
    return false;
  }
  const int longest = std::max(w, h);
  const int k = longest > maxSide ? static_cast<int>((static_cast<long long>(longest) + maxSide - 1) / maxSide) : 1;
  const int ow = static_cast<int>((static_cast<long long>(w) + k - 1) / k);
  const int oh = static_cast<int>((static_cast<long long>(h) + k - 1) / k);
  if (ow < kMinHeightmapSide || oh < kMinHeightmapSide) {
    out.error = sizeText(w, h) + " would have to shrink by " + std::to_string(k) + " to " + sizeText(ow, oh) +
                " to fit the " + std::to_string(maxSide) + " samples a side the meadow keeps, under the " +
                std::to_string(kMinHeightmapSide) + " a side a heightmap needs";
    return false;
  }
  if (k > 1)
    out.warnings.push_back(sizeText(w, h) + " is larger than the " + std::to_string(maxSide) +
                           " samples a side the meadow keeps: shrunk by " + std::to_string(k) + " to " +
                           sizeText(ow, oh));

  HeightGridData& g = out.grid;
  g.width = ow;
  g.height = oh;
  g.metres.assign(static_cast<std::size_t>(ow) * static_cast<std::size_t>(oh), 0.0f);
  std::vector<double> sums(static_cast<std::size_t>(ow));
  for (int oy = 0; oy < oh; ++oy) {
    std::fill(sums.begin(), sums.end(), 0.0);
    const int y0 = oy * k, y1 = std::min(h, y0 + k);
    for (int y = y0; y < y1; ++y)
      for (int ox = 0, x = 0; ox < ow; ++ox) {
        double s = 0.0;
        for (const int xEnd = std::min(w, x + k); x < xEnd; ++x) s += sample(x, y);
        sums[static_cast<std::size_t>(ox)] += s;
      }
    float* row = g.metres.data() + static_cast<std::size_t>(oy) * static_cast<std::size_t>(ow);
    for (int ox = 0; ox < ow; ++ox) {
      // Blocks at the right and bottom edges may be partial: they average the samples that exist.
      const int cols = std::min(w, ox * k + k) - ox * k;
      row[ox] = static_cast<float>(sums[static_cast<std::size_t>(ox)] / (static_cast<double>(cols) * (y1 - y0)));
    }
  }

  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x) {
      const float v = g.at(x, y);
      if (!std::isfinite(v)) {
        out.error = "the height at row " + std::to_string(y) + ", column " + std::to_string(x) + " came out " +
                    num(v) + " m, not a finite number";
        return false;
      }
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  g.minHeight = lo;
  g.maxHeight = hi;
  return true;
}

std::string trimLower(const std::string& text) {
  std::size_t b = 0, e = text.size();
  while (b < e && std::isspace(static_cast<unsigned char>(text[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1]))) --e;
  std::string s = text.substr(b, e - b);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool validFormat(HeightmapFormat f) {
  return f == HeightmapFormat::Auto || f == HeightmapFormat::Gray16 || f == HeightmapFormat::TerrainRgb ||
         f == HeightmapFormat::Terrarium;
}

}  // namespace

const char* heightmapFormatName(HeightmapFormat f) {
  switch (f) {
    case HeightmapFormat::Auto: return "auto";
    case HeightmapFormat::Gray16: return "gray16";
    case HeightmapFormat::TerrainRgb: return "terrain-rgb";
    case HeightmapFormat::Terrarium: return "terrarium";
  }
  return "unknown";
}

bool parseHeightmapFormat(const std::string& text, HeightmapFormat& out) {
  const std::string s = trimLower(text);
  for (HeightmapFormat f : {HeightmapFormat::Auto, HeightmapFormat::Gray16, HeightmapFormat::TerrainRgb,
                            HeightmapFormat::Terrarium})
    if (s == heightmapFormatName(f)) {
      out = f;
      return true;
    }
  return false;
}

HeightmapDecode decodeHeightmapPng(const std::uint8_t* bytes, std::size_t size, HeightmapFormat format,
                                   float rangeMin, float rangeMax, int maxSide) {
  HeightmapDecode out;
  out.format = format;
  if (!validFormat(format))
    return fail(out, "heightmapFormat " + std::to_string(static_cast<int>(format)) +
                         " is none of auto, gray16, terrain-rgb and terrarium");
  if (!bytes || size == 0) return fail(out, "the file is empty");
  const std::size_t head = std::min<std::size_t>(size, sizeof kPngSignature);
  if (std::memcmp(bytes, kPngSignature, head) != 0)
    return fail(out, "not a PNG file (it starts with " + describeStart(bytes, size) + ")");
  if (size < sizeof kPngSignature)
    return fail(out, "the file is cut short: " + std::to_string(size) + " bytes, under a PNG's 8-byte signature");
  if (size > static_cast<std::size_t>(INT_MAX))
    return fail(out, "the file is " + std::to_string(size) + " bytes, more than the 2 GiB stb_image reads");
  const int len = static_cast<int>(size);

  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, len, &w, &h, &channels)) {
    // stbi_info only says "unknown image type"; a load fails at the same broken header and says what broke.
    StbPixels retry(stbi_load_from_memory(bytes, len, &w, &h, &channels, 0));
    return fail(out, std::string("the PNG's header could not be read: ") + stbi_failure_reason());
  }
  if (w < kMinHeightmapSide || h < kMinHeightmapSide)
    return fail(out, "the image is " + sizeText(w, h) + ": a heightmap needs at least " +
                         std::to_string(kMinHeightmapSide) + " samples a side");
  const bool is16 = stbi_is_16_bit_from_memory(bytes, len) != 0;
  const std::uint64_t decoded = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h) *
                                static_cast<std::uint64_t>(std::max(channels, 1)) * (is16 ? 2u : 1u);
  if (decoded > kMaxDecodedBytes)
    return fail(out, "the image is " + sizeText(w, h) + " (" + imageKind(channels, is16) + "): " +
                         std::to_string(decoded >> 20) + " MiB decoded, over the " +
                         std::to_string(kMaxDecodedBytes >> 20) + " MiB this reads; shrink it first");
  const bool grey = channels <= 2;
  const std::string setting = std::string("heightmapFormat '") + heightmapFormatName(format) + "'";

  // Decide what the image's type can hold before paying for the decode; only Auto's colour guess needs pixels.
  switch (format) {
    case HeightmapFormat::Auto:
      if (!grey && is16)
        return fail(out, "a 16-bit colour PNG (" + imageKind(channels, is16) +
                             ") has no known height encoding: heightmapFormat=auto reads 16-bit greyscale, 8-bit "
                             "greyscale, and 8-bit Terrain-RGB or Terrarium colour");
      break;
    case HeightmapFormat::Gray16:
      if (!grey)
        return fail(out, setting + " needs a 16-bit greyscale PNG, but this one is colour (" +
                             imageKind(channels, is16) + ")");
      if (!is16)
        return fail(out, setting + " needs a 16-bit greyscale PNG, but this one has " +
                             std::to_string(ihdrBitDepth(bytes, size)) +
                             " bits a channel (heightmapFormat=auto reads it as " +
                             std::to_string(1 << std::clamp(ihdrBitDepth(bytes, size), 1, 8)) + " levels)");
      break;
    case HeightmapFormat::TerrainRgb:
    case HeightmapFormat::Terrarium:
      if (grey || is16)
        return fail(out, setting + " needs an 8-bit RGB or RGBA PNG, but this one is " + imageKind(channels, is16));
      break;
  }
  if (grey && !(std::isfinite(rangeMin) && std::isfinite(rangeMax)))
    return fail(out, "the height range " + num(rangeMin) + " .. " + num(rangeMax) + " m is not finite");

  int dw = 0, dh = 0, n = 0;
  StbPixels pixels(is16 ? static_cast<void*>(stbi_load_16_from_memory(bytes, len, &dw, &dh, &n, 0))
                        : static_cast<void*>(stbi_load_from_memory(bytes, len, &dw, &dh, &n, 0)));
  if (!pixels) return fail(out, std::string("the PNG could not be decoded: ") + stbi_failure_reason());
  // A tRNS chunk can add an alpha channel the header scan did not count; the layout must still be the same kind.
  if (dw != w || dh != h || n < 1 || n > 4 || (n <= 2) != grey)
    return fail(out, "the PNG decoded as " + sizeText(dw, dh) + " (" + imageKind(n, is16) +
                         ") though its header says " + sizeText(w, h) + " (" + imageKind(channels, is16) + ")");
  const std::size_t stride = static_cast<std::size_t>(w) * static_cast<std::size_t>(n);
  auto index = [stride, n](int x, int y) {
    return static_cast<std::size_t>(y) * stride + static_cast<std::size_t>(x) * static_cast<std::size_t>(n);
  };

  bool filled = false;
  if (grey) {
    // Black is rangeMin, white rangeMax; alpha, where there is one, is ignored. In double so the ends come out
    // exact and a huge range cannot overflow on the way.
    const double lo = rangeMin, span = static_cast<double>(rangeMax) - static_cast<double>(rangeMin);
    out.format = HeightmapFormat::Gray16;
    if (is16) {
      const auto* p = static_cast<const std::uint16_t*>(pixels.get());
      const double scale = span / 65535.0;
      filled = fillGrid(w, h, maxSide, [&](int x, int y) { return lo + p[index(x, y)] * scale; }, out);
    } else {
      const int depth = std::clamp(ihdrBitDepth(bytes, size), 1, 8), levels = 1 << depth;
      out.warnings.push_back(std::to_string(depth) + "-bit greyscale: only " + std::to_string(levels) +
                             " levels of height (steps of " + num(std::abs(span) / (levels - 1)) +
                             " m); a 16-bit PNG gives smooth slopes");
      const auto* p = static_cast<const std::uint8_t*>(pixels.get());
      const double scale = span / 255.0;  // stb scales 1/2/4-bit grey to 0..255
      filled = fillGrid(w, h, maxSide, [&](int x, int y) { return lo + p[index(x, y)] * scale; }, out);
    }
  } else {
    const auto* p = static_cast<const std::uint8_t*>(pixels.get());
    HeightmapFormat f = format;
    if (f == HeightmapFormat::Auto) {
      std::size_t histogram[256] = {};
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) ++histogram[p[index(x, y)]];
      const std::size_t half = (static_cast<std::size_t>(w) * static_cast<std::size_t>(h) + 1) / 2;
      int median = 0;
      for (std::size_t seen = histogram[0]; seen < half; seen += histogram[++median]) {
      }
      f = median >= kTerrariumRedThreshold ? HeightmapFormat::Terrarium : HeightmapFormat::TerrainRgb;
      out.warnings.push_back(std::string("an 8-bit colour PNG, read as ") +
                             (f == HeightmapFormat::Terrarium ? "Terrarium" : "Terrain-RGB") +
                             ": guessed from its red channel (median " + std::to_string(median) +
                             "; Terrain-RGB keeps it under " + std::to_string(kTerrariumRedThreshold) +
                             ", Terrarium near 128); set heightmapFormat to 'terrain-rgb' or 'terrarium' to be sure");
    }
    out.format = f;
    if (f == HeightmapFormat::TerrainRgb)
      filled = fillGrid(w, h, maxSide, [&](int x, int y) {
        const std::uint8_t* c = p + index(x, y);
        return -10000.0 + (c[0] * 65536.0 + c[1] * 256.0 + c[2]) * 0.1;
      }, out);
    else
      filled = fillGrid(w, h, maxSide, [&](int x, int y) {
        const std::uint8_t* c = p + index(x, y);
        return c[0] * 256.0 + c[1] + c[2] / 256.0 - 32768.0;
      }, out);
  }
  if (!filled) return fail(out, out.error);
  out.ok = true;
  return out;
}

PngChannels decodePngChannels(const std::uint8_t* bytes, std::size_t size, int maxSide) {
  PngChannels out;
  const auto failed = [&](std::string why) {
    out.ok = false;
    out.error = std::move(why);
    out.values.clear();
    return out;
  };
  if (!bytes || size == 0) return failed("the file is empty");
  const std::size_t head = std::min<std::size_t>(size, sizeof kPngSignature);
  if (std::memcmp(bytes, kPngSignature, head) != 0 || size < sizeof kPngSignature)
    return failed("not a PNG file (it starts with " + describeStart(bytes, size) + ")");
  if (size > static_cast<std::size_t>(INT_MAX)) return failed("the file is more than the 2 GiB stb_image reads");
  const int len = static_cast<int>(size);
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, len, &w, &h, &channels)) {
    StbPixels retry(stbi_load_from_memory(bytes, len, &w, &h, &channels, 0));
    return failed(std::string("the PNG's header could not be read: ") + stbi_failure_reason());
  }
  if (w < kMinHeightmapSide || h < kMinHeightmapSide)
    return failed("the image is " + sizeText(w, h) + ": a map needs at least " + std::to_string(kMinHeightmapSide) + " samples a side");
  if (w > maxSide || h > maxSide)
    return failed("the image is " + sizeText(w, h) + ", over the " + std::to_string(maxSide) + " samples a side a map may have");
  const bool is16 = stbi_is_16_bit_from_memory(bytes, len) != 0;
  const int keep = channels <= 2 ? 1 : 3;
  out.width = w;
  out.height = h;
  out.channels = keep;
  out.values.resize(static_cast<std::size_t>(w) * h * keep);
  if (is16) {
    int cw = 0, ch = 0, cc = 0;
    StbPixels px(stbi_load_16_from_memory(bytes, len, &cw, &ch, &cc, 0));
    const auto* p = static_cast<const std::uint16_t*>(px.get());
    if (!p || cw != w || ch != h) return failed(std::string("the PNG could not be decoded: ") + stbi_failure_reason());
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i)
      for (int c = 0; c < keep; ++c) out.values[i * keep + c] = p[i * cc + c] / 65535.0f;
  } else {
    int cw = 0, ch = 0, cc = 0;
    StbPixels px(stbi_load_from_memory(bytes, len, &cw, &ch, &cc, 0));
    const auto* p = static_cast<const std::uint8_t*>(px.get());
    if (!p || cw != w || ch != h) return failed(std::string("the PNG could not be decoded: ") + stbi_failure_reason());
    for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i)
      for (int c = 0; c < keep; ++c) out.values[i * keep + c] = p[i * cc + c] / 255.0f;
  }
  out.ok = true;
  return out;
}

HeightmapDecode heightmapFromArray(const float* heights, int width, int height, int maxSide) {
  HeightmapDecode out;
  if (!heights) return fail(out, "the heights pointer is null");
  if (width < kMinHeightmapSide || height < kMinHeightmapSide)
    return fail(out, "the array's size " + sizeText(width, height) + " is under the " +
                         std::to_string(kMinHeightmapSide) + " samples a side a heightmap needs");
  const std::size_t w = static_cast<std::size_t>(width);
  // Checked up front, before any averaging can hide where the bad value was.
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float v = heights[static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)];
      if (!std::isfinite(v))
        return fail(out, "heights[row " + std::to_string(y) + ", column " + std::to_string(x) + "] is " +
                             (std::isnan(v) ? std::string("NaN") : std::string(v > 0 ? "+inf" : "-inf")));
    }
  const bool filled = fillGrid(width, height, maxSide, [&](int x, int y) {
    return static_cast<double>(heights[static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)]);
  }, out);
  if (!filled) return fail(out, out.error);
  out.ok = true;
  return out;
}

std::vector<std::uint8_t> encodePng(int width, int height, int channels, const std::vector<std::uint8_t>& pixels) {
  std::vector<std::uint8_t> out;
  if (width < 1 || height < 1 || channels < 1 || channels > 4 ||
      pixels.size() != static_cast<std::size_t>(width) * height * channels)
    return out;
  stbi_write_png_to_func(
      [](void* context, void* data, int size) {
        auto* o = static_cast<std::vector<std::uint8_t>*>(context);
        o->insert(o->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
      },
      &out, width, height, channels, pixels.data(), width * channels);
  return out;
}

}  // namespace scene
