// Terrain G-buffer: tiling PBR maps (albedo with AO in alpha, normal with roughness in alpha),
// normal mapped in a tangent frame built from the heightfield normal; a second, larger-scale sample
// breaks up visible tiling. With distance the ground takes on the meadow's look: its colour where
// thinned grass no longer hides it, and past the grass distance also the grass's normal, roughness
// and translucency, so the meadow seems to go on to the horizon. Positions are in render space;
// uTexOrigin carries the origin's phase in each map's repeat, so the maps stay put in the world. The
// wind's gusts brighten the far meadow where they pass.
// Two variants leave out what cannot show (a rasteriser that runs both sides of a branch, llvmpipe,
// pays for every term in every pixel), each giving exactly the full shader's result where it is used:
//  - TERRAIN_BARE, for ground with no meadow tint at all (uGrassTint 0: no blades drawn): the soil
//    alone, without the patch and gust reads;
//  - TERRAIN_MEADOW, for ground wholly past the blades (at least uGrassDistance - 5 m away) under a
//    full tint (uGrassTint 1): there the meadow's colour, normal, roughness and AO replace the soil's
//    entirely, so the soil's maps are not read.
#include "common.glsl"
#include "gbuffer_out.glsl"
#include "wind.glsl"
#include "season.glsl"
#include "land.glsl"
#include "growth.glsl"

in vec3 vWorld;
in vec3 vNormal;

uniform sampler2D uAlbedoMap;  // sRGB colour; ambient occlusion in alpha
uniform sampler2D uNormalMap;  // tangent-space normal * 0.5 + 0.5; roughness in alpha
uniform vec3 uCameraPos;
uniform float uGrassTint;  // 0..1: how much far ground takes the grass's colour (0: bare, reference)
uniform float uGrassDistance;  // metres: where the last blades are drawn
uniform float uFloorCover;     // 0..1: how much of the ground under the blades is the meadow's floor
uniform vec4 uTexOrigin;   // the render origin / each repeat (3 m: xy, 21.9 m: zw), fractional part
uniform sampler2D uPatchMap;   // the meadow's patches (scene/Clumps.h), as the grass reads them
uniform vec4 uMapOrigin;       // the render origin's phase in the patch map's period (zw)
uniform float uVariety;        // the colorVariation setting
uniform float uRelief;         // as grass.vert

const float kTileMetres = 3.0;

