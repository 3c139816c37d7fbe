// Fixed views shared by the browser and native tests, so both targets are checked on the same
// pictures. Poses are {x, y, z, yaw, pitch}; y is ignored (the camera stands on the ground).
export const GOLDEN = {
  width: 320,
  height: 180,
  time: 1.5,
  camera: { x: -8, y: 0, z: 22, yaw: 20, pitch: -6 },
  settings: { seed: 1337, ui: false },
};

// Looking at a slope that faces the low sun but lies in the shadow of a hill between it and the
// sun (found by ray-marching the terrain of seed 1337 towards the sun at pitch 7, yaw -35).
export const HILL_SHADOW = {
  camera: { x: -36, y: 0, z: 27, yaw: 180, pitch: -14 },
  settings: { seed: 1337, lightPitch: 7, lightYaw: -35, ui: false },
  // The shadowed slope fills the lower half of the frame.
  region: { x0: 0.0, y0: 0.5, x1: 1.0, y1: 1.0 },
};

// Looking down at sparse blades on a small field under a high sun: their thin shadows on the ground
// 2-4 m away need fine shadow texels (the first cascade) to show as more than a faint blur.
export const CRISP_SHADOW = {
  camera: { x: 0, y: 0, z: 0, yaw: 0, pitch: -60 },
  // Contact shadows off: what is measured is the shadow map's resolution.
  settings: { seed: 1337, ui: false, bladeCount: 6000, terrainSize: 20, windSpeed: 0, lightPitch: 55, lightYaw: 90, contactShadows: false },
};

export const cameraArg = (c) => `${c.x},${c.y},${c.z},${c.yaw},${c.pitch}`;
export const setArgs = (s) => Object.entries(s).flatMap(([k, v]) => ['--set', `${k}=${v}`]);
export const query = (s) => Object.entries(s).map(([k, v]) => `${k}=${encodeURIComponent(v)}`).join('&');

// Far blades: the band of the default view between the hills' outline and the near meadow, where
// blades are a pixel or two wide at 320x180.
export const FAR_BLADES = { x0: 0.0, y0: 0.42, x1: 1.0, y1: 0.6 };

// Blade tips against the sky: the endless meadow's hills are too gentle to put near blades against
// the sky, so this view uses the report's finite field (reference mode, the same blade shaders): at
// its east edge, looking down past the last blades over the edge of the terrain (seed 1337).
export const SKYLINE = {
  camera: { x: 48.6, y: 0, z: -8, yaw: 90, pitch: -30 },
  // Evenly spread blades of one colour family (the meadow's clumps, patches and flowers off): what
  // is measured here is the blades' edges against the sky, a clear one (no clouds behind them).
  settings: { seed: 1337, ui: false, reference: true, clumping: 0, colorVariation: 0, flowers: 0, cloudCover: 0 },
  region: { x0: 0.0, y0: 0.35, x1: 1.0, y1: 0.7 },  // blade tips over the sky
  sky: { x0: 0.0, y0: 0.05, x1: 1.0, y1: 0.2 },
};
