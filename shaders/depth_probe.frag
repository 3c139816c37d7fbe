// One texel of the G-buffer's depth, as 24 bits in the red, green and blue bytes of an RGBA8 pixel
// (a depth texture cannot be read back by glReadPixels in OpenGL ES or WebGL).
out vec4 outColor;
uniform highp sampler2D uDepth;
uniform ivec2 uTexel;
void main() {
  float d = floor(texelFetch(uDepth, uTexel, 0).r * 16777215.0 + 0.5);
  float hi = floor(d / 65536.0);
  float mid = floor((d - hi * 65536.0) / 256.0);
  float lo = d - hi * 65536.0 - mid * 256.0;
  outColor = vec4(hi, mid, lo, 255.0) / 255.0;
}
