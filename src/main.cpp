// Builds the App from the command line and hands it to the platform's loop; nothing else.
#include "app/App.h"
#include "app/CommandLine.h"
#include "platform/Platform.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  app::CommandLine cmd;
  std::string error;
  if (!app::parseCommandLine(std::vector<std::string>(argv + 1, argv + argc), cmd, error)) {
    std::fprintf(stderr, "grass: %s\n%s", error.c_str(), app::usageText());
    return 2;
  }
  if (cmd.help) {
    std::printf("%s", app::usageText());
    return 0;
  }
  // On the heap: on the web, run() hands control to the browser's loop and never returns, and the
  // App must outlive main()'s frame.
  auto application = std::make_unique<app::App>();
  if (!cmd.query.empty()) application->applySettings(cmd.query, true);
  for (const auto& s : cmd.sets) application->applySettings(s, false);
  if (cmd.camera) application->setCamera(*cmd.camera);
  if (cmd.time) application->freeze(*cmd.time);
  application->setEagerShaders(cmd.eagerShaders);
  application->meadow().setProgressiveStart(cmd.progressiveStart);
  application->meadow().setStartLog(cmd.startLog);
  application->setTouchUi(cmd.touch);
  application->setCameraPath(cmd.walkPath     ? app::App::CameraPath::Walk
                             : cmd.cameraPath ? app::App::CameraPath::Circle
                                              : app::App::CameraPath::None);
  return platform::run(*application, cmd);
}
