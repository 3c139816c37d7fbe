// The endless terrain on the GPU (scene/Clipmap.h has the scheme): one (N + 1)^2 grid of vertices
// shared by every level, index ranges for level 0's whole window and for the 9 ring shapes of the
// others, and the levels' heights in one toroidal RGBA32F 2D array texture (a layer per level, each
// texel the four corner heights of a cell, so a blade root needs one fetch). update() computes only
// the samples a move made new and uploads only the texels they touch.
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
  // Binds the heights to `unit` and sets uHeights and uLevels for a render origin.
  void bind(const gfx::Program& p, int unit, const scene::Clipmap& clipmap, const glm::dvec3& origin) const;
  // Draws every level whose box meets `frustum` with `p` (a clipmap.vert program, bound by bind());
  // returns the levels drawn.
  int draw(const gfx::Program& p, const scene::Clipmap& clipmap, const glm::dvec3& origin, const scene::Frustum& frustum,
           DrawCounters& counters) const;
  // A level's box relative to the render origin.
  static scene::Aabb levelBox(const scene::Clipmap& clipmap, int level, const glm::dvec3& origin);
  std::uint64_t samplesComputed() const { return samplesComputed_; }

 private:
  std::unique_ptr<gfx::Mesh> grid_;
  std::size_t first_[10] = {}, count_[10] = {};  // [0]: level 0 whole; [1 + v]: ring shape v
  gfx::Texture heights_{gfx::NoCreate};
  std::vector<float> samples_;    // per level, T x T toroidal
  std::vector<float> staging_;    // RGBA texels of one upload
  std::uint64_t samplesComputed_ = 0;
};

}  // namespace render
