// A linked GLSL ES 3.00 program from embedded shader files. The loader prepends the `#version 300 es`
// line, precision statements and the caller's #defines, resolves `#include "file"` from the embedded
// table, and reports compile and link errors with the file name and the driver's info log.
//
// A program is built when it is first used, not when it is constructed: a pass names every variant
// it may draw with, and only those a frame draws with are compiled (start-up compiles about half of
// them). request() starts the compile and link without waiting; where the context offers
// KHR_parallel_shader_compile the driver works on it in the background, and its status is not asked
// for until the program is used. Program::setEager(true) builds every program when it is constructed
// (for comparison and tests). A program that fails is empty: error() says why, and the first failure
// since the last resetBuildLog() is kept for the renderer to report (buildFailure()).
#pragma once

#include "gfx/Buffer.h"
#include "gfx/Gl.h"

#include <glm/glm.hpp>
#include <string>
#include <unordered_map>
#include <vector>

namespace gfx {

class Program {
 public:
  explicit Program(NoCreateT) {}
  // Names `vertexFile` and `fragmentFile` (under shaders/) with `defines` ("NAME" or "NAME VALUE");
  // compiled on first use, or now when programs are eager.
  Program(const std::string& vertexFile, const std::string& fragmentFile, const std::vector<std::string>& defines = {});
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  Program(Program&& o) noexcept;
  Program& operator=(Program&& o) noexcept;

  // True for a named program that has not failed (asks nothing of the driver: a program not yet
  // built counts as good until it is used).
  explicit operator bool() const { return !vertexFile_.empty() && !failed_; }
  // Why the program failed (empty while it has not).
  const std::string& error() const { return error_; }
  const std::string& label() const { return label_; }
  // The GL program, built if need be (0 if it failed).
  GLuint id() const;
  void use() const { glUseProgram(id()); }
  // Starts compiling and linking without waiting for the driver (idempotent).
  void request() const;
  // Whether the program is built (or failed), or the driver has finished it, without waiting.
  bool ready() const;

  GLint uniform(const char* name) const;
  void set(const char* name, int v) const { glUniform1i(uniform(name), v); }
  void set(const char* name, float v) const { glUniform1f(uniform(name), v); }
  void setUint(const char* name, unsigned v) const { glUniform1ui(uniform(name), v); }
  void set(const char* name, const glm::vec2& v) const;
  void set(const char* name, const glm::vec3& v) const;
  void set(const char* name, const glm::vec4& v) const;
  void set(const char* name, const glm::mat4& m) const;
  void set(const char* name, const glm::mat3& m) const;
  void setArray(const char* name, const glm::mat4* m, int count) const;

  // Expands #include lines; exposed for tests and for error messages.
  static std::string preprocess(const std::string& file, const std::vector<std::string>& defines, std::string* error);

  // Build every program when it is constructed (true) or when first used (false, the default).
  static void setEager(bool eager);
  static bool eager();
  // Called once per context (Renderer::create): forgets the count and the first failure, and asks
  // for KHR_parallel_shader_compile.
  static void resetBuildLog();
  // Whether this context compiles in the background (KHR_parallel_shader_compile): then ready()
  // can be true before a program is used.
  static bool compilesInBackground();
  // Programs whose compile was started since resetBuildLog().
  static int compiledCount();
  // The first build failure since resetBuildLog() (empty if none).
  static const std::string& buildFailure();

 private:
  void finish() const;
  void fail(std::string message) const;

  std::string vertexFile_, fragmentFile_;
  std::vector<std::string> defines_;
  std::string label_;
  // Built on first use; mutable because passes hold their programs as const references.
  mutable GLuint id_ = 0;
  mutable GLuint vertexShader_ = 0, fragmentShader_ = 0;  // while the driver compiles
  mutable bool started_ = false, finished_ = false, failed_ = false;
  mutable std::string error_;
  mutable std::unordered_map<std::string, GLint> uniforms_;
};

// The programs a frame draws with, as the passes list them (Renderer::prepare).
using ProgramList = std::vector<const Program*>;

}  // namespace gfx
