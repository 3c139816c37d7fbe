#include "render/ClipmapTerrain.h"

#include <algorithm>
#include <cstdint>

namespace render {

namespace {
constexpr int kT = scene::kClipmapTexels;
constexpr int kN = scene::kClipmapQuads;

struct GridVertex {
  glm::vec2 grid;
};
}  // namespace

void ClipmapTerrain::create() {
  std::vector<GridVertex> vertices;
  vertices.reserve(static_cast<std::size_t>(kN + 1) * (kN + 1));
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) vertices.push_back({glm::vec2(static_cast<float>(i), static_cast<float>(j))});
  std::vector<std::uint16_t> indices;
  const int blockQuads = kN / kBlocks;
  for (int v = -1; v < 9; ++v) {
    const std::vector<glm::ivec2> quads = scene::ringQuads(v);
    for (int b = 0; b < kBlocks * kBlocks; ++b) {
      first_[v + 1][b] = indices.size();
      for (const glm::ivec2& q : quads) {
        if (q.x / blockQuads + kBlocks * (q.y / blockQuads) != b) continue;
        const auto i0 = static_cast<std::uint16_t>(q.y * (kN + 1) + q.x);
        const auto i1 = static_cast<std::uint16_t>(i0 + 1), i2 = static_cast<std::uint16_t>(i0 + kN + 1);
        const auto i3 = static_cast<std::uint16_t>(i2 + 1);
        // Split along i0-i3, the diagonal the heights interpolate on; counter-clockwise seen from above.
        indices.insert(indices.end(), {i0, i3, i1, i0, i2, i3});
      }
      count_[v + 1][b] = indices.size() - first_[v + 1][b];
    }
  }
  gfx::VertexFormat format;
  format.add<float>(2);
  grid_ = std::make_unique<gfx::Mesh>("terrain clipmap grid");
  grid_->addSubmesh(format, vertices, indices);

  gfx::TextureDesc d;
  d.target = GL_TEXTURE_2D_ARRAY;
  d.width = d.height = kT;
  d.layers = scene::kClipmapLevels;
  d.internalFormat = GL_RGBA32F;
  d.format = GL_RGBA;
  d.type = GL_FLOAT;
  d.minFilter = d.magFilter = GL_NEAREST;  // read with texelFetch; float textures need not filter
  heights_ = gfx::Texture(d, "terrain clipmap corner heights");
  vertices_ = gfx::Texture(d, "terrain clipmap vertex heights and slopes");
  samples_.assign(static_cast<std::size_t>(scene::kClipmapLevels) * kT * kT, 0.0f);
}

void ClipmapTerrain::release() {
  grid_.reset();
  heights_ = gfx::Texture(gfx::NoCreate);
  vertices_ = gfx::Texture(gfx::NoCreate);
  samples_.clear();
}

std::vector<std::string> ClipmapTerrain::defines() {
  auto f = [](float v) { return std::to_string(v); };
  return {"CLIPMAP_LEVELS " + std::to_string(scene::kClipmapLevels), "CLIPMAP_QUADS " + std::to_string(kN),
          "CLIPMAP_TEXELS " + std::to_string(kT), "CLIPMAP_SPACING " + f(static_cast<float>(scene::kGridSpacing)),
          "MORPH_START " + f(scene::kMorphStart), "MORPH_END " + f(scene::kMorphEnd)};
}

void ClipmapTerrain::update(const scene::Terrain& terrain, const scene::Clipmap& clipmap,
                            const std::vector<scene::SampleRect>& dirty) {
  if (!heights_ || samples_.empty()) return;
  minHeight_ = terrain.minHeight();
  maxHeight_ = terrain.maxHeight();
  auto sample = [&](int level, std::int64_t x, std::int64_t z) -> float& {
    return samples_[(static_cast<std::size_t>(level) * kT + scene::toroidal(z)) * kT + scene::toroidal(x)];
  };
  for (const scene::SampleRect& r : dirty)
    for (std::int64_t z = r.z0; z < r.z1; ++z)
      for (std::int64_t x = r.x0; x < r.x1; ++x) sample(r.level, x, z) = terrain.gridHeight(x * (std::int64_t{1} << r.level), z * (std::int64_t{1} << r.level));
  for (const scene::SampleRect& r : dirty) samplesComputed_ += static_cast<std::uint64_t>(r.count());

  // Texels that read a changed sample: a cell reads its +1 corners, a vertex its +-1 neighbours.
  // Both stay within what the level holds (the margins are there for this).
  for (const scene::SampleRect& r : dirty) {
    const scene::SampleRect held = clipmap.held(r.level);
    const float inv = 1.0f / (2.0f * static_cast<float>(scene::levelSpacing(r.level)));
    upload(heights_, r.level, std::max(r.x0 - 1, held.x0), std::max(r.z0 - 1, held.z0), std::min(r.x1, held.x1 - 1),
           std::min(r.z1, held.z1 - 1), [&](std::int64_t x, std::int64_t z, float* out) {
             out[0] = sample(r.level, x, z);
             out[1] = sample(r.level, x + 1, z);
             out[2] = sample(r.level, x, z + 1);
             out[3] = sample(r.level, x + 1, z + 1);
           });
    upload(vertices_, r.level, std::max(r.x0 - 1, held.x0 + 1), std::max(r.z0 - 1, held.z0 + 1),
           std::min(r.x1 + 1, held.x1 - 1), std::min(r.z1 + 1, held.z1 - 1), [&](std::int64_t x, std::int64_t z, float* out) {
             out[0] = sample(r.level, x, z);
             out[1] = (sample(r.level, x + 1, z) - sample(r.level, x - 1, z)) * inv;
             out[2] = (sample(r.level, x, z + 1) - sample(r.level, x, z - 1)) * inv;
             out[3] = 0.0f;
           });
  }
}

