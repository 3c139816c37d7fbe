// The atmosphere model shared by its LUT passes (atmosphere_*.frag) and the shaders that read the
// LUTs (sky.glsl): Earth's air as scene/Sky.h describes it (lengths in km), Rayleigh and Mie
// scattering, ozone absorption, and the LUTs' parameterisations after Hillaire 2020 (transmittance
// and sky-view) and Bruneton 2017 (the transmittance's horizon-preserving mapping). Needs
// common.glsl (PI).
uniform vec3 uRayleigh;     // scattering at sea level, per km
uniform vec2 uMie;          // scattering, extinction at sea level, per km
uniform vec3 uOzone;        // absorption at the layer's peak, per km
uniform vec4 uHeights;      // Rayleigh and Mie scale heights, ozone centre and half width (km)
uniform vec2 uRadii;        // ground and top of the atmosphere (km from the centre)
uniform float uMieG;
uniform vec3 uGroundAlbedo;

const float kViewAltitude = 0.05;  // km: the viewer of the sky-view LUT stands here

// Without float render targets (no EXT_color_buffer_float) the LUTs are RGBA8: values in [0, inf)
// are stored as sqrt(x / (1 + x)), coarser but never clipped.
vec4 encodeLut(vec3 x) {
#ifdef ATMOSPHERE_8BIT
  return vec4(sqrt(x / (1.0 + x)), 1.0);
#else
  return vec4(x, 1.0);
#endif
}
vec3 decodeLut(vec3 y) {
#ifdef ATMOSPHERE_8BIT
  vec3 q = y * y;
  return q / max(1.0 - q, 1e-4);
#else
  return y;
#endif
}

// Distance from radius r along a ray with cosine mu to the zenith to the sphere of radius R: the
// nearest hit in front, or -1.
float raySphere(float r, float mu, float R) {
  float disc = r * r * (mu * mu - 1.0) + R * R;
  if (disc < 0.0) return -1.0;
  float s = sqrt(disc);
  float near = -r * mu - s;
  return near > 0.0 ? near : -r * mu + s;
}
bool hitsGround(float r, float mu) {
  return mu < 0.0 && r * r * (mu * mu - 1.0) + uRadii.x * uRadii.x >= 0.0;
}

struct Medium {
  vec3 scatterRayleigh;
  float scatterMie;
  vec3 extinction;
};
Medium mediumAt(float r) {
  float h = max(r - uRadii.x, 0.0);
  float rayleigh = exp(-h / uHeights.x);
  float mie = exp(-h / uHeights.y);
  float ozone = max(0.0, 1.0 - abs(h - uHeights.z) / uHeights.w);
  Medium m;
  m.scatterRayleigh = uRayleigh * rayleigh;
  m.scatterMie = uMie.x * mie;
  m.extinction = uRayleigh * rayleigh + vec3(uMie.y * mie) + uOzone * ozone;
  return m;
}

float rayleighPhase(float c) { return 3.0 / (16.0 * PI) * (1.0 + c * c); }
float miePhase(float c) {
  float g = uMieG, g2 = g * g;
  float k = 3.0 / (8.0 * PI) * (1.0 - g2) / (2.0 + g2);
  return k * (1.0 + c * c) / pow(max(1.0 + g2 - 2.0 * g * c, 1e-4), 1.5);
}

// The transmittance LUT (Bruneton's mapping: the horizon gets as many texels as the zenith).
vec2 transmittanceUv(float r, float mu) {
  float H = sqrt(uRadii.y * uRadii.y - uRadii.x * uRadii.x);
  float rho = sqrt(max(r * r - uRadii.x * uRadii.x, 0.0));
  float d = max(raySphere(r, mu, uRadii.y), 0.0);
  float dMin = uRadii.y - r, dMax = rho + H;
  return vec2((d - dMin) / max(dMax - dMin, 1e-4), rho / H);
}
void transmittanceRMu(vec2 uv, out float r, out float mu) {
  float H = sqrt(uRadii.y * uRadii.y - uRadii.x * uRadii.x);
  float rho = H * uv.y;
  r = sqrt(rho * rho + uRadii.x * uRadii.x);
  float dMin = uRadii.y - r, dMax = rho + H;
  float d = dMin + uv.x * (dMax - dMin);
  mu = d == 0.0 ? 1.0 : clamp((H * H - rho * rho - d * d) / (2.0 * r * d), -1.0, 1.0);
}

// The sky-view LUT: x the azimuth from the sun (0 towards it, 1 away, square-root spaced so the
// sun's halo gets texels), y the sky from the horizon (0) to the zenith (1), spaced as the square
// root of the view's height (its cosine to the zenith), so the horizon, where the light changes
// fastest, gets the most rows. Only the sky above the horizon: below it the frame shows ground
// (sky.glsl's skyDome holds the horizon's colour there). No inverse trigonometry on either side.
vec2 skyViewUv(float viewZenithCos, float azimuthCos) {
  return vec2(sqrt(clamp(-azimuthCos * 0.5 + 0.5, 0.0, 1.0)), sqrt(clamp(viewZenithCos, 0.0, 1.0)));
}
void skyViewDirection(vec2 uv, out float viewZenithCos, out float azimuthCos) {
  viewZenithCos = uv.y * uv.y;
  float x = uv.x * uv.x;
  azimuthCos = -(x * 2.0 - 1.0);
}
