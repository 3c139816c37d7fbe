#include "gfx/Program.h"

#include "gfx/ShaderSources.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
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

// Reads a shader's info log after a failed compile.
std::string shaderLog(GLuint s) {
  GLint len = 0;
  glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
  std::string log(len > 0 ? static_cast<std::size_t>(len) : 1, '\0');
  glGetShaderInfoLog(s, len, nullptr, log.data());
  return log.c_str();
}

GLuint startCompile(GLenum stage, const std::string& text) {
  GLuint s = glCreateShader(stage);
  const char* p = text.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  return s;
}

// What every program shares: the build mode, and this context's count and first failure.
struct BuildLog {
  bool eager = false;
  bool parallel = false;  // KHR_parallel_shader_compile enabled
  int compiled = 0;
  std::string failure;
};
BuildLog& buildLog() {
  static BuildLog log;
  return log;
}

}  // namespace

std::string Program::preprocess(const std::string& file, const std::vector<std::string>& defines, std::string* error) {
  // "#extension ..." entries must come straight after #version; the rest become #defines.
  std::string out = "#version 300 es\n";
  for (const auto& d : defines)
    if (d.rfind("#extension", 0) == 0) out += d + "\n";
  // Every sampler type at highp: OpenGL ES gives a fragment shader's sampler2D and samplerCube lowp
  // by default, and drivers that honour it (Mesa's, phones') return their texels at 16 bits or
  // fewer, which reads a 24-bit depth of 0.9999 as 1 and a float texture's heights coarsely.
  out += "precision highp float;\nprecision highp int;\nprecision highp sampler2D;\nprecision highp samplerCube;\n"
         "precision highp sampler2DArray;\nprecision highp sampler3D;\nprecision highp isampler2D;\n"
         "precision highp usampler2D;\nprecision highp sampler2DShadow;\nprecision highp samplerCubeShadow;\n"
         "precision highp sampler2DArrayShadow;\n";
  for (const auto& d : defines)
    if (d.rfind("#extension", 0) != 0) out += "#define " + d + "\n";
  out += "#line 1\n";
  if (!expandIncludes(file, out, error, 0)) return {};
  return out;
}

Program::Program(const std::string& vertexFile, const std::string& fragmentFile, const std::vector<std::string>& defines)
    : vertexFile_(vertexFile), fragmentFile_(fragmentFile), defines_(defines), label_(vertexFile + " + " + fragmentFile) {
  if (buildLog().eager) id();
}

void Program::setEager(bool eager) { buildLog().eager = eager; }
bool Program::eager() { return buildLog().eager; }
bool Program::compilesInBackground() { return buildLog().parallel; }
int Program::compiledCount() { return buildLog().compiled; }
const std::string& Program::buildFailure() { return buildLog().failure; }

void Program::resetBuildLog() {
  BuildLog& log = buildLog();
  log.compiled = 0;
  log.failure.clear();
  log.parallel = enableParallelShaderCompile();
}

void Program::fail(std::string message) const {
  error_ = std::move(message);
  failed_ = finished_ = true;
  std::fprintf(stderr, "[shader] %s\n", error_.c_str());
  if (buildLog().failure.empty()) buildLog().failure = error_;
}

void Program::request() const {
  if (started_ || vertexFile_.empty()) return;
  started_ = true;
  buildLog().compiled += 1;
  std::string error;
  const std::string vs = preprocess(vertexFile_, defines_, &error);
  const std::string fs = vs.empty() ? std::string() : preprocess(fragmentFile_, defines_, &error);
  if (vs.empty() || fs.empty()) {
    fail(error);
    return;
  }
  // Compile and link without asking for any status: with KHR_parallel_shader_compile (and in
  // browsers, whose GPU process works while the page runs on) this does not wait for the driver.
  vertexShader_ = startCompile(GL_VERTEX_SHADER, vs);
  fragmentShader_ = startCompile(GL_FRAGMENT_SHADER, fs);
  id_ = glCreateProgram();
  glAttachShader(id_, vertexShader_);
  glAttachShader(id_, fragmentShader_);
  glLinkProgram(id_);
}

