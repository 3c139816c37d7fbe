// How the meadow varies, as two small textures that tile the world (generated once from the seed's
// hashes, the same on both targets and in both grass modes; the shaders read them at a blade's root):
//
//  - the clump map: blades grow in clumps, the Voronoi cells of points jittered on a 1 m grid
//    (cells 0.5 to 1.5 m across). Each texel (0.25 m) holds the offset from its centre to its
//    clump's centre and two bytes of the clump's hash, from which a clump takes a shared facing,
//    lean, height and hue. Blades lean out from their clump's centre, as real tufts do.
//  - the patch map: two octaves of smooth value noise (about 10 m and 30 m across), read with
//    bilinear filtering: drier and yellower patches, lusher and taller ones, and where the
//    wildflowers and the tall grass grow.
//
// The maps repeat every kClumpMapMetres and kPatchMapMetres; the two periods are unrelated (128 and
// 384 m), so no repeat of the pair shows. No GL in here.
#pragma once

#include <cstdint>
#include <vector>

namespace scene {

inline constexpr int kClumpMapTexels = 512;     // per side, RGBA8
inline constexpr float kClumpMapMetres = 128.0f;
inline constexpr float kClumpCellMetres = 1.0f;  // the jittered grid the clump centres sit on
inline constexpr float kClumpOffsetRange = 2.0f; // metres an offset byte spans (-range/2 .. range/2)
inline constexpr int kPatchMapTexels = 128;      // per side, RG8 (stored as RGBA8)
inline constexpr float kPatchMapMetres = 384.0f;

struct MeadowMaps {
  // kClumpMapTexels^2 texels, RGBA8: offset x, offset z (to the clump's centre, 128 = 0), hash, hash.
  std::vector<std::uint8_t> clumps;
  // kPatchMapTexels^2 texels, RGBA8: dryness (about 10 m across), lushness (about 30 m), 0, 255.
  std::vector<std::uint8_t> patches;
};

MeadowMaps makeMeadowMaps(std::uint32_t seed);

// The clump centre nearest to world point (x, z) on the tiling grid (the map's definition, in metres
// within one period), for tests.
void nearestClump(float x, float z, std::uint32_t seed, float& cx, float& cz, std::uint32_t& hash);

}  // namespace scene
