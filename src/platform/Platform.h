// The seam between the program and its host: window, GL context, input and the main loop. One
// implementation per target, chosen at build time: PlatformNative.cpp (GLFW + OpenGL ES 3.0) and
// PlatformWeb.cpp (Emscripten's GLFW + WebGL2, emscripten_set_main_loop). Both call App::frame().
#pragma once

#include "app/App.h"
#include "app/CommandLine.h"

namespace platform {

// Runs the program until the window closes (or `cmd.frames` frames were drawn). Returns the exit code.
int run(app::App& app, const app::CommandLine& cmd);

}  // namespace platform
