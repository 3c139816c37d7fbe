// The desktop platform: a GLFW window with an OpenGL ES 3.0 context (Mesa or the driver provides
// it), the same GL calls and shaders as WebGL2. Owns the `while` loop, keyboard (GLFW keys are
// physical positions, so AZERTY walks too), mouse look with a disabled cursor, gamepads (GLFW's
// gamepad state, plugged in and out at any time), the paint tool's pointer (the left button on
// the scene while the cursor is free), files the panel saves (the grass map, into the current
// directory), and the --frames/--screenshot/--stats automation. ImGui's GLFW backend lives here. Every device is translated into
// app::DeviceInput; app/Controls.h decides what it means.
#include "platform/Platform.h"

#include "platform/ImageWriter.h"
#include "ui/SettingsPanel.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>
#include <link.h>
#endif

namespace platform {

namespace {

void onGlfwError(int code, const char* text) { std::fprintf(stderr, "[glfw] error %d: %s\n", code, text); }

GLFWwindow* openWindow(int width, int height) {
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  GLFWwindow* w = glfwCreateWindow(width, height, "Grass", nullptr, nullptr);
  if (!w) {
    // Some X servers offer ES contexts only through EGL.
    glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
    w = glfwCreateWindow(width, height, "Grass", nullptr, nullptr);
  }
  return w;
}

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer checks at exit, after glfwTerminate has unloaded the GL driver (Mesa's swrast_dri.so
// with its libLLVM). Memory the driver still reaches from its own globals then has no root left and
// is reported as leaked from "<unknown module>", which no suppression can name. Sanitizer builds
// therefore keep every library loaded so far resident: the leak check still scans the driver's
// globals, and whatever it reports comes with a module name.
void keepLibrariesResident() {
  std::vector<std::string> names;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        if (info->dlpi_name && *info->dlpi_name) static_cast<std::vector<std::string>*>(out)->push_back(info->dlpi_name);
        return 0;
      },
      &names);
  // Reopening with RTLD_NOLOAD loads nothing new; RTLD_NODELETE pins the object already there.
  for (const std::string& name : names) dlopen(name.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
}
#else
void keepLibrariesResident() {}
#endif

// glfwTerminate, with the driver kept resident in sanitizer builds (see keepLibrariesResident).
void terminateGlfw() {
  keepLibrariesResident();
  glfwTerminate();
}

// The first joystick GLFW knows as a gamepad (SDL's controller database maps it to the standard
// layout), translated into the W3C standard mapping's terms. Says when one comes or goes.
class GamepadPoll {
 public:
  app::GamepadState poll() {
    app::GamepadState pad;
    int found = -1;
    GLFWgamepadstate st;
    for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST && found < 0; ++j)
      if (glfwJoystickIsGamepad(j) && glfwGetGamepadState(j, &st)) found = j;
    if (found != current_) {
      if (found >= 0) {
        const char* name = glfwGetGamepadName(found);
        std::fprintf(stderr, "grass: gamepad connected: %s (left stick walks, right stick looks, LB/RB runs)\n",
                     name ? name : "unnamed");
      } else {
        std::fprintf(stderr, "grass: gamepad disconnected\n");
      }
      current_ = found;
    }
    if (found < 0) return pad;
    pad.connected = true;
    pad.leftStick = {st.axes[GLFW_GAMEPAD_AXIS_LEFT_X], st.axes[GLFW_GAMEPAD_AXIS_LEFT_Y]};
    pad.rightStick = {st.axes[GLFW_GAMEPAD_AXIS_RIGHT_X], st.axes[GLFW_GAMEPAD_AXIS_RIGHT_Y]};
    pad.leftShoulder = st.buttons[GLFW_GAMEPAD_BUTTON_LEFT_BUMPER] == GLFW_PRESS;
    pad.rightShoulder = st.buttons[GLFW_GAMEPAD_BUTTON_RIGHT_BUMPER] == GLFW_PRESS;
    pad.leftStickClick = st.buttons[GLFW_GAMEPAD_BUTTON_LEFT_THUMB] == GLFW_PRESS;
    pad.rightStickClick = st.buttons[GLFW_GAMEPAD_BUTTON_RIGHT_THUMB] == GLFW_PRESS;
    return pad;
  }

