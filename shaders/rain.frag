// A rain streak (rain.vert): the drop's colour over the scene, premultiplied, its coverage falling
// off over the half pixel past its width and towards the streak's older end.
flat in vec4 vColour;
flat in float vWidth;
in float vAcross;
in float vAlong;
out vec4 outColor;

void main() {
  float edge = clamp(0.5 * vWidth + 0.5 - abs(vAcross), 0.0, 1.0);
  float a = vColour.a * edge * (1.0 - 0.6 * vAlong);
  outColor = vec4(vColour.rgb * a, a);
}
