// Where grass grows by the lie of the land (the settings grassHeightRange and grassMaxSlope), and
// a land's rock on its steep slopes: the blades (grass.vert) thin out by it, and the ground
// (terrain.frag) shows bare soil and rock where they do, so the far meadow keeps the meadow's colour
// only where grass grows. Set by render::GrassRenderer::setLandUniforms.
uniform vec4 uGrassRules;  // the height range (render space), its fade margin (metres), the water's level
                           // (render space; far below every ground without water)
uniform vec2 uGrassSlope;  // slope tangents: blades start to thin, none are left
uniform float uRock;       // 1 on a land (its steep slopes are rock), 0 over the procedural hills

// 0..1: the share of the meadow's blades that grow at render-space height y on ground of slope
// tangent `slopeTan` (|gradient|).
float grassGrowth(float y, float slopeTan) {
  float m = uGrassRules.z;
  float h = smoothstep(uGrassRules.x, uGrassRules.x + m, y) * (1.0 - smoothstep(uGrassRules.y - m, uGrassRules.y, y));
  float s = 1.0 - smoothstep(uGrassSlope.x, uGrassSlope.y, slopeTan);
  // None under water; the shore's blades start a hand's width above it (scene/Water.h).
  float w = smoothstep(uGrassRules.w + SHORE_BARE, uGrassRules.w + SHORE_GRASS, y);
  return h * s * w;
}

// 0..1: how wet the ground is at height y from the water lapping at its shore (0 without water).
float shoreWet(float y) { return 1.0 - smoothstep(uGrassRules.w, uGrassRules.w + SHORE_WET, y); }

// 0..1: how much the ground is rock: a land's slopes of 40 to 50 degrees turn to rock.
float rockAt(float slopeTan) { return uRock * smoothstep(0.84, 1.19, slopeTan); }
