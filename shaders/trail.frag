// The trampling trail (scene/Trail.h): one texel per patch of ground around the camera, holding the
// push (direction away from the feet times strength 0..1) of the blades there. Reads last frame's
// trail shifted by the whole texels the window moved, lets it spring back, and stamps each
// trampler's path since last frame (a capsule, so fast walking leaves no gaps). The stronger push
// wins, so a trampler that stands still keeps a steady trail.
uniform highp sampler2D uPrevious;
uniform ivec2 uShift;        // texels the window moved since last frame
uniform float uDecay;        // what is left of a push after this frame's clock time
uniform vec2 uOrigin;        // world x, z of texel (0, 0)'s corner
uniform float uTexel;        // metres per texel
const int kMaxStamps = 8;    // render/TrailPass.h
uniform int uStampCount;
uniform vec2 uFootFrom[kMaxStamps];  // each trampler's path this frame (render space x, z)
uniform vec2 uFootTo[kMaxStamps];
uniform float uRadius[kMaxStamps];
out vec4 outPush;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  ivec2 src = t + uShift;
  ivec2 size = textureSize(uPrevious, 0);
  vec2 push = vec2(0.0);
  if (all(greaterThanEqual(src, ivec2(0))) && all(lessThan(src, size))) push = texelFetch(uPrevious, src, 0).rg * uDecay;

  vec2 p = uOrigin + (vec2(t) + 0.5) * uTexel;
  for (int i = 0; i < kMaxStamps; ++i) {
    if (i >= uStampCount) break;
    vec2 seg = uFootTo[i] - uFootFrom[i];
    float len2 = dot(seg, seg);
    vec2 closest = uFootFrom[i] + seg * (len2 > 1e-8 ? clamp(dot(p - uFootFrom[i], seg) / len2, 0.0, 1.0) : 0.0);
    vec2 away = p - closest;
    float d = length(away);
    float strength = 1.0 - smoothstep(0.45 * uRadius[i], uRadius[i], d);
    // Right under the feet the blades are flattened; which way hardly matters, so take the walk's.
    vec2 dir = d > 0.02 ? away / d : (len2 > 1e-8 ? seg / sqrt(len2) : vec2(0.0));
    vec2 stamp = dir * strength;
    if (dot(stamp, stamp) > dot(push, push)) push = stamp;
  }
  outPush = vec4(push, 0.0, 1.0);
}
