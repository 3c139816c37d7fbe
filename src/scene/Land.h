// A heightmap laid on the world: where it lies (the metres its width spans and the world point of
// its centre), how it is read between its samples (Catmull-Rom, so a 30 m map has no creases along
// its pixel rows and a ramp stays a ramp), the fine procedural detail that rides on it below its
// sample spacing (terrainDetail), and what lies past its edge (the edge's height carried on, or the
// procedural hills blended in over a margin). The image lies as a map does: its top to the north
// (+Z) and its right to the east (-X) of the sky's compass (scene/Sky.h). No GL in here.
#pragma once

#include "scene/Heightmap.h"

#include <grass/Settings.h>

#include <glm/glm.hpp>

#include <memory>

namespace scene {

using LandEdge = grass::HeightmapEdge;

struct LandPlacement {
  double size = 1000.0;             // metres the map's width spans (its height: in proportion)
  glm::dvec2 center{0.0, 0.0};      // world (x, z) of the map's centre
  LandEdge edge = LandEdge::Hills;
  float detail = 0.5f;              // 0..1: the fine procedural detail below the map's spacing
};

class Land {
 public:
  Land(std::shared_ptr<const HeightGridData> grid, const LandPlacement& placement);

  // The map's height at world (x, z) with its detail, without the hills past its edge: the edge's
  // height carries on outside it.
  double mapHeight(double x, double z) const;
  // How far (metres) world (x, z) lies outside the map's rectangle (0 inside).
  double outside(double x, double z) const;
  // The weight of the procedural hills at (x, z): 0 inside the map and at its edge, rising to 1
  // over edgeMargin() outside it (always 0 with LandEdge::Flat).
  double hillsWeight(double x, double z) const;
  double edgeMargin() const { return margin_; }

  // Metres between the map's samples.
  double spacing() const { return spacing_; }
  // The world rectangle the map covers (its east and south edges at the minimum).
  glm::dvec2 minCorner() const { return lo_; }
  glm::dvec2 maxCorner() const { return hi_; }
  // The heights the map with its detail can reach (without the hills).
  float minHeight() const { return minHeight_; }
  float maxHeight() const { return maxHeight_; }
  const HeightGridData& grid() const { return *grid_; }
  const LandPlacement& placement() const { return placement_; }
  // The amplitude bound of the detail (metres either way).
  float detailAmplitude() const { return detailAmp_; }

 private:
  double sample(double u, double v) const;  // Catmull-Rom at fractional column u, row v (clamped)
  double detailAt(double x, double z) const;

  std::shared_ptr<const HeightGridData> grid_;
  LandPlacement placement_;
  double spacing_ = 1.0, margin_ = 200.0;
  glm::dvec2 lo_{0.0}, hi_{0.0};
  float minHeight_ = 0.0f, maxHeight_ = 0.0f;
  float detailAmp_ = 0.0f;
  double detailWavelength_ = 4.0, detailFirst_ = 0.0;  // the first octave's wavelength and amplitude
  int detailOctaves_ = 0;
};

}  // namespace scene
