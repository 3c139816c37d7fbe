// Grass blades. Three ways to know where a blade stands:
//  - reference (the report's): per-instance attributes root, rotation about y and height multiplier,
//    with attribute divisor 1;
//  - GPU_PLACEMENT: nothing per blade. Blade k of a tile (from gl_InstanceID) stands at the k-th point of
//    the tile's R2 sequence seeded by the tile's hash, its rotation and height from a hash, its root
//    on the terrain read from the clipmap's heights: bit for bit what scene/GrassField.cpp computes
//    on the CPU. Positions are relative to the render origin (scene/WorldOrigin.h), so blades stand
//    as still at 100 km as at the start. Far blades thin out by rank and widen to keep coverage, and
//    fade out before the grass distance (scene/GrassLod.h).
//  - BLADE_CACHE: GPU placement, with what belongs to the whole blade (where it stands, its kind,
//    look and lean) computed once per blade into the blade cache (render/BladeCache.h) and read
//    from it, four texels a blade; only its height on the drawn terrain, its thinning with distance
//    and what moves are computed per vertex. BLADE_CACHE_BUILD is the program that fills the cache:
//    one point per blade, drawn into its record's texel of the cache's four textures.
// GPU placement draws BLADES_PER_INSTANCE blades an instance, each its own copy of the blade mesh
// (its slot in aPosition.z): a software rasterizer pays for every instance whatever its vertices,
// and a GPU packs a 3- or 15-vertex instance badly into its vertex waves.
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
#include "season.glsl"
#include "land.glsl"
#include "growth.glsl"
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
#if defined(BLADE_CACHE) || defined(BLADE_CACHE_BUILD)
// A blade's record (render/BladeCache.h), as float bits: see Blade below for what each holds.
//   0: offset in the tile (x, z), the clump's pull (x, z)   1: rotation, index in the tile, height multiplier, dryness
//   2: lean (x, z), variation, variation2                   3: clump hue, lushness, kept (0 or 1), kind
// Record r is texel (r % CACHE_WIDTH, r / CACHE_WIDTH) of each of the four textures.
ivec2 recordTexel(uint r) { return ivec2(int(r % uint(CACHE_WIDTH)), int(r / uint(CACHE_WIDTH))); }
#endif
#ifdef BLADE_CACHE
uniform highp usampler2D uBlades0, uBlades1, uBlades2, uBlades3;
#ifndef MULTI_DRAW
uniform uint uRunFirst;        // the tile's first record
#endif
#endif
#ifdef BLADE_CACHE_BUILD
uniform uint uRunFirst;        // point i is record uRunFirst + i, blade i of the tile
flat out uvec4 oBlade0, oBlade1, oBlade2, oBlade3;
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
uniform float uRelief;         // 1: the hills (heights within +-9.5 m say valley or top), 0: a land
uniform float uCanopy;         // 0..1: how dense the meadow is, for the occlusion at the roots

// What the fragment shaders read, packed four to a vector: a software rasterizer sets up every
// vector of every triangle, and a GPU has a limited budget of them. Flat: the same for the whole blade.
#ifdef SHADOW_PASS
out vec2 vUV;
out vec3 vWorld;               // (point lights: the fragment's distance to the light)
#else
out vec4 vSurface;             // uv, across (-1 / +1 on the drawn side edges, 0 on the midrib and at the
                               // tip), the blade's own half width here (metres)
out vec4 vUpOcclusion;         // the blade's axis here, canopy occlusion at this height
out vec4 vFaceHead;            // the face normal, how much of the head's colour here
flat out vec4 vTintDry;        // colour multiplier of the blade's albedo, how far it has turned (0..1)
flat out vec3 vTurnTo;         // what it turns to: straw, or the season's gold, rust or brown (season.glsl)
flat out vec4 vSideCoverage;   // the across direction (for the rounded normal), coverage (< 1 where the
                               // blade was widened to the minimum width)
flat out vec4 vHeadPixel;      // the head's albedo (seed head or flower), metres per pixel at the
                               // blade (0: no soft edges)
#endif

// What belongs to the whole blade: computed per vertex without the cache, once per blade with it.
struct Blade {
  vec2 p;           // where it stands (render space), before its clump pulls it
  vec2 pull;        // the clump's pull on the root (the root is at p + pull)
  float rootY;      // the terrain's height at the root (render space)
  float rotation;   // about y, after turning towards its clump's facing
  float k;          // its index in the tile (GPU placement: its rank in the thinning)
  float heightMul;  // multiplier of the base height (its own, its clump's, the meadow's, its kind's)
  float dryness;    // 0..1
  vec2 lean;        // its own or its clump's lean, before wind and trampling
  float variation, variation2;
  float clumpHue;   // the clump's height-and-hue value
  float lushness;
  float kept;       // 0: dropped where the meadow is sparse
  float kind;       // 0 meadow grass, 1 fine short grass, 2 tall grass with a seed head, 3 wildflower
};

