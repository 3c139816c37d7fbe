// The per-blade cache: what belongs to a whole blade (where it stands, its clump's pull, rotation,
// kind, height, lean and colours) computed once per blade when its tile comes into reach, not once
// per vertex in every pass. The records, 64 bytes a blade, live in four RGBA32UI textures of
// kWidth x kHeight texels (kBudgetBytes in all: the pool never grows; scene/BladePool.h keeps its
// books). A build draws one point per blade through grass.vert's BLADE_CACHE_BUILD program into the
// four textures at once (a texel each, so any run of records can be written and nothing is copied).
// The passes then draw a cached tile with the BLADE_CACHE programs, whose vertex shader reads the
// blade's record (texelFetch) and does only what differs per vertex and per frame: the height on the
// drawn terrain (its clipmap morph follows the camera), the thinning, the curve, wind, trampling and
// widening.
//
// Before the passes, update() gives every tile within the grass's reach a run that holds the blades
// any pass may draw of it this frame (nearest tiles first). Nothing changes in the picture when it
// cannot: a tile the pool has no room for, or whose build is beyond this frame's budget
// (kBuildRecordsPerFrame, so that a new seed or a jump spreads its builds over a few frames), is
// drawn through the placement programs, which compute the same blades per vertex.
#pragma once

#include "gfx/Framebuffer.h"
#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "gfx/VertexArray.h"
#include "render/FrameContext.h"
#include "scene/BladePool.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace render {

class BladeCache {
 public:
  static constexpr int kWidth = 1024, kHeight = 1024;
  static constexpr std::uint32_t kRecords = static_cast<std::uint32_t>(kWidth) * kHeight;
  static constexpr std::uint32_t kRecordBytes = 64;  // 4 x RGBA32UI a blade
  static constexpr std::uint64_t kBudgetBytes = std::uint64_t(kRecords) * kRecordBytes;  // 64 MiB
  static constexpr std::uint32_t kBuildRecordsPerFrame = 1u << 18;
  static constexpr int kFirstUnit = 8;  // the four textures' units (GrassRenderer uses 0 to 7)

  // The cached tiles of a pass: each tile as planned and its run's first record, side by side (the
  // draw table takes them so).
  struct Draws {
    std::vector<scene::TileDraw> tiles;
    std::vector<std::uint32_t> firstRecords;
    bool empty() const { return tiles.empty(); }
  };
  struct FrameStats {
    std::uint64_t builds = 0, built = 0;  // runs and records built this frame
    std::uint64_t cachedDraws = 0, directDraws = 0;
    std::uint64_t tilesWanted = 0, tilesHeld = 0;  // tiles within reach, and those with a run this frame
  };

  void create();
  void release();
  // The programs a frame with these settings draws with.
  void listPrograms(const scene::Settings& s, gfx::ProgramList& out) const;
  // Before the passes: forgets every run when what the blades look like has changed (the seed,
  // clumping, flowers, colour variation), then builds the runs this frame needs. `setup` sets the
  // grass uniforms of the build program and binds the meadow's maps and the clipmap.
  void update(const FrameContext& ctx, const std::function<void(const gfx::Program&)>& setup);
  // Splits a pass's planned tiles into `cached` draws and `direct` ones (no GL).
  void split(const FrameContext& ctx, const std::vector<scene::TileDraw>& tiles, Draws& cached,
             std::vector<scene::TileDraw>& direct);
  // Binds the four textures for a BLADE_CACHE program.
  void bind(const gfx::Program& p) const;

  bool active(const scene::Settings& s) const { return s.bladeCache && !s.reference && !failed_; }
  const scene::BladePoolStats& poolStats() const { return pool_.stats(); }
  const FrameStats& frameStats() const { return frame_; }
  std::uint64_t bytesUsed() const { return pool_.stats().used * kRecordBytes; }
  // Why the cache is off (empty while it works): its textures could not be made.
  const std::string& error() const { return error_; }

 private:
  bool ensureTargets();

  gfx::Program build_{gfx::NoCreate};
  gfx::Texture records_[4] = {gfx::Texture(gfx::NoCreate), gfx::Texture(gfx::NoCreate), gfx::Texture(gfx::NoCreate),
                              gfx::Texture(gfx::NoCreate)};
  gfx::Framebuffer target_{gfx::NoCreate};
  gfx::VertexArray empty_{gfx::NoCreate};  // the build's vertex array: no attributes, gl_VertexID only
  scene::BladePool pool_{kRecords};
  std::uint64_t frameIndex_ = 0;
  std::uint64_t lookKey_ = 0;
  bool created_ = false, failed_ = false;
  std::string error_;
  FrameStats frame_;
};

}  // namespace render
