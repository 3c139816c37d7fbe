// Wind: a bend (direction * angle in radians) for a blade rooted at p (render space). Gusts travel
// along the wind direction, so neighbouring blades sway together; a per-blade flutter keeps it
// alive. uWindPhase carries the render origin's share of the two phases (computed in double on the
// CPU, wrapped to one period), so the gusts are a function of the world position and do not jump
// when the origin steps.
uniform float uTime;
uniform vec2 uWindDir;     // unit vector on the ground, the direction the wind blows towards
uniform float uWindSpeed;  // m/s
uniform vec2 uWindPhase;   // the origin's phase of the gust wave (x) and of its modulation (y), radians

vec2 windBend(vec2 p, float bladeHash) {
  float strength = uWindSpeed * 0.085;
  float travel = dot(p, uWindDir) * 0.18;
  float phase = travel + uWindPhase.x - uTime * (0.8 + 0.15 * uWindSpeed);
  float slow = (travel - uTime * (0.8 + 0.15 * uWindSpeed)) * 0.41 + p.x * 0.05 + uWindPhase.y + 1.3;
  float gust = 0.5 + 0.5 * sin(phase) * (0.6 + 0.4 * sin(slow));
  float flutter = sin(uTime * (3.0 + 2.0 * bladeHash) + bladeHash * 6.2831) * 0.18;
  float angle = min(strength * (0.3 + 0.7 * gust + flutter), 1.25);
  vec2 across = vec2(-uWindDir.y, uWindDir.x);
  return uWindDir * angle + across * (strength * 0.12 * sin(uTime * 1.7 + bladeHash * 9.0));
}
