#include "render/GrowthTexture.h"

#include <algorithm>
#include <cmath>

namespace render {

namespace {
std::int64_t floorDiv(double v, double step) { return static_cast<std::int64_t>(std::floor(v / step)); }
int wrap(std::int64_t g) { return static_cast<int>(g & (GrowthTexture::kTexels - 1)); }
}  // namespace

void GrowthTexture::create() {
  gfx::TextureDesc d;
  d.width = d.height = kTexels;
  d.internalFormat = GL_RGBA8;
  d.format = GL_RGBA;
  d.type = GL_UNSIGNED_BYTE;
  d.minFilter = d.magFilter = GL_LINEAR;
  d.wrap = GL_REPEAT;  // toroidal
  window_ = gfx::Texture(d, "grass growth window");
  valid_ = false;
  mapGeneration_ = 0;
  mapWidth_ = mapHeight_ = 0;
  map_ = gfx::Texture(gfx::NoCreate);
}

void GrowthTexture::release() {
  window_ = gfx::Texture(gfx::NoCreate);
  map_ = gfx::Texture(gfx::NoCreate);
  valid_ = false;
  mapWidth_ = mapHeight_ = 0;
}

std::size_t GrowthTexture::gpuBytes() const {
  return (window_ ? static_cast<std::size_t>(kTexels) * kTexels * 4 : 0) + static_cast<std::size_t>(mapWidth_) * mapHeight_;
}

void GrowthTexture::update(scene::GrowthField& field, double eyeX, double eyeZ) {
  if (!window_) return;
  bool all = false;
  const std::vector<scene::WorldRect> changes = field.takeChanges(&all);
  active_ = field.hasMap() || field.clearings() > 0;
  if (field.hasMap() && mapGeneration_ != field.mapGeneration()) uploadMap(field);
  if (!field.hasMap()) {
    map_ = gfx::Texture(gfx::NoCreate);
    mapWidth_ = mapHeight_ = 0;
  }
  if (!active_) {
    valid_ = false;  // the next field that limits growth fills the whole window
    return;
  }
  const std::int64_t nx = floorDiv(eyeX, kTexel) - kTexels / 2, nz = floorDiv(eyeZ, kTexel) - kTexels / 2;
  if (!valid_ || all || std::abs(nx - gx0_) >= kTexels || std::abs(nz - gz0_) >= kTexels) {
    gx0_ = nx;
    gz0_ = nz;
    rasterise(field, gx0_, gz0_, gx0_ + kTexels, gz0_ + kTexels);
    valid_ = true;
    return;
  }
  // The strips the window moved onto: columns (all rows), then rows (the columns kept).
  const std::int64_t ox = gx0_, oz = gz0_;
  gx0_ = nx;
  gz0_ = nz;
  if (nx < ox) rasterise(field, nx, nz, ox, nz + kTexels);
  if (nx > ox) rasterise(field, ox + kTexels, nz, nx + kTexels, nz + kTexels);
  const std::int64_t kx0 = std::max(nx, ox), kx1 = std::min(nx, ox) + kTexels;
  if (nz < oz) rasterise(field, kx0, nz, kx1, oz);
  if (nz > oz) rasterise(field, kx0, oz + kTexels, kx1, nz + kTexels);
  // What changed, where it meets the window.
  for (const scene::WorldRect& r : changes) {
    const std::int64_t x0 = std::max(floorDiv(r.lo.x, kTexel), gx0_), z0 = std::max(floorDiv(r.lo.y, kTexel), gz0_);
    const std::int64_t x1 = std::min(floorDiv(r.hi.x, kTexel) + 1, gx0_ + kTexels), z1 = std::min(floorDiv(r.hi.y, kTexel) + 1, gz0_ + kTexels);
    if (x0 < x1 && z0 < z1) rasterise(field, x0, z0, x1, z1);
  }
}

void GrowthTexture::rasterise(const scene::GrowthField& field, std::int64_t x0, std::int64_t z0, std::int64_t x1,
                              std::int64_t z1) {
  const auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  const auto share = [](float v) { return v < 0.0f ? std::uint8_t{0} : static_cast<std::uint8_t>(1 + std::lround(std::clamp(v, 0.0f, 1.0f) * 254.0f)); };
  // Split where the torus wraps, so each upload is one rectangle of the texture.
  for (std::int64_t zs = z0; zs < z1;) {
    const std::int64_t ze = std::min(z1, zs + (kTexels - wrap(zs)));
    for (std::int64_t xs = x0; xs < x1;) {
      const std::int64_t xe = std::min(x1, xs + (kTexels - wrap(xs)));
      const int w = static_cast<int>(xe - xs), h = static_cast<int>(ze - zs);
      staging_.resize(static_cast<std::size_t>(w) * h * 4);
      std::uint8_t* out = staging_.data();
      for (std::int64_t z = zs; z < ze; ++z)
        for (std::int64_t x = xs; x < xe; ++x, out += 4) {
          // The texel's centre: texture coordinates (world / side) put texel centres there.
          const scene::Growth g = field.at((static_cast<double>(x) + 0.5) * kTexel, (static_cast<double>(z) + 0.5) * kTexel);
          out[0] = byte(g.density);
          out[1] = share(g.tall);
          out[2] = share(g.flowers);
          out[3] = byte(g.earth);
        }
      window_.upload(wrap(xs), wrap(zs), 0, w, h, staging_.data());
      rasterised_ += static_cast<std::uint64_t>(w) * h;
      xs = xe;
    }
    zs = ze;
  }
}

void GrowthTexture::uploadMap(scene::GrowthField& field) {
  const scene::GrassMapData& m = *field.map();
  scene::GrowthField::SampleSpan span = field.takeMapChanges();
  if (!map_ || mapWidth_ != m.width || mapHeight_ != m.height) {
    span.full = true;
    gfx::TextureDesc d;
    d.width = m.width;
    d.height = m.height;
    d.internalFormat = GL_R8;
    d.format = GL_RED;
    d.type = GL_UNSIGNED_BYTE;
    map_ = gfx::Texture(d, "grass map density");
    mapWidth_ = m.width;
    mapHeight_ = m.height;
  }
  // A new map whole; a painted one only where the brush went.
  if (span.full) span = {0, 0, m.width, m.height, true};
  const int w = span.x1 - span.x0, h = span.y1 - span.y0;
  if (w > 0 && h > 0) {
    staging_.resize(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        staging_[static_cast<std::size_t>(y) * w + x] = static_cast<std::uint8_t>(
            std::lround(std::clamp(m.density[static_cast<std::size_t>(span.y0 + y) * m.width + span.x0 + x], 0.0f, 1.0f) * 255.0f));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    map_.upload(span.x0, span.y0, 0, w, h, staging_.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  }
  mapLo_ = field.mapMin();
  mapHi_ = field.mapMax();
  mapGeneration_ = field.mapGeneration();
}

void GrowthTexture::bind(const gfx::Program& p, int unit, const glm::dvec3& origin) const {
  p.set("uGrowthOn", active_ ? 1 : 0);
  if (!active_) return;
  window_.bind(unit);
  p.set("uGrowth", unit);
  p.set("uGrowthArea", glm::vec4(static_cast<float>(std::fmod(origin.x, kSide)), static_cast<float>(std::fmod(origin.z, kSide)),
                                 static_cast<float>(kSide), 0.0f));
  if (map_) {
    map_.bind(unit + 1);
    p.set("uGrassMap", unit + 1);
    p.set("uGrassMapArea", glm::vec4(static_cast<float>(mapLo_.x - origin.x), static_cast<float>(mapLo_.y - origin.z),
                                     static_cast<float>(mapHi_.x - mapLo_.x), static_cast<float>(mapHi_.y - mapLo_.y)));
  } else {
    p.set("uGrassMapArea", glm::vec4(0.0f));
  }
}

}  // namespace render
