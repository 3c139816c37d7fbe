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
  for (int v = -1; v < 9; ++v) {
    first_[v + 1] = indices.size();
    for (const glm::ivec2& q : scene::ringQuads(v)) {
      const auto a = static_cast<std::uint16_t>(q.y * (kN + 1) + q.x);
      const auto b = static_cast<std::uint16_t>(a + 1), c = static_cast<std::uint16_t>(a + kN + 1);
      const auto d = static_cast<std::uint16_t>(c + 1);
      // Split along a-d, the diagonal the heights interpolate on; counter-clockwise seen from above.
      indices.insert(indices.end(), {a, d, b, a, c, d});
    }
    count_[v + 1] = indices.size() - first_[v + 1];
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
  heights_ = gfx::Texture(d, "terrain clipmap heights");
  samples_.assign(static_cast<std::size_t>(scene::kClipmapLevels) * kT * kT, 0.0f);
}

void ClipmapTerrain::release() {
  grid_.reset();
  heights_ = gfx::Texture(gfx::NoCreate);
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
  auto sample = [&](int level, std::int64_t x, std::int64_t z) -> float& {
    return samples_[(static_cast<std::size_t>(level) * kT + scene::toroidal(z)) * kT + scene::toroidal(x)];
  };
  for (const scene::SampleRect& r : dirty)
    for (std::int64_t z = r.z0; z < r.z1; ++z)
      for (std::int64_t x = r.x0; x < r.x1; ++x) sample(r.level, x, z) = terrain.gridHeight(x << r.level, z << r.level);
  for (const scene::SampleRect& r : dirty) samplesComputed_ += static_cast<std::uint64_t>(r.count());

  // The cells whose corners changed: the dirty samples' cells and those just below them, within the
  // cells the level holds (a cell needs its +1 corners held).
  for (const scene::SampleRect& r : dirty) {
    const scene::SampleRect held = clipmap.held(r.level);
    const std::int64_t x0 = std::max(r.x0 - 1, held.x0), x1 = std::min(r.x1, held.x1 - 1);
    const std::int64_t z0 = std::max(r.z0 - 1, held.z0), z1 = std::min(r.z1, held.z1 - 1);
    // Split where the torus wraps, so each upload is one rectangle of the texture.
    for (std::int64_t zs = z0; zs < z1;) {
      const std::int64_t ze = std::min(z1, zs + (kT - scene::toroidal(zs)));
      for (std::int64_t xs = x0; xs < x1;) {
        const std::int64_t xe = std::min(x1, xs + (kT - scene::toroidal(xs)));
        const int w = static_cast<int>(xe - xs), h = static_cast<int>(ze - zs);
        staging_.resize(static_cast<std::size_t>(w) * h * 4);
        float* out = staging_.data();
        for (std::int64_t z = zs; z < ze; ++z)
          for (std::int64_t x = xs; x < xe; ++x) {
            *out++ = sample(r.level, x, z);
            *out++ = sample(r.level, x + 1, z);
            *out++ = sample(r.level, x, z + 1);
            *out++ = sample(r.level, x + 1, z + 1);
          }
        heights_.upload(scene::toroidal(xs), scene::toroidal(zs), r.level, w, h, staging_.data());
        xs = xe;
      }
      zs = ze;
    }
  }
}

void ClipmapTerrain::bind(const gfx::Program& p, int unit, const scene::Clipmap& clipmap, const glm::dvec3& origin) const {
  heights_.bind(unit);
  p.set("uHeights", unit);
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
}

scene::Aabb ClipmapTerrain::levelBox(const scene::Clipmap& clipmap, int level, const glm::dvec3& origin) {
  const double s = scene::levelSpacing(level);
  const glm::i64vec2 o = clipmap.origin(level);
  const glm::vec2 lo(static_cast<float>(static_cast<double>(o.x) * s - origin.x), static_cast<float>(static_cast<double>(o.y) * s - origin.z));
  const float side = static_cast<float>(kN * s);
  return {glm::vec3(lo.x, scene::Terrain::minHeight(), lo.y), glm::vec3(lo.x + side, scene::Terrain::maxHeight(), lo.y + side)};
}

int ClipmapTerrain::draw(const gfx::Program& p, const scene::Clipmap& clipmap, const glm::dvec3& origin,
                         const scene::Frustum& frustum, DrawCounters& counters) const {
  if (!grid_ || !clipmap.valid()) return 0;
  const GLint level = p.uniform("uLevel");
  int drawn = 0;
  for (int l = 0; l < scene::kClipmapLevels; ++l) {
    if (!frustum.intersects(levelBox(clipmap, l, origin))) continue;
    const int slot = l == 0 ? 0 : 1 + clipmap.holeVariant(l);
    glUniform1i(level, l);
    grid_->drawRange(0, first_[slot], count_[slot]);
    counters.add(1, count_[slot]);
    ++drawn;
  }
  return drawn;
}

}  // namespace render
