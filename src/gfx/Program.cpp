#include "gfx/Program.h"

#include "gfx/ShaderSources.h"

#include <glm/gtc/type_ptr.hpp>

#include <cstdio>
#include <cstring>
#include <sstream>
#include <utility>

namespace gfx {

const char* findShaderSource(const char* name) {
  for (const ShaderSource* s = kShaderSources; s->name; ++s)
    if (std::strcmp(s->name, name) == 0) return s->source;
  return nullptr;
}

namespace {

bool expandIncludes(const std::string& file, std::string& out, std::string* error, int depth) {
  const char* src = findShaderSource(file.c_str());
  if (!src) {
    if (error) *error = "shader file '" + file + "' is not among the embedded shaders (shaders/)";
    return false;
  }
  if (depth > 8) {
    if (error) *error = "shader file '" + file + "': #include nested too deep (a cycle?)";
    return false;
  }
  std::istringstream in(src);
  std::string line;
  while (std::getline(in, line)) {
    auto pos = line.find("#include");
    if (pos != std::string::npos && line.find_first_not_of(" \t") == pos) {
      auto a = line.find('"', pos), b = line.rfind('"');
      if (a == std::string::npos || b <= a) {
        if (error) *error = "shader file '" + file + "': malformed #include: " + line;
        return false;
      }
      if (!expandIncludes(line.substr(a + 1, b - a - 1), out, error, depth + 1)) return false;
      out += "\n";
    } else {
      out += line;
      out += "\n";
    }
  }
  return true;
}

GLuint compile(GLenum stage, const std::string& file, const std::string& text, std::string& error) {
  GLuint s = glCreateShader(stage);
  const char* p = text.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::string log(len > 0 ? static_cast<std::size_t>(len) : 1, '\0');
    glGetShaderInfoLog(s, len, nullptr, log.data());
    error = "shader '" + file + "' (GLSL ES 3.00) failed to compile:\n" + log.c_str();
    glDeleteShader(s);
    return 0;
  }
  return s;
}

}  // namespace

std::string Program::preprocess(const std::string& file, const std::vector<std::string>& defines, std::string* error) {
  // "#extension ..." entries must come straight after #version; the rest become #defines.
  std::string out = "#version 300 es\n";
  for (const auto& d : defines)
    if (d.rfind("#extension", 0) == 0) out += d + "\n";
  out += "precision highp float;\nprecision highp int;\nprecision highp sampler2DShadow;\n"
         "precision highp samplerCubeShadow;\n";
  for (const auto& d : defines)
    if (d.rfind("#extension", 0) != 0) out += "#define " + d + "\n";
  out += "#line 1\n";
  if (!expandIncludes(file, out, error, 0)) return {};
  return out;
}

Program::Program(const std::string& vertexFile, const std::string& fragmentFile, const std::vector<std::string>& defines)
    : label_(vertexFile + " + " + fragmentFile) {
  std::string vs = preprocess(vertexFile, defines, &error_);
  if (vs.empty()) { std::fprintf(stderr, "[shader] %s\n", error_.c_str()); return; }
  std::string fs = preprocess(fragmentFile, defines, &error_);
  if (fs.empty()) { std::fprintf(stderr, "[shader] %s\n", error_.c_str()); return; }

  GLuint v = compile(GL_VERTEX_SHADER, vertexFile, vs, error_);
  GLuint f = v ? compile(GL_FRAGMENT_SHADER, fragmentFile, fs, error_) : 0;
  if (!v || !f) {
    if (v) glDeleteShader(v);
    std::fprintf(stderr, "[shader] %s\n", error_.c_str());
    return;
  }
  GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
    std::string log(len > 0 ? static_cast<std::size_t>(len) : 1, '\0');
    glGetProgramInfoLog(p, len, nullptr, log.data());
    error_ = "program '" + label_ + "' failed to link:\n" + log.c_str();
    std::fprintf(stderr, "[shader] %s\n", error_.c_str());
    glDeleteProgram(p);
    return;
  }
  id_ = p;
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

Program::Program(Program&& o) noexcept
    : id_(std::exchange(o.id_, 0)), label_(std::move(o.label_)), error_(std::move(o.error_)),
      uniforms_(std::move(o.uniforms_)) {}

Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = std::exchange(o.id_, 0);
    label_ = std::move(o.label_);
    error_ = std::move(o.error_);
    uniforms_ = std::move(o.uniforms_);
  }
  return *this;
}

GLint Program::uniform(const char* name) const {
  auto it = uniforms_.find(name);
  if (it != uniforms_.end()) return it->second;
  GLint loc = glGetUniformLocation(id_, name);
  uniforms_.emplace(name, loc);
  return loc;
}

void Program::set(const char* name, const glm::vec2& v) const { glUniform2fv(uniform(name), 1, glm::value_ptr(v)); }
void Program::set(const char* name, const glm::vec3& v) const { glUniform3fv(uniform(name), 1, glm::value_ptr(v)); }
void Program::set(const char* name, const glm::vec4& v) const { glUniform4fv(uniform(name), 1, glm::value_ptr(v)); }
void Program::set(const char* name, const glm::mat4& m) const {
  glUniformMatrix4fv(uniform(name), 1, GL_FALSE, glm::value_ptr(m));
}
void Program::set(const char* name, const glm::mat3& m) const {
  glUniformMatrix3fv(uniform(name), 1, GL_FALSE, glm::value_ptr(m));
}
void Program::setArray(const char* name, const glm::mat4* m, int count) const {
  glUniformMatrix4fv(uniform(name), count, GL_FALSE, glm::value_ptr(m[0]));
}

}  // namespace gfx
