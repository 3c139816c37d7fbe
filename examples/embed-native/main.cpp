// The smallest program that embeds the meadow: its own GLFW window and OpenGL ES 3.0 context, its
// own orbiting camera, and its own object (a post on a wheel) that stands on the terrain, rolls
// round a circle and tramples the grass, lit and shadowed with the rest, and clears the grass under
// its base. It links grass::grass (find_package(grass CONFIG)) and uses only <grass/Meadow.h>.
// --heightmap FILE stands it on a land of one's own (a 16-bit greyscale PNG, Terrain-RGB or
// Terrarium; heightmapSize=... and heightmapRange=... say where and how high).
// After the meadow it draws a thing with GL of its own: a yellow marker at the circle's centre,
// its foot sunk in the ground, depth-tested against the meadow's depth (grass::Target::depth), so
// the grass in front of it hides its foot. --no-depth draws it without the meadow's depth (over
// everything), --no-marker not at all.
//   embed-native [--frames N --screenshot FILE] [--width W --height H] [--hide-post] [--heightmap FILE]
//                [--no-depth] [--no-marker] [name=value ...]
#include <grass/Meadow.h>

#include <GLES3/gl3.h>
#include <GLFW/glfw3.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

// A box of half-extents (hx, hy, hz) with its base at y = 0: 24 vertices, a normal per face.
void addBox(std::vector<float>& p, std::vector<float>& n, std::vector<std::uint32_t>& idx, float hx, float hy, float hz) {
  const float s[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& f : s) {
    const glm::vec3 nf(f[0], f[1], f[2]);
    const glm::vec3 u = std::abs(nf.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0), v = glm::cross(nf, u);
    const auto base = static_cast<std::uint32_t>(p.size() / 3);
    for (int k = 0; k < 4; ++k) {
      const glm::vec3 c = nf + u * (k == 1 || k == 2 ? 1.0f : -1.0f) + v * (k >= 2 ? 1.0f : -1.0f);
      p.insert(p.end(), {c.x * hx, (c.y + 1.0f) * hy, c.z * hz});
      n.insert(n.end(), {nf.x, nf.y, nf.z});
    }
    // Counter-clockwise seen from outside.
    if (glm::dot(glm::cross(u, v), nf) > 0) idx.insert(idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    else idx.insert(idx.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
  }
}

grass::View viewFrom(const glm::dvec3& eye, const glm::dvec3& target, float aspect) {
  const glm::dmat4 v = glm::lookAt(eye, target, glm::dvec3(0, 1, 0));
  const glm::mat4 p = glm::perspective(glm::radians(55.0f), aspect, 0.1f, 5000.0f);
  grass::View out;
  for (int i = 0; i < 16; ++i) {
    out.view[i] = (&v[0][0])[i];
    out.projection[i] = (&p[0][0])[i];
  }
  return out;
}

// The program's own GL: one flat-coloured box drawn with its own shader, as any renderer of the
// caller's would draw after the meadow.
struct Marker {
  GLuint program = 0, vao = 0, vbo = 0, ibo = 0;
  GLsizei count = 0;
  GLint mvp = -1;

  static GLuint compile(GLenum type, const char* src) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[1024] = {0};
      glGetShaderInfoLog(s, sizeof log, nullptr, log);
      std::fprintf(stderr, "embed-native: the marker's shader: %s\n", log);
    }
    return s;
  }
  bool create() {
    const char* vs = "#version 300 es\nlayout(location = 0) in vec3 aPos;\nuniform mat4 uMvp;\n"
                     "void main() { gl_Position = uMvp * vec4(aPos, 1.0); }\n";
    const char* fs = "#version 300 es\nprecision mediump float;\nout vec4 outColor;\n"
                     "void main() { outColor = vec4(1.0, 0.85, 0.0, 1.0); }\n";
    program = glCreateProgram();
    const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
    glAttachShader(program, v);
    glAttachShader(program, f);
    glLinkProgram(program);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) return false;
    mvp = glGetUniformLocation(program, "uMvp");
    std::vector<float> pos, nrm;
    std::vector<std::uint32_t> idx;
    addBox(pos, nrm, idx, 0.2f, 0.7f, 0.2f);  // 0.4 x 1.4 x 0.4 m, its base at y = 0
    count = static_cast<GLsizei>(idx.size());
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(pos.size() * sizeof(float)), pos.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glGenBuffers(1, &ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * 4), idx.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    return true;
  }
  // Drawn with the meadow's view and projection (world space is fine this near the origin).
  void draw(const grass::View& view, const glm::dvec3& at, bool depthTest) const {
    glm::dmat4 v, p;
    for (int i = 0; i < 16; ++i) {
      (&v[0][0])[i] = view.view[i];
      (&p[0][0])[i] = view.projection[i];
    }
    const glm::mat4 m = glm::mat4(p * v * glm::translate(glm::dmat4(1.0), at));
    if (depthTest) glEnable(GL_DEPTH_TEST);
    else glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glUseProgram(program);
    glUniformMatrix4fv(mvp, 1, GL_FALSE, &m[0][0]);
    glBindVertexArray(vao);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_DEPTH_TEST);
  }
  void destroy() {
    glDeleteBuffers(1, &vbo);
    glDeleteBuffers(1, &ibo);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program);
  }
};

}  // namespace