 private:
  int current_ = -1;
};

// The panel's downloads: written into the current directory, and where they went printed.
bool saveFile(const std::string& name, const std::vector<std::uint8_t>& bytes, std::string* message) {
  std::error_code ec;
  std::filesystem::path where = std::filesystem::absolute(name, ec);
  if (ec) where = name;
  std::ofstream out(name, std::ios::binary | std::ios::trunc);
  if (out) out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (out) out.close();
  if (!out) {
    const int e = errno;
    *message = "Could not write " + where.string() + (e ? std::string(": ") + std::strerror(e) : std::string());
    return false;
  }
  char size[32];
  std::snprintf(size, sizeof size, "%.1f KB", bytes.size() / 1024.0);
  *message = "Saved " + where.string() + " (" + size + ")";
  std::printf("grass: saved %s (%zu bytes)\n", where.string().c_str(), bytes.size());
  std::fflush(stdout);
  return true;
}

struct KeyEdge {
  bool down = false;
  bool pressed(GLFWwindow* w, int key) {
    bool now = glfwGetKey(w, key) == GLFW_PRESS;
    bool edge = now && !down;
    down = now;
    return edge;
  }
};

}  // namespace

int run(app::App& app, const app::CommandLine& cmd) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr, "grass: could not initialise GLFW (no display? run it under xvfb-run)\n");
    return 1;
  }
  GLFWwindow* window = openWindow(cmd.width, cmd.height);
  if (!window) {
    std::fprintf(stderr, "grass: could not create an OpenGL ES 3.0 window (install libgles-dev / Mesa)\n");
    terminateGlfw();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(cmd.frames > 0 || cmd.benchmark ? 0 : 1);
  // The benchmark's clearings: circles spread along its camera path (a circle of 18 m round the centre).
  for (int i = 0; i < cmd.clearings; ++i) {
    grass::Clearing c;
    const double a = 6.28318530718 * (i + 0.5) / cmd.clearings;
    c.x = 18.0 * std::sin(a) + 3.0 * std::cos(a);
    c.z = 18.0 * std::cos(a) - 3.0 * std::sin(a);
    c.radius = 1.5f;
    app.meadow().addClearing(c);
  }

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  float scaleX = 1.0f, scaleY = 1.0f;
  glfwGetWindowContentScale(window, &scaleX, &scaleY);
  app.setUiScale(std::max(scaleX, 1.0f));
  ImGui_ImplGlfw_InitForOpenGL(window, true);

  app.setFileSaver(saveFile);

  std::string error;
  if (!app.initGraphics(error)) {
    std::fprintf(stderr, "grass: %s\n", error.c_str());
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    terminateGlfw();
    return 1;
  }

  // The report starts with the cursor locked; automated runs leave it alone.
  bool locked = cmd.frames < 0;
  if (locked) glfwSetInputMode(window, GLFW_CURSOR, GLFW_CURSOR_DISABLED);
  double lastX = 0, lastY = 0;
  glfwGetCursorPos(window, &lastX, &lastY);
  KeyEdge fKey;
  GamepadPoll gamepad;
  bool buttonWasDown = false, painting = false;  // the left button, and whether its press paints

  int exitCode = 0;
  int appliedFrame = -1, waitedForCapture = 0;
  for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
    glfwPollEvents();
    ImGui_ImplGlfw_NewFrame();
    const ImGuiIO& io = ImGui::GetIO();

    app::FrameInput in;
    glfwGetFramebufferSize(window, &in.width, &in.height);
    in.seconds = glfwGetTime();
    if (!io.WantTextInput) {
      if (fKey.pressed(window, GLFW_KEY_F)) {
        locked = !locked;
        glfwSetInputMode(window, GLFW_CURSOR, locked ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
        glfwGetCursorPos(window, &lastX, &lastY);
      }
      auto key = [&](int a, int b) { return glfwGetKey(window, a) == GLFW_PRESS || glfwGetKey(window, b) == GLFW_PRESS; };
      in.devices.forward = key(GLFW_KEY_W, GLFW_KEY_UP);
      in.devices.back = key(GLFW_KEY_S, GLFW_KEY_DOWN);
      in.devices.right = key(GLFW_KEY_D, GLFW_KEY_RIGHT);
      in.devices.left = key(GLFW_KEY_A, GLFW_KEY_LEFT);
      in.devices.run = key(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT);
    }
    in.devices.gamepad = cmd.gamepad ? *cmd.gamepad : gamepad.poll();
    if (glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS && locked) {
      locked = false;
      glfwSetInputMode(window, GLFW_CURSOR, GLFW_CURSOR_NORMAL);
    }
    double x, y;
    glfwGetCursorPos(window, &x, &y);
    if (locked) {
      in.devices.mouseDx = static_cast<float>(x - lastX);
      in.devices.mouseDy = static_cast<float>(y - lastY);
    }
    lastX = x;
    lastY = y;
    in.cursorLocked = locked;
    // The paint tool: with the cursor free, a left-button press on the scene (not on the panel,
    // which ImGui's window coordinates say) paints until the button is let go.
    const bool buttonDown = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    if (locked || !app.paintActive()) painting = false;
    else if (buttonDown && !buttonWasDown) painting = !app.uiCovers(static_cast<float>(x), static_cast<float>(y));
    else if (!buttonDown) painting = false;
    buttonWasDown = buttonDown;
    if (!locked && app.paintActive()) {
      int winW = 1, winH = 1;
      glfwGetWindowSize(window, &winW, &winH);
      in.pointer.present = painting || glfwGetWindowAttrib(window, GLFW_HOVERED) == GLFW_TRUE;
      in.pointer.down = painting;
      in.pointer.x = static_cast<float>(x * in.width / std::max(winW, 1));
      in.pointer.y = static_cast<float>(y * in.height / std::max(winH, 1));
    }

    // (A frame of the start's picture does not count: its number comes again.)
    const bool fresh = frame != appliedFrame;
    appliedFrame = frame;
    for (const auto& c : cmd.changes)
      if (fresh && c.frame == frame) app.applySettings(c.pair, false);
    for (const int n : cmd.clearAt)
      if (fresh && n == frame) {
        const app::CameraPose& pose = app.camera().pose;
        const double yaw = pose.yaw * 3.14159265358979 / 180.0;
        grass::Clearing c;
        c.x = pose.x + 6.0 * std::sin(yaw);  // yaw 0 looks towards -z, 90 towards +x
        c.z = pose.z - 6.0 * std::cos(yaw);
        c.radius = 2.0f;
        app.meadow().addClearing(c);
      }
    const bool last = cmd.frames > 0 && frame + 1 >= cmd.frames;
    if (last && !cmd.screenshot.empty()) app.requestCapture(app.settings().ui);
    if (!app.frame(in)) {  // the first frame's programs are still compiling: not a frame yet
      --frame;
      continue;
    }
    if (frame == 0 && !app.shaderError().empty()) {  // the first frame's programs did not build
      std::fprintf(stderr, "grass: %s\n", app.shaderError().c_str());
      exitCode = 1;
      break;
    }
    if (cmd.benchmark) glFinish();  // the frame is drawn before its time is taken
    glfwSwapBuffers(window);
    // The start's picture and the frames the blades grow in are shown, not counted: --frames counts
    // the full meadow's.
    if (!app.meadow().stats().meadowReady) {
      --frame;
      continue;
    }

    // The panel's capture waits for it to be laid out (App::frame): a few frames more at most.
    if (last && !cmd.screenshot.empty() && !app.capture().ready && ++waitedForCapture < 30) {
      --frame;
      continue;
    }
    if (last) {
      if (!cmd.screenshot.empty()) {
        const auto& c = app.capture();
        if (!c.ready || !writePng(cmd.screenshot, c.width, c.height, c.rgba, error)) {
          std::fprintf(stderr, "grass: %s\n", c.ready ? error.c_str() : "the screenshot was not captured");
          exitCode = 1;
        }
      }
      if (!cmd.statsPath.empty()) {
        std::ofstream out(cmd.statsPath);
        std::string stats = app.statsJson();
        if (!cmd.picks.empty()) {
          std::string picks = ",\"picks\":[";
          for (const auto& [px, py] : cmd.picks) {
            const grass::Pick p = app.meadow().pick(px, py);
            if (picks.back() != '[') picks += ",";
            char buf[256];
            if (p.hit)
              std::snprintf(buf, sizeof buf, "{\"x\":%.6f,\"y\":%.6f,\"z\":%.6f,\"distance\":%.6f,\"heightAt\":%.6f}", p.x, p.y, p.z,
                            p.distance, static_cast<double>(app.meadow().heightAt(p.x, p.z)));
            else
              std::snprintf(buf, sizeof buf, "null");
            picks += buf;
          }
          stats.insert(stats.size() - 1, picks + "]");
        }
        if (cmd.benchmark) stats.insert(stats.size() - 1, ",\"frameTimes\":" + app.takeFrameTimesJson());
        out << stats << "\n";
        if (!out) {
          std::fprintf(stderr, "grass: could not write %s\n", cmd.statsPath.c_str());
          exitCode = 1;
        }
      }
      break;
    }
  }

  app.releaseGraphics();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  terminateGlfw();
  return exitCode;
}

}  // namespace platform
