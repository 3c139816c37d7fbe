// The sky, shared by the lighting pass (its indirect specular and its aerial perspective read it)
// and sky.frag (the sky's own pixels): an analytic dome around the chosen sky colour, paler and
// brighter towards the horizon, a forward-scattering halo around the sun (Henyey-Greenstein) and the
// sun's disc, tinted by the light's colour; then ACES tone mapping and gamma. Needs common.glsl (PI).
uniform vec3 uLightColor;      // colour * intensity, linear
uniform vec3 uSkyColor;        // linear
#ifndef POINT_LIGHT
uniform vec3 uLightDir;        // towards the light
#endif

// Henyey-Greenstein phase function (forward scattering for g > 0), normalised over the sphere.
float phaseHG(float cosTheta, float g) {
  float g2 = g * g;
  float x = max(1.0 + g2 - 2.0 * g * cosTheta, 1e-4);
  return (1.0 - g2) / (4.0 * PI * x * sqrt(x));
}

// The sky's radiance without the sun's disc, scaled so that after tone mapping the sky straight up
// shows about the chosen sky colour; the horizon is paler and brighter, as haze makes it.
vec3 skyDome(vec3 dir) {
  float up = clamp(dir.y, 0.0, 1.0);
  vec3 zenith = uSkyColor * 1.6;
  vec3 horizon = mix(uSkyColor * 1.6, vec3(1.45, 1.42, 1.36), 0.5);
  vec3 sky = mix(horizon, zenith, pow(up, 0.45));
#ifndef POINT_LIGHT
  float mu = dot(dir, uLightDir);
  // The halo: strongest around the sun, wider and warmer near the horizon (longer air path).
  float airmass = 1.0 / (max(up, 0.0) + 0.15);
  sky += uLightColor * (phaseHG(mu, 0.78) * 0.09 + phaseHG(mu, 0.3) * 0.05) * min(airmass, 4.0) * 0.5;
#endif
  return sky;
}

vec3 skyRadiance(vec3 dir) {
  vec3 sky = skyDome(dir);
#ifndef POINT_LIGHT
  // The sun's disc (about half a degree across), with a soft rim.
  float mu = dot(dir, uLightDir);
  sky += uLightColor * smoothstep(0.99993, 0.99997, mu) * 12.0 * step(-0.02, uLightDir.y);
#endif
  return sky;
}


vec3 acesFilm(vec3 x) {
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// The finished (tone-mapped, gamma-encoded) colour of the sky seen in direction `dir`.
vec4 skyPixel(vec3 dir) { return vec4(pow(acesFilm(skyRadiance(dir)), vec3(1.0 / 2.2)), 1.0); }