bool Program::ready() const {
  if (vertexFile_.empty()) return true;  // not named (yet): nothing to build or wait for
  request();
  if (finished_) return true;
  if (!buildLog().parallel) return false;
  GLint done = 0;
  glGetProgramiv(id_, kCompletionStatusKhr, &done);
  return done != 0;
}

void Program::finish() const {
  request();
  if (finished_) return;
  finished_ = true;
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    // The shaders' logs name the line; the link log explains interface mismatches.
    std::string message;
    const std::pair<GLuint, const std::string*> stages[] = {{vertexShader_, &vertexFile_}, {fragmentShader_, &fragmentFile_}};
    for (const auto& [shader, file] : stages) {
      GLint compiled = 0;
      glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
      if (!compiled && message.empty())
        message = "shader '" + *file + "' (GLSL ES 3.00) failed to compile:\n" + shaderLog(shader);
    }
    if (message.empty()) {
      GLint len = 0;
      glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &len);
      std::string log(len > 0 ? static_cast<std::size_t>(len) : 1, '\0');
      glGetProgramInfoLog(id_, len, nullptr, log.data());
      message = "program '" + label_ + "' failed to link:\n" + log.c_str();
    }
    glDeleteProgram(id_);
    id_ = 0;
    fail(message);
  } else {
    // Every uniform's location now, in one go: a later first look-up in the middle of a frame
    // would wait until the browser's GPU process has drawn everything queued before it.
    GLint count = 0, longest = 0;
    glGetProgramiv(id_, GL_ACTIVE_UNIFORMS, &count);
    glGetProgramiv(id_, GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
    std::vector<char> name(static_cast<std::size_t>(std::max(longest, 1)) + 1);
    for (GLint i = 0; i < count; ++i) {
      GLsizei length = 0;
      GLint size = 0;
      GLenum type = 0;
      glGetActiveUniform(id_, static_cast<GLuint>(i), static_cast<GLsizei>(name.size()), &length, &size, &type, name.data());
      std::string n(name.data(), static_cast<std::size_t>(length));
      if (n.size() > 3 && n.compare(n.size() - 3, 3, "[0]") == 0) n.resize(n.size() - 3);  // arrays by their name
      uniforms_.emplace(n, glGetUniformLocation(id_, n.c_str()));
    }
  }
  glDeleteShader(vertexShader_);
  glDeleteShader(fragmentShader_);
  vertexShader_ = fragmentShader_ = 0;
}

GLuint Program::id() const {
  finish();
  return id_;
}

Program::~Program() {
  if (vertexShader_) glDeleteShader(vertexShader_);
  if (fragmentShader_) glDeleteShader(fragmentShader_);
  if (id_) glDeleteProgram(id_);
}

Program::Program(Program&& o) noexcept { *this = std::move(o); }

Program& Program::operator=(Program&& o) noexcept {
  if (this != &o) {
    if (vertexShader_) glDeleteShader(vertexShader_);
    if (fragmentShader_) glDeleteShader(fragmentShader_);
    if (id_) glDeleteProgram(id_);
    vertexFile_ = std::move(o.vertexFile_);
    fragmentFile_ = std::move(o.fragmentFile_);
    defines_ = std::move(o.defines_);
    label_ = std::move(o.label_);
    id_ = std::exchange(o.id_, 0);
    vertexShader_ = std::exchange(o.vertexShader_, 0);
    fragmentShader_ = std::exchange(o.fragmentShader_, 0);
    started_ = std::exchange(o.started_, false);
    finished_ = std::exchange(o.finished_, false);
    failed_ = std::exchange(o.failed_, false);
    error_ = std::move(o.error_);
    uniforms_ = std::move(o.uniforms_);
    o.vertexFile_.clear();  // the moved-from program is empty
  }
  return *this;
}

GLint Program::uniform(const char* name) const {
  if (!id()) return -1;  // failed: glUniform* ignores location -1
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
