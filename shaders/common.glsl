// Shared by every shader: attribute locations (the C++ VertexFormat assigns the same ones, in order),
// the integer hash that scene/Hash.h also implements, and the G-buffer encoding.

// Attribute locations.
#define LOC_POSITION 0
#define LOC_TEXCOORD 1   // grass blade: texture coordinate; terrain: normal
#define LOC_INSTANCE_ROOT 2
#define LOC_INSTANCE_ROTATION 3
#define LOC_INSTANCE_HEIGHT 4

const float PI = 3.14159265359;

// PCG-style hash, bit-identical to scene::hash32.
uint hash32(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}
float unitFloat(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

// A hash of a world position (millimetre grid), for per-blade variation that is the same however
// the blade was placed.
float positionHash(vec2 p) {
  ivec2 q = ivec2(floor(p * 1000.0));
  return unitFloat(hash32(uint(q.x) * 73856093u ^ hash32(uint(q.y) * 19349663u)));
}

// G-buffer normal: RGBA16F stores the normal as is; the 8-bit fallback (no EXT_color_buffer_float)
// stores n * 0.5 + 0.5. The fourth component is 1 where indirect specular is off (grass).
vec4 encodeNormal(vec3 n, float noIndirectSpecular) {
#ifdef NORMAL_8BIT
  return vec4(n * 0.5 + 0.5, noIndirectSpecular);
#else
  return vec4(n, noIndirectSpecular);
#endif
}
vec3 decodeNormal(vec4 e) {
#ifdef NORMAL_8BIT
  return normalize(e.xyz * 2.0 - 1.0);
#else
  return normalize(e.xyz);
#endif
}

// Albedo is stored with a square-root curve in its 8 bits (dark greens keep their precision).
vec3 encodeAlbedo(vec3 linearColor) { return sqrt(max(linearColor, 0.0)); }
vec3 decodeAlbedo(vec3 stored) { return stored * stored; }
