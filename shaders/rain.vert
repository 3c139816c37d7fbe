// The rain's streaks (render/RainPass.h): six vertices a drop, from gl_VertexID alone. Drop k is a
// hashed point of the box of air round the camera, moved by the rain's velocity on the clock
// (uBoxShift) and wrapped into the box; its streak runs from where it was uStreak seconds ago to
// where it is, a quad across the streak on screen as wide as the drop at its distance, at least a
// pixel (below that its coverage fades instead), half a pixel wider each side for a soft edge. Lit
// by the sky's light from all round (sky.glsl); fades out towards the box's walls and near the eye.
#include "common.glsl"
#include "sky.glsl"

uniform mat4 uViewProj;
uniform vec3 uBoxShift;     // the drops' fall less the camera's place in the world, wrapped to the box
uniform float uBox;         // metres a side
uniform vec3 uVelocity;     // metres a second: the fall and the wind's drift
uniform float uStreak;      // seconds of fall a streak shows
uniform vec2 uViewport;     // pixels
uniform float uPixelAngle;  // radians a pixel takes of the view

flat out vec4 vColour;      // tone-mapped, gamma-encoded; alpha the drop's opacity
flat out float vWidth;      // the streak's drawn width in pixels
out float vAcross;          // pixels from the streak's centre line
out float vAlong;           // 0 at the drop, 1 at the streak's tail

const float kDropWidth = 0.004;  // metres: a drop with the blur of its fall
const float kOpacity = 0.55;     // a drop is clear water: the sky through it, bent

void main() {
  int drop = gl_VertexID / 6;
  int corner = gl_VertexID - drop * 6;
  uint h = hash32(uint(drop) * 9781u + 6271u);
  vec3 base = vec3(unitFloat(h), unitFloat(hash32(h + 1u)), unitFloat(hash32(h + 2u))) * uBox;
  vec3 q = mod(base + uBoxShift, uBox) - 0.5 * uBox;  // from the camera
  vec3 head = uCameraPos + q;
  vec3 tail = head - uVelocity * uStreak;
  vec4 a = uViewProj * vec4(head, 1.0);
  vec4 b = uViewProj * vec4(tail, 1.0);
  float dist = length(q);
  vColour = vec4(0.0);
  vWidth = 1.0;
  vAcross = 0.0;
  vAlong = 0.0;
  if (a.w < 0.2 || b.w < 0.2) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // behind the eye or against it: outside the view
    return;
  }
  vec2 half_ = 0.5 * uViewport;
  vec2 pa = a.xy / a.w * half_, pb = b.xy / b.w * half_;
  vec2 along = pb - pa;
  float len = length(along);
  vec2 dir = len > 1e-3 ? along / len : vec2(0.0, -1.0);
  vec2 across = vec2(-dir.y, dir.x);
  float widthPx = kDropWidth / (uPixelAngle * a.w);
  float drawn = max(widthPx, 1.0);
  bool atTail = corner == 2 || corner == 4 || corner == 5;
  float side = (corner == 1 || corner == 2 || corner == 4) ? 1.0 : -1.0;
  vec4 c = atTail ? b : a;
  // A streak seen end-on is at least a pixel long.
  vec2 offset = across * (side * 0.5 * (drawn + 1.0)) + (atTail ? dir * max(1.0 - len, 0.0) : vec2(0.0));
  c.xy += offset / half_ * c.w;
  gl_Position = c;
  float fade = (1.0 - smoothstep(0.3 * uBox, 0.5 * uBox, dist)) * smoothstep(0.3, 1.2, dist);
  vec3 light = skyAmbient() * 1.5;
  // Thinner than a pixel, a streak fades with its width, but no further than a third: the eye
  // picks out a moving streak that a still picture's coverage would lose.
  vColour = vec4(pow(acesFilm(light), vec3(1.0 / 2.2)), kOpacity * clamp(widthPx, 0.35, 1.0) * fade);
  vWidth = drawn;
  vAcross = side * 0.5 * (drawn + 1.0);
  vAlong = atTail ? 1.0 : 0.0;
}
