// FXAA (fast approximate anti-aliasing) on the tone-mapped, gamma-encoded scene, at the scene
// resolution. Per pixel: the luma contrast of the 4 neighbours decides whether it lies on an edge;
// the 3x3 luma gradients say whether the edge runs horizontally or vertically and on which side
// of the pixel it is; a search along the edge in both directions finds its ends, and the pixel is
// re-sampled (bilinearly) across the edge by how close it is to the nearer end, so long stair
// steps become ramps. A sub-pixel term blends isolated one-pixel details (thin far blades, dither)
// with their neighbours by how much they stand out from the 3x3 average.
in vec2 vUV;
out vec4 outColor;

uniform sampler2D uImage;
uniform vec2 uTexel;  // 1 / size

const float kEdgeThresholdMin = 0.0312;  // ignore contrast below this (dark noise)
const float kEdgeThreshold = 0.125;      // ... or below this fraction of the local maximum
const float kSubpixel = 0.75;            // strength of the sub-pixel blend
#ifdef LEGACY_PASSES
const int kSearchSteps = 10;
const float kStepScale[kSearchSteps] = float[kSearchSteps](1.0, 1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 4.0, 8.0);
#else
// Six rounds reach 21.5 pixels along an edge, about as far as ten unit-heavy rounds (22.5): the
// long, shallow edges the far steps are for are few, and every round is paid by all the pixels a
// software rasterizer shades together.
const int kSearchSteps = 6;
const float kStepScale[kSearchSteps] = float[kSearchSteps](1.0, 1.0, 1.5, 2.0, 4.0, 12.0);
#endif

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
float lumaAt(vec2 uv) { return luma(textureLod(uImage, uv, 0.0).rgb); }
#ifdef LEGACY_PASSES
// Texel offsets must be constant expressions, hence a macro.
#define LUMA_OFF(x, y) luma(textureLodOffset(uImage, vUV, 0.0, ivec2(x, y)).rgb)
#define CENTRE() textureLod(uImage, vUV, 0.0).rgb
#else
// The pass runs at the image's size: this pixel and its neighbours are whole texels, read with
// texelFetch (no filtering, the same values), clamped to the image's edge as the sampler would be.
#define LUMA_OFF(x, y) luma(texelFetch(uImage, clamp(pixel + ivec2(x, y), ivec2(0), last), 0).rgb)
#define CENTRE() texelFetch(uImage, pixel, 0).rgb
#endif

void main() {
#ifndef LEGACY_PASSES
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(uImage, 0) - 1;
#endif
  vec3 centre = CENTRE();
  float lM = luma(centre);
  float lN = LUMA_OFF(0, 1), lS = LUMA_OFF(0, -1);
  float lE = LUMA_OFF(1, 0), lW = LUMA_OFF(-1, 0);
  float lMin = min(lM, min(min(lN, lS), min(lE, lW)));
  float lMax = max(lM, max(max(lN, lS), max(lE, lW)));
  float range = lMax - lMin;
  if (range < max(kEdgeThresholdMin, lMax * kEdgeThreshold)) {
    outColor = vec4(centre, 1.0);
    return;
  }
  float lNE = LUMA_OFF(1, 1), lNW = LUMA_OFF(-1, 1);
  float lSE = LUMA_OFF(1, -1), lSW = LUMA_OFF(-1, -1);

  // Second differences across each direction: large vertically = a horizontal edge.
  float edgeH = abs(lNW + lSW - 2.0 * lW) + 2.0 * abs(lN + lS - 2.0 * lM) + abs(lNE + lSE - 2.0 * lE);
  float edgeV = abs(lNW + lNE - 2.0 * lN) + 2.0 * abs(lW + lE - 2.0 * lM) + abs(lSW + lSE - 2.0 * lS);
  bool horizontal = edgeH >= edgeV;

  // Which side of the pixel the edge is on: the neighbour with the steeper gradient.
  float l1 = horizontal ? lS : lW, l2 = horizontal ? lN : lE;
  float g1 = l1 - lM, g2 = l2 - lM;
  bool side1 = abs(g1) >= abs(g2);
  float gradient = 0.25 * max(abs(g1), abs(g2));
  float stepLength = horizontal ? uTexel.y : uTexel.x;
  float lEdge;
  if (side1) {
    stepLength = -stepLength;
    lEdge = 0.5 * (l1 + lM);
  } else {
    lEdge = 0.5 * (l2 + lM);
  }

  // Walk along the edge (half a pixel towards it) until the luma leaves the edge's average.
  vec2 uv = vUV;
  if (horizontal) uv.y += 0.5 * stepLength;
  else uv.x += 0.5 * stepLength;
  vec2 along = horizontal ? vec2(uTexel.x, 0.0) : vec2(0.0, uTexel.y);
  vec2 uv1 = uv - along, uv2 = uv + along;
  float e1 = lumaAt(uv1) - lEdge, e2 = lumaAt(uv2) - lEdge;
  bool done1 = abs(e1) >= gradient, done2 = abs(e2) >= gradient;
  if (!done1) uv1 -= along;
  if (!done2) uv2 += along;
  for (int i = 2; i < kSearchSteps && !(done1 && done2); ++i) {
    if (!done1) e1 = lumaAt(uv1) - lEdge;
    if (!done2) e2 = lumaAt(uv2) - lEdge;
    done1 = abs(e1) >= gradient;
    done2 = abs(e2) >= gradient;
    if (!done1) uv1 -= along * kStepScale[i];
    if (!done2) uv2 += along * kStepScale[i];
  }

  float d1 = horizontal ? vUV.x - uv1.x : vUV.y - uv1.y;
  float d2 = horizontal ? uv2.x - vUV.x : uv2.y - vUV.y;
  bool nearer1 = d1 < d2;
  float edgeOffset = 0.5 - min(d1, d2) / (d1 + d2);
  // Only move towards the edge if the end found has the luma change on this pixel's side.
  bool centreDarker = lM < lEdge;
  if (((nearer1 ? e1 : e2) < 0.0) == centreDarker) edgeOffset = 0.0;

  // Sub-pixel: how much the pixel differs from its 3x3 low-pass, shaped and scaled.
  float average = (2.0 * (lN + lS + lE + lW) + lNE + lNW + lSE + lSW) / 12.0;
  float sub = clamp(abs(average - lM) / range, 0.0, 1.0);
  sub = (-2.0 * sub + 3.0) * sub * sub;
  float offset = max(edgeOffset, sub * sub * kSubpixel);

  vec2 finalUV = vUV;
  if (horizontal) finalUV.y += offset * stepLength;
  else finalUV.x += offset * stepLength;
  outColor = vec4(textureLod(uImage, finalUV, 0.0).rgb, 1.0);
}
