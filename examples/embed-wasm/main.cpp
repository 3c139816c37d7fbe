// The meadow in a WebAssembly program of its own: it creates its own WebGL2 context on its own
// canvas, runs its own loop and flies its own camera along a slow line over the hills, linking the
// grass package built with Emscripten (find_package(grass CONFIG)) and using only <grass/Meadow.h>.
// The page (index.html) shows the canvas; the program sets document.title to "ready <frames>" as
// it draws, and to "error: ..." when it cannot. With ?frames=N in the page's address it stops
// after N frames and says "done N" (the canvas keeps the last picture), for screenshots.
#include <grass/Meadow.h>

#include <GLES3/gl3.h>
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

grass::Meadow* meadow = nullptr;
int frame = 0;
int stopAt = 0;  // 0: never

// A look-at view (column-major, world to eye) and a perspective projection, by hand: this
// program needs no maths library.
grass::View viewAt(double ex, double ey, double ez, double yaw, double pitch, double aspect) {
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  const double f[3] = {cp * sy, sp, -cp * cy};        // forward
  const double r[3] = {cy, 0.0, sy};                  // right
  const double u[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};  // up
  grass::View v;
  for (int i = 0; i < 3; ++i) {
    v.view[i * 4 + 0] = r[i];
    v.view[i * 4 + 1] = u[i];
    v.view[i * 4 + 2] = -f[i];
    v.view[i * 4 + 3] = 0.0;
  }
  v.view[12] = -(r[0] * ex + r[1] * ey + r[2] * ez);
  v.view[13] = -(u[0] * ex + u[1] * ey + u[2] * ez);
  v.view[14] = f[0] * ex + f[1] * ey + f[2] * ez;
  v.view[15] = 1.0;
  const double n = 0.1, fa = 5000.0, t = 1.0 / std::tan(0.5 * 60.0 * 3.14159265358979 / 180.0);
  for (float& p : v.projection) p = 0.0f;
  v.projection[0] = static_cast<float>(t / aspect);
  v.projection[5] = static_cast<float>(t);
  v.projection[10] = static_cast<float>((fa + n) / (n - fa));
  v.projection[11] = -1.0f;
  v.projection[14] = static_cast<float>(2.0 * fa * n / (n - fa));
  return v;
}

void tick() {
  if (stopAt > 0 && frame >= stopAt) return;
  int w = 0, h = 0;
  emscripten_get_canvas_element_size("#canvas", &w, &h);
  const double t = frame / 30.0;  // a fixed step: the same pictures on every machine
  const double x = -20.0 + t * 2.0, z = 10.0;
  meadow->render(viewAt(x, meadow->heightAt(x, z) + 2.5, z, 0.6, -0.12, static_cast<double>(w) / h), {0, w, h}, t);
  ++frame;
  if (frame == stopAt) EM_ASM({ document.title = 'done ' + $0; }, frame);
  else EM_ASM({ document.title = 'ready ' + $0; }, frame);
}

}  // namespace

int main() {
  stopAt = EM_ASM_INT({ return Number(new URLSearchParams(location.search).get('frames')) | 0; });
  EmscriptenWebGLContextAttributes attrs;
  emscripten_webgl_init_context_attributes(&attrs);
  attrs.majorVersion = 2;
  attrs.minorVersion = 0;
  attrs.preserveDrawingBuffer = EM_TRUE;  // the page can be captured between frames
  const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE context = emscripten_webgl_create_context("#canvas", &attrs);
  if (context <= 0) {
    EM_ASM({ document.title = 'error: no WebGL2 context'; });
    return 1;
  }
  emscripten_webgl_make_context_current(context);
  meadow = new grass::Meadow();
  meadow->set("timeOfDay=17&bladeCount=120000&cloudCover=0.4");
  std::string error;
  if (!meadow->create(&error)) {
    EM_ASM({ document.title = 'error: ' + UTF8ToString($0); }, error.c_str());
    return 1;
  }
  emscripten_set_main_loop(tick, 0, false);
  return 0;
}
