// Present: the finished scene picture into the default framebuffer at the output size. The source
// has linear filtering, so a render scale below 1 is upscaled bilinearly (and a scale of 2 averages
// 2x2 texels); at scale 1 every pixel samples its texel's centre, an exact copy.
in vec2 vUV;
out vec4 outColor;

uniform sampler2D uImage;

void main() { outColor = vec4(texture(uImage, vUV).rgb, 1.0); }
