// A linked GLSL ES 3.00 program from embedded shader files. The loader prepends the `#version 300 es`
// line, precision statements and the caller's #defines, resolves `#include "file"` from the embedded
// table, and reports compile and link errors with the file name and the driver's info log.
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
  // Compiles `vertexFile` and `fragmentFile` (names under shaders/) with `defines` ("NAME" or
  // "NAME VALUE"). On failure the program is empty and error() says what went wrong.
  Program(const std::string& vertexFile, const std::string& fragmentFile, const std::vector<std::string>& defines = {});
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  Program(Program&& o) noexcept;
  Program& operator=(Program&& o) noexcept;

  explicit operator bool() const { return id_ != 0; }
  const std::string& error() const { return error_; }
  const std::string& label() const { return label_; }
  GLuint id() const { return id_; }
  void use() const { glUseProgram(id_); }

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

 private:
  GLuint id_ = 0;
  std::string label_;
  std::string error_;
  mutable std::unordered_map<std::string, GLint> uniforms_;
};

}  // namespace gfx
