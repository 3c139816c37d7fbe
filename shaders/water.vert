// The water's plane as one quad round the camera, out to the far plane (uExtent), at the water's
// level: rasterised geometry, so the depth test rejects what the ground and the blades hide before
// water.frag runs.
uniform mat4 uViewProj;
uniform vec3 uCameraPos;   // render space
uniform float uWaterLevel;
uniform float uExtent;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  gl_Position = uViewProj * vec4(uCameraPos.x + corner.x * uExtent, uWaterLevel, uCameraPos.z + corner.y * uExtent, 1.0);
}
