// The browser platform: Emscripten's GLFW port with a WebGL2 context on <canvas id="canvas">, the
// frame driven by emscripten_set_main_loop (requestAnimationFrame). Keyboard movement follows
// KeyboardEvent.code (physical keys: AZERTY walks too), the mouse looks under pointer lock, gamepads
// are polled through the Gamepad API, and the canvas follows its CSS size times the device pixel
// ratio. Pointers that are not locked (mouse, pen and touch alike) arrive from web/input.js, which
// translates Pointer Events: the touch stick's push, look drags, the pointer the interface
// follows, and the paint tool's pointer (a drag that paints, without pointer lock). Everything lands in app::DeviceInput; app/Controls.h decides what it means. The C
// functions at the end are what web/app.js and web/input.js call.
#include "app/ClearingArgs.h"
#include "platform/Platform.h"

#include "gfx/Gl.h"
#include "scene/Quality.h"
#include "ui/SettingsPanel.h"

#include <GLFW/glfw3.h>
#include <emscripten/emscripten.h>
#include <emscripten/heap.h>
#include <emscripten/html5.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <malloc.h>
#include <set>
#include <string>
#include <vector>

namespace platform {

namespace {

constexpr float kMaxPixelRatio = 2.0f;

struct WebState {
  app::App* app = nullptr;
  GLFWwindow* window = nullptr;
  std::set<std::string> keys;  // KeyboardEvent.code of keys held down
  float lookDx = 0, lookDy = 0;          // mouse motion under pointer lock
  float dragDx = 0, dragDy = 0;          // a mouse drag on the scene without the lock (web/input.js)
  float touchDx = 0, touchDy = 0;        // look drags of fingers and pens, CSS pixels
  float stickX = 0, stickY = 0;          // the touch stick's push
  bool locked = false;
  bool dragging = false;  // left button held on the scene: look without pointer lock
  // The pointer the interface follows (CSS pixels): the mouse's hover and press, or a finger that
  // landed on the panel. `pressed` holds a press until a frame has seen it (a tap may go down and
  // up between two frames); `leave` counts down the frames until a lifted finger's position is
  // dropped: the frame that sees the press, the frame that sees the release (over the same spot,
  // or the button would not fire), then gone (no hover is left behind).
  struct {
    float x = 0, y = 0;
    bool present = false, down = false, pressed = false;
    int leave = 0;
  } ui;
  // The pointer the paint tool follows (CSS pixels), from web/input.js while painting is on: a
  // mouse hovering or a finger down, and whether it paints. `pressed` holds a click until a frame
  // has seen it (it may go down and up between two frames).
  struct {
    float x = 0, y = 0;
    bool present = false, down = false, pressed = false;
  } paint;
  float cssToPixels = 1.0f;  // canvas pixels per CSS pixel, last frame
  bool gamepadConnected = false;
  int panelFolded = -1;  // as last told to the page
  bool meadowReported = false;  // the page was told the full meadow is in (Module.onMeadowReady)
  int width = 0, height = 0;
  std::uint64_t frame = 0;
  bool benchmark = false;
  bool contextLost = false;
  bool probing = false;        // start-up probe: wait for each frame and record its cost
  std::vector<float> busyMs;   // per probed frame: frame() plus the wait until the GPU finished
};
WebState g;

bool isMovementKey(const char* code) {
  static const char* kKeys[] = {"KeyW", "KeyA", "KeyS", "KeyD", "ArrowUp", "ArrowDown", "ArrowLeft", "ArrowRight",
                                "ShiftLeft", "ShiftRight"};
  for (const char* k : kKeys)
    if (std::strcmp(code, k) == 0) return true;
  return false;
}

bool held(const char* a, const char* b) { return g.keys.count(a) || g.keys.count(b); }

void togglePointerLock() {
  if (g.locked) emscripten_exit_pointerlock();
  else emscripten_request_pointerlock("#canvas", 1);
}

EM_BOOL onKey(int type, const EmscriptenKeyboardEvent* e, void*) {
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantTextInput) return EM_FALSE;
  if (type == EMSCRIPTEN_EVENT_KEYDOWN) {
    if (std::strcmp(e->code, "KeyF") == 0 && !e->repeat) togglePointerLock();
    if (isMovementKey(e->code)) g.keys.insert(e->code);
  } else {
    g.keys.erase(e->code);
  }
  // Arrow keys would scroll the page.
  return std::strncmp(e->code, "Arrow", 5) == 0 ? EM_TRUE : EM_FALSE;
}

EM_BOOL onBlur(int, const EmscriptenFocusEvent*, void*) {
  g.keys.clear();
  g.dragging = false;
  return EM_FALSE;
}

EM_BOOL onMouseMove(int, const EmscriptenMouseEvent* e, void*) {
  // Under pointer lock the motion comes as mouse events; unlocked drags come from web/input.js.
  if (g.locked) {
    g.lookDx += static_cast<float>(e->movementX);
    g.lookDy += static_cast<float>(e->movementY);
  }
  return EM_FALSE;
}

// The first gamepad the Gamepad API lists, in its standard mapping (a pad the browser does not
// map is read the same way: most report their sticks as axes 0-3).
app::GamepadState pollGamepad() {
  app::GamepadState pad;
  if (emscripten_sample_gamepad_data() != EMSCRIPTEN_RESULT_SUCCESS) return pad;
  const int n = std::min(emscripten_get_num_gamepads(), 8);
  EmscriptenGamepadEvent st;
  for (int i = 0; i < n; ++i) {
    if (emscripten_get_gamepad_status(i, &st) != EMSCRIPTEN_RESULT_SUCCESS || !st.connected || st.numAxes < 2) continue;
    auto axis = [&](int a) { return a < st.numAxes && std::isfinite(st.axis[a]) ? static_cast<float>(st.axis[a]) : 0.0f; };
    auto button = [&](int b) { return b < st.numButtons && (st.digitalButton[b] || st.analogButton[b] > 0.5); };
    pad.connected = true;
    pad.leftStick = {axis(0), axis(1)};
    pad.rightStick = {axis(2), axis(3)};
    pad.leftShoulder = button(4);
    pad.rightShoulder = button(5);
    pad.leftStickClick = button(10);
    pad.rightStickClick = button(11);
    break;
  }
  return pad;
}

EM_BOOL onPointerLock(int, const EmscriptenPointerlockChangeEvent* e, void*) {
  g.locked = e->isActive;
  g.dragging = false;
  g.lookDx = g.lookDy = 0;
  g.dragDx = g.dragDy = 0;
  EM_ASM({ if (Module.onPointerLock) Module.onPointerLock($0); }, e->isActive ? 1 : 0);
  return EM_FALSE;
}

EM_BOOL onContextLost(int, const void*, void*) {
  g.contextLost = true;
  g.app->loseGraphics();
  EM_ASM({ if (Module.onContext) Module.onContext(0, ""); });
  return EM_TRUE;  // preventDefault: asks the browser to restore the context
}

EM_BOOL onContextRestored(int, const void*, void*) {
  // Extensions are disabled on a restored context until asked for again.
  EM_ASM({
    var c = GL.currentContext;
    if (c) { c.initExtensionsDone = false; GL.initExtensions(c); }
  });
  std::string error;
  g.contextLost = false;
  const bool ok = g.app->initGraphics(error);
  if (!ok) std::fprintf(stderr, "grass: the restored WebGL context failed: %s\n", error.c_str());
  EM_ASM({ if (Module.onContext) Module.onContext($0, UTF8ToString($1)); }, ok ? 1 : -1, error.c_str());
  return EM_TRUE;
}

float pixelRatio() { return std::min<float>(static_cast<float>(emscripten_get_device_pixel_ratio()), kMaxPixelRatio); }

void frame(void*) {
  if (g.contextLost) return;
  const double start = emscripten_get_now();
  // Follow the canvas's CSS size at the device pixel ratio (capped: huge backbuffers cost more
  // than they show), within what the GPU can render.
  double cssW = 0, cssH = 0;
  emscripten_get_element_css_size("#canvas", &cssW, &cssH);
  const float ratio = pixelRatio();
  g.app->setUiScale(std::max(ratio, 1.0f));  // follows the window onto another screen
  const int maxSize = g.app->maxFramebufferSize();
  int w = std::clamp(static_cast<int>(std::lround(cssW * ratio)), 1, maxSize);
  int h = std::clamp(static_cast<int>(std::lround(cssH * ratio)), 1, maxSize);
  g.cssToPixels = cssW > 0.0 ? static_cast<float>(w / cssW) : ratio;
  if (w != g.width || h != g.height) {
    // Not glfwSetWindowSize: Emscripten's GLFW turns a window the size of the screen into a
    // fullscreen request. This sets the canvas and tells GLFW through its resize listener.
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wdeprecated-declarations"
    emscripten_set_canvas_size(w, h);
#pragma clang diagnostic pop
    g.width = w;
    g.height = h;
  }

  ImGui_ImplGlfw_NewFrame();
  {
    // The interface follows web/input.js's pointer rather than GLFW's, which knows no touch: a
    // finger's position arrives with its press, in the same frame, so a tap lands where it is aimed.
    ImGuiIO& io = ImGui::GetIO();
    if (g.ui.present && !g.locked) io.MousePos = ImVec2(g.ui.x * g.cssToPixels, g.ui.y * g.cssToPixels);
    else io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    io.MouseDown[0] = !g.locked && (g.ui.down || g.ui.pressed);
    g.ui.pressed = false;
    if (g.ui.leave > 0 && !g.ui.down && --g.ui.leave == 0) g.ui.present = false;
  }
  app::FrameInput in;
  in.width = w;
  in.height = h;
  in.seconds = emscripten_get_now() / 1000.0;
  in.devices.forward = held("KeyW", "ArrowUp");
  in.devices.back = held("KeyS", "ArrowDown");
  in.devices.right = held("KeyD", "ArrowRight");
  in.devices.left = held("KeyA", "ArrowLeft");
  in.devices.run = held("ShiftLeft", "ShiftRight");
  in.devices.mouseDx = g.lookDx + g.dragDx;
  in.devices.mouseDy = g.lookDy + g.dragDy;
  in.devices.touchDx = g.touchDx;
  in.devices.touchDy = g.touchDy;
  in.devices.stick = {g.stickX, g.stickY};
  in.devices.gamepad = pollGamepad();
  in.cursorLocked = g.locked || g.dragging;
  in.pointer.present = (g.paint.present || g.paint.pressed) && !g.locked;
  in.pointer.down = in.pointer.present && (g.paint.down || g.paint.pressed);
  in.pointer.x = g.paint.x * g.cssToPixels;
  in.pointer.y = g.paint.y * g.cssToPixels;
  g.paint.pressed = false;
  g.lookDx = g.lookDy = g.dragDx = g.dragDy = g.touchDx = g.touchDy = 0;
  if (in.devices.gamepad.connected != g.gamepadConnected) {
    g.gamepadConnected = in.devices.gamepad.connected;
    EM_ASM({ if (Module.onGamepad) Module.onGamepad($0); }, g.gamepadConnected ? 1 : 0);
  }
  const std::uint64_t settingsBefore = g.app->settingsVersion();

  if (!g.app->frame(in)) return;  // nothing drawn yet: the page keeps its status ('Preparing shaders')
  const bool meadowIn = g.app->meadow().stats().meadowReady;
  if (!g.meadowReported && !g.app->shaderError().empty()) {
    // The first frame's programs did not build: a failed start, not a black page.
    EM_ASM({ if (Module.onFatal) Module.onFatal(UTF8ToString($0)); }, g.app->shaderError().c_str());
    emscripten_cancel_main_loop();
    return;
  }
  if (g.benchmark || g.probing || g.frame == 0 || (meadowIn && !g.meadowReported)) {
    // glFinish only flushes in browsers; reading a pixel back waits until the frame is drawn, so
    // the next frame's start time measures this one (and the first frame counts as drawn, for
    // grass.timing(), when it is).
    std::uint8_t px[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    // The browser's frame pacing (vsync) hides how long a frame really takes; this does not.
    if (g.probing && g.busyMs.size() < 1024) g.busyMs.push_back(static_cast<float>(emscripten_get_now() - start));
  }
  ++g.frame;
  // The full meadow is in (the start's picture came first): the page's meadowReady.
  if (meadowIn && !g.meadowReported) {
    g.meadowReported = true;
    EM_ASM({ if (Module.onMeadowReady) Module.onMeadowReady($0); }, static_cast<double>(g.frame));
  }
  if (const int folded = g.app->panelFolded() ? 1 : 0; folded != g.panelFolded) {
    g.panelFolded = folded;
    EM_ASM({ if (Module.onPanel) Module.onPanel($0); }, folded);
  }
  // A changed setting is stored by the page at once (web/storage.js), not on a timer.
  if (g.app->settingsVersion() != settingsBefore) EM_ASM({ if (Module.onSettingsChanged) Module.onSettingsChanged(); });
  EM_ASM({ if (Module.onFrame) Module.onFrame($0); }, static_cast<double>(g.frame));
}

}  // namespace

int run(app::App& app, const app::CommandLine& cmd) {
  g.app = &app;
  g.benchmark = cmd.benchmark;
  if (!glfwInit()) {
    std::fprintf(stderr, "grass: GLFW could not initialise\n");
    return 1;
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  // The canvas only receives the finished picture (post pass, panel): no depth or stencil buffer for
  // the browser to clear after every frame, and opaque, so the page's compositor copies it rather
  // than blending it over the page.
  glfwWindowHint(GLFW_ALPHA_BITS, 0);
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  g.window = glfwCreateWindow(cmd.width, cmd.height, "Grass", nullptr, nullptr);
  if (!g.window) {
    EM_ASM({ if (Module.onFatal) Module.onFatal("This browser could not create a WebGL2 context."); });
    return 1;
  }
  glfwMakeContextCurrent(g.window);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no file system to keep imgui.ini in
  // ImGui's GLFW backend would set GLFW_CURSOR_NORMAL every frame to show its cursor shapes, and
  // Emscripten's GLFW answers that with exitPointerLock(): walking would end after one frame.
  ImGui::GetIO().ConfigFlags |= ImGuiConfigFlags_NoMouseCursorChange;
  app.setUiScale(std::max(pixelRatio(), 1.0f));
  ImGui_ImplGlfw_InitForOpenGL(g.window, true);

  // The panel's downloads (the grass map): the page makes a Blob of the bytes and saves it under
  // the name (web/app.js); nothing leaves the machine.
  app.setFileSaver([](const std::string& name, const std::vector<std::uint8_t>& bytes, std::string* message) {
    const int ok = EM_ASM_INT({
      if (!Module.onDownload) return 0;
      Module.onDownload(UTF8ToString($0), $1, $2);
      return 1;
    }, name.c_str(), bytes.data(), static_cast<int>(bytes.size()));
    char text[160];
    if (ok) std::snprintf(text, sizeof text, "Downloading %s (%.1f KB)", name.c_str(), bytes.size() / 1024.0);
    else std::snprintf(text, sizeof text, "This page cannot download %s (it has no download handler)", name.c_str());
    *message = text;
    return ok != 0;
  });

  std::string error;
  if (!app.initGraphics(error)) {
    std::fprintf(stderr, "grass: %s\n", error.c_str());
    EM_ASM({ if (Module.onFatal) Module.onFatal(UTF8ToString($0)); }, error.c_str());
    return 1;
  }
  // The scene is built; the first frame's shader programs may still be compiling.
  EM_ASM({ if (Module.onStage) Module.onStage('shaders'); });

  emscripten_set_keydown_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_TRUE, onKey);
  emscripten_set_keyup_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_TRUE, onKey);
  emscripten_set_blur_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, nullptr, EM_TRUE, onBlur);
  emscripten_set_mousemove_callback("#canvas", nullptr, EM_TRUE, onMouseMove);
  emscripten_set_pointerlockchange_callback(EMSCRIPTEN_EVENT_TARGET_DOCUMENT, nullptr, EM_TRUE, onPointerLock);
  emscripten_set_webglcontextlost_callback("#canvas", nullptr, EM_TRUE, onContextLost);
  emscripten_set_webglcontextrestored_callback("#canvas", nullptr, EM_TRUE, onContextRestored);

  emscripten_set_main_loop_arg(frame, nullptr, 0, 1);
  return 0;
}

}  // namespace platform

