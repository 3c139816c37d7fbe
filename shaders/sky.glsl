// The sky as the frame sees it, from the atmosphere pass's LUTs (render/AtmospherePass.h): the
// sky-view LUT for the air's own light, the sun's and the moon's discs, the stars turning about the
// pole, and the cloud layer lit through the same air, drifting with the wind. Shared by sky.frag
// (the sky's pixels) and the lighting pass (indirect light, the far hills' haze, cloud shadows).
// Every radiance is already exposed (scene/Sky.h); skyPixel tone-maps. Needs common.glsl (PI).
// The stars and the clouds are compiled in only with SKY_STARS and SKY_CLOUDS: a rasteriser that
// runs both sides of a branch (llvmpipe) pays for them in every sky pixel, shown or not, so the
// lighting pass uses the programs with them only at night and under a cloud cover.
#include "atmosphere.glsl"

uniform vec3 uCameraPos;       // render space
uniform sampler2D uSkyView;    // exposed radiance (atmosphere_skyview.frag)
#ifdef SKY_AMBIENT_VARYING
flat in vec3 vSkyAmbient;      // the 1 x 1 ambient texel, read by fullscreen.vert
#else
uniform sampler2D uSkyAmbient; // 1 x 1: the sky's light on a level surface / pi, exposed
#endif
uniform sampler2D uWeather;    // red: clouds, green: gusts (scene/WeatherNoise.h), tiling
uniform sampler2D uClouds;     // the clouds with their detail (scene::cloudMap), tiling
uniform vec3 uSunDir;          // towards the sun (it may be below the horizon)
uniform vec2 uSunAzimuth;      // the sun's direction along the ground (x, z), unit length
uniform vec3 uMoonDir;
uniform vec3 uSunDisc;         // the sun's disc and the moon's, exposed
uniform vec3 uMoonDisc;
uniform float uStarGlow;       // a star's radiance, exposed
uniform float uStarTwilight;   // how far the twilight sky's brightness lowers the stars' contrast (1 at night)
uniform mat3 uStarTurn;        // the sky's directions to the stars' sphere (the hour's turn)
uniform float uCloudCover;     // 0..1
uniform vec2 uCloudOffset;     // the cloud map's place (scene::mapOffset)
uniform vec3 uCloudLight;      // sunlight and moonlight at the cloud layer, exposed
uniform float uCloudHeight;    // the layer's height in render space (metres)
// The air near the ground (render/AtmospherePass.cpp): x how many times hazier than the clear air
// it is at its base, y and z where the terrain's last stretch fades into it (metres from the
// camera: the drawn terrain's end), w the height over which it thins by a factor e (0: it does not).
uniform vec4 uAir;
uniform float uAirBase;        // the haze's base height (render space)
uniform vec4 uOvercast;        // the rain's overcast (scene::Overcast): the grey sky's zenith radiance, exposed; how far it has closed (0..1)
uniform float uCloudBlock;     // how much of the direct light a cloud stops
uniform vec3 uAmbientFill;     // the twilight sky's light the LUT lacks, as an ambient, exposed (scene::SkyLight::twilightFill):
                               // the lighting adds it to the meadow's indirect light

const float kCloudMetres = 9000.0;  // scene::kCloudMetres
const float kCloudMapLow = 0.11, kCloudMapRange = 1.22;  // scene::cloudMap's encoding

// Henyey-Greenstein phase function (forward scattering for g > 0), normalised over the sphere.
float phaseHG(float cosTheta, float g) {
  float g2 = g * g;
  float x = max(1.0 + g2 - 2.0 * g * cosTheta, 1e-4);
  return (1.0 - g2) / (4.0 * PI * x * sqrt(x));
}

// The overcast sky's radiance at elevation sin h = `up` (as the CIE overcast sky, brighter towards
// the zenith, but with the rain's haze only halving it at the horizon); below it, the horizon's.
vec3 overcastSky(float up) { return uOvercast.rgb * (0.5 + 0.5 * max(up, 0.0)); }

vec3 skyAmbient() {
#ifdef SKY_AMBIENT_VARYING
  vec3 clear = decodeLut(vSkyAmbient);
#else
  vec3 clear = decodeLut(texelFetch(uSkyAmbient, ivec2(0), 0).rgb);
#endif
  // Under that sky a level surface gets E = pi Lz (1/2 + 1/3): its ambient (E / pi) is 5/6 Lz.
  return mix(clear, uOvercast.rgb * (5.0 / 6.0), uOvercast.a);
}

// The cosine of the angle along the ground between the horizontal direction `h` and the sun.
float azimuthCosTo(vec2 h) {
  float lh = length(h);
  return lh > 1e-4 ? dot(h, uSunAzimuth) / lh : 1.0;
}

// The air's light seen in direction `dir` (no discs, stars or clouds). Below the horizon the
// ground hides the air beyond (the endless terrain, or past the report's field the haze): the
// horizon's colour in that direction.
vec3 skyDome(vec3 dir) {
  vec3 clear = decodeLut(texture(uSkyView, skyViewUv(dir.y, azimuthCosTo(dir.xz))).rgb);
  return mix(clear, overcastSky(dir.y), uOvercast.a);
}

// The sky just above the horizon (3 % up) towards the horizontal direction `h`: the light of a
// long path through the air near the ground, which the aerial perspective of far hills takes on.
vec3 skyHorizon(vec2 h) {
  vec3 clear = decodeLut(texture(uSkyView, skyViewUv(0.03, azimuthCosTo(h))).rgb);
  return mix(clear, overcastSky(0.03), uOvercast.a);
}

