// Grass blades. Two ways to know where a blade stands:
//  - reference (the report's): per-instance attributes root, rotation about y and height multiplier,
//    with attribute divisor 1;
//  - GPU_PLACEMENT: nothing per blade. Blade k = gl_InstanceID of a tile stands at the k-th point of
//    the tile's R2 sequence seeded by the tile's hash, its rotation and height from a hash, its root
//    on the terrain read from the clipmap's heights: bit for bit what scene/GrassField.cpp computes
//    on the CPU. Positions are relative to the render origin (scene/WorldOrigin.h), so blades stand
//    as still at 100 km as at the start. Far blades thin out by rank and widen to keep coverage, and
//    fade out before the grass distance (scene/GrassLod.h).
// Either way the blade then takes its look from where it stands (scene/Clumps.h): its clump (shared
// facing, lean, height and hue), the patch of meadow (drier and yellower, lusher and taller) and the
// terrain (valleys lusher, slopes and tops sparser), and its kind (meadow grass, fine short grass,
// tall grass with a seed head, or a wildflower). Its centre line is a cubic Bezier curve from the
// root, rising straight first and bending over towards its tip by its lean, curl, the wind and the
// walker's push; seen edge-on it is widened on screen so it never thins to a line.
#include "common.glsl"
#include "wind.glsl"
#include "trample.glsl"
#include "clipmap.glsl"
#ifndef WIDEN_CAP
#define WIDEN_CAP 1.0
#endif
// Geometric anti-aliasing: the narrowest a blade's base may be on screen, in pixels (a tapering
// blade then covers about a pixel on average).
#define MIN_BLADE_PIXELS 1.5

layout(location = LOC_POSITION) in vec3 aPosition;   // x across [-0.5, 0.5], y along [0, 1]
layout(location = LOC_TEXCOORD) in vec2 aTexCoord;

#ifdef GPU_PLACEMENT
#ifdef MULTI_DRAW
// One multi-draw call covers up to MULTI_DRAW draws; each reads its tile from this table by
// gl_DrawID: (corner x, corner z as float bits, the tile's hash, blades in the tile * 32 + sub-cell + 1).
uniform highp uvec4 uDraws[MULTI_DRAW];
#else
uniform vec2 uTileOrigin;      // the tile's corner, render space
uniform uint uTileHash;
uniform float uTileBlades;     // blades in this tile at full density
uniform int uSubCell;          // -1: instance = blade of the tile; else instance = blade of this sub-cell
#endif
uniform uint uSeed;
uniform vec4 uDensity;         // full-density distance, minimum density, fade band, grass distance
uniform vec2 uDensityCap;      // the screen's caps: canopy / max(d, 1), pixel / max(d, 1)^3 (scene/ScreenDensity.h)
uniform float uGrassFade;      // metres over which blades shrink away before the grass distance
const float kSubCell = 2.5;    // scene::kSubCellSize
#else
layout(location = LOC_INSTANCE_ROOT) in vec3 iRoot;
layout(location = LOC_INSTANCE_ROTATION) in float iRotation;
layout(location = LOC_INSTANCE_HEIGHT) in float iHeight;
#endif

uniform mat4 uViewProj;
uniform vec3 uCameraPos;       // render space (the density, thickening and morph follow the camera)
uniform float uBladeHeight;
uniform float uBladeWidth;
uniform float uPixelScale;     // metres per pixel at 1 m of view depth; 0: no minimum width (shadow maps)
uniform highp sampler2D uClumpMap;  // scene/Clumps.h: offset to the clump centre, clump hash (nearest)
uniform sampler2D uPatchMap;        // dryness, lushness (bilinear)
uniform vec4 uMapOrigin;       // the render origin's phase in the clump map's (xy) and patch map's (zw) period
uniform vec3 uLook;            // clumping, flowers, colour variation (0..1 each)
uniform float uCanopy;         // 0..1: how dense the meadow is, for the occlusion at the roots