template <typename Fill>
void ClipmapTerrain::upload(const gfx::Texture& texture, int level, std::int64_t x0, std::int64_t z0, std::int64_t x1,
                            std::int64_t z1, Fill fill) {
  // Split where the torus wraps, so each upload is one rectangle of the texture.
  for (std::int64_t zs = z0; zs < z1;) {
    const std::int64_t ze = std::min(z1, zs + (kT - scene::toroidal(zs)));
    for (std::int64_t xs = x0; xs < x1;) {
      const std::int64_t xe = std::min(x1, xs + (kT - scene::toroidal(xs)));
      const int w = static_cast<int>(xe - xs), h = static_cast<int>(ze - zs);
      staging_.resize(static_cast<std::size_t>(w) * h * 4);
      float* out = staging_.data();
      for (std::int64_t z = zs; z < ze; ++z)
        for (std::int64_t x = xs; x < xe; ++x, out += 4) fill(x, z, out);
      texture.upload(scene::toroidal(xs), scene::toroidal(zs), level, w, h, staging_.data());
      xs = xe;
    }
    zs = ze;
  }
}

void ClipmapTerrain::bind(const gfx::Program& p, int unit, const scene::Clipmap& clipmap, const glm::dvec3& origin) const {
  heights_.bind(unit);
  vertices_.bind(unit + 1);
  p.set("uHeights", unit);
  p.set("uVertices", unit + 1);
  GLint levels[scene::kClipmapLevels * 4];
  for (int l = 0; l < scene::kClipmapLevels; ++l) {
    const double s = scene::levelSpacing(l);
    // The origin is a multiple of every level's spacing (scene/WorldOrigin.h): exact integers.
    const glm::i64vec2 o = clipmap.origin(l);
    const auto ox = static_cast<std::int64_t>(std::llround(origin.x / s)), oz = static_cast<std::int64_t>(std::llround(origin.z / s));
    levels[l * 4 + 0] = static_cast<GLint>(o.x - ox);
    levels[l * 4 + 1] = static_cast<GLint>(o.y - oz);
    levels[l * 4 + 2] = scene::toroidal(o.x);
    levels[l * 4 + 3] = scene::toroidal(o.y);
  }
  glUniform4iv(p.uniform("uLevels"), scene::kClipmapLevels, levels);
  glUniform1i(p.uniform("uClipmapOuter"), clipmap.levels() - 1);
}

scene::Aabb ClipmapTerrain::levelBox(const scene::Clipmap& clipmap, int level, const glm::dvec3& origin, float lo, float hi,
                                     int block) {
  const double s = scene::levelSpacing(level);
  const glm::i64vec2 o = clipmap.origin(level);
  glm::dvec2 corner(static_cast<double>(o.x) * s - origin.x, static_cast<double>(o.y) * s - origin.z);
  double side = kN * s;
  if (block >= 0) {
    side /= kBlocks;
    corner += glm::dvec2(block % kBlocks, block / kBlocks) * side;
  }
  const float f = static_cast<float>(side);
  return {glm::vec3(static_cast<float>(corner.x), lo, static_cast<float>(corner.y)),
          glm::vec3(static_cast<float>(corner.x) + f, hi, static_cast<float>(corner.y) + f)};
}

bool ClipmapTerrain::Band::takes(const scene::Aabb& box) const {
  const float dx = std::max({box.lo.x - eye.x, eye.x - box.hi.x, 0.0f});
  const float dz = std::max({box.lo.z - eye.y, eye.y - box.hi.z, 0.0f});
  return (dx * dx + dz * dz >= from * from) == beyond;
}

int ClipmapTerrain::draw(const gfx::Program& p, const scene::Clipmap& clipmap, const glm::dvec3& origin,
                         const scene::Frustum& frustum, DrawCounters& counters, int firstLevel, int lastLevel,
                         const Band* band) const {
  if (!grid_ || !clipmap.valid()) return 0;
  const GLint level = p.uniform("uLevel");
  int drawn = 0;
  for (int l = std::max(firstLevel, 0); l <= std::min(lastLevel, clipmap.levels() - 1); ++l) {
    if (!frustum.intersects(levelBox(clipmap, l, origin, minHeight_, maxHeight_))) continue;
    const int shape = l == 0 ? 0 : 1 + clipmap.holeVariant(l);
    glUniform1i(level, l);
    for (int b = 0; b < kBlocks * kBlocks; ++b) {
      const scene::Aabb box = levelBox(clipmap, l, origin, minHeight_, maxHeight_, b);
      if (count_[shape][b] == 0 || !frustum.intersects(box) || (band && !band->takes(box))) continue;
      grid_->drawRange(0, first_[shape][b], count_[shape][b]);
      counters.drawCalls += 1;  // not instances: those count grass
      counters.vertices += count_[shape][b];
      ++drawn;
    }
  }
  return drawn;
}

}  // namespace render
