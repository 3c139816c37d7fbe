// Wind: a bend (direction * angle in radians) for a blade rooted at p (render space). Two parts,
// mixed by gustiness: a travelling wave along the wind direction, so neighbouring blades sway
// together (uWindPhase carries the render origin's share of its two phases, computed in double on
// the CPU, wrapped to one period, so it does not jump when the origin steps), and gusts: patches of
// stronger wind tens of metres across, read from the weather map's gust noise as it scrolls with the
// wind (scene/Sky.h: mapOffset), so they roll through the meadow. A per-blade flutter keeps it alive.
// The far meadow's ground (terrain.frag) reads the same gusts, so they show past the blades too.
uniform float uTime;
uniform vec2 uWindDir;     // unit vector on the ground, the direction the wind blows towards
uniform float uWindSpeed;  // m/s
uniform vec2 uWindPhase;   // the origin's phase of the gust wave (x) and of its modulation (y), radians
uniform sampler2D uWeather;  // green: the gusts' noise (scene/WeatherNoise.h)
uniform float uGustiness;    // 0..1
uniform vec2 uGustOffset;    // the gust map's place (scene::mapOffset)

const float kGustMetres = 240.0;  // scene::kGustMetres

// The gusts at p: 0 between them, 1 in a gust's core.
float gustAt(vec2 p) {
  return smoothstep(0.45, 0.92, textureLod(uWeather, p / kGustMetres + uGustOffset, 0.0).g);
}

vec2 windBend(vec2 p, float bladeHash) {
  float strength = uWindSpeed * 0.085;
  float travel = dot(p, uWindDir) * 0.18;
  float phase = travel + uWindPhase.x - uTime * (0.8 + 0.15 * uWindSpeed);
  float slow = (travel - uTime * (0.8 + 0.15 * uWindSpeed)) * 0.41 + p.x * 0.05 + uWindPhase.y + 1.3;
  float wave = 0.5 + 0.5 * sin(phase) * (0.6 + 0.4 * sin(slow));
  float gust = uGustiness > 0.0 ? mix(wave, 0.1 + 1.25 * gustAt(p), uGustiness) : wave;
  float flutter = sin(uTime * (3.0 + 2.0 * bladeHash) + bladeHash * 6.2831) * 0.18;
  float angle = min(strength * (0.3 + 0.7 * gust + flutter), 1.25);
  vec2 across = vec2(-uWindDir.y, uWindDir.x);
  return uWindDir * angle + across * (strength * 0.12 * sin(uTime * 1.7 + bladeHash * 9.0));
}
