// The terrain's clipmap levels on the GPU (scene/Clipmap.h explains the scheme): per level a layer of
// a toroidal RGBA32F texture whose texel for cell c holds the heights of its four corners
// (c, c + x, c + z, c + x + z), and where each level's window lies. Grid indices here are relative
// to the render origin (scene/WorldOrigin.h), so every number stays small at any distance from the
// world's origin. The constants come from C++ as defines (render/ClipmapTerrain.cpp).
//   CLIPMAP_LEVELS, CLIPMAP_QUADS, CLIPMAP_TEXELS, CLIPMAP_SPACING, MORPH_START, MORPH_END

uniform highp sampler2DArray uHeights;   // per cell: the corner heights h00, h10, h01, h11
uniform highp sampler2DArray uVertices;  // per grid point: height, dh/dx, dh/dz
// Per level: the window's minimum corner as a grid index relative to the render origin (xy), and
// the texel that holds it (zw).
uniform highp ivec4 uLevels[CLIPMAP_LEVELS];
// The outermost level drawn (the clipmap keeps fewer than CLIPMAP_LEVELS for the hills): it does
// not morph.
uniform int uClipmapOuter;

float levelSpacing(int level) { return CLIPMAP_SPACING * float(1 << level); }

// The corner heights of the cell at relative grid index `rel` of a level (within its window and margins).
vec4 levelCell(int level, ivec2 rel) {
  ivec4 w = uLevels[level];
  ivec2 t = (w.zw + rel - w.xy) & (CLIPMAP_TEXELS - 1);  // CLIPMAP_TEXELS is a power of two
  return texelFetch(uHeights, ivec3(t, level), 0);
}

// The height and slope at grid point `rel` of a level.
vec4 levelVertex(int level, ivec2 rel) {
  ivec4 w = uLevels[level];
  ivec2 t = (w.zw + rel - w.xy) & (CLIPMAP_TEXELS - 1);
  return texelFetch(uVertices, ivec3(t, level), 0);
}

// The height inside a cell at fraction f, on the cell's two triangles (split from corner 00 to 11),
// the same expression as scene::Terrain::heightAt.
float cellHeight(vec4 h, vec2 f) {
  return f.x >= f.y ? h.x + f.x * (h.y - h.x) + f.y * (h.w - h.y) : h.x + f.y * (h.z - h.x) + f.x * (h.w - h.z);
}

// The morph factor of a level at Chebyshev distance d from the camera (0 for the outermost level).
float levelMorph(int level, float d) {
  if (level >= uClipmapOuter) return 0.0;
  return clamp((d / levelSpacing(level) - MORPH_START) / (MORPH_END - MORPH_START), 0.0, 1.0);
}

// The drawn height at p from level l, if its window holds p (d: p's Chebyshev distance from the
// camera), blended towards the next level by the level's morph.
bool levelHeightAt(int l, vec2 p, float d, out float height) {
  float s = levelSpacing(l);
  vec2 u = p / s;
  ivec2 c = ivec2(floor(u));
  ivec2 local = c - uLevels[l].xy;
  height = 0.0;
  if (any(lessThan(local, ivec2(0))) || any(greaterThanEqual(local, ivec2(CLIPMAP_QUADS)))) return false;
  float h = cellHeight(levelCell(l, c), u - vec2(c));
  float a = levelMorph(l, d);
  if (a <= 0.0) {
    height = h;
    return true;
  }
  vec2 u1 = u * 0.5;
  ivec2 c1 = ivec2(floor(u1));
  float h1 = cellHeight(levelCell(l + 1, c1), u1 - vec2(c1));
  height = a >= 1.0 ? h1 : h + (h1 - h) * a;
  return true;
}

// The drawn terrain's height at render-space point p (x, z) for a camera at `eye` (render space):
// the finest level whose window holds p, blended towards the next by that level's morph. Levels
// beyond `maxLevel` are not searched (grass never stands that far).
float terrainHeightAt(vec2 p, vec3 eye, int maxLevel) {
  float d = max(abs(p.x - eye.x), abs(p.y - eye.z));
  for (int l = 0; l < CLIPMAP_LEVELS; ++l) {
    if (l > maxLevel || l > uClipmapOuter) break;
    float h;
    if (levelHeightAt(l, p, d, h)) return h;
  }
  return 0.0;
}

// The same for a point at any distance, searching only the levels round the one its distance
// calls for: a level's window reaches at least 58 of its cells from the camera on every side
// (half its quads less the snapping) and at most 60, so the finest level holding p is the one
// whose 58 cells fall short of p's distance, or the next.
float terrainHeightAnywhere(vec2 p, vec3 eye) {
  float d = max(abs(p.x - eye.x), abs(p.y - eye.z));
  int first = clamp(int(floor(log2(max(d, 1.0) / (58.0 * CLIPMAP_SPACING)))), 0, uClipmapOuter);
  for (int k = 0; k < 2; ++k) {
    int l = first + k;
    if (l > uClipmapOuter) break;
    float h;
    if (levelHeightAt(l, p, d, h)) return h;
  }
  return 0.0;
}

// The terrain's slope (dh/dx, dh/dz) at the grid point nearest to p, from the finest level whose
// window holds p (the grass's look follows the lie of the land; both grass modes read it here).
vec2 terrainSlopeAt(vec2 p, vec3 eye) {
  for (int l = 0; l < CLIPMAP_LEVELS; ++l) {
    if (l > uClipmapOuter) break;
    ivec2 g = ivec2(floor(p / levelSpacing(l) + 0.5));
    ivec2 local = g - uLevels[l].xy;
    if (any(lessThan(local, ivec2(0))) || any(greaterThan(local, ivec2(CLIPMAP_QUADS)))) continue;
    return levelVertex(l, g).yz;
  }
  return vec2(0.0);
}
