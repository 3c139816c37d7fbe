// The endless terrain on the GPU (scene/Clipmap.h has the scheme): one (N + 1)^2 grid of vertices
// shared by every level, index ranges for level 0's whole window and for the 9 ring shapes of the
// others, each cut into 4 x 4 blocks that are culled on their own (a level surrounds the camera, so
// most of it is behind or beside the view), and the levels' heights in one toroidal RGBA32F 2D
// array texture (a layer per level, each texel the four corner heights of a cell, so a blade root
// needs one fetch), and a second one whose texels hold each grid point's height and slope, so a
// terrain vertex needs one fetch too (two more where it morphs). update() computes only the samples
// a move made new and uploads only the texels they touch.
#pragma once

#include "gfx/Mesh.h"
#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "render/FrameContext.h"
#include "scene/Clipmap.h"
#include "scene/Culling.h"
#include "scene/Terrain.h"

#include <memory>
#include <string>
#include <vector>

namespace render {

class ClipmapTerrain {
 public:
  void create();
  void release();
  // Forgets every sample (the terrain changed or the context was restored): the next update()
  // must be given the whole windows.
  void invalidate() { samples_.assign(samples_.size(), 0.0f); }
  // Refills the `dirty` samples from the terrain and uploads the cells they touch.
  void update(const scene::Terrain& terrain, const scene::Clipmap& clipmap, const std::vector<scene::SampleRect>& dirty);

  // The defines of a program that includes clipmap.glsl.
  static std::vector<std::string> defines();
  // Binds the corner heights to `unit` and the vertex heights and slopes to `unit` + 1, and sets
  // uHeights, uVertices and uLevels for a render origin.
  void bind(const gfx::Program& p, int unit, const scene::Clipmap& clipmap, const glm::dvec3& origin) const;
  // Which blocks a draw takes by their distance along the ground from `eye` (render space): with
  // `beyond`, those whose nearest point is at least `from` metres away; without, the others. Two
  // draws with the same eye and distance, one each way, draw every block once.
  struct Band {
    glm::vec2 eye{0.0f};
    float from = 0.0f;
    bool beyond = true;
    bool takes(const scene::Aabb& box) const;
  };
  // Draws the blocks of levels [firstLevel, lastLevel] whose box meets `frustum` (and that `band`
  // takes, if given) with `p` (a clipmap.vert program, bound by bind()); returns the blocks drawn.
  int draw(const gfx::Program& p, const scene::Clipmap& clipmap, const glm::dvec3& origin, const scene::Frustum& frustum,
           DrawCounters& counters, int firstLevel = 0, int lastLevel = scene::kClipmapLevels - 1,
           const Band* band = nullptr) const;
  // A level's box relative to the render origin, or one of its 4 x 4 blocks, between the heights
  // lo and hi.
  static scene::Aabb levelBox(const scene::Clipmap& clipmap, int level, const glm::dvec3& origin, float lo, float hi,
                              int block = -1);
  static constexpr int kBlocks = 4;  // per side
  std::uint64_t samplesComputed() const { return samplesComputed_; }

 private:
  // Fills the texels [x0, x1) x [z0, z1) of a level of `texture` with `fill(x, z, rgba)` and uploads them.
  template <typename Fill>
  void upload(const gfx::Texture& texture, int level, std::int64_t x0, std::int64_t z0, std::int64_t x1, std::int64_t z1,
              Fill fill);

  std::unique_ptr<gfx::Mesh> grid_;
  // [shape][block]: shape 0 is level 0's whole window, 1 + v ring shape v; blocks row by row.
  std::size_t first_[10][kBlocks * kBlocks] = {}, count_[10][kBlocks * kBlocks] = {};
  gfx::Texture heights_{gfx::NoCreate};   // per cell: corner heights h00, h10, h01, h11
  gfx::Texture vertices_{gfx::NoCreate};  // per grid point: height, dh/dx, dh/dz (central differences)
  std::vector<float> samples_;    // per level, T x T toroidal
  std::vector<float> staging_;    // RGBA texels of one upload
  std::uint64_t samplesComputed_ = 0;
  float minHeight_ = -scene::kMaxTerrainHeight, maxHeight_ = scene::kMaxTerrainHeight;  // the terrain's, at update()
};

}  // namespace render
