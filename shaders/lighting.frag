// Deferred lighting: reads the G-buffer, reconstructs the world position from depth, and shades one
// light (the sun or at night the moon, or a point light when POINT_LIGHT is defined) with
// Cook-Torrance, shadowed by its shadow map with PCF (the sun's cascades, cross-faded at their
// borders) and by the clouds. Indirect light (the sky's, from the atmosphere's ambient texel, and
// except on grass sky specular from the sky-view LUT) is scaled by ambient occlusion and is never
// shadowed. Aerial perspective, ACES tone mapping and gamma end it: the air between the camera and
// the point dims it and adds the air's own light, the sky just above the horizon in that direction
// (the light of a long path through the same air), so far hills turn lighter and bluer and the haze
// towards the sun glows; it reaches the horizon's colour before the terrain's last level ends.
#include "common.glsl"
#include "pbr.glsl"
#include "sky.glsl"
#ifdef FOG
#include "fog.glsl"
#endif

in vec2 vUV;
out vec4 outColor;

uniform sampler2D uAlbedo;
uniform sampler2D uNormal;
uniform sampler2D uMaterial;
uniform sampler2D uDepth;

uniform mat4 uInvViewProj;
uniform vec3 uLightColor;      // the light's radiance at the ground, exposed
uniform float uAmbient;        // the ambientOcclusion setting: strength of the indirect light
uniform bool uShadows;
uniform float uWet;            // the meadow's wetness (scene::wetnessAfter): wet blades shine more

#ifdef POINT_LIGHT
uniform samplerCubeShadow uShadowCube;
uniform vec3 uLightPos;
uniform float uLightFar;
#else
uniform vec3 uLightDir;        // towards the light (the sun, or the moon at night)
uniform highp sampler2DArrayShadow uShadowMap;  // one layer per cascade
uniform mat4 uLightViewProj[4];
uniform int uCascadeCount;     // 1..4
uniform vec4 uCascadeEnd;      // far end of each cascade along the view axis (metres)
uniform vec4 uCascadeBand;     // cross-fade band after each cascade's end (metres)
uniform vec3 uCameraForward;
uniform bool uShadowDebug;     // tint each cascade
uniform vec2 uShadowTexel;     // 1 / shadow map size
uniform float uShadowCover;    // metres from the camera the shadow map covers
uniform bool uContactShadows;  // march the depth buffer towards the sun near the camera
uniform mat4 uViewProj;        // the G-buffer's (jittered) view-projection
uniform vec2 uNearFar;         // the camera's near and far planes
#endif

// The G-buffer at this pixel. The pass runs at the G-buffer's size, so this pixel's texel is
// ivec2(gl_FragCoord.xy): texelFetch reads it without the filtering and level selection a sampled
// read pays for (the same value). legacyPasses samples it.
#ifdef LEGACY_PASSES
#define GBUFFER_AT(map) texture(map, vUV)
#else
#define GBUFFER_AT(map) texelFetch(map, ivec2(gl_FragCoord.xy), 0)
#endif

// Aerial perspective: the share of the colour at distance d (metres) along the unit direction dir
// (from the camera) that reaches the camera, per channel, from the air's extinction at the ground
// (uAir.x times the clear air's: the aerosol the lowest air holds), thinning with height over a
// land (uAir.w: the density's mean along the ray, e^(-h/H) integrated in closed form). The last
// stretch of the terrain fades completely, so the ground never shows an edge against the sky.
vec3 airTransmittance(vec3 dir, float d) {
  vec3 extinction = uRayleigh + vec3(uMie.y);  // per km at the ground
  float path = d;
  if (uAir.w > 0.0) {
    float k = max(dir.y * d / uAir.w, -30.0);
    float mean = abs(k) > 1e-3 ? (1.0 - exp(-k)) / k : 1.0 - 0.5 * k;
    path = d * exp(-max(uCameraPos.y - uAirBase, 0.0) / uAir.w) * mean;
  }
  return exp(-extinction * (uAir.x * path / 1000.0)) * (1.0 - smoothstep(uAir.y, uAir.z, d));
}

