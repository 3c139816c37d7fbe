// Where the grass grows, on the GPU (scene/GrowthField.h): a window of 1024 x 1024 texels of 0.25 m
// round the camera (256 m: the blades reach 95 m), toroidal like the clipmap's levels, RGBA8 with
// the density, the shares of tall grass and of flowers (0: the meadow's own, else 1 + 254 x share)
// and a path's trodden earth; rasterised from the field only where the window moved onto new
// ground or the field changed, so a clearing added costs its own rectangle of texels. And the grass
// map's density as a texture of its own (R8), for the far ground past the window. With no map and
// no clearing the shaders skip both (uGrowthOn 0) and the meadow draws as it always has.
#pragma once

#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "scene/GrowthField.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace render {

class GrowthTexture {
 public:
  static constexpr int kTexels = 1024;
  static constexpr double kTexel = 0.25;  // metres
  static constexpr double kSide = kTexels * kTexel;

  void create();
  void release();
  // Moves the window to the camera at world (x, z) and rasterises what is new or what changed.
  void update(scene::GrowthField& field, double eyeX, double eyeZ);
  // Binds the window to `unit` and the map to `unit` + 1 and sets uGrowth, uGrowthArea, uGrowthOn,
  // uGrassMap, uGrassMapArea for a render origin.
  void bind(const gfx::Program& p, int unit, const glm::dvec3& origin) const;
  bool active() const { return active_; }
  std::uint64_t texelsRasterised() const { return rasterised_; }
  // Bytes on the GPU (the window, and the map's texture).
  std::size_t gpuBytes() const;

 private:
  void rasterise(const scene::GrowthField& field, std::int64_t x0, std::int64_t z0, std::int64_t x1, std::int64_t z1);
  void uploadMap(scene::GrowthField& field);

  gfx::Texture window_{gfx::NoCreate};
  gfx::Texture map_{gfx::NoCreate};
  int mapWidth_ = 0, mapHeight_ = 0;
  glm::dvec2 mapLo_{0.0}, mapHi_{0.0};
  std::uint64_t mapGeneration_ = 0;
  bool valid_ = false, active_ = false;
  std::int64_t gx0_ = 0, gz0_ = 0;  // the window's first texel, as a world texel index
  std::vector<std::uint8_t> staging_;
  std::uint64_t rasterised_ = 0;
};

}  // namespace render
