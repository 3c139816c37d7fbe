// Grass G-buffer: albedo along the blade times the tint grass.vert chose (blade, clump, patch, kind),
// or a seed head's or a flower's colour at the top; its own roughness, AO (dark roots, deeper in a
// dense meadow) and translucency; the normal mostly "up" (bent with the blade) plus the face normal
// turned about the blade's axis by how far across the blade the pixel is, so a flat strip is lit
// like a rounded leaf; indirect specular is switched off for grass (normal.w = 1), as the report explains.
// Soft edges without blending or sorting (uDither, the bladeTransparency setting): each pixel's
// coverage is estimated (its distance to the blade's edge and tapering tip, from a strip that
// grass.vert drew half a pixel wider, and the outline's alpha, each as a ramp one pixel wide
// centred on the edge; times the far blades' coverage from grass.vert) and compared with an
// ordered-dither threshold: the fragment is kept or discarded, screen-door transparency, which
// FXAA smooths and TAA averages.
#include "common.glsl"
#include "gbuffer_out.glsl"
#include "season.glsl"

in vec4 vSurface;             // uv, across, half width (grass.vert)
in vec4 vUpOcclusion;
in vec4 vFaceHead;
flat in vec4 vTintDry;
flat in vec3 vTurnTo;
flat in vec4 vSideCoverage;
flat in vec4 vHeadPixel;

uniform sampler2D uGrassAlbedo;
uniform sampler2D uGrassMaterial;
uniform bool uDither;
uniform float uDitherOffset;  // moves the dither pattern each frame under TAA (0 otherwise)

// 4x4 Bayer matrix: thresholds in (0, 1) spread evenly over every 2x2 and 4x4 block.
float bayer4(ivec2 p) {
  const float m[16] = float[16](0.0, 8.0, 2.0, 10.0, 12.0, 4.0, 14.0, 6.0, 3.0, 11.0, 1.0, 9.0, 15.0, 7.0, 13.0, 5.0);
  return (m[(p.y & 3) * 4 + (p.x & 3)] + 0.5) / 16.0;
}

void main() {
  vec2 vUV = vSurface.xy;
  float vAcross = vSurface.z, vHalfWidth = vSurface.w, vPixel = vHeadPixel.w;
  float vCoverage = vSideCoverage.w, vOcclusion = vUpOcclusion.w, vDry = vTintDry.w;
  vec3 vUp = vUpOcclusion.xyz, vFace = vFaceHead.xyz, vSide = vSideCoverage.xyz, vTint = vTintDry.rgb;
  vec4 vHead = vec4(vHeadPixel.rgb, vFaceHead.w);
  vec4 albedo = texture(uGrassAlbedo, vUV);
  if (uDither) {
    float outline = clamp((albedo.a - 0.5) / max(fwidth(albedo.a), 1e-3) + 0.5, 0.0, 1.0);
    float inside = (vHalfWidth - abs(vAcross) * (vHalfWidth + 0.5 * vPixel)) / max(vPixel, 1e-6);  // pixels
    float edge = clamp(inside + 0.5, 0.0, 1.0);
    float coverage = outline * edge * vCoverage;
    if (coverage <= fract(bayer4(ivec2(gl_FragCoord.xy)) + uDitherOffset)) discard;
  } else if (albedo.a < 0.5) {
    discard;  // the tapered tip
  }
  vec3 m = texture(uGrassMaterial, vUV).rgb;
  vec3 colour = albedo.rgb * vTint;
  // Dry grass (and the season's): the leaf's own light and shade, in straw, gold, rust or brown.
  float leaf = dot(albedo.rgb, vec3(0.3, 0.6, 0.1));
  colour = mix(colour, vTurnTo * leaf * 1.9, vDry);
  colour = mix(colour, vHead.rgb, vHead.a);
  vec3 face = gl_FrontFacing ? vFace : -vFace;
  // Rounded across: the face normal turned towards the edge the pixel is nearest.
  float turn = clamp(vAcross, -1.0, 1.0) * 0.8;
  vec3 rounded = face * cos(turn) + normalize(vSide) * sin(turn);
  vec3 n = normalize(normalize(vUp) + 0.5 * rounded);
  float rough = mix(m.r, 0.65, vHead.a);
  colour *= mix(1.0, kWetDarkGrass, uWet);
  rough *= mix(1.0, kWetRough, uWet);
  outAlbedo = vec4(encodeAlbedo(colour), 1.0);
  outNormal = encodeNormal(n, 1.0);
  outMaterial = vec4(rough, m.g * vOcclusion, m.b * (1.0 - 0.5 * vHead.a), 1.0);
}
