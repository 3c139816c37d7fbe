#include "app/CommandLine.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace app {

namespace {
bool parseInt(const std::string& s, int lo, int hi, int& out) {
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end || errno || v < lo || v > hi) return false;
  out = static_cast<int>(v);
  return true;
}
bool parseDouble(const std::string& s, double& out) {
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end || errno || !std::isfinite(v)) return false;
  out = v;
  return true;
}
bool parseFloat(const std::string& s, float& out) {
  char* end = nullptr;
  errno = 0;
  float v = std::strtof(s.c_str(), &end);
  if (s.empty() || *end || errno || !std::isfinite(v)) return false;
  out = v;
  return true;
}
// Up to `max` comma-separated numbers into `v`; their count, or -1 for a part that is not one or
// more than `max` parts.
int parseNumbers(const std::string& text, int max, double* v) {
  std::stringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n == max || !parseDouble(part, v[n])) return -1;
    ++n;
  }
  return n;
}
}  // namespace

bool parseCameraPose(const std::string& text, CameraPose& pose) {
  double v[5];
  if (parseNumbers(text, 5, v) != 5) return false;
  pose = {v[0], v[1], v[2], static_cast<float>(v[3]), static_cast<float>(v[4])};
  return true;
}

bool parseGamepad(const std::string& text, GamepadState& pad) {
  double v[5] = {0, 0, 0, 0, 0};
  if (parseNumbers(text, 5, v) < 4) return false;
  for (int i = 0; i < 4; ++i)
    if (v[i] < -1.0 || v[i] > 1.0) return false;
  if (v[4] != 0.0 && v[4] != 1.0) return false;
  pad = GamepadState{};
  pad.connected = true;
  pad.leftStick = {static_cast<float>(v[0]), static_cast<float>(v[1])};
  pad.rightStick = {static_cast<float>(v[2]), static_cast<float>(v[3])};
  pad.rightShoulder = v[4] == 1.0;
  return true;
}

const char* usageText() {
  return "usage: grass [options]\n"
         "  --set name=value      change a setting (repeatable), e.g. --set bladeCount=500000\n"
         "  --camera x,y,z,yaw,pitch  start pose (metres, degrees; y follows the ground)\n"
         "  --time t              freeze the animation clock at t seconds\n"
         "  --frames n            render n frames, then exit\n"
         "  --width w --height h  window size in pixels (default 1280x720)\n"
         "  --screenshot out.png  save the last frame as PNG\n"
         "  --stats out.json      save the last frame's statistics as JSON\n"
         "  --benchmark           no vsync; wait for the GPU after every frame; record frame times\n"
         "  --camera-path         walk the benchmark's fixed camera path (a circle)\n"
         "  --walk-path           run the benchmark's straight line east at running speed\n"
         "  --change-at n name=value  change a setting before frame n (benchmarks)\n"
         "  --clearings n         clear n circles of 1.5 m along the benchmark's camera path (benchmarks)\n"
         "  --clear-at n          clear a circle of 2 m, 6 m ahead of the camera, before frame n (the\n"
         "                        frame a clearing costs, benchmarks; repeatable)\n"
         "  --pick x,y            the world point the last frame drew at window pixel (x, y) and the\n"
         "                        ground's height there, into --stats as \"picks\" (repeatable)\n"
         "  --shaders lazy|eager  build shader programs when first drawn with (default) or all up front\n"
         "  --start progressive|full  the sky and the ground first while the meadow's programs compile\n"
         "                        (default), or the full meadow from the first frame\n"
         "  --start-log           record the start's frames (the page's startLog(); --stats prints them)\n"
         "  --touch               size the interface for fingers; the panel starts folded (the page\n"
         "                        passes it on touch screens)\n"
         "  --gamepad lx,ly,rx,ry[,run]  hold a stand-in gamepad's sticks (-1..1, +y down) and RB (run 1)\n"
         "                        for the whole run, in place of a real one (tests)\n"
         "  --help                this text\n";
}

