// The G-buffer pass's outputs (render/GBuffer.cpp attaches the targets in this order).
layout(location = 0) out vec4 outAlbedo;    // RGBA8: albedo (sqrt-encoded), a = 1 on geometry
layout(location = 1) out vec4 outNormal;    // RGBA16F (or RGBA8): normal, w = no indirect specular
layout(location = 2) out vec4 outMaterial;  // RGB8: roughness, ambient occlusion, translucency
