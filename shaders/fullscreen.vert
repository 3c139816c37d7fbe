// One triangle covering the screen, from gl_VertexID alone (no vertex buffer). With AT_FAR_PLANE it
// lies on the far plane (window depth exactly 1.0, the G-buffer's clear value), so a depth test
// against the G-buffer's depth tells the geometry's pixels (GL_GREATER) from the sky's (GL_LEQUAL).
// With SKY_AMBIENT_VARYING it hands the fragment shader the atmosphere's ambient texel (sky.glsl).
out vec2 vUV;
#ifdef SKY_AMBIENT_VARYING
// The sky's ambient texel is the same for every pixel: read once a vertex, not once a pixel.
uniform sampler2D uSkyAmbient;
flat out vec3 vSkyAmbient;
#endif
void main() {
#ifdef SKY_AMBIENT_VARYING
  vSkyAmbient = texelFetch(uSkyAmbient, ivec2(0), 0).rgb;
#endif
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  vUV = p;
#ifdef AT_FAR_PLANE
  gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
#else
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
#endif
}
