// grass/Meadow.h: the meadow as a library. A Meadow draws the whole scene (the endless hills, the
// grass, the sky, the sun's shadows, anti-aliasing) into a framebuffer of the caller's, from the
// caller's camera, on the caller's OpenGL ES 3.0 (or WebGL2) context. The caller owns the window,
// the context and the loop: the library never creates a window, polls input or swaps buffers.
//
//   grass::Meadow meadow;                        // cheap; no GL yet
//   std::string error;
//   if (!meadow.create(&error)) fail(error);     // with the caller's context current
//   meadow.settings().timeOfDay = 18.0f;         // or meadow.set("timeOfDay=18&bladeCount=300000")
//   every frame: meadow.render(view, {0, width, height}, seconds);
//   meadow.destroy();                            // with the context still current
//
// Every call that touches GL must be made with the context current, on the thread that owns it.
// docs/EMBEDDING.md has a complete program, every setting and what each call writes.
#pragma once

#include <grass/Settings.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace grass {

inline constexpr int kVersionMajor = 0, kVersionMinor = 2, kVersionPatch = 0;

// The caller's camera. Matrices are column-major (OpenGL's order: element [column * 4 + row]),
// y up, in metres. The view is world -> eye and rigid (a rotation and a translation); it is in
// double because the world is 2,000 km wide and a float eye position 500 km out is off by
// centimetres. The projection is eye -> clip, a perspective projection with GL's clip depth
// (-w..w), as glm::perspective or glFrustum make it; its field of view and near and far planes are
// read from it (the meadow's own camera uses 60 degrees, 0.05 m and 6,000 m: the horizon's hills
// lie 3.8 km out).
struct View {
  double view[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  float projection[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

// Where the picture goes: a framebuffer of the caller's (0: the default one) and its size in
// pixels. The meadow writes every pixel of its colour. With `depth`, it also writes its depth into
// the framebuffer's depth attachment (the window depth of the view's projection, 1 on the sky), so
// that what the caller draws after render() with the same view is depth-tested against the hills,
// the blades and the water: hidden behind a hill, its foot hidden in the grass. Without, the
// framebuffer needs no depth and its depth is left as it was.
struct Target {
  unsigned framebuffer = 0;
  int width = 1, height = 1;
  bool depth = false;
};

// Something that bends the grass where it goes: a walker's feet, a character, a wheel. Give the
// same id every frame for the same thing: the stretch it moved since the last frame is trampled
// too, so a fast mover leaves no gaps (a jump of over 3 m tramples only where it lands). Only
// tramplers within 10 m of the camera leave a trail (the trail covers 20 m around the camera).
struct Trampler {
  std::uint32_t id = 0;
  double x = 0.0, z = 0.0;  // world metres on the ground
  float radius = 0.6f;      // metres around it that are pushed over
};

// An opaque mesh of the caller's: triangles in its own object space, drawn into the scene with the
// meadow's lighting (the sun, the sky's ambient light, ambient occlusion), casting shadows onto the
// ground and the grass and receiving theirs. Positions and normals are 3 floats a vertex.
struct MeshDesc {
  const float* positions = nullptr;
  const float* normals = nullptr;
  int vertexCount = 0;
  const std::uint32_t* indices = nullptr;  // triangles; nullptr: every three vertices are one
  int indexCount = 0;
  Float3 albedo{0.6f, 0.6f, 0.6f};  // sRGB 0..1
  float roughness = 0.6f;           // 0 (mirror) .. 1 (chalk)
  // The grass under its footprint (the outline of its lowest half metre on the ground, turned and
  // moved with it, plus a margin of 0.15 m) is cleared; false leaves it growing.
  bool clearsGrass = true;
  // false: the meadow does not draw it, but it still casts its shadow on the ground and the grass
  // and clears its footprint: for an object the caller's own renderer draws (the three.js layer's
  // objects, drawn by three after the meadow).
  bool drawn = true;
};

// A shape on the ground inside which no grass grows (docs/EMBEDDING.md, "Where the grass grows"),
// in world metres: a circle round (x, z); a rectangle of width (along x) by depth (along z) round
// (x, z), turned by angle degrees (x towards -z); or a path through points with a width, drawn as
// trodden earth. The grass comes back over `margin` metres beyond the outline.
struct Clearing {
  enum class Shape { Circle, Rect, Path };
  Shape shape = Shape::Circle;
  double x = 0.0, z = 0.0;
  float radius = 1.0f;
  float width = 1.0f, depth = 1.0f, angle = 0.0f;
  std::vector<double> points;  // path: x0, z0, x1, z1, ...
  float pathWidth = 1.0f;
  float margin = 0.15f;
};
using ClearingId = std::uint32_t;  // 0 is never a clearing

// What the grass is at a point (Meadow::grassAt).
struct GrassSample {
  float density = 0.0f;   // 0 (bare, a clearing, water) .. 1 the meadow's full density, after every map, rule and clearing
  float height = 0.0f;    // metres: the blades' mean height there
  float trampled = 0.0f;  // 0..1: how far the blades there are pushed over now
};
using MeshId = std::uint32_t;  // 0 is never a mesh

// The world point drawn at a pixel of the last frame (Meadow::pick).
struct Pick {
  bool hit = false;            // false on the sky, outside the target, or before the first frame
  double x = 0.0, y = 0.0, z = 0.0;  // world metres
  double distance = 0.0;       // metres from the eye
};

// The meadow's light as it is now, for a renderer of the caller's to light its own things alike
// (the three.js layer does): linear colours, exposed as the meadow exposes its own (multiplied by
// its exposure), to be tone mapped as it is (ACES, then a 2.2 gamma).
struct Lighting {
  float direction[3] = {0, 1, 0};  // world, towards the light: the sun, or the moon at night
  float color[3] = {1, 1, 1};      // the light's radiance at the ground (a surface facing it gets color x albedo / pi)
  float sky[3] = {0, 0, 0};        // the sky's light from above on a level surface, over pi (the atmosphere's, read back from the GPU after the frames that follow a first call; until then estimated)
  float ground[3] = {0, 0, 0};     // the lit meadow's from below, over pi
  float exposure = 1.0f;
  float ambientOcclusion = 1.0f;   // settings().ambientOcclusion: the indirect light's strength
  bool moon = false;               // the moon lights the meadow (night)
  // The height fog's (the fog and rain settings) near the last frame's camera: its extinction per
  // metre along a level line half way down to the ground (0: no fog) and the light it scatters towards the eye (exposed,
  // linear): fogColor from all round, plus fogGlow times the Henyey-Greenstein phase function
  // (g = 0.55) of the angle between the view and `direction`, the light's forward glow. A thing d
  // metres away keeps exp(-fogExtinction d) of its own colour and takes the rest of that light.
  // The clear air's own haze (under 2 % at 100 m) is not in it.
  float fogExtinction = 0.0f;
  float fogColor[3] = {0, 0, 0};
  float fogGlow[3] = {0, 0, 0};
};

// What the last frame drew, for a readout.
struct Stats {
  std::uint64_t instances = 0, vertices = 0, drawCalls = 0;  // every pass
  std::uint64_t bladesDrawn = 0;  // blades in the camera's view
  int sceneWidth = 0, sceneHeight = 0;  // the resolution the scene was drawn at (size x renderScale)
  float renderScale = 1.0f;
  // GPU milliseconds of the passes (shadow, gbuffer, lighting, post), -1 where not measured; only
  // where the context has EXT_disjoint_timer_query(_webgl2).
  bool gpuTimers = false;
  float gpuMs[4] = {-1.0f, -1.0f, -1.0f, -1.0f};
  // The start (docs/EMBEDDING.md, "The start"): frames of the start's picture drawn so far (the sky
  // and the ground while the meadow's programs compile), and whether the full meadow is in (its
  // blades grown in).
  int startFrames = 0;
  bool meadowDrawn = false;  // a frame of the meadow's own was drawn (the blades may still be growing in)
  bool meadowReady = false;
};

// A read-back of a frame, for screenshots and tests: RGBA8, row 0 at the top.
struct Capture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

class Meadow {
 public:
  Meadow();
  ~Meadow();  // releases what is left; call destroy() first while the context is current
  Meadow(const Meadow&) = delete;
  Meadow& operator=(const Meadow&) = delete;

  // Creates the GL objects on the current context (OpenGL ES 3.0 / WebGL2) and starts compiling
  // the shader programs the first frame needs. false, with *error set, where the context lacks
  // what the meadow needs; call it again after destroy() or contextLost() to start over.
  bool create(std::string* error = nullptr);
  // The progressive start (on by default; set it before create()): the first frames draw the sky
  // and the ground with two small programs while the meadow's own compile (in the background where
  // the driver can), then the meadow's frame takes over and the blades grow in over about half a
  // second (at most a few frames); stats().meadowReady turns true once they are in. A frame asked to
  // write depth (Target::depth), the reference renderer and `false` here draw the full meadow from
  // the first frame, as before.
  void setProgressiveStart(bool on);
  // Deletes every GL object (the context must be current). The settings and the camera stay.
  void destroy();
  // The context was lost (WebGL's webglcontextlost): lets go of every GL object (deleting the
  // names of a lost WebGL context does nothing); create() on the restored context builds them again.
  void contextLost();
  bool created() const;

  // The settings (grass/Settings.h). Change them at any time; the next render() applies them.
  Settings& settings();
  const Settings& settings() const;
  // Applies "name=value" pairs separated by '&' or newlines; returns one warning per pair that was
  // rejected or clamped (a rejected value leaves its setting as it was).
  std::vector<std::string> set(const std::string& pairs);

  // True when every shader program the next frame needs is built. Where the driver compiles in
  // the background (KHR_parallel_shader_compile), a caller that keeps its page responsive draws its
  // own loading state until this turns true; render() otherwise waits for the programs. Given the
  // view the first frame will be drawn from, it also makes the terrain and the meadow round that
  // eye ready meanwhile.
  bool ready(const View* view = nullptr);

  // Draws one frame into `target` from `view`. `seconds` is the caller's animation clock: the wind,
  // the clouds, the trampled grass springing back and, with daySpeed > 0, the time of day (which
  // then moves settings().timeOfDay and the sun) follow it; hold it still and they hold still.
  // Count it from the program's start (it is kept in single precision for the shaders).
  void render(const View& view, const Target& target, double seconds);

  // The ground's height (metres) at a world point, as the terrain is drawn: stand things on it.
  float heightAt(double x, double z) const;
  // Where one stands at a world point: the ground, or the water's surface where settings().waterLevel
  // covers it (the walker wades on it rather than under it).
  float surfaceAt(double x, double z) const;

  // The land (docs/EMBEDDING.md, "Your own land"): a heightmap instead of the procedural hills,
  // laid where settings().heightmapSize, heightmapCenter and heightmapEdge say, with
  // settings().terrainDetail on it. Each returns "" when the land is in use (heightAt() answers for
  // it at once, the next frame draws it), or why it could not be used; the land then stays as it
  // was. *warnings receives what was accepted with a caveat (an 8-bit map, a guessed encoding, a
  // map shrunk to fit). Setting settings().heightmap to a file's path does the same natively at the
  // next frame (the error then in landError()).
  //   A PNG's bytes: 16-bit greyscale (settings().heightmapRange gives the metres of black and
  //   white), Terrain-RGB, Terrarium or 8-bit greyscale, read as settings().heightmapFormat says;
  //   `name` becomes settings().heightmap. Changing heightmapFormat or heightmapRange later decodes
  //   the same bytes again.
  std::string setHeightmapPng(const std::uint8_t* bytes, std::size_t size, const std::string& name = "",
                              std::vector<std::string>* warnings = nullptr);
  //   Heights in metres, row-major, width x height, row 0 the north edge, column 0 the west.
  std::string setHeightmap(const float* heights, int width, int height, std::vector<std::string>* warnings = nullptr);
  // Back to the procedural hills.
  void clearHeightmap();
  // How far from the camera the ground is drawn (metres): 3,840 over the procedural hills; on a
  // heightmap's land, far enough to see across it from its edge (7,680, 15,360 or, for a land
  // over some 20 km across, 30,720). A far plane at 1.5 times this holds every corner of it.
  double horizon() const;
  bool hasHeightmap() const;
  // Why the last land asked for could not be used ("" when it was).
  const std::string& landError() const;
  // The land in use as JSON: {heightmap, source, minHeight, maxHeight, and for a map width, height,
  // spacing (metres between samples), its edges (west, east, north, south), bytes kept; warnings, error}.
  std::string landJson() const;
  // In reference mode (settings().reference) the field is finite: [*lo, *hi] in x and in z. false
  // when the meadow is endless.
  bool fieldBounds(double* lo, double* hi) const;

  // Where the grass grows (docs/EMBEDDING.md). A grass map over the world rectangle of
  // settings().grassMapSize metres (0: the heightmap's size) centred on grassMapCenter (or the
  // heightmap's centre): a greyscale PNG is the density (black bare, white the meadow's full
  // density), an RGBA one the density in red, the share of tall seed grass in green and of flowers
  // in blue. Outside it the meadow grows as everywhere. "" on success, else why not (the map stays
  // as it was); *warnings as for heightmaps.
  std::string setGrassMapPng(const std::uint8_t* bytes, std::size_t size, const std::string& name = "",
                             std::vector<std::string>* warnings = nullptr);
  //   From code: width x height densities 0..1 (row 0 the north), with optional shares (nullptr: the meadow's own).
  std::string setGrassMap(const float* density, int width, int height, const float* tall = nullptr, const float* flowers = nullptr,
                          std::vector<std::string>* warnings = nullptr);
  void clearGrassMap();
  // The grass map as a PNG (8-bit greyscale, or RGBA where it has shares): what painting made of it.
  // Empty when there is none.
  std::vector<std::uint8_t> grassMapPng() const;
  // A soft brush into the grass map: full strength within half of `radius` metres of (x, z),
  // fading to none at it, towards `density` (0 bare .. 1 full). Without a grass map one is made
  // over the heightmap's extent (or 512 m round the first stroke, set as grassMapSize and grassMapCenter) at 0.25 m a sample (at most 4097
  // a side). Shows the next frame.
  void paintGrass(double x, double z, float radius, float density);
  // Clearings: shown from the next frame; addClearing returns 0, with *error set, for a shape it
  // cannot use (a radius or width not above 0, a path of no points, a value that is not finite).
  ClearingId addClearing(const Clearing& clearing, std::string* error = nullptr);
  bool removeClearing(ClearingId id);
  // The grass at a world point: after the map, painting, the height and slope rules, a land's rock
  // and every clearing (0 inside one); the blades' mean height there; how trampled it is now.
  GrassSample grassAt(double x, double z) const;
  // What the last frame drew at pixel (x, y) of its target (pixels from the top left, fractions
  // allowed): the ground, a blade, the water or a mesh, as the depth buffer holds it. For clicks and
  // tools, not for every frame: it reads one pixel back from the GPU, which waits for the frame.
  Pick pick(double x, double y);

  // What bends the grass from the next frame on (replaces the last list; an empty list tramples
  // nothing). Trampling is on with settings().trampling.
  void setTramplers(const Trampler* tramplers, std::size_t count);

  // Meshes: added, moved (a column-major object -> world matrix, in double like the view) and
  // removed at any time; they stay while the meadow lives (also over destroy() and create()).
  // addMesh copies the data and returns 0, with *error set, for a description it cannot draw.
  MeshId addMesh(const MeshDesc& mesh, std::string* error = nullptr);
  void setMeshTransform(MeshId id, const double objectToWorld[16]);
  void setMeshVisible(MeshId id, bool visible);
  void removeMesh(MeshId id);

  const Stats& stats() const;
  // How wet the meadow is (0 dry .. 1 soaked): it follows settings().rain on the clock render() is
  // given, wet within half a minute of a downpour, dry a few minutes after it stops (docs/WEATHER.md).
  // The first frame, and a clock set back, start it where the rain then is (dry without rain).
  float wetness() const;
  // The GL renderer's name (GL_RENDERER), once created.
  const std::string& rendererName() const;
  // The largest framebuffer side the context renders (min of its texture, renderbuffer and
  // viewport limits), once created.
  int maxFramebufferSize() const;
  // What went wrong last: a shader program that failed to build, or a failed allocation (too many
  // reference blades). Empty while all is well. The meadow keeps drawing what it can.
  const std::string& error() const;
  // The first shader program that failed to build, if any (a failed start when it is the first
  // frame's).
  const std::string& shaderError() const;

  // Diagnostics for tools and tests. The next render() reads its picture back (after
  // anti-aliasing, before anything the caller draws over it) or, with `coverage`, the G-buffer's
  // albedo at the scene resolution, whose alpha is 1 where geometry was drawn and 0 where the sky
  // shows.
  // A capture is taken from the first frame of the full meadow (stats().meadowReady) unless
  // `anyFrame` takes the next frame drawn, the start's picture too.
  void requestCapture(bool coverage = false, bool anyFrame = false);
  // The capture, once the frame after requestCapture() was drawn (nullptr before).
  const Capture* capture() const;
  // Moves the capture into *out (its pixels are then the caller's) and forgets it; false when
  // there is none.
  bool takeCapture(Capture* out);
  // Statistics as JSON (the counts above, the blade cache, the sky, the programs built, ...);
  // the page's stats() and the desktop program's --stats print these fields.
  std::string statsJson() const;
  std::string skyJson() const;
  // The light now (Lighting above), and as JSON with the same names.
  Lighting lighting() const;
  std::string lightingJson() const;
  std::string bladeCacheJson() const;
  // The start's frames, for tests (set before create()): each frame from the first until three
  // after the meadow is in, at most 64, as JSON [{"frame", "ms" (since create()), "kind"
  // ("start", "growing" or "meadow"), "grow" (0..1), "top" and "bottom" (the mean RGB of the
  // output's top and bottom thirds), "black" (the share of its pixels darker than 8 of 255 in every
  // channel)}]; each frame logged reads the output back (a GPU round trip).
  void setStartLog(bool on);
  std::string startLogJson() const;
  // Shader programs built when first drawn with (the default) or all at create().
  static void setEagerShaders(bool eager);

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// Quality levels: "low", "medium", "high", "ultra" (cheapest first) and "custom". Each fixes
// renderScale, shadowMapSize, shadowCascades, antiAliasing, contactShadows and bladeCount;
// applyQuality sets them, qualityOf tells which level a Settings has.
std::vector<std::string> qualityNames();
bool applyQuality(Settings& s, const std::string& name);
std::string qualityOf(const Settings& s);
// The levels as a JSON array of objects with the settings' public names.
std::string qualityLevelsJson();
// Puts the sun on its day's path for s.timeOfDay, s.latitude and s.dayOfYear (sets lightPitch and
// lightYaw), as the settings' parser does when any of them is set by name.
void placeSunOnPath(Settings& s);
// When the sun rises and sets (local solar hours) on s.dayOfYear at s.latitude: sunrise < 12 <
// sunset; in a polar day 0 and 24, in a polar night both 12.
struct Daylight {
  float sunrise = 6.0f, sunset = 18.0f;
  bool polarDay = false, polarNight = false;
};
Daylight daylightOf(const Settings& s);
// "20 Mar": day 1..365 of a year of 365 days as a date.
std::string dateOfDay(std::int64_t dayOfYear);

}  // namespace grass
