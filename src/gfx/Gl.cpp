// GL error reporting and extension queries shared by the GL layer.
#include "gfx/Gl.h"

#ifdef __EMSCRIPTEN__
#include <emscripten/html5.h>
#endif

#include <cstdio>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace gfx {

const char* glEnumName(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_FRAMEBUFFER_COMPLETE: return "GL_FRAMEBUFFER_COMPLETE";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS: return "GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    default: return "(unknown GL enum)";
  }
}

void checkGl(const char* what, const char* file, int line) {
  static std::set<std::string> reported;
  for (GLenum err = glGetError(); err != GL_NO_ERROR; err = glGetError()) {
    std::string key = std::string(file) + ":" + std::to_string(line) + ":" + std::to_string(err);
    if (reported.insert(key).second)
      std::fprintf(stderr, "[gl] %s after %s (%s:%d)\n", glEnumName(err), what, file, line);
  }
}

namespace {
std::vector<std::string>& extensionCache() {
  static std::vector<std::string> cache;
  return cache;
}
bool& extensionCacheValid() {
  static bool valid = false;
  return valid;
}
}  // namespace

void resetExtensionCache() {
  extensionCache().clear();
  extensionCacheValid() = false;
}

bool hasExtension(const char* name) {
  auto& cache = extensionCache();
  if (!extensionCacheValid()) {
    GLint n = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (GLint i = 0; i < n; ++i) {
      const char* ext = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
      if (ext) cache.emplace_back(ext);
    }
    extensionCacheValid() = true;
  }
  // WebGL names differ from GLES names ("EXT_color_buffer_float" vs "GL_EXT_color_buffer_float");
  // Emscripten reports both forms for the extensions it knows, so match either.
  for (const auto& ext : cache) {
    if (ext == name) return true;
    if (ext.size() > 3 && ext.compare(0, 3, "GL_") == 0 && ext.compare(3, std::string::npos, name) == 0) return true;
  }
  return false;
}

bool enableParallelShaderCompile() {
#ifdef __EMSCRIPTEN__
  const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = emscripten_webgl_get_current_context();
  return context && emscripten_webgl_enable_extension(context, "KHR_parallel_shader_compile");
#else
  return hasExtension("GL_KHR_parallel_shader_compile");
#endif
}

bool multiDrawAvailable() {
#ifdef __EMSCRIPTEN__
  return hasExtension("WEBGL_multi_draw");
#else
  return false;
#endif
}

bool multiDrawElementsInstanced(GLenum type, GLsizei indexCount, const GLsizei* instanceCounts, GLsizei drawCount) {
#ifdef __EMSCRIPTEN__
  static std::vector<GLsizei> counts;
  static std::vector<const GLvoid*> offsets;
  counts.assign(static_cast<std::size_t>(drawCount), indexCount);
  offsets.assign(static_cast<std::size_t>(drawCount), nullptr);
  glMultiDrawElementsInstancedWEBGL(GL_TRIANGLES, counts.data(), type, offsets.data(), instanceCounts, drawCount);
  return true;
#else
  (void)type;
  (void)indexCount;
  (void)instanceCounts;
  (void)drawCount;
  return false;
#endif
}

}  // namespace gfx