void main() {
  float d = distance(vWorld.xz, uCameraPos.xz);
  vec3 n = normalize(vNormal);
  // Where grass grows (land.glsl): the meadow's look only there; a land's steep ground is rock.
  float slopeTan = length(n.xz) / max(n.y, 0.05);
  float rock = rockAt(slopeTan);
  float growth = grassGrowth(vWorld.y, slopeTan) * (1.0 - rock);
  // The map, painting and clearings (growth.glsl): in the window round the camera, past it the map.
  vec4 grown = d < 110.0 ? growthAt(vWorld.xz) : vec4(grassMapAt(vWorld.xz), -1.0, -1.0, 0.0);
  growth *= grown.r;
#ifdef TERRAIN_MEADOW
  // What the lines below give with far = canopy = 1.
  vec3 albedo = vec3(0.1, 0.18, 0.06);
  vec3 mapped = normalize(n + vec3(0.0, 1.5, 0.0));
  float rough = 0.42, ao = 0.7;
  float far = 1.0, canopy = 1.0, floorCover = 1.0;
#else
  vec2 uv = vWorld.xz / kTileMetres + uTexOrigin.xy;
  vec2 uvLarge = vWorld.xz / (kTileMetres * 7.3) + uTexOrigin.zw + 0.31;
  vec4 albedoAo = texture(uAlbedoMap, uv);
  vec3 albedo = mix(albedoAo.rgb, texture(uAlbedoMap, uvLarge).rgb, 0.4);
  vec4 normalRough = texture(uNormalMap, uv);
  vec3 tn = normalRough.xyz * 2.0 - 1.0;
  float rough = normalRough.a;
  float ao = albedoAo.a;

  // Tangent frame of a heightfield whose texture u runs along +x and v along +z.
  vec3 t = normalize(vec3(n.y, -n.x, 0.0));
  vec3 b = normalize(cross(t, n));
  b = -b;  // v grows towards +z
  vec3 mapped = normalize(t * tn.x + b * tn.y + n * tn.z);
#ifdef TERRAIN_BARE
  float far = 0.0, canopy = 0.0, floorCover = 0.0;
#else
  // The meadow's floor: under the blades the ground is thatch, dead blades and moss, not bare soil
  // (bare soil shows only where the land's maps, rules and clearings leave no grass, and in the
  // reference renderer). The soil map's light and dark carry on through it, so it keeps its grain.
  float soilLight = clamp(dot(albedo, vec3(0.3, 0.6, 0.1)) / 0.11, 0.55, 1.6);
  float floorCover = uFloorCover * growth;
  albedo = mix(albedo, vec3(0.05, 0.16, 0.012) * soilLight, floorCover);
  // Far away the thinned grass no longer hides the soil; tint the soil towards the meadow's mean
  // colour there, so the hills stay green.
  float far = smoothstep(14.0, 45.0, d) * uGrassTint * growth;
  albedo = mix(albedo, vec3(0.085, 0.16, 0.03), far);
  rough = mix(rough, 0.6, far);
  ao = mix(ao, 0.7, far);
  // Past the blades: the meadow's canopy as a surface (normals leaning up like the blades', no
  // indirect specular, the blades' translucency).
  float canopy = smoothstep(uGrassDistance - 25.0, uGrassDistance - 5.0, d) * uGrassTint * growth;
  mapped = normalize(mix(mapped, normalize(n + vec3(0.0, 1.5, 0.0)), canopy));
  // ... and the blades' sheen and lighter tips, as a far field of blades shows them on average.
  albedo = mix(albedo, vec3(0.1, 0.18, 0.06), canopy);
  rough = mix(rough, 0.42, canopy);
#endif
#endif
#ifndef TERRAIN_BARE
  // The meadow's patches tint its floor and the far ground as they tint the blades (grass.vert: the
  // same map and the same lie-of-the-land terms), so drier and lusher patches carry on under and
  // past the blades.
  vec2 patchTexel = texture(uPatchMap, (vWorld.xz + uMapOrigin.zw) / PATCH_METRES).rg;
  float steep = clamp(length(n.xz) / max(n.y, 0.2) * 1.6, 0.0, 1.0);
  float lush = clamp(patchTexel.g + 0.04 * uRelief * (-vWorld.y) - 0.25 * steep, 0.0, 1.0);
  float dry = clamp(patchTexel.r + 0.015 * uRelief * vWorld.y + 0.2 * steep, 0.0, 1.0);
  float meadow = max(max(far, canopy), floorCover);
  // (The floor's low growth stays greener than a dry patch's tips: half their drying.)
  albedo = mix(albedo, vec3(0.16, 0.13, 0.05), smoothstep(0.52, 0.8, dry) * uVariety * 0.6 * max(max(far, canopy), 0.5 * floorCover));
  albedo = mix(albedo, albedo * vec3(0.78, 1.04, 0.72), smoothstep(0.45, 0.75, lush) * uVariety * 0.6 * meadow);
  // The season turns the floor and the far meadow as it turns the blades (season.glsl), as an
  // average blade does.
  vec4 turn = seasonTurn(0.0, 0.5, 0.5);
  albedo = mix(albedo, turn.rgb * dot(albedo, vec3(0.3, 0.6, 0.1)) * 1.9, turn.a * meadow);

  // Gusts (wind.glsl) roll through the far meadow as patches of bent, paler grass: the blades lie
  // over and show their sheen. Calm wind shows none.
  float gust = gustAt(vWorld.xz) * uGustiness * smoothstep(0.5, 3.0, uWindSpeed) * max(far, canopy);
  albedo *= 1.0 + 0.55 * gust;
  mapped = normalize(mapped + vec3(uWindDir.x, 0.0, uWindDir.y) * (0.6 * gust * canopy));
#endif

#ifndef TERRAIN_MEADOW
  // Under the blades the floor sees less of the sky (denser meadow, darker floor).
  ao *= 1.0 - 0.3 * uGrassTint * growth * (1.0 - canopy) * (1.0 - far);
#endif

  // A path's trodden earth: packed, darker and smoother than the meadow's soil.
  if (grown.a > 0.0) {
    albedo = mix(albedo, vec3(0.20, 0.15, 0.10), grown.a);
    rough = mix(rough, 0.9, grown.a);
    mapped = normalize(mix(mapped, n, 0.6 * grown.a));
  }
  // Rock: grey-brown, rougher, its own normal (no grass leans over it), lighter where it faces up.
  if (rock > 0.0) {
    vec3 stone = vec3(0.17, 0.16, 0.145) * (0.8 + 0.35 * n.y);
#ifndef TERRAIN_MEADOW
    // The soil map's light and dark, stronger, as the rock's grain, and its normals as its relief.
    stone *= 0.45 + 2.2 * dot(albedoAo.rgb, vec3(0.3, 0.6, 0.1));
    vec3 grain = normalize(t * tn.x + b * tn.y + n * tn.z);
#else
    vec3 grain = n;
#endif
    albedo = mix(albedo, stone, rock);
    rough = mix(rough, 0.8, rock);
    mapped = normalize(mix(mapped, grain, rock));
    ao = mix(ao, 0.9, rock);
  }

  // The shore: the ground the water laps at is dark and glossy (the water hides what lies below).
  float shore = shoreWet(vWorld.y);
  if (shore > 0.0) {
    albedo = mix(albedo, albedo * 0.5, shore);
    rough = mix(rough, 0.3, shore);
    mapped = normalize(mix(mapped, n, 0.5 * shore));
  }
  // Wet after rain (season.glsl): the meadow's ground as its blades, bare soil darker still.
  albedo *= mix(1.0, mix(kWetDarkSoil, kWetDarkGrass, max(far, canopy)), uWet);
  rough *= mix(1.0, kWetRough, uWet);

  outAlbedo = vec4(encodeAlbedo(albedo), 1.0);
  // The meadow's ground is grass seen from afar: like the blades it takes no indirect specular and
  // only a capped sheen (lighting.frag), so it never glares towards a low sun.
  outNormal = encodeNormal(mapped, step(0.5, max(far, canopy)));
  outMaterial = vec4(rough, ao, 0.35 * canopy, 1.0);
}