// The clouds' shadow on a point: the layer's density where the ray towards the light meets it.
float cloudShadow(vec3 world, vec3 L) {
#ifndef SKY_CLOUDS
  return 1.0;
#endif
  if (uCloudCover <= 0.0) return 1.0;
  vec3 q = world + L * ((uCloudHeight - world.y) / max(L.y, 0.08));
  // A rain's deck is closed: its shadow lies everywhere, not only under the layer's thick parts.
  return 1.0 - uCloudBlock * max(cloudDensity(q.xz, false), uOvercast.a);
}

#ifndef POINT_LIGHT
float cascadeShadow(vec3 p, int cascade) {
  vec4 ls = uLightViewProj[cascade] * vec4(p, 1.0);
  vec3 c = ls.xyz / ls.w * 0.5 + 0.5;
  if (c.x <= 0.0 || c.x >= 1.0 || c.y <= 0.0 || c.y >= 1.0 || c.z >= 1.0) return 1.0;
  float bias = 0.0004;
  float sum = 0.0;
#ifdef LEGACY_PASSES
  // 3x3 PCF over hardware-filtered (bilinear) comparisons: a soft 4.5x4.5-texel footprint.
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x)
      sum += texture(uShadowMap, vec4(c.xy + vec2(x, y) * uShadowTexel * 1.25, float(cascade), c.z - bias));
  return sum / 9.0;
#else
  // 2x2 hardware-filtered (bilinear) comparisons two texels apart: each covers 2x2 texels, together
  // a 4x4-texel footprint whose weights fall off towards its rim, as a tent filter's do. Nearly the
  // 3x3 pattern's softness for 4 taps instead of 9.
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      sum += texture(uShadowMap, vec4(c.xy + (vec2(x, y) * 2.0 - 1.0) * uShadowTexel, float(cascade), c.z - bias));
  return sum * 0.25;
#endif
}

// The cascade that holds a point `viewDepth` metres along the view axis (uCascadeCount past the last).
int cascadeAt(float viewDepth) {
  int i = 0;
  for (int k = 0; k < 3; ++k)
    if (k + 1 < uCascadeCount && viewDepth >= uCascadeEnd[k]) i = k + 1;
  return viewDepth >= uCascadeEnd[uCascadeCount - 1] ? uCascadeCount : i;
}

float sunShadow(vec3 world, vec3 n, float viewDepth) {
  float NdotL = clamp(dot(n, uLightDir), 0.0, 1.0);
  // Normal offset grows at grazing angles; the shadow pass also applies slope-scaled polygon offset.
  vec3 p = world + n * (0.03 + 0.06 * (1.0 - NdotL));
#ifdef ONE_CASCADE
  // One map (shadowCascades 1): no cascade to choose and no border to cross-fade, so neither is
  // compiled in (a rasteriser that runs both sides of a branch would take the second lookup always).
  return cascadeShadow(p, 0);
#else
  int i = min(cascadeAt(viewDepth), uCascadeCount - 1);
  float s = cascadeShadow(p, i);
  // Just past a cascade's end the previous cascade still holds the point (the shadow pass fits each
  // cascade over the band): cross-fade from it, so the change of resolution shows no seam.
  if (i > 0) {
    float into = viewDepth - uCascadeEnd[i - 1];
    float band = uCascadeBand[i - 1];
    if (into < band) s = mix(cascadeShadow(p, i - 1), s, clamp(into / band, 0.0, 1.0));
  }
  return s;
#endif
}
// Contact shadows: a short march from the point towards the sun through the G-buffer's depth. A
// step that lands behind what the camera saw there, by less than a blade's thickness, is in the
// shadow of that blade: the fine shadows of blades on each other and on the ground that a shadow
// map's texels are too coarse for. Only near the camera, where they show.
float viewDepthAt(ivec2 texel) {
  float z = texelFetch(uDepth, texel, 0).r * 2.0 - 1.0;
  return 2.0 * uNearFar.x * uNearFar.y / (uNearFar.y + uNearFar.x - z * (uNearFar.y - uNearFar.x));
}

