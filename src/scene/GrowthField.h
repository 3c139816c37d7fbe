// Where the grass grows, as one field that the blades, the ground and grassAt() all read: a grass
// map (density, and the shares of tall seed grass and of flowers) laid on the world, painting into
// it, and clearings (circles, turned rectangles and paths, each kept clear to a small margin; paths
// drawn as trodden earth). The GPU takes it as a window of texels round the camera rasterised here
// when it changes or the window moves (render/GrowthTexture), never per blade on the CPU. The land's
// height and slope rules (shaders/land.glsl) multiply in on top. No GL in here.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace scene {

// A grass map: per sample density 0..1 and, where given (RGBA maps), the shares of tall grass and
// of flowers 0..1 (negative: the meadow's own). Row 0 the north, column 0 the west, as a heightmap.
struct GrassMapData {
  int width = 0, height = 0;
  std::vector<float> density, tall, flowers;  // tall and flowers empty for a greyscale map
};

struct ClearingShape {
  enum class Kind { Circle, Rect, Path };
  Kind kind = Kind::Circle;
  glm::dvec2 centre{0.0};       // circle, rect
  double radius = 1.0;          // circle
  double width = 1.0, depth = 1.0, angle = 0.0;  // rect: sides along x and z, turned by angle degrees (x towards -z)
  std::vector<glm::dvec2> points;  // path
  double pathWidth = 1.0;          // path
  double margin = 0.15;            // metres beyond the outline over which the grass comes back
};

// What the field says at a point.
struct Growth {
  float density = 1.0f;  // 0 bare .. 1 the meadow's full density (map x paint x clearings)
  float tall = -1.0f;    // the map's share of tall seed grass, or -1: the meadow's own
  float flowers = -1.0f;
  float earth = 0.0f;    // 0..1: a path's trodden earth
};

// A world rectangle [lo, hi) that changed, for the texture to rasterise again.
struct WorldRect {
  glm::dvec2 lo{0.0}, hi{0.0};
};

class GrowthField {
 public:
  // The grass map over the world rectangle of `size` metres wide (its height in proportion)
  // centred on `centre`; nullptr: none (the meadow grows everywhere, as far as clearings allow).
  void setMap(std::shared_ptr<GrassMapData> map, double size, glm::dvec2 centre);
  bool hasMap() const { return map_ != nullptr; }
  const GrassMapData* map() const { return map_.get(); }
  glm::dvec2 mapMin() const { return lo_; }
  glm::dvec2 mapMax() const { return hi_; }
  double mapSpacing() const { return spacing_; }

  // Clearings: an id (never 0) to take it away by; false for an id it does not hold.
  std::uint32_t add(const ClearingShape& shape);
  bool remove(std::uint32_t id);
  // Replaces clearing `id`'s shape (a moved mesh's footprint); false for an unknown id.
  bool move(std::uint32_t id, const ClearingShape& shape);
  std::size_t clearings() const { return shapes_.size(); }

  // A soft brush of `radius` metres into the map towards `density` (0 bare .. 1 full): full
  // strength within half the radius, fading to none at it. Without a map, one is made first: over
  // `extentSize` metres round `extentCentre` (the land's, or a field round the stroke), at
  // `spacing` metres a sample.
  void paint(double x, double z, double radius, float density, double extentSize, glm::dvec2 extentCentre, double spacing);

  Growth at(double x, double z) const;
  // The map's density only (1 outside it), for the far ground.
  float mapDensity(double x, double z) const;

  // What changed since the last call (the texture rasterises these again); `all` when everything did.
  std::vector<WorldRect> takeChanges(bool* all);
  std::uint64_t generation() const { return generation_; }
  // Changes with the map's contents only (set, painted): not with clearings.
  std::uint64_t mapGeneration() const { return mapGeneration_; }
  // The map's samples painted since the last call: columns [x0, x1) and rows [y0, y1), or the
  // whole map (full) after a new one.
  struct SampleSpan {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool full = false;
  };
  SampleSpan takeMapChanges();
  // Changes when the map's tall and flower shares do (a new map): the blades' kinds follow them.
  std::uint64_t sharesGeneration() const { return sharesGeneration_; }

  // The outline's bounds of a shape, margin included.
  static WorldRect bounds(const ClearingShape& s);
  // 0 inside the shape (and its margin's inner part), 1 outside its margin; the earth of a path.
  static float clearingCover(const ClearingShape& s, double x, double z, float* earth);

 private:
  double sampleOf(const std::vector<float>& v, double x, double z) const;  // bilinear; -1e9 outside
  void changed(const WorldRect& r);

  std::shared_ptr<GrassMapData> map_;
  glm::dvec2 lo_{0.0}, hi_{0.0};
  double spacing_ = 1.0;
  std::map<std::uint32_t, ClearingShape> shapes_;
  std::uint32_t nextId_ = 1;
  std::vector<WorldRect> changes_;
  bool all_ = true;
  std::uint64_t generation_ = 1, mapGeneration_ = 1, sharesGeneration_ = 1;
  SampleSpan mapChanges_{0, 0, 0, 0, true};
};

}  // namespace scene
