// The terrain to the horizon as a geometry clipmap (after Losasso and Hoppe, SIGGRAPH 2004, and
// Asirvatham and Hoppe, GPU Gems 2, chapter 2): kClipmapLevels nested square grids centred on the
// walker, level l with a spacing of kGridSpacing * 2^l, each kClipmapQuads quads on a side, so each
// level covers twice the side of the one inside it; level 0 is drawn whole, every other level as a
// ring around the hole that the level inside it fills. The levels' heights live in small toroidal
// textures that are refilled only where a window moved (a few rows or columns a step), so walking
// costs no more than standing.
//
// Why it is seamless: each window's corner is an even grid index, so its border lies on the next
// level's grid. Within each level, vertices morph towards the coarser grid with distance (as in
// Strugar's CDLOD): an odd vertex slides onto its even neighbour and takes its height, so by the
// outer border (morph 1) the fine level is exactly the coarse level's grid there, vertex for vertex
// and bit for bit, and the coarse level is still unmorphed (morph 0) where it meets it. No cracks,
// no T-junctions, no pops: the geometry is a continuous function of the camera position. The hole
// a ring leaves is where the inner level's window lies, which can sit one coarse cell off centre
// either way, so rings come in 3 x 3 shapes (holeVariant). No GL in here.
#pragma once

#include "scene/Terrain.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace scene {

// Levels the textures hold: level 10 has 512 m between samples and reaches 30.7 km from the walker,
// for a land from a heightmap (mountains seen across a valley). The procedural hills, at most 9.5 m
// high, draw the first kHillsLevels (level 7: 64 m spacing, out to 3.8 km), where the haze has
// taken them.
inline constexpr int kClipmapLevels = 11;
inline constexpr int kHillsLevels = 8;
inline constexpr int kClipmapQuads = 120;       // N: quads per level side (even, multiple of 4)
inline constexpr int kClipmapMargin = 2;        // samples kept beyond each window side (normals need 2)
// Texels per side of a level's toroidal texture (>= N + 1 + 2 margins); a power of two, so the
// shaders wrap with a mask (integer division is slow on software GPUs).
inline constexpr int kClipmapTexels = 128;
// Morph band of every level, in its own grid spacings of Chebyshev distance from the camera: 0 up
// to kMorphStart, 1 from kMorphEnd. The window border is at least N/2 - 1 = 59 spacings away (morph
// 1 there), and at most N/2 + 1 = 61 fine spacings = 30.5 coarse ones (the coarse level's morph 0).
inline constexpr float kMorphStart = 36.0f;
inline constexpr float kMorphEnd = 55.0f;
static_assert(kClipmapQuads % 4 == 0, "windows must be even and centred holes integral");
static_assert(kClipmapTexels >= kClipmapQuads + 1 + 2 * kClipmapMargin, "texture must hold the window and margins");
static_assert((kClipmapTexels & (kClipmapTexels - 1)) == 0, "the toroidal wrap is a mask");
static_assert(kMorphEnd < kClipmapQuads / 2 - 1, "morph must end before the window border");
static_assert(kMorphStart > (kClipmapQuads / 2 + 1) * 0.5f, "morph must start beyond the inner level's border");

inline double levelSpacing(int level) { return kGridSpacing * static_cast<double>(1 << level); }

// The levels a terrain is drawn with: the hills' kHillsLevels, or for a land as many as reach
// from its centre past its far corner, the hills' blend beyond it and 2 km more (so a walker on its
// edge still sees across it), at most kClipmapLevels (30.7 km).
inline int levelsFor(const Terrain& terrain) {
  const Land* land = terrain.land();
  if (!land) return kHillsLevels;
  const glm::dvec2 half = (land->maxCorner() - land->minCorner()) * 0.5;
  const double need = glm::length(half) + land->edgeMargin() + 2000.0;
  int levels = kHillsLevels;
  while (levels < kClipmapLevels && levelSpacing(levels - 1) * (kClipmapQuads / 2) < need) ++levels;
  return levels;
}

// The window's minimum corner (in the level's grid indices) for a camera at `eye` metres: the even
// index nearest to the camera, minus half the window.
inline std::int64_t windowOrigin(double eye, int level) {
  const double c = eye / levelSpacing(level);
  return 2 * static_cast<std::int64_t>(std::llround(c * 0.5)) - kClipmapQuads / 2;
}

// The morph factor at Chebyshev distance d (metres) from the camera in a level of `spacing` metres.
inline float morphFactor(float d, float spacing) {
  const float t = (d / spacing - kMorphStart) / (kMorphEnd - kMorphStart);
  return t <= 0.0f ? 0.0f : t >= 1.0f ? 1.0f : t;
}

// A rectangle of grid samples [x0, x1) x [z0, z1) of one level, in that level's grid indices.
struct SampleRect {
  int level = 0;
  std::int64_t x0 = 0, z0 = 0, x1 = 0, z1 = 0;
  std::int64_t count() const { return (x1 - x0) * (z1 - z0); }
};

// The toroidal texel that holds grid index g of a level.
inline int toroidal(std::int64_t g) { return static_cast<int>(g & (kClipmapTexels - 1)); }

// Where the levels' windows are, and which samples each step of the walker makes new.
class Clipmap {
 public:
  // Moves the windows to a camera at world (x, z) and appends the rectangles of samples that are
  // new (the whole window plus margins after a jump, otherwise the strips the window moved over).
  void update(double x, double z, std::vector<SampleRect>& dirty);
  bool valid() const { return valid_; }
  // How many levels are kept and drawn (1..kClipmapLevels; kHillsLevels unless told): a change
  // refills every level at the next update().
  void setLevels(int levels);
  int levels() const { return levels_; }
  // How far from the walker the outermost level reaches (half its side).
  double horizon() const;
  // The window's minimum corner of a level, in its grid indices (always even).
  glm::i64vec2 origin(int level) const { return origin_[static_cast<std::size_t>(level)]; }
  // Level >= 1: where the inner level's window lies in this level's window, in quads (N/4 - 1 ..
  // N/4 + 1 on each axis), and as one of the 9 ring shapes: (x - (N/4 - 1)) + 3 * (z - (N/4 - 1)).
  glm::ivec2 holeOffset(int level) const;
  int holeVariant(int level) const;
  // The samples a level's texture holds: the window plus margins.
  SampleRect held(int level) const;

 private:
  bool valid_ = false;
  int levels_ = kHillsLevels;
  std::array<glm::i64vec2, kClipmapLevels> origin_{};
};

// The ring's quads for one hole shape (or the whole window for variant < 0): quad (i, j) for
// 0 <= i, j < N, left out where (i - hx, j - hz) lies in [0, N/2)^2.
std::vector<glm::ivec2> ringQuads(int variant);

// The height of the drawn terrain at world (x, z) as a level draws it without morphing: that level's
// grid triangles (level 0 is Terrain::heightAt).
float levelHeight(const Terrain& terrain, int level, double x, double z);
// ... and with the morph of a camera at (eyeX, eyeZ): what the vertex shader puts there, for a
// point on the level's grid (i, j in its indices).
float morphedVertexHeight(const Terrain& terrain, int level, std::int64_t i, std::int64_t j, double eyeX, double eyeZ,
                          glm::dvec2* morphedXZ = nullptr);

}  // namespace scene
