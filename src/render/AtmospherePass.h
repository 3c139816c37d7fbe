// The atmosphere pass: the sky's look-up tables after Hillaire 2020, each a small full-screen draw
// into its own texture, kept up to date with the frame's sun, moon, air (skyColor tints it) and
// exposure (scene/Sky.h):
//   transmittance (256 x 64)   the air's transmittance to space from any height, any direction;
//   multiple scattering (32 x 32)  light after two or more bounces, per height and sun angle;
//   sky-view (192 x 108)       the sky's radiance from the ground in every direction, exposed;
//   ambient (1 x 1)            the sky's light on a level surface, from the sky-view LUT.
// Each is redrawn only when what it depends on changed: the first two when the air does, the last
// two when the sun, the moon or the exposure move (every frame while the day passes; a few ms on a
// software rasteriser). The pass also owns the weather's noise (scene/WeatherNoise.h). Afterwards
// the sky-view LUT, the ambient texel and the weather map stay bound at their units for the frame:
// sky.glsl, wind.glsl and the far meadow read them.
//
// Without float colour targets (EXT_color_buffer_float) the LUTs are RGBA8 with values encoded
// (atmosphere.glsl: sqrt(x / (1 + x))): coarser, never black or clipped.
#pragma once

#include "gfx/Framebuffer.h"
#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "gfx/VertexArray.h"
#include "render/FrameContext.h"

#include <string>

namespace render {

class AtmospherePass {
 public:
  static constexpr int kWeatherUnit = 12, kSkyViewUnit = 13, kAmbientUnit = 14, kCloudUnit = 15;
  static constexpr int kWeatherSize = 256;
  static constexpr int kCloudMapScale = 4;  // the cloud map's texels to one of the weather noise's, across

  bool create(bool floatTargets, std::string& error);
  void release();
  void listPrograms(const scene::Settings& s, gfx::ProgramList& out) const;
  // Brings the LUTs up to date for this frame and binds what the frame's shaders read.
  void render(FrameContext& ctx);
  // The uniforms of sky.glsl (the sky's pixels, the indirect light, the haze, the clouds).
  void setSkyUniforms(const gfx::Program& p, const FrameContext& ctx) const;
  // Whether the stars can show in a sky under this light (sky.glsl's stars(): at dusk and night).
  static bool starsShow(const scene::Settings& s, const scene::SkyLight& sky);
  // The gusts' uniforms of wind.glsl (the weather map and where it stands).
  static void setGustUniforms(const gfx::Program& p, const scene::Settings& s, float time, const glm::dvec3& origin);
  // How many times each LUT was drawn (stats, tests).
  struct Counts {
    std::uint64_t air = 0, sky = 0;
  };
  const Counts& counts() const { return counts_; }
  // The clear sky's light on a level surface as the GPU worked it out (sky.glsl's skyAmbient()
  // before the overcast; exposed, E / pi), for a caller's renderer to light its things alike
  // (grass::Meadow::lighting). Asking starts a 1-pixel read-back after each change of the sky (at
  // most twice a second of the clock); false until the first has been read.
  bool readAmbient(glm::vec3* out) const {
    ambientWanted_ = true;
    if (haveAmbient_ && out) *out = ambientRead_;
    return haveAmbient_;
  }

 private:
  void setAirUniforms(const gfx::Program& p, const scene::Atmosphere& a) const;
  void draw(const gfx::Program& p, const gfx::Framebuffer& target, int width, int height) const;

  bool float_ = true;
  gfx::Program transmittance_{gfx::NoCreate}, multiScatter_{gfx::NoCreate}, skyView_{gfx::NoCreate},
      ambient_{gfx::NoCreate};
  gfx::Texture transmittanceLut_{gfx::NoCreate}, multiScatterLut_{gfx::NoCreate}, skyViewLut_{gfx::NoCreate},
      ambientLut_{gfx::NoCreate}, weather_{gfx::NoCreate}, clouds_{gfx::NoCreate};
  gfx::Framebuffer transmittanceTarget_{gfx::NoCreate}, multiScatterTarget_{gfx::NoCreate},
      skyViewTarget_{gfx::NoCreate}, ambientTarget_{gfx::NoCreate};
  gfx::VertexArray empty_{gfx::NoCreate};
  // What the LUTs were last drawn for.
  glm::vec3 airKey_{-1.0f};
  glm::vec4 skyKey_[3];
  bool haveSky_ = false;
  Counts counts_;
  // readAmbient()'s: asked for, the value read, when (the clock), and whether the sky changed since.
  mutable bool ambientWanted_ = false;
  bool haveAmbient_ = false, ambientStale_ = true;
  glm::vec3 ambientRead_{0.0f};
  float ambientReadAt_ = 0.0f;
};

}  // namespace render
