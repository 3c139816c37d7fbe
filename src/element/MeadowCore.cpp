// <grass-meadow>'s side of the web module (web/grass-meadow.js): one grass::Meadow on the element's
// own canvas, driven by the element. The same grass.wasm holds the project's page (main() and
// src/platform/PlatformWeb.cpp, which an element never calls); this file uses the library's public
// API and the walker only. The element owns the loop (requestAnimationFrame
// while it is on screen), the canvas size, the clock and the input; this module turns them into a
// camera (app::Walker, app::mapControls: the same walk and look as the project's page) and a frame.
// One module instance per element: each has its own heap, its own WebGL2 context and this state.
// (The page's instance runs main() and leaves this unused.)
//
// Every entry point is plain C (ccall from the element). Strings returned stay valid until the
// next call that returns one.
#include "app/ClearingArgs.h"
#include "app/Controls.h"
#include "app/Json.h"
#include "app/Walker.h"

#include <grass/Meadow.h>

#include <GLES3/gl3.h>
#include <emscripten/emscripten.h>
#include <emscripten/heap.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <malloc.h>
#include <string>
#include <vector>

namespace {

struct Core {
  Core() { walker.pose = {-8.0, 0.0, 22.0, 20.0f, -6.0f}; }  // the project's page's start
  grass::Meadow meadow;
  app::Walker walker;
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = 0;
  bool created = false;
  bool contextLost = false;
  std::uint64_t frame = 0;
  app::DeviceInput input;    // keys held; look motion gathered since the last frame
  std::string error;
  grass::Capture capture;
  std::vector<std::uint8_t> png;  // gm_grass_map_png's
};

Core* core = nullptr;
std::string g_out;

const char* out(std::string s) {
  g_out = std::move(s);
  return g_out.c_str();
}

using app::json::quoted;
const auto num = app::json::coord;  // positions and angles, as the camera gives them

app::HeightAt heights() {
  return [](double x, double z) { return core->meadow.surfaceAt(x, z); };
}

app::WalkArea walkArea() {
  app::WalkArea area;
  double lo = 0.0, hi = 0.0;
  if (core->meadow.fieldBounds(&lo, &hi)) area = {lo + 0.5, hi - 0.5};  // the border, less half a metre
  return area;
}

std::string cameraJson() {
  const auto& p = core->walker.pose;
  return "{\"x\":" + num(p.x) + ",\"y\":" + num(p.y) + ",\"z\":" + num(p.z) + ",\"yaw\":" + num(p.yaw) +
         ",\"pitch\":" + num(p.pitch) + "}";
}

}  // namespace

