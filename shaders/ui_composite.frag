// The cached settings panel (render/UiCache.h) over the picture: one texel per pixel, premultiplied
// (blended with ONE / ONE_MINUS_SRC_ALPHA), drawn only within the panel's rectangle (a scissor).
out vec4 outColor;

uniform sampler2D uPanel;

void main() { outColor = texelFetch(uPanel, ivec2(gl_FragCoord.xy), 0); }
