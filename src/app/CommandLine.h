// Command-line options of the program (natively from argv; on the web the page passes the URL's
// parameters the same way). Pure parsing, unit-tested.
#pragma once

#include "app/Walker.h"
#include "app/Controls.h"

#include <optional>
#include <string>
#include <vector>

namespace app {

struct CommandLine {
  std::vector<std::string> sets;     // --set name=value
  std::string query;                 // --query a=1&b=2 (URL syntax, percent-decoded)
  std::optional<CameraPose> camera;
  std::optional<float> time;         // --time t: freeze the animation clock at t seconds
  int frames = -1;                   // --frames n: render n frames, then exit (-1: until closed)
  int width = 1280, height = 720;
  std::string screenshot;            // --screenshot out.png (the last frame)
  std::string statsPath;             // --stats out.json (after the last frame)
  bool benchmark = false;            // --benchmark: no vsync, wait for the GPU after each frame
  bool cameraPath = false;           // --camera-path: follow the benchmark's camera path (a circle)
  bool walkPath = false;             // --walk-path: the benchmark's straight run east (app::walkingPose)
  bool eagerShaders = false;         // --shaders eager: build every shader program up front (default lazy)
  bool progressiveStart = true;     // --start full: the full meadow from the first frame (no start's picture)
  bool startLog = false;            // --start-log: log the start's frames (grass::Meadow::startLogJson)
  bool touch = false;                // --touch: the interface sized for fingers, the panel starting folded
  // --gamepad lx,ly,rx,ry[,run]: a stand-in gamepad held so for the whole run, in place of any GLFW
  // finds (tests: the desktop's path from a pad to the camera); run 1 holds RB.
  std::optional<GamepadState> gamepad;
  struct TimedSet {
    int frame;
    std::string pair;  // name=value
  };
  std::vector<TimedSet> changes;     // --change-at n name=value: apply a setting before frame n
  int clearings = 0;                 // --clearings n: n circles of 1.5 m cleared along the benchmark's path
  std::vector<int> clearAt;          // --clear-at n: a circle of 2 m cleared 6 m ahead of the camera before frame n
  std::vector<std::pair<double, double>> picks;  // --pick x,y: what the last frame drew at window pixel (x, y), into --stats
  bool help = false;
};

// Returns false with a message naming the bad argument.
bool parseCommandLine(const std::vector<std::string>& args, CommandLine& out, std::string& error);
// "x,y,z,yaw,pitch" -> pose.
bool parseCameraPose(const std::string& text, CameraPose& pose);
// "lx,ly,rx,ry" or "lx,ly,rx,ry,run" (sticks in -1..1, +y down; run 0 or 1) -> a connected pad.
bool parseGamepad(const std::string& text, GamepadState& pad);
const char* usageText();

}  // namespace app