float contactShadow(vec3 world, vec3 n, float dist) {
  if (!uContactShadows || dist > 24.0) return 1.0;
  float fade = 1.0 - smoothstep(16.0, 24.0, dist);
  float stepLen = 0.04 * (1.0 + dist * 0.06);
  // Interleaved gradient noise: a different start in neighbouring pixels, which FXAA/TAA smooth.
  float jitter = fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
  vec3 start = world + n * 0.02;
  // The march is a straight line, so it steps in clip space: the start's clip position plus a
  // multiple of the step's (one matrix product for the whole march, not one a step). The depth it
  // compares with is the G-buffer's texel under each step (the texel a nearest-filtered read gives).
  vec4 c0 = uViewProj * vec4(start, 1.0);
  vec4 dc = uViewProj * vec4(uLightDir * stepLen, 0.0);
  vec2 size = vec2(textureSize(uDepth, 0));
  for (int i = 0; i < 12; ++i) {
    vec4 c = c0 + dc * (float(i) + jitter + 0.5);
    vec2 uv = c.xy / c.w * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) break;
    float dz = c.w - viewDepthAt(min(ivec2(uv * size), ivec2(size) - 1));
    if (dz > 0.015 && dz < 0.3) return 1.0 - 0.6 * fade;
  }
  return 1.0;
}
#else
float pointShadow(vec3 world, vec3 n, vec3 L) {
  vec3 p = world + n * 0.04;
  vec3 d = p - uLightPos;
  float dist = length(d) / uLightFar - 0.002;
  // PCF on the cube: four taps around the direction, spread in proportion to distance.
  vec3 a = normalize(abs(d.x) < 0.9 * length(d) ? cross(d, vec3(1, 0, 0)) : cross(d, vec3(0, 1, 0)));
  vec3 b = normalize(cross(d, a));
  float r = 0.012 * length(d);
  float s = 0.0;
  s += texture(uShadowCube, vec4(d + a * r, dist));
  s += texture(uShadowCube, vec4(d - a * r, dist));
  s += texture(uShadowCube, vec4(d + b * r, dist));
  s += texture(uShadowCube, vec4(d - b * r, dist));
  return s * 0.25;
}
#endif