#ifdef GPU_PLACEMENT
// Blade k of the tile: its offset from the tile's corner (scene::bladeOffset), its rotation and
// height from its hash.
vec2 bladeOffset(uint tileHash, uint k) {
  uint cell = k % 16u, j = k / 16u;
  uint n = hash32((tileHash * 16u + cell) * 0x9E3779B9u ^ uSeed) + j;
  vec2 r2 = vec2(float((n * 3242174889u) >> 8), float((n * 2447445414u) >> 8)) * (1.0 / 16777216.0);
  return vec2(float(cell % 4u), float(cell / 4u)) * kSubCell + r2 * kSubCell;
}
#endif

// The blade takes its look from where it stands: `root` (y: the reference mode's root height),
// its own rotation and height multiplier.
Blade bladeLook(vec3 root, float rotation, float heightMul) {
  Blade b;
  b.p = root.xz;
  // Per-blade variation from the bits of the rotation's hash the rotation hardly uses (the same in
  // both modes, wherever the render origin is).
  float variation = fract(rotation * 5.09295818);
  float variation2 = fract(rotation * 41.8930);
  float variation3 = fract(rotation * 327.011);
  float variation4 = fract(rotation * 2039.17);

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
  float lush = clamp(patchTexel.g + 0.04 * uRelief * (-root.y) - 0.25 * steep, 0.0, 1.0);
  float dry = clamp(patchTexel.r + 0.015 * uRelief * root.y + 0.2 * steep, 0.0, 1.0);
  float dryness = smoothstep(0.52, 0.8, dry) * variety;
  float lushness = smoothstep(0.45, 0.75, lush) * variety;

  // The kind: wildflowers and tall seed grass in lush ground, fine short grass in dry ground.
  float pick = variation3;
  float pFlower = flowerAmount * 0.07 * (0.3 + 1.4 * lush);
  float pTall = 0.04 + 0.12 * lush;
  // A grass map's shares of tall grass and flowers (growth.glsl) replace the meadow's own.
  vec4 mapped = growthAt(root.xz);
  if (mapped.g >= 0.0) pTall = mapped.g;
  if (mapped.b >= 0.0) pFlower = mapped.b * flowerAmount;
  float pFine = 0.12 + 0.45 * dry;
  int kind = pick < pFlower ? 3 : pick < pFlower + pTall ? 2 : pick < pFlower + pTall + pFine ? 1 : 0;
  float kindHeight = kind == 1 ? 0.6 : kind == 2 ? 1.7 : kind == 3 ? 1.25 : 1.0;

  // The clump's share: its own height and facing, and a lean that its blades follow.
  float clumpHeight = 0.7 + 0.6 * clump.z;
  heightMul *= mix(1.0, clumpHeight, clumping) * (1.0 + 0.35 * lushness - 0.35 * dryness - 0.2 * steep) * kindHeight;
  float clumpFacing = clump.w * 6.28318530718;
  float turn = mod(clumpFacing - rotation + 3.14159265, 6.28318530718) - 3.14159265;
  rotation += turn * 0.6 * clumping;

  // Density follows the meadow too: dry patches and steep slopes lose some of their blades (a
  // dropped blade collapses to nothing), so lush hollows read as thicker.
  float sparse = (0.25 * dryness + 0.25 * steep) * variety;
  // Where the land's rules (land.glsl) let fewer grow, fewer do: a blade is kept where its own
  // share lies under the growth there, so the meadow thins out over the rules' margins.
  float slopeTan = length(slope);
  float growth = grassGrowth(root.y, slopeTan) * (1.0 - rockAt(slopeTan));

  // The blade's own lean, or with clumping its clump's lean and a lean out from the clump's centre
  // (tufts open upwards).
  vec2 facing = vec2(sin(rotation), cos(rotation));
  vec2 ownLean = facing * (0.15 + 0.35 * variation);
  float clumpAngle = clump.z * 17.0;
  vec2 clumpLean = vec2(sin(clumpAngle), cos(clumpAngle)) * (0.1 + 0.25 * clump.w);
  vec2 outward = -toCentre / max(length(toCentre), 0.05) * min(length(toCentre) * 0.6, 0.35);

  b.pull = pull;
  b.rootY = root.y;
  b.rotation = rotation;
  b.k = 0.0;
  b.heightMul = heightMul;
  b.dryness = dryness;
  b.lean = mix(ownLean, clumpLean + outward, clumping);
  b.variation = variation;
  b.variation2 = variation2;
  b.clumpHue = clump.z;
  b.lushness = lushness;
  b.kept = step(sparse, variation4) * (fract(rotation * 16661.3) < growth ? 1.0 : 0.0);
  b.kind = float(kind);
  return b;
}

