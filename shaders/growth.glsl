// Where the grass grows (render/GrowthTexture.h): the window of texels round the camera with the
// grass map, painting and clearings rasterised in (density, tall share, flower share, trodden
// earth), and the grass map's density for the far ground. Points are render space.
uniform sampler2D uGrowth;     // toroidal, REPEAT
uniform vec4 uGrowthArea;      // the render origin's phase in the window's side (xy), the side (z)
// 0: nothing limits growth (no map, no clearing), 1: it does. Read as a loop's count: a rasteriser
// that runs both sides of a branch (llvmpipe) still skips a loop no lane enters, so with nothing
// to read the texture is not read at all.
uniform int uGrowthOn;
uniform sampler2D uGrassMap;   // the map's density (R8), 1 outside
uniform vec4 uGrassMapArea;    // the map's south-east corner (render space, xy) and its size (zw); zw 0: none

// density, tall share, flower share (each 0..1, or -1 for the meadow's own), trodden earth.
vec4 growthAt(vec2 p) {
  vec4 g = vec4(1.0, 0.0, 0.0, 0.0);  // full density, the meadow's own kinds, no earth
  for (int i = 0; i < uGrowthOn; ++i) g = texture(uGrowth, (p + uGrowthArea.xy) / uGrowthArea.z);
  vec2 shares = vec2(g.g, g.b) * 255.0;
  return vec4(g.r, shares.x < 0.5 ? -1.0 : (shares.x - 1.0) / 254.0, shares.y < 0.5 ? -1.0 : (shares.y - 1.0) / 254.0, g.a);
}

// The grass map's density alone, for ground past the window.
float grassMapAt(vec2 p) {
  // Column 0 is the west (+X), row 0 the north (+Z): the texture's u runs west to east.
  vec2 uv = vec2(1.0, 1.0) - (p - uGrassMapArea.xy) / max(uGrassMapArea.zw, vec2(1e-3));
  float d = 1.0;
  for (int i = 0; i < uGrowthOn; ++i) d = texture(uGrassMap, uv).r;
  bool outside = uGrassMapArea.z <= 0.0 || any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)));
  return outside ? 1.0 : d;
}