bool parseCommandLine(const std::vector<std::string>& args, CommandLine& out, std::string& error) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& v) {
      if (i + 1 >= args.size()) {
        error = "option " + a + " needs a value";
        return false;
      }
      v = args[++i];
      return true;
    };
    // One of two words: *first is whether it was the first.
    auto choice = [&](const char* one, const char* other, bool* first) {
      std::string w;
      if (!value(w)) return false;
      if (w != one && w != other) {
        error = a + " expects " + one + " or " + other + ", got '" + w + "'";
        return false;
      }
      *first = w == one;
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") out.help = true;
    else if (a == "--benchmark") out.benchmark = true;
    else if (a == "--camera-path") out.cameraPath = true;
    else if (a == "--walk-path") out.walkPath = true;
    else if (a == "--touch") out.touch = true;
    else if (a == "--start-log") out.startLog = true;
    else if (a == "--start") {
      if (!choice("progressive", "full", &out.progressiveStart)) return false;
    }
    else if (a == "--gamepad") {
      if (!value(v)) return false;
      GamepadState pad;
      if (!parseGamepad(v, pad)) {
        error = "--gamepad expects lx,ly,rx,ry or lx,ly,rx,ry,run (sticks -1..1, run 0 or 1), got '" + v + "'";
        return false;
      }
      out.gamepad = pad;
    }
    else if (a == "--shaders") {
      bool lazy = true;
      if (!choice("lazy", "eager", &lazy)) return false;
      out.eagerShaders = !lazy;
    } else if (a == "--set") {
      if (!value(v)) return false;
      if (v.find('=') == std::string::npos) {
        error = "--set expects name=value, got '" + v + "'";
        return false;
      }
      out.sets.push_back(v);
    } else if (a == "--change-at") {
      std::string at;
      if (!value(at) || !value(v)) {
        error = "--change-at expects a frame number and name=value";
        return false;
      }
      int frame;
      if (!parseInt(at, 0, 100000000, frame) || v.find('=') == std::string::npos) {
        error = "--change-at expects a frame number and name=value, got '" + at + " " + v + "'";
        return false;
      }
      out.changes.push_back({frame, v});
    } else if (a == "--clearings") {
      if (!value(v) || !parseInt(v, 0, 10000, out.clearings)) {
        error = "--clearings expects a whole number 0..10000, got '" + v + "'";
        return false;
      }
    } else if (a == "--query") {
      if (!value(v)) return false;
      out.query = v;
    } else if (a == "--clear-at") {
      int n = 0;
      if (!value(v) || !parseInt(v, 0, 100000000, n)) {
        error = "--clear-at expects a frame number, got '" + v + "'";
        return false;
      }
      out.clearAt.push_back(n);
    } else if (a == "--pick") {
      double xy[2];
      if (!value(v) || parseNumbers(v, 2, xy) != 2 || xy[0] < 0.0 || xy[1] < 0.0) {
        error = "--pick expects x,y (window pixels from the top left), got '" + v + "'";
        return false;
      }
      out.picks.push_back({xy[0], xy[1]});
    } else if (a == "--camera") {
      if (!value(v)) return false;
      CameraPose p;
      if (!parseCameraPose(v, p)) {
        error = "--camera expects x,y,z,yaw,pitch (five numbers), got '" + v + "'";
        return false;
      }
      out.camera = p;
    } else if (a == "--time") {
      if (!value(v)) return false;
      float t;
      if (!parseFloat(v, t)) {
        error = "--time expects a number of seconds, got '" + v + "'";
        return false;
      }
      out.time = t;
    } else if (a == "--frames") {
      if (!value(v)) return false;
      if (!parseInt(v, 1, 100000000, out.frames)) {
        error = "--frames expects a whole number >= 1, got '" + v + "'";
        return false;
      }
    } else if (a == "--width" || a == "--height") {
      if (!value(v)) return false;
      int px;
      if (!parseInt(v, 1, 16384, px)) {
        error = a + " expects a size in pixels (1 to 16384), got '" + v + "'";
        return false;
      }
      (a == "--width" ? out.width : out.height) = px;
    } else if (a == "--screenshot") {
      if (!value(out.screenshot)) return false;
    } else if (a == "--stats") {
      if (!value(out.statsPath)) return false;
    } else {
      error = "unknown option '" + a + "'";
      return false;
    }
  }
  return true;
}

}  // namespace app