// --- window.grass, through web/app.js -----------------------------------------------------------------
// Strings returned here stay valid until the next call of the same function.
namespace {
std::string g_out;
const char* out(std::string s) {
  g_out = std::move(s);
  return g_out.c_str();
}
app::App& theApp() { return *platform::g.app; }
}  // namespace

extern "C" {

// --- input from web/input.js (Pointer Events), CSS pixels ----------------------------------------

// A look drag: kind 0 a mouse drag on the scene without pointer lock, 1 a finger or a pen.
EMSCRIPTEN_KEEPALIVE void grass_input_look(int kind, double dx, double dy) {
  if (!std::isfinite(dx) || !std::isfinite(dy)) return;
  if (kind == 0) {
    platform::g.dragDx += static_cast<float>(dx);
    platform::g.dragDy += static_cast<float>(dy);
  } else {
    platform::g.touchDx += static_cast<float>(dx);
    platform::g.touchDy += static_cast<float>(dy);
  }
}
// Whether a mouse drag-look is under way (the panel's hint; mouse drags count only then).
EMSCRIPTEN_KEEPALIVE void grass_input_drag(int on) { platform::g.dragging = on != 0; }
// The touch stick's push (x right, y forward, 1 at the rim); 0, 0 when the thumb lifts.
EMSCRIPTEN_KEEPALIVE void grass_input_stick(double x, double y) {
  const bool ok = std::isfinite(x) && std::isfinite(y);
  platform::g.stickX = ok ? static_cast<float>(std::clamp(x, -4.0, 4.0)) : 0.0f;
  platform::g.stickY = ok ? static_cast<float>(std::clamp(y, -4.0, 4.0)) : 0.0f;
}
// The pointer the interface follows: present 0 when it left (or a touch ended: then `down` 0 and
// `present` 1, and the position is dropped after the release was seen, `touch` 1).
EMSCRIPTEN_KEEPALIVE void grass_input_ui(double x, double y, int down, int present, int touch) {
  auto& ui = platform::g.ui;
  if (std::isfinite(x) && std::isfinite(y)) {
    ui.x = static_cast<float>(x);
    ui.y = static_cast<float>(y);
  }
  if (down && !ui.down) ui.pressed = true;
  ui.down = down != 0;
  ui.present = present != 0;
  ui.leave = touch != 0 && !down ? 2 : 0;
}
// The paint tool's pointer: where it is (CSS pixels), whether it paints (`down`: a press that
// began on the scene), whether there is one (0: the mouse left the canvas, a finger lifted).
EMSCRIPTEN_KEEPALIVE void grass_input_paint(double x, double y, int down, int present) {
  auto& p = platform::g.paint;
  if (std::isfinite(x) && std::isfinite(y)) {
    p.x = static_cast<float>(x);
    p.y = static_cast<float>(y);
  }
  if (down && !p.down) p.pressed = true;
  p.down = down != 0;
  p.present = present != 0;
}
// Whether a press on the scene paints (the paint tool is on) rather than looks.
EMSCRIPTEN_KEEPALIVE int grass_paint_active() { return theApp().paintActive() ? 1 : 0; }
// Whether a point (CSS pixels) is on the interface drawn last frame.
EMSCRIPTEN_KEEPALIVE int grass_ui_hit(double x, double y) {
  const float k = platform::g.cssToPixels;
  return theApp().uiCovers(static_cast<float>(x) * k, static_cast<float>(y) * k) ? 1 : 0;
}
EMSCRIPTEN_KEEPALIVE const char* grass_ui_layout() { return out(theApp().uiLayoutJson(platform::g.cssToPixels)); }
// The interface sized for fingers (a coarse pointer, or the first touch).
EMSCRIPTEN_KEEPALIVE void grass_set_touch(int on) { theApp().setTouchUi(on != 0); }

EMSCRIPTEN_KEEPALIVE void* grass_malloc(int bytes) { return std::malloc(static_cast<std::size_t>(std::max(bytes, 1))); }
EMSCRIPTEN_KEEPALIVE void grass_free(void* p) { std::free(p); }

// Applies newline-separated name=value pairs; returns the settings after clamping, as JSON.
EMSCRIPTEN_KEEPALIVE const char* grass_set(const char* pairs) {
  theApp().applySettings(pairs ? pairs : "", false);
  return out(theApp().settingsJson());
}
EMSCRIPTEN_KEEPALIVE const char* grass_settings() { return out(theApp().settingsJson()); }
EMSCRIPTEN_KEEPALIVE const char* grass_defaults() { return out(theApp().defaultsJson()); }
EMSCRIPTEN_KEEPALIVE const char* grass_reset() {
  theApp().resetSettings();
  return out(theApp().settingsJson());
}
EMSCRIPTEN_KEEPALIVE const char* grass_quality_levels() { return out(grass::qualityLevelsJson()); }
EMSCRIPTEN_KEEPALIVE const char* grass_camera_get() { return out(theApp().cameraJson()); }
EMSCRIPTEN_KEEPALIVE const char* grass_camera_set(double x, double y, double z, double yaw, double pitch) {
  theApp().setCamera({x, y, z, static_cast<float>(yaw), static_cast<float>(pitch)});
  return out(theApp().cameraJson());
}
EMSCRIPTEN_KEEPALIVE void grass_freeze(int frozen, double t) {
  theApp().freeze(frozen ? std::optional<float>(static_cast<float>(t)) : std::nullopt);
}
EMSCRIPTEN_KEEPALIVE const char* grass_stats() { return out(theApp().statsJson()); }
EMSCRIPTEN_KEEPALIVE const char* grass_start_log() { return out(theApp().meadow().startLogJson()); }
EMSCRIPTEN_KEEPALIVE const char* grass_frame_times() { return out(theApp().takeFrameTimesJson()); }
EMSCRIPTEN_KEEPALIVE double grass_height_at(double x, double z) {
  return theApp().heightAt(x, z);
}
// The land from the page (web/app.js fetched the PNG, or the visitor dropped one): "" when in use,
// else why not. `kind` 0: the heightmap, 1: the grass map.
EMSCRIPTEN_KEEPALIVE const char* grass_set_map_png(int kind, const std::uint8_t* bytes, int size, const char* name) {
  std::vector<std::string> warnings;
  grass::Meadow& m = theApp().meadow();
  const std::size_t n = static_cast<std::size_t>(std::max(size, 0));
  std::string error = kind == 1 ? m.setGrassMapPng(bytes, n, name ? name : "", &warnings)
                                : m.setHeightmapPng(bytes, n, name ? name : "", &warnings);
  std::string text = error;
  for (const std::string& w : warnings) text += (text.empty() ? "" : "\n") + std::string("warning: ") + w;
  return out(error.empty() && warnings.empty() ? std::string() : (error.empty() ? text : "error: " + text));
}
EMSCRIPTEN_KEEPALIVE const char* grass_land() { return out(theApp().meadow().landJson()); }
// A clearing (shape 0 circle, 1 rect, 2 path of `count` x, z pairs): its id, or 0 and why in
// grass_clearing_error().
std::string g_clearingError;
EMSCRIPTEN_KEEPALIVE double grass_add_clearing(int shape, double x, double z, double radius, double width, double depth,
                                               double angle, double pathWidth, double margin, const double* points, int count) {
  const grass::Clearing c = app::clearingOf(shape, x, z, radius, width, depth, angle, pathWidth, margin, points, count);
  return theApp().meadow().addClearing(c, &g_clearingError);
}
EMSCRIPTEN_KEEPALIVE const char* grass_clearing_error() { return out(g_clearingError); }
EMSCRIPTEN_KEEPALIVE int grass_remove_clearing(double id) {
  return id >= 1 && id < 4294967296.0 && theApp().meadow().removeClearing(static_cast<grass::ClearingId>(id)) ? 1 : 0;
}
EMSCRIPTEN_KEEPALIVE void grass_paint_grass(double x, double z, double radius, double density) {
  theApp().meadow().paintGrass(x, z, static_cast<float>(radius), static_cast<float>(density));
}
// The grass map as a PNG: its size; its bytes at grass_grass_map_png_ptr().
std::vector<std::uint8_t> g_grassMapPng;
EMSCRIPTEN_KEEPALIVE int grass_grass_map_png() {
  g_grassMapPng = theApp().meadow().grassMapPng();
  return static_cast<int>(g_grassMapPng.size());
}
EMSCRIPTEN_KEEPALIVE const std::uint8_t* grass_grass_map_png_ptr() { return g_grassMapPng.data(); }
EMSCRIPTEN_KEEPALIVE double grass_grass_at(double x, double z, int what) {
  const grass::GrassSample g = theApp().meadow().grassAt(x, z);
  return what == 0 ? g.density : what == 1 ? g.height : g.trampled;
}
// mode: 0 the scene, 1 with the panel, 2 the G-buffer coverage (Capture::coverage).
// mode 0: the picture, 1: with the panel, 2: coverage; + 4: from the next frame drawn, the start's too.
EMSCRIPTEN_KEEPALIVE void grass_request_capture(int mode) { theApp().requestCapture((mode & 3) == 1, (mode & 3) == 2, (mode & 4) != 0); }
EMSCRIPTEN_KEEPALIVE const std::uint8_t* grass_capture_ptr() {
  const auto& c = theApp().capture();
  return c.ready ? c.rgba.data() : nullptr;
}
EMSCRIPTEN_KEEPALIVE int grass_capture_width() { return theApp().capture().width; }
EMSCRIPTEN_KEEPALIVE int grass_capture_height() { return theApp().capture().height; }

// The start-up probe: on = 1 starts recording what each frame costs (drawing it and waiting for
// the GPU); on = 0 stops and returns the milliseconds recorded, as a JSON array.
EMSCRIPTEN_KEEPALIVE const char* grass_probe(int on) {
  std::string list = "[";
  if (!on) {
    for (std::size_t i = 0; i < platform::g.busyMs.size(); ++i)
      list += (i ? "," : "") + std::to_string(platform::g.busyMs[i]);
  }
  platform::g.busyMs.clear();
  platform::g.probing = on != 0;
  return out(list + "]");
}

// The GL errors raised since the last call (each distinct code once), as a JSON array of names.
EMSCRIPTEN_KEEPALIVE const char* grass_gl_errors() {
  std::string list = "[";
  for (int i = 0; i < 16; ++i) {
    GLenum e = glGetError();
    if (e == GL_NO_ERROR || e == 0x9242 /* CONTEXT_LOST_WEBGL */) break;
    if (list.size() > 1) list += ",";
    list += "\"" + std::string(gfx::glEnumName(e)) + "\"";
  }
  return out(list + "]");
}

// The wasm heap: its size and the bytes malloc has handed out (for leak checks).
EMSCRIPTEN_KEEPALIVE const char* grass_memory() {
  struct mallinfo m = mallinfo();
  return out("{\"heapBytes\":" + std::to_string(emscripten_get_heap_size()) +
             ",\"usedBytes\":" + std::to_string(static_cast<unsigned>(m.uordblks)) + "}");
}

}  // extern "C"
