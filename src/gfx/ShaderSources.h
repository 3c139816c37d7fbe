// The table of shader files embedded at build time by cmake/EmbedShaders.cmake.
#pragma once

namespace gfx {

struct ShaderSource {
  const char* name;    // file name under shaders/, e.g. "grass.vert"
  const char* source;  // its text
};

// Terminated by {nullptr, nullptr}.
extern const ShaderSource kShaderSources[];

// The text of an embedded shader file, or nullptr.
const char* findShaderSource(const char* name);

}  // namespace gfx