extern "C" {

// Creates the meadow on the element's canvas (Module.canvas) with `pairs` (name=value lines)
// applied first. 1 on success; 0 with gm_error() saying why.
EMSCRIPTEN_KEEPALIVE int gm_create(const char* pairs) {
  if (!core) core = new Core();
  core->error.clear();
  core->meadow.set(pairs ? pairs : "");
  // The canvas lives in the element's shadow root, out of reach of document.querySelector: it is
  // named to the HTML5 API through its table of special targets.
  EM_ASM({ specialHTMLTargets["!canvas"] = Module["canvas"]; });
  EmscriptenWebGLContextAttributes attrs;
  emscripten_webgl_init_context_attributes(&attrs);
  attrs.majorVersion = 2;
  attrs.minorVersion = 0;
  attrs.alpha = EM_FALSE;
  attrs.depth = EM_FALSE;  // the meadow draws into its own targets and writes every pixel
  attrs.stencil = EM_FALSE;
  attrs.antialias = EM_FALSE;
  attrs.powerPreference = EM_WEBGL_POWER_PREFERENCE_HIGH_PERFORMANCE;
  core->context = emscripten_webgl_create_context("!canvas", &attrs);
  if (core->context <= 0) {
    core->error = "this browser gives no WebGL2 context";
    return 0;
  }
  emscripten_webgl_make_context_current(core->context);
  if (!core->meadow.create(&core->error)) return 0;
  core->created = true;
  core->walker.settle(heights(), walkArea());
  return 1;
}

EMSCRIPTEN_KEEPALIVE const char* gm_error() { return out(core ? core->error : std::string()); }

// Frees every GL object and the context (the element was removed from the page).
EMSCRIPTEN_KEEPALIVE void gm_destroy() {
  if (!core) return;
  if (core->context > 0) {
    emscripten_webgl_make_context_current(core->context);
    if (!core->contextLost) core->meadow.destroy();
    else core->meadow.contextLost();
    emscripten_webgl_make_context_current(0);
    emscripten_webgl_destroy_context(core->context);
  }
  delete core;
  core = nullptr;
}

EMSCRIPTEN_KEEPALIVE void gm_context_lost() {
  if (!core || core->contextLost) return;
  core->contextLost = true;
  core->meadow.contextLost();
}

// The restored context: builds every GL object again. 1 on success.
EMSCRIPTEN_KEEPALIVE int gm_context_restored() {
  if (!core) return 0;
  core->contextLost = false;
  emscripten_webgl_make_context_current(core->context);
  // Extensions are disabled on a restored context until asked for again.
  EM_ASM({
    var c = GL.currentContext;
    if (c) { c.initExtensionsDone = false; GL.initExtensions(c); }
  });
  core->error.clear();
  return core->meadow.create(&core->error) ? 1 : 0;
}

// One "name=value" pair; returns a JSON object {"warnings": [...], "settings": {...}}: the
// warnings name what was rejected or clamped (a rejected value leaves its setting as it was).
EMSCRIPTEN_KEEPALIVE const char* gm_set(const char* pairs) {
  std::string warnings = "[";
  if (core) {
    for (const auto& w : core->meadow.set(pairs ? pairs : "")) warnings += (warnings.size() > 1 ? "," : "") + quoted(w);
  }
  return out("{\"warnings\":" + warnings + "],\"settings\":" + (core ? grass::toJson(core->meadow.settings()) : "{}") + "}");
}
EMSCRIPTEN_KEEPALIVE const char* gm_settings() { return out(core ? grass::toJson(core->meadow.settings()) : "{}"); }
EMSCRIPTEN_KEEPALIVE const char* gm_defaults() { return out(grass::toJson(grass::Settings{})); }

EMSCRIPTEN_KEEPALIVE const char* gm_camera() { return out(core ? cameraJson() : "{}"); }
// Places the camera (metres, degrees; the height follows the ground).
EMSCRIPTEN_KEEPALIVE const char* gm_set_camera(double x, double z, double yaw, double pitch) {
  if (!core) return out("{}");
  if (std::isfinite(x) && std::isfinite(z) && std::isfinite(yaw) && std::isfinite(pitch)) {
    app::CameraPose p = core->walker.pose;
    p.x = std::clamp(x, -app::kWorldLimit, app::kWorldLimit);
    p.z = std::clamp(z, -app::kWorldLimit, app::kWorldLimit);
    p.yaw = static_cast<float>(std::fmod(yaw, 360.0));
    p.pitch = static_cast<float>(std::clamp(pitch, -89.0, 89.0));
    core->walker.setPose(p);
    core->walker.settle(heights(), walkArea());
  }
  return out(cameraJson());
}

// Keys held in the element (bits: 1 forward, 2 back, 4 left, 8 right, 16 run).
EMSCRIPTEN_KEEPALIVE void gm_keys(int bits) {
  if (!core) return;
  auto& in = core->input;
  in.forward = bits & 1;
  in.back = bits & 2;
  in.left = bits & 4;
  in.right = bits & 8;
  in.run = bits & 16;
}
// A look drag over the element since the last call: CSS pixels, as the page's mouse drag.
EMSCRIPTEN_KEEPALIVE void gm_look(double dx, double dy) {
  if (!core || !std::isfinite(dx) || !std::isfinite(dy)) return;
  core->input.mouseDx += static_cast<float>(dx);
  core->input.mouseDy += static_cast<float>(dy);
}

// Draws one frame of `width` x `height` pixels at the clock's `seconds`, `dt` seconds after the
// last (the walk and the turns), with `turnRate` degrees a second of automatic turn; with `wait`,
// until the GPU has drawn it (a pixel read back: glFinish only flushes in browsers). Returns 1
// when a frame was drawn, 0 while the first frame's shader programs are still building (nothing
// drawn yet), -1 when the meadow cannot draw (gm_error()), -2 while the context is lost.
EMSCRIPTEN_KEEPALIVE int gm_frame(int width, int height, double seconds, double dt, double turnRate, int wait) {
  if (core && core->contextLost) return -2;
  if (!core || !core->created) return -1;
  emscripten_webgl_make_context_current(core->context);
  width = std::max(width, 1);
  height = std::max(height, 1);
  const float step = std::isfinite(dt) ? static_cast<float>(std::clamp(dt, 0.0, 0.25)) : 0.0f;
  auto& in = core->input;
  const app::ControlOutput c = app::mapControls(in, step, core->meadow.settings().mouseSensitivity);
  in.mouseDx = in.mouseDy = 0.0f;
  core->walker.turn(c.yawDegrees + static_cast<float>(std::isfinite(turnRate) ? turnRate : 0.0) * step, c.pitchDegrees);
  core->walker.setReach(core->meadow.horizon());
  core->walker.walk(c.move, step, heights(), walkArea());
  const grass::View view = core->walker.view(static_cast<float>(width) / static_cast<float>(height), core->meadow.horizon());
  if (core->frame == 0 && !core->meadow.ready(&view)) return 0;
  const grass::Trampler feet{0, core->walker.pose.x, core->walker.pose.z, 0.6f};
  core->meadow.setTramplers(&feet, 1);
  core->meadow.render(view, {0, width, height}, seconds);
  if (!core->meadow.shaderError().empty() && !core->meadow.stats().meadowReady) {
    core->error = core->meadow.shaderError();
    return -1;
  }
  if (wait) {
    std::uint8_t px[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  }
  ++core->frame;
  return 1;
}

EMSCRIPTEN_KEEPALIVE const char* gm_stats() {
  if (!core) return out("{}");
  std::string s = core->meadow.statsJson();
  // The element's own fields first: the frames drawn and the renderer.
  return out("{\"frame\":" + std::to_string(core->frame) + ",\"renderer\":" + quoted(core->meadow.rendererName()) +
             (s.size() > 2 ? "," + s.substr(1) : "}"));
}

// Whether the full meadow is in (the start's picture came first; grass::Stats::meadowReady).
EMSCRIPTEN_KEEPALIVE int gm_meadow_ready() { return core && core->meadow.stats().meadowReady ? 1 : 0; }
// The start's frames (grass::Meadow::startLogJson), recorded when gm_start_log(1) came before gm_create.
EMSCRIPTEN_KEEPALIVE void gm_start_log(int on) {
  if (!core) core = new Core();
  core->meadow.setStartLog(on != 0);
}
EMSCRIPTEN_KEEPALIVE const char* gm_start_log_json() { return out(core ? core->meadow.startLogJson() : std::string("[]")); }

EMSCRIPTEN_KEEPALIVE double gm_height_at(double x, double z) { return core ? core->meadow.heightAt(x, z) : 0.0; }

// Bytes on the heap for the element to hand over (a heightmap's PNG, an array of heights).
EMSCRIPTEN_KEEPALIVE void* gm_malloc(int bytes) { return bytes > 0 ? std::malloc(static_cast<std::size_t>(bytes)) : nullptr; }
EMSCRIPTEN_KEEPALIVE void gm_free(void* p) { std::free(p); }

namespace {
// What a land call did: {"error": null or why, "warnings": [...], "land": Meadow::landJson()}.
const char* landResult(const std::string& error, const std::vector<std::string>& warnings) {
  std::string w = "[";
  for (const auto& line : warnings) w += (w.size() > 1 ? "," : "") + quoted(line);
  if (error.empty()) core->walker.settle(heights(), walkArea());  // the view stands on the new ground
  return out("{\"error\":" + (error.empty() ? std::string("null") : quoted(error)) + ",\"warnings\":" + w +
             "],\"land\":" + core->meadow.landJson() + "}");
}
}  // namespace

// A heightmap PNG's bytes (the element fetched them), named by its URL.
EMSCRIPTEN_KEEPALIVE const char* gm_set_heightmap_png(const std::uint8_t* bytes, int size, const char* name) {
  if (!core) return out("{\"error\":\"the meadow has not started\",\"warnings\":[],\"land\":null}");
  std::vector<std::string> warnings;
  const std::string error = core->meadow.setHeightmapPng(bytes, static_cast<std::size_t>(std::max(size, 0)), name ? name : "", &warnings);
  return landResult(error, warnings);
}
// Heights in metres, width x height, row 0 the north.
EMSCRIPTEN_KEEPALIVE const char* gm_set_heightmap_array(const float* heights, int width, int height) {
  if (!core) return out("{\"error\":\"the meadow has not started\",\"warnings\":[],\"land\":null}");
  std::vector<std::string> warnings;
  const std::string error = core->meadow.setHeightmap(heights, width, height, &warnings);
  return landResult(error, warnings);
}
EMSCRIPTEN_KEEPALIVE const char* gm_clear_heightmap() {
  if (!core) return out("{}");
  core->meadow.clearHeightmap();
  return landResult({}, {});
}
EMSCRIPTEN_KEEPALIVE const char* gm_land() { return out(core ? core->meadow.landJson() : "null"); }

// A grass map PNG's bytes (the element fetched them): {"error": null or why}.
EMSCRIPTEN_KEEPALIVE const char* gm_set_grass_map_png(const std::uint8_t* bytes, int size, const char* name) {
  if (!core) return out("{\"error\":\"the meadow has not started\"}");
  const std::string error = core->meadow.setGrassMapPng(bytes, static_cast<std::size_t>(std::max(size, 0)), name ? name : "");
  return out("{\"error\":" + (error.empty() ? std::string("null") : quoted(error)) + "}");
}
// Densities 0..1, width x height, row 0 the north (tall and flowers: 0 for none).
EMSCRIPTEN_KEEPALIVE const char* gm_set_grass_map_array(const float* density, int width, int height, const float* tall,
                                                        const float* flowers) {
  if (!core) return out("{\"error\":\"the meadow has not started\"}");
  const std::string error = core->meadow.setGrassMap(density, width, height, tall, flowers);
  return out("{\"error\":" + (error.empty() ? std::string("null") : quoted(error)) + "}");
}
EMSCRIPTEN_KEEPALIVE void gm_clear_grass_map() {
  if (core) core->meadow.clearGrassMap();
}
// The grass map as a PNG: its bytes at gm_grass_map_png_ptr() (0 bytes: no map).
EMSCRIPTEN_KEEPALIVE int gm_grass_map_png() {
  if (!core) return 0;
  core->png = core->meadow.grassMapPng();
  return static_cast<int>(core->png.size());
}
EMSCRIPTEN_KEEPALIVE const std::uint8_t* gm_grass_map_png_ptr() { return core ? core->png.data() : nullptr; }
// A clearing (shape 0 circle, 1 rect, 2 path with `count` x, z pairs at `points`): its id, or 0
// with gm_error() saying why.
EMSCRIPTEN_KEEPALIVE double gm_add_clearing(int shape, double x, double z, double radius, double width, double depth,
                                            double angle, double pathWidth, double margin, const double* points, int count) {
  if (!core) return 0;
  const grass::Clearing c = app::clearingOf(shape, x, z, radius, width, depth, angle, pathWidth, margin, points, count);
  std::string error;
  const grass::ClearingId id = core->meadow.addClearing(c, &error);
  core->error = error;
  return id;
}
EMSCRIPTEN_KEEPALIVE int gm_remove_clearing(double id) {
  return core && id >= 1 && id < 4294967296.0 && core->meadow.removeClearing(static_cast<grass::ClearingId>(id)) ? 1 : 0;
}
EMSCRIPTEN_KEEPALIVE void gm_paint_grass(double x, double z, double radius, double density) {
  if (core) core->meadow.paintGrass(x, z, static_cast<float>(radius), static_cast<float>(density));
}
EMSCRIPTEN_KEEPALIVE const char* gm_grass_at(double x, double z) {
  if (!core) return out("null");
  const grass::GrassSample g = core->meadow.grassAt(x, z);
  return out("{\"density\":" + num(g.density) + ",\"height\":" + num(g.height) + ",\"trampled\":" + num(g.trampled) + "}");
}

// What the last frame drew at canvas pixel (x, y) from the top left: {x, y, z, distance}, or null.
EMSCRIPTEN_KEEPALIVE const char* gm_pick(double x, double y) {
  if (!core) return out("null");
  const grass::Pick p = core->meadow.pick(x, y);
  if (!p.hit) return out("null");
  return out("{\"x\":" + num(p.x) + ",\"y\":" + num(p.y) + ",\"z\":" + num(p.z) + ",\"distance\":" + num(p.distance) + "}");
}

// The plain WebGL2 entry (web/grass-webgl.js) draws with the caller's view into the caller's
// framebuffer. A WebGLFramebuffer of the caller's (Module.adoptFramebuffer) is entered in the GL
// layer's table of names once, so that the library can bind it by name: its name, or 0 for none
// (the canvas's own framebuffer).
EM_JS(int, gm_js_adopt_framebuffer, (), {
  var fb = Module["adoptFramebuffer"];
  if (!fb) return 0;
  if (!fb.__grassName || GL.framebuffers[fb.__grassName] !== fb) {
    var id = GL.getNewId(GL.framebuffers);
    GL.framebuffers[id] = fb;
    fb.__grassName = id;
  }
  return fb.__grassName;
});
EMSCRIPTEN_KEEPALIVE int gm_adopt_framebuffer() { return gm_js_adopt_framebuffer(); }

// One frame from the caller's view (16 doubles, world to eye, column-major) and projection (16
// floats) into framebuffer `framebuffer` (a name from gm_adopt_framebuffer, 0: the canvas's) of
// width x height, at the caller's clock; with `depth` its depth too (grass::Target::depth).
// 0 when there is no meadow to draw (not created, or its context lost).
EMSCRIPTEN_KEEPALIVE int gm_render_view(const double* view, const float* projection, int framebuffer, int width, int height,
                                        double seconds, int depth) {
  if (!core || !core->created || core->contextLost || !view || !projection) return 0;
  emscripten_webgl_make_context_current(core->context);
  grass::View v;
  for (int i = 0; i < 16; ++i) {
    v.view[i] = view[i];
    v.projection[i] = projection[i];
  }
  core->meadow.render(v, {static_cast<unsigned>(std::max(framebuffer, 0)), std::max(width, 1), std::max(height, 1), depth != 0},
                      seconds);
  return 1;
}

// A mesh of the caller's (grass::Meadow::addMesh): positions and normals (3 floats a vertex),
// triangles (indices; 0 of them: every three vertices), its albedo (sRGB) and roughness, whether it
// clears the grass under it and whether the meadow draws it (0: the caller's renderer does, the
// meadow takes its shadow and footprint). Its id, or 0 with gm_error() saying why.
EMSCRIPTEN_KEEPALIVE double gm_add_mesh(const float* positions, const float* normals, int vertexCount, const std::uint32_t* indices,
                                        int indexCount, double r, double g, double b, double roughness, int clearsGrass, int drawn) {
  if (!core) return 0;
  grass::MeshDesc d;
  d.positions = positions;
  d.normals = normals;
  d.vertexCount = vertexCount;
  d.indices = indexCount > 0 ? indices : nullptr;
  d.indexCount = indexCount;
  d.albedo = {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)};
  d.roughness = static_cast<float>(roughness);
  d.clearsGrass = clearsGrass != 0;
  d.drawn = drawn != 0;
  core->error.clear();
  return core->meadow.addMesh(d, &core->error);
}
// Its world matrix (16 doubles, column-major), shown or hidden, removed.
EMSCRIPTEN_KEEPALIVE void gm_set_mesh_transform(double id, const double* m) {
  if (core && m) core->meadow.setMeshTransform(static_cast<grass::MeshId>(id), m);
}
EMSCRIPTEN_KEEPALIVE void gm_set_mesh_visible(double id, int visible) {
  if (core) core->meadow.setMeshVisible(static_cast<grass::MeshId>(id), visible != 0);
}
EMSCRIPTEN_KEEPALIVE void gm_remove_mesh(double id) {
  if (core) core->meadow.removeMesh(static_cast<grass::MeshId>(id));
}

// What bends the grass from the next frame on (grass::Meadow::setTramplers): `count` of them,
// four doubles each (id, x, z, radius), replacing the last list.
EMSCRIPTEN_KEEPALIVE void gm_set_tramplers(const double* data, int count) {
  if (!core) return;
  std::vector<grass::Trampler> list;
  for (int i = 0; data && i < count; ++i) {
    const double* t = data + i * 4;
    list.push_back({static_cast<std::uint32_t>(t[0]), t[1], t[2], static_cast<float>(t[3])});
  }
  core->meadow.setTramplers(list.data(), list.size());
}

// The meadow's light now (grass::Meadow::lightingJson), for the caller's renderer.
EMSCRIPTEN_KEEPALIVE const char* gm_lighting() { return out(core ? core->meadow.lightingJson() : "null"); }

// The next frame's picture is read back (coverage: the G-buffer's coverage instead).
EMSCRIPTEN_KEEPALIVE void gm_request_capture(int coverage) {
  if (core) core->meadow.requestCapture(coverage != 0);
}
// Takes the capture once drawn: 1 and its pixels at gm_capture_ptr(), 0 before.
EMSCRIPTEN_KEEPALIVE int gm_take_capture() { return core && core->meadow.takeCapture(&core->capture) ? 1 : 0; }
EMSCRIPTEN_KEEPALIVE const std::uint8_t* gm_capture_ptr() { return core ? core->capture.rgba.data() : nullptr; }
EMSCRIPTEN_KEEPALIVE int gm_capture_width() { return core ? core->capture.width : 0; }
EMSCRIPTEN_KEEPALIVE int gm_capture_height() { return core ? core->capture.height : 0; }
EMSCRIPTEN_KEEPALIVE void gm_capture_free() {
  if (core) core->capture = {};
}

// The heap: its size and the bytes malloc has handed out.
EMSCRIPTEN_KEEPALIVE const char* gm_memory() {
  struct mallinfo m = mallinfo();
  return out("{\"heapBytes\":" + std::to_string(emscripten_get_heap_size()) +
             ",\"usedBytes\":" + std::to_string(static_cast<unsigned>(m.uordblks)) + "}");
}

}  // extern "C"

