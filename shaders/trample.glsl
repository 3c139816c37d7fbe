// Trampling: the bend (direction * angle in radians) the walker's trail gives a blade rooted at p,
// read from the trail texture (render/TrailPass, scene/Trail.h). Zero outside it and when off.
uniform highp sampler2D uTrail;
uniform vec3 uTrailArea;   // world x, z of the trail's corner, its size in metres
uniform float uTrample;    // radians for a full push; 0 = trampling off

vec2 trampleBend(vec2 p) {
  if (uTrample <= 0.0) return vec2(0.0);
  vec2 uv = (p - uTrailArea.xy) / uTrailArea.z;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return vec2(0.0);
  return textureLod(uTrail, uv, 0.0).rg * uTrample;
}