#ifdef GPU_PLACEMENT
// Blade k of the tile with hash `tileHash` at `tileOrigin`, placed and given its look.
Blade placedBlade(vec2 tileOrigin, uint tileHash, uint k) {
  vec2 p = tileOrigin + bladeOffset(tileHash, k);
  uint h = hash32(tileHash * 65537u + k * 2654435761u + uSeed);
  float rotation = unitFloat(h) * 6.28318530718;
  float heightMul = 0.6 + 0.8 * unitFloat(hash32(h));
  Blade b = bladeLook(vec3(p.x, 0.0, p.y), rotation, heightMul);
  b.k = float(k);
  return b;
}
#endif

#ifdef BLADE_CACHE_BUILD
// The cache's build: point i is blade i of the tile, drawn into its record's texel.
void main() {
  uint k = uint(gl_VertexID);
  Blade b = placedBlade(uTileOrigin, uTileHash, k);
  // The offset again rather than b.p - uTileOrigin: the draw adds it to the corner as placement does.
  oBlade0 = floatBitsToUint(vec4(bladeOffset(uTileHash, k), b.pull));
  oBlade1 = floatBitsToUint(vec4(b.rotation, b.k, b.heightMul, b.dryness));
  oBlade2 = floatBitsToUint(vec4(b.lean, b.variation, b.variation2));
  oBlade3 = floatBitsToUint(vec4(b.clumpHue, b.lushness, b.kept, b.kind));
  vec2 texel = vec2(recordTexel(uRunFirst + k)) + 0.5;
  gl_Position = vec4(texel / vec2(float(CACHE_WIDTH), float(CACHE_HEIGHT)) * 2.0 - 1.0, 0.0, 1.0);
  gl_PointSize = 1.0;
}
#else
void main() {
#ifdef GPU_PLACEMENT
#ifdef MULTI_DRAW
  uvec4 draw = uDraws[gl_DrawID];
  vec2 uTileOrigin = uintBitsToFloat(draw.xy);
#ifdef BLADE_CACHE
  uint uRunFirst = draw.z;     // the cached variant: the tile's first record in place of its hash
#else
  uint uTileHash = draw.z;
#endif
  float uTileBlades = float(draw.w >> 5u);
  int uSubCell = int(draw.w & 31u) - 1;
#endif
  uint blade = uint(gl_InstanceID) * uint(BLADES_PER_INSTANCE) + uint(aPosition.z);
  uint k = uSubCell < 0 ? blade : blade * 16u + uint(uSubCell);
#ifdef BLADE_CACHE
  ivec2 texel = recordTexel(uRunFirst + k);
  vec4 r0 = uintBitsToFloat(texelFetch(uBlades0, texel, 0));
  vec4 r1 = uintBitsToFloat(texelFetch(uBlades1, texel, 0));
  vec4 r2 = uintBitsToFloat(texelFetch(uBlades2, texel, 0));
  vec4 r3 = uintBitsToFloat(texelFetch(uBlades3, texel, 0));
  Blade b;
  b.p = uTileOrigin + r0.xy;
  b.pull = r0.zw;
  b.rootY = terrainHeightAt(b.p + b.pull, uCameraPos, 2);
  b.rotation = r1.x;
  b.k = r1.y;
  b.heightMul = r1.z;
  b.dryness = r1.w;
  b.lean = r2.xy;
  b.variation = r2.z;
  b.variation2 = r2.w;
  b.clumpHue = r3.x;
  b.lushness = r3.y;
  b.kept = r3.z;
  b.kind = r3.w;
#else
  Blade b = placedBlade(uTileOrigin, uTileHash, k);
#endif
  // The last instance's slots past the tile's blades draw nothing.
  if (float(k) >= uTileBlades) b.kept = 0.0;
  // Where the grass grows (growth.glsl: the map, painting, clearings), read as it is drawn so a
  // clearing shows the next frame: a blade stays where its own share lies under the density.
  if (fract(b.rotation * 7919.7) >= growthAt(b.p + b.pull).r) b.kept = 0.0;

  // Thinning with distance: blades ranked past the density at their distance shrink away over the
  // fade band; the survivors widen so the meadow keeps its coverage.
  float dist = distance(b.p, uCameraPos.xz);
  float density = dist <= uDensity.x ? 1.0 : max(uDensity.x * uDensity.x / (dist * dist), uDensity.y);
  // However dense the meadow, no more than the screen can show (scene/ScreenDensity.h).
  float capDist = max(dist, 1.0);
  density = min(density, min(uDensityCap.x / capDist, uDensityCap.y / (capDist * capDist * capDist)));
  float rank = (b.k + 0.5) / uTileBlades;
  float keep = clamp((density * (1.0 + uDensity.z) - rank) / (density * uDensity.z), 0.0, 1.0);
  // Width * count would keep the coverage, but wider blades read as cards: WIDEN_CAP is 1 (the
  // blades keep their width, at least MIN_BLADE_PIXELS on screen) and the terrain takes on the
  // grass's colour in the distance for the rest.
  float widen = min(1.0 / density, WIDEN_CAP);
  // Before the grass distance every blade shrinks away; the ground beyond wears the meadow's colour.
  keep *= clamp((uDensity.w - dist) / uGrassFade, 0.0, 1.0);
#else
  Blade b = bladeLook(iRoot, iRotation, iHeight);
  float keep = 1.0;
  float widen = 1.0;
#endif
  keep *= b.kept;
  vec3 root = vec3(b.p.x + b.pull.x, b.rootY, b.p.y + b.pull.y);
  int kind = int(b.kind);
  float variation = b.variation, variation2 = b.variation2;
  float clumping = uLook.x, variety = uLook.z;
  float kindWidth = kind == 1 ? 0.6 : kind == 2 ? 0.5 : kind == 3 ? 0.28 : 1.0;

  float height = uBladeHeight * b.heightMul * keep;
  float width = uBladeWidth * (0.75 + 0.5 * variation) * widen * keep * kindWidth;
  // Below the minimum width on screen the blade keeps that width and fades its coverage instead
  // (dithered in grass.frag), so thin far blades neither shimmer nor vanish between pixels.
  float pixel = uPixelScale * (uViewProj * vec4(root, 1.0)).w;
  float coverage = 1.0;
  if (width < MIN_BLADE_PIXELS * pixel) {
    coverage = width / (MIN_BLADE_PIXELS * pixel);
    width = MIN_BLADE_PIXELS * pixel;
  }

  vec3 side = vec3(cos(b.rotation), 0.0, -sin(b.rotation));

  // Total bend: the blade's lean plus the wind and the walker's push.
  // Wet, the blade is heavier: it hangs further over along its lean and sways less.
  float leanLength = length(b.lean);
  vec2 bend = b.lean + (b.lean / max(leanLength, 1e-4)) * (0.35 * uWet) + windBend(root.xz, variation) * (1.0 - 0.3 * uWet) +
              trampleBend(root.xz);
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
    // In flower (a share uSeason.w of them, all at the default day): the head, fuller in early
    // summer's flush; gone to seed: a small dry head.
    float headSize = variation < uSeason.w ? 5.0 * (1.0 + 0.6 * uFlush) : 2.0;
    taper = t < 0.74 ? 0.6 : headSize * (1.0 - abs(hd - 0.5) * 2.0) * step(t, 0.999);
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
  tint *= mix(vec3(1.0), mix(vec3(0.86, 1.04, 0.86), vec3(1.16, 1.04, 0.74), b.clumpHue), 0.9 * variety * clumping);
  tint = mix(tint, tint * vec3(0.78, 1.04, 0.72), b.lushness * 0.6);
  if (kind == 1) tint *= vec3(0.92, 1.0, 0.95);
  // Seed heads: straw-brown (linear), paler as they ripen in late summer.
  vec3 headColour = mix(vec3(0.30, 0.22, 0.10), vec3(0.55, 0.45, 0.26), uSeason.x);
  if (kind == 3 && variation < uSeason.w) {
    int hue = int(variation2 * 5.0);
    headColour = hue == 0 ? vec3(0.75, 0.55, 0.02) : hue == 1 ? vec3(0.78, 0.78, 0.72)
               : hue == 2 ? vec3(0.30, 0.12, 0.62) : hue == 3 ? vec3(0.72, 0.16, 0.38) : vec3(0.62, 0.05, 0.03);
  }
  // Autumn and winter darken every head.
  headColour = mix(headColour, vec3(0.16, 0.11, 0.06), max(uSeason.y, uSeason.z) * 0.7);
  vec4 turn = seasonTurn(b.dryness * (0.55 + 0.35 * variation2), variation, variation2);

#ifdef SHADOW_PASS
  vUV = aTexCoord;
  vWorld = world;
#else
  // Canopy occlusion: roots in dense grass see little sky; tips see it all.
  float occlusion = mix(1.0, 0.35 + 0.65 * smoothstep(0.0, 0.8, t), uCanopy);
  vSurface = vec4(aTexCoord, sign(aPosition.x), halfWidth);
  vUpOcclusion = vec4(tangent, occlusion);
  vFaceHead = vec4(face, headAmount);
  vTintDry = vec4(tint, turn.a);
  vTurnTo = turn.rgb;
  vSideCoverage = vec4(side, coverage);
  vHeadPixel = vec4(headColour, pixel);
#endif
  gl_Position = uViewProj * vec4(world, 1.0);
}
#endif
