// The meadow's depth into the caller's framebuffer (grass::Target::depth): each output pixel takes
// the G-buffer's depth under it (the scene may be drawn at another resolution; with TAA the
// G-buffer's picture is shifted by this frame's jitter, which uJitterUV undoes), so the caller's
// own draws after the meadow are depth-tested against its sky, ground, blades and water. Colour
// writes are off while it runs.
in vec2 vUV;
uniform highp sampler2D uDepth;
uniform vec2 uJitterUV;  // this frame's jitter in the G-buffer's UV (0 without TAA)
void main() {
  ivec2 size = textureSize(uDepth, 0);
  ivec2 texel = clamp(ivec2((vUV + uJitterUV) * vec2(size)), ivec2(0), size - 1);
  gl_FragDepth = texelFetch(uDepth, texel, 0).r;
}
