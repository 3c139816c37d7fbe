// The meadow through the year (scene::seasonOf, docs/WEATHER.md): what a leaf turns to and how far;
// and how wet it is after rain.
// Shared by grass.vert (each blade, with its own variations) and terrain.frag (the far meadow, as
// an average blade). At the default day every weight is 0 and bloom 1: spring's green, as ever.
uniform vec4 uSeason;  // straw (late summer), autumn (gold, brown), winter (dull brown), bloom (0..1)
uniform float uFlush;  // 0..1: early summer's fullest flowering
uniform float uWet;    // 0..1: the meadow's wetness after rain (scene::wetnessAfter)

// Wet leaves and soil: darker (the film of water lets less light scatter back out) and glossier.
const float kWetDarkGrass = 0.72, kWetDarkSoil = 0.55, kWetRough = 0.45;

const vec3 kStraw = vec3(1.0, 0.78, 0.3);  // dry grass: the leaf's own light and shade in straw

// The colour the leaf turns to (times its own luminance, grass.frag) and how far (0..1), from its
// dryness in the meadow and two per-blade variations v, w (0..1): which blades turn first, and
// whether to gold or to rust.
vec4 seasonTurn(float dry, float v, float w) {
  vec3 to = kStraw;
  float turn = max(dry, uSeason.x * (0.3 + 0.7 * w));
  to = mix(to, mix(vec3(1.2, 0.66, 0.16), vec3(0.7, 0.32, 0.12), v), uSeason.y);
  turn = mix(turn, 0.55 + 0.45 * w, uSeason.y);
  to = mix(to, vec3(0.34, 0.27, 0.17), uSeason.z);
  turn = mix(turn, 0.8 + 0.2 * w, uSeason.z);
  return vec4(to, turn);
}
