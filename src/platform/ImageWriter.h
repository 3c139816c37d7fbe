// PNG output for native screenshots (stb_image_write from Debian's libstb-dev).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace platform {

bool writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba,
              std::string& error);

}  // namespace platform
