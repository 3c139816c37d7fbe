// The blade cache's build: each point writes its blade's record into its texel of the four
// textures (grass.vert, BLADE_CACHE_BUILD).
flat in highp uvec4 oBlade0, oBlade1, oBlade2, oBlade3;
layout(location = 0) out highp uvec4 record0;
layout(location = 1) out highp uvec4 record1;
layout(location = 2) out highp uvec4 record2;
layout(location = 3) out highp uvec4 record3;
void main() {
  record0 = oBlade0;
  record1 = oBlade1;
  record2 = oBlade2;
  record3 = oBlade3;
}
