// The smallest program that embeds the meadow: its own GLFW window and OpenGL ES 3.0 context, its
// own orbiting camera, and its own object (a post on a wheel) that stands on the terrain, rolls
// round a circle and tramples the grass, lit and shadowed with the rest, and clears the grass under
// its base. It links grass::grass (find_package(grass CONFIG)) and uses only <grass/Meadow.h>.
// --heightmap FILE stands it on a land of one's own (a 16-bit greyscale PNG, Terrain-RGB or
// Terrarium; heightmapSize=... and heightmapRange=... say where and how high).
//   embed-native [--frames N --screenshot FILE] [--width W --height H] [--hide-post] [--heightmap FILE] [name=value ...]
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

}  // namespace

int main(int argc, char** argv) {
  int frames = 0, width = 960, height = 540;
  std::string screenshot, settings = "timeOfDay=9&cloudCover=0.2";
  bool hidePost = false;  // the post still rolls and tramples, unseen (the test tells it from its trail)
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
    else if (a.find('=') != std::string::npos) settings += "&" + a;
    else {
      std::fprintf(stderr, "embed-native: unknown argument '%s'\nusage: embed-native [--frames N --screenshot FILE] "
                           "[--width W --height H] [--hide-post] [--heightmap FILE] [name=value ...]\n", a.c_str());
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
    meadow.render(viewFrom(eye, target, static_cast<float>(w) / static_cast<float>(h)), {0, w, h}, t);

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
      meadow.destroy();
      glfwDestroyWindow(window);
      glfwTerminate();
      return code;
    }
    glfwSwapBuffers(window);
  }
  meadow.destroy();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}