// The cloud layer's density at a point of the layer (render-space x, z), thresholded so that a share
// cloudCover of the sky is cloud: for the sky (`detail`) from the cloud map, whose texels hold the
// fBm with a finer copy over it for the edges (scene::cloudMap); shadows on the ground, soft anyway,
// from the fBm alone, read magnified (a texel is 35 m), at its base level.
float cloudDensity(vec2 p, bool detail) {
  if (uCloudCover <= 0.0) return 0.0;
  vec2 uv = p / kCloudMetres + uCloudOffset;
  float n = detail ? texture(uClouds, uv).r * kCloudMapRange - kCloudMapLow : textureLod(uWeather, uv, 0.0).r;
  float edge = 1.0 - uCloudCover;
  return smoothstep(edge - 0.04, edge + 0.22, n) * smoothstep(0.0, 0.08, uCloudCover);
}

// The clouds in direction `dir` over the sky behind them (`behind`).
vec3 withClouds(vec3 dir, vec3 behind) {
  if (dir.y <= 0.005 || uCloudCover <= 0.0) return behind;
  float t = uCloudHeight / dir.y;  // metres to the layer (the camera's height is small beside it)
  vec2 p = dir.xz * t;
  float d = cloudDensity(p + uCameraPos.xz, true);
  // Far out the layer thins into the haze of the horizon.
  float alpha = d * (1.0 - smoothstep(12000.0, 45000.0, t));
  float mu = dot(dir, uSunDir);
  // Lit by the sun through the air: a bright forward-scattering rim around the sun, thicker parts
  // darker underneath; the sky lights them from all round.
  vec3 lit = uCloudLight * (0.11 + 0.9 * phaseHG(mu, 0.5)) * (1.0 - 0.5 * d) + skyAmbient() * (1.4 - 0.6 * d);
  // A rain deck: thick grey cloud lit through itself, darker where it is thickest.
  lit = mix(lit, uOvercast.rgb * (1.12 - 0.45 * d), uOvercast.a);
  vec3 cloud = mix(lit, behind, smoothstep(6000.0, 30000.0, t) * 0.6);
  return mix(behind, cloud, alpha);
}

// The stars: a hashed cell grid on the turning sphere of the stars, about one pixel each, fading
// towards the horizon (the air's extinction). A star shows only where it outshines the sky behind
// it (`behind`, exposed) by enough to be seen: none in a bright twilight, the brightest first as it
// darkens, all of them in full night. Its peak stays under the tone map's shoulder, so a star is
// a point of a pixel or two at any exposure, never a white blob.
vec3 stars(vec3 dir, vec3 behind) {
  // By day even the brightest (12.3 times uStarGlow) would not show: nothing to do.
  if (uStarGlow < 2e-4 || dir.y <= 0.0) return vec3(0.0);  // 2e-4: AtmospherePass kStarsShow
  vec3 q = uStarTurn * dir * 220.0;
  vec3 cell = floor(q);
  uint h = hash32(uint(int(cell.x) + 4096) * 73856093u ^ hash32(uint(int(cell.y) + 4096) * 19349663u) ^
                  hash32(uint(int(cell.z) + 4096) * 83492791u));
  float u = unitFloat(h);
  const float kShare = 0.022;  // of the cells hold a star
  if (u > kShare) return vec3(0.0);
  vec3 at = cell + 0.5 + (vec3(unitFloat(hash32(h)), unitFloat(hash32(h + 1u)), unitFloat(hash32(h + 2u))) - 0.5) * 0.6;
  float core = exp(-dot(q - at, q - at) * 6.0);
  float bright = (pow(1.0 - u / kShare, 6.0) * 12.0 + 0.3) * uStarGlow;  // a few bright ones, many faint
  float sky = dot(behind, vec3(0.2126, 0.7152, 0.0722));
  // Twilight lowers a star's contrast against the sky (uStarTwilight, AtmospherePass).
  float seen = smoothstep(2.0, 6.0, bright * uStarTwilight / max(sky, 1e-7));
  vec3 tint = mix(vec3(1.0, 0.85, 0.7), vec3(0.75, 0.85, 1.0), unitFloat(hash32(h + 3u)));
  return tint * (core * min(bright, 0.8) * seen * smoothstep(0.0, 0.25, dir.y));
}

vec3 skyRadiance(vec3 dir) {
  vec3 sky = skyDome(dir);
  // The discs (about half a degree across) with soft rims; the moon's shows its round limb.
  float mu = dot(dir, uSunDir);
  // (An overcast hides them, the horizon's band too.)
  float open = 1.0 - uOvercast.a;
  sky += uSunDisc * (smoothstep(0.99993, 0.99997, mu) * step(-0.02, uSunDir.y) * open);
  float muMoon = dot(dir, uMoonDir);
  sky += uMoonDisc * (smoothstep(0.99993, 0.99996, muMoon) * step(-0.02, uMoonDir.y) * open);
#ifdef SKY_STARS
  sky += stars(dir, sky) * open;
#endif
#ifdef SKY_CLOUDS
  return withClouds(dir, sky);
#else
  return sky;
#endif
}

vec3 acesFilm(vec3 x) {
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// The finished (tone-mapped, gamma-encoded) colour of the sky seen in direction `dir`.
vec4 skyPixel(vec3 dir) { return vec4(pow(acesFilm(skyRadiance(dir)), vec3(1.0 / 2.2)), 1.0); }