void main() {
  float depth = GBUFFER_AT(uDepth).r;
  vec4 clip = vec4(vUV * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  vec4 w = uInvViewProj * clip;
  vec3 world = w.xyz / w.w;
  vec3 toCamera = uCameraPos - world;
  vec3 V = normalize(toCamera);

#if defined(LEGACY_PASSES) || defined(POINT_LIGHT)
  // legacyPasses shades every pixel in this one pass, the sky's too (the point light's programs
  // serve both paths, so they keep it). Otherwise the pass runs depth-tested and the sky's pixels
  // never get here (sky.frag draws them): the sky is not compiled in at all, since a rasteriser
  // that runs both sides of a branch (llvmpipe) would pay for it in every lit pixel.
  if (depth >= 1.0) {
#ifdef FOG
    outColor = vec4(pow(acesFilm(fogged(skyRadiance(-V), -V, kSkyFogReach)), vec3(1.0 / 2.2)), 1.0);
#else
    outColor = skyPixel(-V);
#endif
    return;
  }
#endif

  vec3 albedo = decodeAlbedo(GBUFFER_AT(uAlbedo).rgb);
  vec4 nEnc = GBUFFER_AT(uNormal);
  vec3 N = decodeNormal(nEnc);
  bool noIndirectSpecular = nEnc.w > 0.5;
  vec3 mat = GBUFFER_AT(uMaterial).rgb;
  float roughness = clamp(mat.r, 0.05, 1.0);
  float ao = mat.g;
  float translucency = mat.b;

#ifdef POINT_LIGHT
  vec3 Lvec = uLightPos - world;
  float dist = length(Lvec);
  vec3 L = Lvec / dist;
  float falloff = 1.0 / (1.0 + dist * dist);
  falloff *= clamp(1.0 - pow(dist / uLightFar, 4.0), 0.0, 1.0);
  vec3 radiance = uLightColor * 12.0 * falloff;
  float shadow = uShadows ? pointShadow(world, N, L) : 1.0;
#else
  vec3 L = uLightDir;
  vec3 radiance = uLightColor;
  float viewDepth = dot(world - uCameraPos, uCameraForward);
  float shadow = uShadows ? sunShadow(world, N, viewDepth) : 1.0;
  // Fade out before the edge of the area the shadow map covers, rather than cut.
  shadow = mix(shadow, 1.0, smoothstep(0.85 * uShadowCover, uShadowCover, length(toCamera)));
  if (uShadows) shadow *= contactShadow(world, N, length(toCamera));
  float clouds = cloudShadow(world, L);
  shadow *= clouds;
#endif

  vec3 diffuse, specular;
  cookTorranceParts(N, V, L, albedo, roughness, radiance, diffuse, specular);
  // Grass (no indirect specular): its sheen is spread over many thin, tilted blades, so a highlight
  // stays dim and never blows out.
  // Wet, the film of water on each blade gives a sharper, brighter glint.
  if (noIndirectSpecular) specular = min(specular * (0.45 + 0.3 * uWet), radiance * (0.1 + 0.12 * uWet));
  vec3 direct = diffuse + specular;
  // Thin leaves let light through: seen against the light, lit blades glow in the colour of the leaf.
  float back = clamp(dot(-V, L), 0.0, 1.0);
  back = back * back * back;
  direct += albedo * translucency * radiance * (0.08 + 1.0 * back) * step(0.0, L.y);
  direct *= shadow;

  // Indirect: the sky above and the lit meadow below for diffuse, the sky for specular; scaled by
  // AO, unshadowed. Thin leaves pass the sky's light through too.
  // (In twilight with the fill of the twilight sky's light the LUT lacks; 0 by day.)
  vec3 sky = skyAmbient() + uAmbientFill;
#ifdef POINT_LIGHT
  vec3 groundLight = sky;
#else
  vec3 groundLight = sky + uLightColor * max(uLightDir.y, 0.0) * clouds / PI;
#endif
  vec3 hemi = mix(groundLight * vec3(0.16, 0.18, 0.08), sky, N.y * 0.5 + 0.5);
  float occlusion = ao * uAmbient;
  vec3 indirect = albedo * (hemi + sky * translucency * 0.5) * occlusion;
  if (!noIndirectSpecular) {
    vec3 R = reflect(-V, N);
    vec3 F = fresnelSchlickRoughness(max(dot(N, V), 0.0), vec3(0.04), roughness);
    indirect += F * skyDome(R) * (1.0 - roughness) * occlusion;
  }

  vec3 color = direct + indirect;
  // Aerial perspective: what the air lets through, plus its own light.
  vec3 through = airTransmittance(-V, length(toCamera));
  color = color * through + skyHorizon(-V.xz) * (1.0 - through);
#ifdef FOG
  color = fogged(color, -V, length(toCamera));
#endif
  outColor = vec4(pow(acesFilm(color), vec3(1.0 / 2.2)), 1.0);
#ifndef POINT_LIGHT
  if (uShadowDebug) {
    // Past the last cascade (and past the shadow's reach) nothing is tinted.
    int i = cascadeAt(viewDepth);
    bool covered = i < uCascadeCount && length(toCamera) < uShadowCover;
    vec3 tint = i == 0 ? vec3(1.0, 0.15, 0.1) : i == 1 ? vec3(0.1, 1.0, 0.15) : i == 2 ? vec3(0.15, 0.3, 1.0)
              : vec3(1.0, 0.9, 0.05);
    if (covered) outColor.rgb = mix(outColor.rgb, tint, 0.45);
  }
#endif
}
