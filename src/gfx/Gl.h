// The only header that includes OpenGL. Both targets speak OpenGL ES 3.0 (WebGL2 in the browser, a
// GLES 3.0 context from Mesa or the driver natively), so the same calls and GLSL ES 3.00 work on both.
// GL errors are checked after calls in native debug builds only (glGetError stalls; WebGL logs its own).
#pragma once

#include <GLES3/gl3.h>
#include <GLES2/gl2ext.h>

#include <string>

#ifdef __EMSCRIPTEN__
// WEBGL_multi_draw, implemented by Emscripten's WebGL library (webgl/webgl1_ext.h declares it too,
// but that header clashes with GLES2/gl2ext.h).
extern "C" void glMultiDrawElementsInstancedWEBGL(GLenum mode, const GLsizei* counts, GLenum type,
                                                  const GLvoid* const* offsets, const GLsizei* instanceCounts,
                                                  GLsizei drawCount);
#endif

namespace gfx {

// Many instanced draws of one index buffer in one call (WEBGL_multi_draw, which gives the shader
// gl_DrawID). Available in browsers that have the extension; natively (GLES 3.0) never, and
// callers draw one by one. Returns false when it could not draw.
bool multiDrawAvailable();
bool multiDrawElementsInstanced(GLenum type, GLsizei indexCount, const GLsizei* instanceCounts, GLsizei drawCount);

// Reports (once per site and code) a GL error left by the call named `what`. Compiled to nothing in
// release and on the web.
void checkGl(const char* what, const char* file, int line);

// Human-readable name of a GL enum, for error messages.
const char* glEnumName(GLenum e);

// True if the context lists the named extension (queried once per context).
bool hasExtension(const char* name);
void resetExtensionCache();

// KHR_parallel_shader_compile: the driver compiles and links in the background, and
// GL_COMPLETION_STATUS_KHR asks without waiting whether it is done. Enables it where WebGL needs an
// extension enabled before use (Emscripten 3.1.6 does not do it for this one). Per context.
bool enableParallelShaderCompile();
constexpr GLenum kCompletionStatusKhr = 0x91B1;  // GL_COMPLETION_STATUS_KHR

}  // namespace gfx

#if defined(GRASS_DEBUG_GL) && GRASS_DEBUG_GL && !defined(__EMSCRIPTEN__)
#define GL_CHECK(what) ::gfx::checkGl(what, __FILE__, __LINE__)
#else
#define GL_CHECK(what) ((void)0)
#endif
