// Shadow pass: depth only. A point light's cube faces store linear distance / far instead of the
// projective depth, so the lighting pass compares distances directly.
in vec3 vWorld;

#ifdef POINT_SHADOW
uniform vec3 uLightPos;
uniform float uLightFar;
#endif

void main() {
#ifdef POINT_SHADOW
  gl_FragDepth = clamp(length(vWorld - uLightPos) / uLightFar, 0.0, 1.0);
#endif
}
