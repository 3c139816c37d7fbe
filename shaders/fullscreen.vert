// One triangle covering the screen, from gl_VertexID alone (no vertex buffer). With AT_FAR_PLANE it
// lies on the far plane (window depth exactly 1.0, the G-buffer's clear value), so a depth test
// against the G-buffer's depth tells the geometry's pixels (GL_GREATER) from the sky's (GL_LEQUAL).
out vec2 vUV;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  vUV = p;
#ifdef AT_FAR_PLANE
  gl_Position = vec4(p * 2.0 - 1.0, 1.0, 1.0);
#else
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
#endif
}
