// The settings <grass-meadow> takes (include/grass/Settings.h), each with the type of its value as
// the element's properties give it and, for TypeScript, the values it takes: plain data, imported
// by the element (web/grass-meadow.js) and by scripts/package.mjs, which writes the package's
// TypeScript declaration from it. tests/browser/element.test.mjs checks this list against the
// module's own. Attributes are the names in kebab-case (timeOfDay: time-of-day).
export const SETTINGS = Object.freeze({
  quality: ['string', "'low' | 'medium' | 'high' | 'ultra' | 'custom'", 'a quality level: renderScale, shadows, anti-aliasing and blade count at once'],
  timeOfDay: ['number', 'number', 'hours, 0 to 24: places the sun on its path'],
  latitude: ['number', 'number', 'degrees north, -90 to 90: the sun\'s path'],
  dayOfYear: ['number', 'number', 'day 1 to 365: the sun\'s path through the year and the season (80: 20 March)'],
  daySpeed: ['number', 'number', 'hours of the day a minute of the clock (0: the sun stands still)'],
  lightPitch: ['number', 'number', 'the sun\'s height in degrees (off its path)'],
  lightYaw: ['number', 'number', 'the sun\'s compass direction in degrees (off its path)'],
  lightIntensity: ['number', 'number', 'the sun\'s strength'],
  lightColor: ['string', 'string', 'the sun above the air, #rrggbb'],
  ambientOcclusion: ['number', 'number', 'ambient occlusion strength, 0 to 1'],
  bladeCount: ['number', 'number', 'blades of grass, up to 16,777,216'],
  skyColor: ['string', 'string', 'the sky\'s tint, #rrggbb'],
  mouseSensitivity: ['number', 'number', 'degrees of turn a pixel of drag'],
  shadows: ['boolean', 'boolean', 'the sun\'s shadows'],
  windDirection: ['number', 'number', 'degrees the wind blows towards'],
  windSpeed: ['number', 'number', 'metres a second'],
  gustiness: ['number', 'number', '0 to 1'],
  cloudCover: ['number', 'number', '0 (clear) to 1 (overcast)'],
  fog: ['number', 'number', 'height fog in the valleys, 0 (none) to 1'],
  rain: ['number', 'number', 'rain, 0 (dry) to 1 (a downpour): the sky closes over and the meadow gets wet'],
  seed: ['number', 'number', 'the hills\' and the meadow\'s random seed'],
  lightType: ['string', "'sun' | 'point'", 'the light: the sun, or a point light'],
  pointLightPosition: ['string', 'string', '"x,y,z": metres on the field, y above the ground'],
  shadowMapSize: ['number', 'number', 'texels a side of each shadow map, 256 to 4096'],
  ui: ['boolean', 'boolean', 'the project page\'s settings panel (the element has none)'],
  terrainSize: ['number', 'number', 'metres a side of the reference field'],
  reference: ['boolean', 'boolean', 'the report\'s finite field instead of endless hills'],
  multiDraw: ['boolean', 'boolean', 'WEBGL_multi_draw where the browser has it'],
  bladeCache: ['boolean', 'boolean', 'blades kept on the GPU between frames'],
  antiAliasing: ['string', "'off' | 'fxaa' | 'taa'", 'post-process anti-aliasing'],
  bladeTransparency: ['boolean', 'boolean', 'soft blade edges'],
  renderScale: ['number|string', "number | 'auto'", 'the scene\'s resolution against the canvas, 0.25 to 2, or auto'],
  targetFrameMs: ['number', 'number', 'the frame time renderScale=auto holds'],
  shadowCascades: ['number', 'number', 'sun shadow maps along the view, 1 to 4'],
  shadowDebug: ['boolean', 'boolean', 'tints each shadow cascade'],
  trampling: ['boolean', 'boolean', 'the walker\'s feet bend the grass'],
  clumping: ['number', 'number', 'how much blades gather in clumps, 0 to 1'],
  flowers: ['number', 'number', 'the share of flowers, 0 to 1'],
  colorVariation: ['number', 'number', 'colour variation between blades, 0 to 1'],
  contactShadows: ['boolean', 'boolean', 'screen-space contact shadows'],
  legacyPasses: ['boolean', 'boolean', 'the benchmark\'s yardstick passes'],
});
// The element's own attributes, beside the settings.
export const VIEW_ATTRIBUTES = Object.freeze(['controls', 'camera', 'auto-turn', 'loading', 'alt', 'benchmark']);
export const kebab = (name) => name.replace(/[A-Z]/g, (c) => '-' + c.toLowerCase());