int main(int argc, char** argv) {
  int frames = 0, width = 960, height = 540;
  std::string screenshot, settings = "timeOfDay=9&cloudCover=0.2";
  bool hidePost = false;  // the post still rolls and tramples, unseen (the test tells it from its trail)
  bool depth = true, marker = true;
  std::string heightmap;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--frames" && more) frames = std::atoi(argv[++i]);
    else if (a == "--screenshot" && more) screenshot = argv[++i];
    else if (a == "--width" && more) width = std::atoi(argv[++i]);
    else if (a == "--height" && more) height = std::atoi(argv[++i]);
    else if (a == "--hide-post") hidePost = true;
    else if (a == "--heightmap" && more) heightmap = argv[++i];
    else if (a == "--no-depth") depth = false;
    else if (a == "--no-marker") marker = false;
    else if (a.find('=') != std::string::npos) settings += "&" + a;
    else {
      std::fprintf(stderr, "embed-native: unknown argument '%s'\nusage: embed-native [--frames N --screenshot FILE] "
                           "[--width W --height H] [--hide-post] [--heightmap FILE] [--no-depth] [--no-marker] [name=value ...]\n",
                   a.c_str());
      return 2;
    }
  }
  if (frames < 0 || width < 16 || height < 16 || (!screenshot.empty() && frames < 1)) {
    std::fprintf(stderr, "embed-native: --frames must be at least 1 with --screenshot, sizes at least 16\n");
    return 2;
  }

  // The window and the context are the program's own.
  if (!glfwInit()) return std::fprintf(stderr, "embed-native: GLFW could not initialise\n"), 1;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  GLFWwindow* window = glfwCreateWindow(width, height, "A meadow of one's own", nullptr, nullptr);
  if (!window) return std::fprintf(stderr, "embed-native: no OpenGL ES 3.0 window\n"), glfwTerminate(), 1;
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);

  grass::Meadow meadow;
  for (const std::string& w : meadow.set(settings)) std::fprintf(stderr, "embed-native: %s\n", w.c_str());
  meadow.settings().ui = false;
  std::string error;
  if (!meadow.create(&error)) return std::fprintf(stderr, "embed-native: %s\n", error.c_str()), 1;
  if (!heightmap.empty()) {
    // The program reads its file; the library decodes the bytes and says what it made of them.
    std::vector<std::uint8_t> bytes;
    if (std::FILE* f = std::fopen(heightmap.c_str(), "rb")) {
      std::uint8_t buf[65536];
      for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes.insert(bytes.end(), buf, buf + n);
      std::fclose(f);
    } else {
      return std::fprintf(stderr, "embed-native: cannot read %s\n", heightmap.c_str()), 1;
    }
    std::vector<std::string> warnings;
    error = meadow.setHeightmapPng(bytes.data(), bytes.size(), heightmap, &warnings);
    for (const std::string& w : warnings) std::fprintf(stderr, "embed-native: %s\n", w.c_str());
    if (!error.empty()) return std::fprintf(stderr, "embed-native: %s\n", error.c_str()), 1;
  }

  // The object: a post on a wide base, weathered red.
  std::vector<float> pos, nrm;
  std::vector<std::uint32_t> idx;
  addBox(pos, nrm, idx, 0.45f, 0.12f, 0.45f);
  const std::size_t base = pos.size();
  addBox(pos, nrm, idx, 0.15f, 0.9f, 0.15f);
  for (std::size_t i = base + 1; i < pos.size(); i += 3) pos[i] += 0.24f;  // the post stands on the base
  grass::MeshDesc desc;
  desc.positions = pos.data();
  desc.normals = nrm.data();
  desc.vertexCount = static_cast<int>(pos.size() / 3);
  desc.indices = idx.data();
  desc.indexCount = static_cast<int>(idx.size());
  desc.albedo = {0.75f, 0.12f, 0.08f};
  desc.roughness = 0.5f;
  const grass::MeshId post = meadow.addMesh(desc, &error);
  if (!post) return std::fprintf(stderr, "embed-native: %s\n", error.c_str()), 1;
  meadow.setMeshVisible(post, !hidePost);
  Marker own;
  if (marker && !own.create()) return std::fprintf(stderr, "embed-native: the marker's program did not link\n"), 1;

  for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
    glfwPollEvents();
    // A fixed step, so a screenshot after N frames is the same picture on every machine.
    const double t = frame / 30.0;
    int w = width, h = height;
    glfwGetFramebufferSize(window, &w, &h);
    // The object rolls round a circle of 3 m at 1 m/s, standing on the ground.
    const double a = t / 3.0;
    const double ox = 3.0 * std::cos(a), oz = 3.0 * std::sin(a);
    glm::dmat4 model = glm::translate(glm::dmat4(1.0), glm::dvec3(ox, meadow.heightAt(ox, oz), oz));
    model = glm::rotate(model, -a, glm::dvec3(0, 1, 0));
    meadow.setMeshTransform(post, &model[0][0]);
    const grass::Trampler feet{1, ox, oz, 0.8f};
    meadow.setTramplers(&feet, 1);
    // The camera orbits the circle's centre, 9 m out and 3 m above the ground, looking at the post.
    const double c = 0.8 + t * 0.05;
    const double cx = 9.0 * std::cos(c), cz = 9.0 * std::sin(c);
    const glm::dvec3 eye(cx, meadow.heightAt(cx, cz) + 3.0, cz), target(ox, meadow.heightAt(ox, oz) + 0.6, oz);
    const grass::View view = viewFrom(eye, target, static_cast<float>(w) / static_cast<float>(h));
    meadow.render(view, {0, w, h, depth}, t);
    // The program's own thing after the meadow, in the meadow's depth: its foot sunk 0.3 m into the
    // ground at the circle's centre. (Without the meadow's depth the framebuffer's depth is cleared.)
    if (marker) {
      if (!depth) {
        glDepthMask(GL_TRUE);
        glClear(GL_DEPTH_BUFFER_BIT);
      }
      own.draw(view, glm::dvec3(0.0, meadow.heightAt(0.0, 0.0) - 0.3, 0.0), true);
    }

    if (frames > 0 && frame + 1 >= frames) {
      int code = 0;
      if (!screenshot.empty()) {
        std::vector<unsigned char> rgba(static_cast<std::size_t>(w) * h * 4);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        stbi_flip_vertically_on_write(1);
        if (!stbi_write_png(screenshot.c_str(), w, h, 4, rgba.data(), w * 4)) {
          std::fprintf(stderr, "embed-native: could not write %s\n", screenshot.c_str());
          code = 1;
        }
      }
      if (!meadow.error().empty()) std::fprintf(stderr, "embed-native: %s\n", meadow.error().c_str()), code = 1;
      std::printf("%s\n", meadow.statsJson().c_str());
      if (marker) own.destroy();
      meadow.destroy();
      glfwDestroyWindow(window);
      glfwTerminate();
      return code;
    }
    glfwSwapBuffers(window);
  }
  if (marker) own.destroy();
  meadow.destroy();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}
