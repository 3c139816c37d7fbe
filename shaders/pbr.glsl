// Physically based shading terms: Lambert diffuse and Cook-Torrance specular with the GGX (Trowbridge-
// Reitz) distribution, Smith's geometry term (Schlick-GGX, direct-light k) and Schlick's Fresnel.
float distributionGGX(float NdotH, float roughness) {
  float a = roughness * roughness;
  float a2 = a * a;
  float d = NdotH * NdotH * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}

float geometrySchlickGGX(float NdotX, float roughness) {
  float r = roughness + 1.0;
  float k = r * r / 8.0;
  return NdotX / (NdotX * (1.0 - k) + k);
}

float geometrySmith(float NdotV, float NdotL, float roughness) {
  return geometrySchlickGGX(NdotV, roughness) * geometrySchlickGGX(NdotL, roughness);
}

vec3 fresnelSchlick(float cosTheta, vec3 F0) {
  float x = clamp(1.0 - cosTheta, 0.0, 1.0), x2 = x * x;
  return F0 + (1.0 - F0) * (x2 * x2 * x);
}

vec3 fresnelSchlickRoughness(float cosTheta, vec3 F0, float roughness) {
  float x = clamp(1.0 - cosTheta, 0.0, 1.0), x2 = x * x;
  return F0 + (max(vec3(1.0 - roughness), F0) - F0) * (x2 * x2 * x);
}

// Radiance reflected towards V from a light of radiance `radiance` arriving from L, as its diffuse
// and specular parts.
void cookTorranceParts(vec3 N, vec3 V, vec3 L, vec3 albedo, float roughness, vec3 radiance, out vec3 diffuseOut,
                       out vec3 specularOut) {
  vec3 H = normalize(V + L);
  float NdotL = max(dot(N, L), 0.0);
  float NdotV = max(dot(N, V), 1e-4);
  float NdotH = max(dot(N, H), 0.0);
  vec3 F0 = vec3(0.04);  // dielectrics: soil and leaves
  vec3 F = fresnelSchlick(max(dot(H, V), 0.0), F0);
  float D = distributionGGX(NdotH, roughness);
  float G = geometrySmith(NdotV, NdotL, roughness);
  vec3 specular = D * G * F / (4.0 * NdotV * max(NdotL, 1e-4));
  vec3 kd = (vec3(1.0) - F);
  vec3 diffuse = kd * albedo / PI;
  diffuseOut = diffuse * radiance * NdotL;
  specularOut = specular * radiance * NdotL;
}

vec3 cookTorrance(vec3 N, vec3 V, vec3 L, vec3 albedo, float roughness, vec3 radiance) {
  vec3 d, s;
  cookTorranceParts(N, V, L, albedo, roughness, radiance, d, s);
  return d + s;
}
