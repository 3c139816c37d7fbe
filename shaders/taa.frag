// TAA resolve. The scene was drawn with a sub-pixel jitter (scene/Jitter.h); here each pixel finds
// where it was in the previous frame (its depth and the previous unjittered view-projection),
// reads the accumulated history there, clamps that history to the colour range of this frame's
// 3x3 neighbourhood (a variance box in YCoCg, inside the min/max box), and blends in the new
// sample. The clamp rejects stale history where blades moved in the wind or something was
// uncovered (disocclusion); history that falls outside the screen is dropped.
in vec2 vUV;
out vec4 outColor;

uniform sampler2D uCurrent;  // this frame's lit scene, jittered
uniform sampler2D uHistory;  // the previous resolve
uniform sampler2D uDepth;    // this frame's G-buffer depth
uniform mat4 uReproject;     // this frame's clip space (unjittered) -> the previous frame's
uniform float uBlend;        // weight of the new frame; 1 starts the history over

const float kVarianceGamma = 1.25;

vec3 toYCoCg(vec3 c) {
  return vec3(dot(c, vec3(0.25, 0.5, 0.25)), dot(c, vec3(0.5, 0.0, -0.5)), dot(c, vec3(-0.25, 0.5, -0.25)));
}
vec3 fromYCoCg(vec3 c) { return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z); }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(uCurrent, 0) - 1;
  vec3 current = vec3(0.0), m1 = vec3(0.0), m2 = vec3(0.0), lo = vec3(1e9), hi = vec3(-1e9);
  float nearest = 1.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) {
      ivec2 q = clamp(p + ivec2(x, y), ivec2(0), last);
      vec3 c = toYCoCg(texelFetch(uCurrent, q, 0).rgb);
      if (x == 0 && y == 0) current = c;
      m1 += c;
      m2 += c * c;
      lo = min(lo, c);
      hi = max(hi, c);
      // The nearest depth around: thin blades in front carry their motion onto their edges.
      nearest = min(nearest, texelFetch(uDepth, q, 0).r);
    }
  vec3 mean = m1 / 9.0;
  vec3 sigma = sqrt(max(m2 / 9.0 - mean * mean, 0.0));
  vec3 boxLo = max(lo, mean - kVarianceGamma * sigma);
  vec3 boxHi = min(hi, mean + kVarianceGamma * sigma);

  vec4 previous = uReproject * vec4(vUV * 2.0 - 1.0, nearest * 2.0 - 1.0, 1.0);
  vec2 previousUV = previous.xy / previous.w * 0.5 + 0.5;
  float blend = uBlend;
  if (any(lessThan(previousUV, vec2(0.0))) || any(greaterThan(previousUV, vec2(1.0)))) blend = 1.0;

  vec3 history = clamp(toYCoCg(texture(uHistory, previousUV).rgb), boxLo, boxHi);
  outColor = vec4(fromYCoCg(mix(history, current, blend)), 1.0);
}