out vec2 vUV;
out vec3 vUp;
out vec3 vFace;
out vec3 vWorld;
out float vVariation;
out float vCoverage;           // < 1 where the blade was widened to the minimum width
out float vAcross;             // -1 / +1 on the drawn side edges, 0 on the midrib and at the tip
out float vHalfWidth;          // the blade's own half width here, metres
out float vPixel;              // metres per pixel at the blade (0: no soft edges)
out vec3 vSide;                // the blade's across direction (for the rounded normal)
out vec3 vTint;                // colour multiplier of the blade's albedo
out vec4 vHead;                // rgb: the head's albedo (seed head or flower), a: how much of it here
out float vOcclusion;          // canopy occlusion at this height of the blade
out float vDry;                // 0..1: how far the blade has dried to straw

void main() {
#ifdef GPU_PLACEMENT
#ifdef MULTI_DRAW
  uvec4 draw = uDraws[gl_DrawID];
  vec2 uTileOrigin = uintBitsToFloat(draw.xy);
  uint uTileHash = draw.z;
  float uTileBlades = float(draw.w >> 5u);
  int uSubCell = int(draw.w & 31u) - 1;
#endif
  uint k = uSubCell < 0 ? uint(gl_InstanceID) : uint(gl_InstanceID) * 16u + uint(uSubCell);
  uint cell = k % 16u, j = k / 16u;
  uint n = hash32((uTileHash * 16u + cell) * 0x9E3779B9u ^ uSeed) + j;
  vec2 r2 = vec2(float((n * 3242174889u) >> 8), float((n * 2447445414u) >> 8)) * (1.0 / 16777216.0);
  vec2 p = uTileOrigin + (vec2(float(cell % 4u), float(cell / 4u)) * kSubCell + r2 * kSubCell);
  uint h = hash32(uTileHash * 65537u + k * 2654435761u + uSeed);
  vec3 root = vec3(p.x, 0.0, p.y);  // its height once it has joined its clump (below)
  float rotation = unitFloat(h) * 6.28318530718;
  float heightMul = 0.6 + 0.8 * unitFloat(hash32(h));

  // Thinning with distance: blades ranked past the density at their distance shrink away over the
  // fade band; the survivors widen so the meadow keeps its coverage.
  float dist = distance(root.xz, uCameraPos.xz);
  float density = dist <= uDensity.x ? 1.0 : max(uDensity.x * uDensity.x / (dist * dist), uDensity.y);
  // However dense the meadow, no more than the screen can show (scene/ScreenDensity.h).
  float capDist = max(dist, 1.0);
  density = min(density, min(uDensityCap.x / capDist, uDensityCap.y / (capDist * capDist * capDist)));
  float rank = (float(k) + 0.5) / uTileBlades;
  float keep = clamp((density * (1.0 + uDensity.z) - rank) / (density * uDensity.z), 0.0, 1.0);
  // Width * count would keep the coverage, but wider blades read as cards: WIDEN_CAP is 1 (the
  // blades keep their width, at least MIN_BLADE_PIXELS on screen) and the terrain takes on the
  // grass's colour in the distance for the rest.
  float widen = min(1.0 / density, WIDEN_CAP);
  // Before the grass distance every blade shrinks away; the ground beyond wears the meadow's colour.
  keep *= clamp((uDensity.w - dist) / uGrassFade, 0.0, 1.0);
#else
  vec3 root = iRoot;
  float rotation = iRotation;
  float heightMul = iHeight;
  float keep = 1.0;
  float widen = 1.0;
#endif

  // Per-blade variation from the bits of the rotation's hash the rotation hardly uses (the same in
  // both modes, wherever the render origin is).
  float variation = fract(rotation * 5.09295818);
  float variation2 = fract(rotation * 41.8930);
  float variation3 = fract(rotation * 327.011);
  float variation4 = fract(rotation * 2039.17);

  // --- The meadow where the blade stands ---
  vec4 clump = textureLod(uClumpMap, (root.xz + uMapOrigin.xy) / CLUMP_METRES, 0.0);
  vec2 toCentre = (clump.xy - 0.5) * CLUMP_OFFSET_RANGE;  // from the root to its clump's centre, metres
  vec2 slope = terrainSlopeAt(root.xz, uCameraPos);       // dh/dx, dh/dz
  // Blades grow in clumps: the root moves part of the way to its clump's centre (tufts with
  // ground between them), and onto the terrain there.
  vec2 pull = toCentre * (0.35 * uLook.x);
#ifdef GPU_PLACEMENT
  root.xz += pull;
  root.y = terrainHeightAt(root.xz, uCameraPos, 2);
#else
  root.xz += pull;
  root.y += dot(slope, pull);
#endif
  toCentre -= pull;
  vec4 patchTexel = textureLod(uPatchMap, (root.xz + uMapOrigin.zw) / PATCH_METRES, 0.0);
  float steep = clamp(length(slope) * 1.6, 0.0, 1.0);
  float clumping = uLook.x, flowerAmount = uLook.y, variety = uLook.z;
  // Valleys are lusher, tops and slopes drier (heights are metres, within +-9.5).
  float lush = clamp(patchTexel.g + 0.04 * (-root.y) - 0.25 * steep, 0.0, 1.0);
  float dry = clamp(patchTexel.r + 0.015 * root.y + 0.2 * steep, 0.0, 1.0);
  float dryness = smoothstep(0.52, 0.8, dry) * variety;
  float lushness = smoothstep(0.45, 0.75, lush) * variety;

  // The kind: wildflowers and tall seed grass in lush ground, fine short grass in dry ground.
  float pick = variation3;
  float pFlower = flowerAmount * 0.07 * (0.3 + 1.4 * lush);
  float pTall = 0.04 + 0.12 * lush;
  float pFine = 0.12 + 0.45 * dry;
  int kind = pick < pFlower ? 3 : pick < pFlower + pTall ? 2 : pick < pFlower + pTall + pFine ? 1 : 0;
  float kindHeight = kind == 1 ? 0.6 : kind == 2 ? 1.7 : kind == 3 ? 1.25 : 1.0;
  float kindWidth = kind == 1 ? 0.6 : kind == 2 ? 0.5 : kind == 3 ? 0.28 : 1.0;

  // The clump's share: its own height and facing, and a lean that its blades follow.
  float clumpHeight = 0.7 + 0.6 * clump.z;
  heightMul *= mix(1.0, clumpHeight, clumping) * (1.0 + 0.35 * lushness - 0.35 * dryness - 0.2 * steep) * kindHeight;
  float clumpFacing = clump.w * 6.28318530718;
  float turn = mod(clumpFacing - rotation + 3.14159265, 6.28318530718) - 3.14159265;
  rotation += turn * 0.6 * clumping;

  // Density follows the meadow too: dry patches and steep slopes lose some of their blades (a
  // dropped blade collapses to nothing), so lush hollows read as thicker.
  float sparse = (0.25 * dryness + 0.25 * steep) * variety;
  keep *= step(sparse, variation4);

  float height = uBladeHeight * heightMul * keep;
  float width = uBladeWidth * (0.75 + 0.5 * variation) * widen * keep * kindWidth;
  // Below the minimum width on screen the blade keeps that width and fades its coverage instead
  // (dithered in grass.frag), so thin far blades neither shimmer nor vanish between pixels.
  float pixel = uPixelScale * (uViewProj * vec4(root, 1.0)).w;
  float coverage = 1.0;
  if (width < MIN_BLADE_PIXELS * pixel) {
    coverage = width / (MIN_BLADE_PIXELS * pixel);
    width = MIN_BLADE_PIXELS * pixel;
  }

  vec3 side = vec3(cos(rotation), 0.0, -sin(rotation));
  vec2 facing = vec2(sin(rotation), cos(rotation));

  // Total bend: the blade's own lean, or with clumping its clump's lean and a lean out from the
  // clump's centre (tufts open upwards), plus the wind and the walker's push.
  vec2 ownLean = facing * (0.15 + 0.35 * variation);
  float clumpAngle = clump.z * 17.0;
  vec2 clumpLean = vec2(sin(clumpAngle), cos(clumpAngle)) * (0.1 + 0.25 * clump.w);
  vec2 outward = -toCentre / max(length(toCentre), 0.05) * min(length(toCentre) * 0.6, 0.35);
  vec2 bend = mix(ownLean, clumpLean + outward, clumping) + windBend(root.xz, variation) + trampleBend(root.xz);
  float phi = clamp(length(bend), 1e-4, 1.5);
  vec2 dir = bend / max(length(bend), 1e-4);

  // The centre line: a cubic Bezier from the root, rising straight first, its tip on a circle of
  // the blade's height tipped over by phi; curl pulls the upper control point further over.
  float t = aPosition.y;
  float curl = (kind == 1 ? 0.7 : 0.35) * (0.5 + variation2);
  vec3 up = vec3(0.0, 1.0, 0.0), over = vec3(dir.x, 0.0, dir.y);
  vec3 p1 = up * (height * 0.42);
  vec3 p2 = up * (height * cos(phi * 0.55) * 0.85) + over * (height * sin(phi * 0.55) * (0.55 + curl));
  vec3 p3 = up * (height * cos(phi)) + over * (height * sin(phi));
  float u = 1.0 - t;
  vec3 centre = (3.0 * u * u * t) * p1 + (3.0 * u * t * t) * p2 + (t * t * t) * p3;
  vec3 tangent = normalize((3.0 * u * u) * p1 + (6.0 * u * t) * (p2 - p1) + (3.0 * t * t) * (p3 - p2) + vec3(0.0, 1e-4, 0.0));

  // The width along the blade: the mesh's taper for grass; a stem with a seed head or a flower.
  float taper = abs(aPosition.x) * 2.0;
  float headAmount = 0.0;
  if (kind == 2) {
    float hd = clamp((t - 0.68) / 0.32, 0.0, 1.0);
    headAmount = step(0.66, t);
    taper = mix(0.55, 1.1 * sin(3.14159 * hd), step(0.66, t)) * step(t, 0.999);
  } else if (kind == 3) {
    float hd = clamp((t - 0.76) / 0.24, 0.0, 1.0);
    headAmount = step(0.74, t);
    taper = t < 0.74 ? 0.6 : 5.0 * (1.0 - abs(hd - 0.5) * 2.0) * step(t, 0.999);
  }
  // Soft edges: the strip is drawn half a pixel wider on each side, and grass.frag turns each
  // pixel's distance to the blade's own edge into coverage (so the blade keeps its width on average).
  float halfWidth = 0.5 * taper * width;
  float across = sign(aPosition.x) * (halfWidth + 0.5 * pixel);
  vec3 world = root + centre + side * across;
  vec3 face = normalize(cross(side, tangent));
#ifndef SHADOW_PASS
  // Seen edge-on a flat blade thins to a line: widen it on screen, across its axis as the camera
  // sees it, by how edge-on it is.
  vec3 view = normalize(world - uCameraPos);
  float edgeOn = 1.0 - abs(dot(face, view));
  vec3 screenAcross = normalize(cross(view, tangent) + vec3(1e-5));
  world += screenAcross * (sign(aPosition.x) * halfWidth * 1.3 * edgeOn * edgeOn);
#endif

  // Colour at three scales: the blade, its clump and the meadow's patch, then its kind.
  vec3 tint = mix(vec3(0.88, 1.0, 0.8), vec3(1.1, 1.02, 0.82), variation);
  tint *= mix(vec3(1.0), mix(vec3(0.86, 1.04, 0.86), vec3(1.16, 1.04, 0.74), clump.z), 0.9 * variety * clumping);
  tint = mix(tint, tint * vec3(0.78, 1.04, 0.72), lushness * 0.6);
  if (kind == 1) tint *= vec3(0.92, 1.0, 0.95);
  vec3 headColour = vec3(0.30, 0.22, 0.10);  // seed heads: straw-brown (linear)
  if (kind == 3) {
    int hue = int(variation2 * 5.0);
    headColour = hue == 0 ? vec3(0.75, 0.55, 0.02) : hue == 1 ? vec3(0.78, 0.78, 0.72)
               : hue == 2 ? vec3(0.30, 0.12, 0.62) : hue == 3 ? vec3(0.72, 0.16, 0.38) : vec3(0.62, 0.05, 0.03);
  }

  vUp = tangent;
  vFace = face;
  vSide = side;
  vTint = tint;
  vHead = vec4(headColour, headAmount);
  vDry = dryness * (0.55 + 0.35 * variation2);
  // Canopy occlusion: roots in dense grass see little sky; tips see it all.
  vOcclusion = mix(1.0, 0.35 + 0.65 * smoothstep(0.0, 0.8, t), uCanopy);
  vUV = aTexCoord;
  vWorld = world;
  vVariation = variation;
  vCoverage = coverage;
  vAcross = sign(aPosition.x);
  vHalfWidth = halfWidth;
  vPixel = pixel;
  gl_Position = uViewProj * vec4(world, 1.0);
}
