// Cascaded shadow maps for the sun, the pure part: where the view frustum is split, the bounding
// sphere of each slice (its size does not depend on where the camera looks, so the light's window
// keeps its size as the camera turns) and the snapping of that window to whole shadow-map texels
// (so a texel always covers the same patch of ground and shadow edges do not swim as the camera
// moves). The renderer (render/ShadowPass.cpp) builds the light matrices from these. No GL in here.
#pragma once

#include "scene/Culling.h"

#include <glm/glm.hpp>

#include <vector>

namespace scene {

inline constexpr int kMaxCascades = 4;
inline constexpr float kCascadeLambda = 0.7f;  // 0 = uniform splits, 1 = logarithmic

// The practical split scheme (Zhang et al.): split i of `count` lies at
// lambda * near * (far / near)^(i / count) + (1 - lambda) * (near + (far - near) * i / count).
// Returns count + 1 distances along the view axis: near, the count - 1 inner splits, far.
std::vector<float> cascadeSplits(float nearDist, float farDist, int count, float lambda = kCascadeLambda);

// How far the sun's cascades reach: the whole field's diagonal, but at least 70 m (the single
// map's reach) and at most 300 m (beyond it aerial fog hides most of the shadow).
float cascadeFar(float terrainSize);

// The smallest sphere around the slice [nearDist, farDist] of a symmetric perspective frustum with
// half-angle tangents tanX, tanY: its centre lies on the view axis at `centre` from the eye.
struct SliceSphere {
  float centre = 0.0f;
  float radius = 0.0f;
};
SliceSphere sliceSphere(float nearDist, float farDist, float tanX, float tanY);

// Snaps a light-space window centre (x, y) down to a multiple of `texel`: moving the eye then moves
// the window by whole texels only.
glm::vec2 snapToTexel(const glm::vec2& centre, float texel);

// The sun's view: looks along -lightDir at the world's origin from `back` metres away. It turns with
// the sun only, never with the camera, so texel snapping in it is stable.
glm::mat4 sunView(const glm::vec3& lightDir, float back);

// The sun's light-space matrix for the slice [nearDist, farDist] of a camera at `eye` looking along
// `forward` (half-angle tangents tanX, tanY): an orthographic window around the slice's sphere,
// its centre snapped to whole texels of a `resolution` map, deep enough for everything in `casters`.
// Positions are in render space; `origin` is the render origin in the world: the snapping happens
// on the world's texel grid (in double), so shadows stay still when the origin steps.
glm::mat4 fitSunToSlice(const glm::vec3& lightDir, const glm::vec3& eye, const glm::vec3& forward, float tanX, float tanY,
                        float nearDist, float farDist, const Aabb& casters, int resolution,
                        const glm::dvec3& origin = glm::dvec3(0.0));

// The sun's light-space matrix for a single map that holds every point within `reach` of the eye,
// wherever the camera looks: a square window of half-side reach * 16 / 15 whose centre is snapped to
// steps of 1/16 of the window (whole texels of any map whose size is a multiple of 16, on the
// world's grid), deep enough for the window's whole column between the heights yMin and yMax (every
// caster whose shadow can fall in the window). The matrix depends on the snapped window alone: it
// stays the same, bit for bit, while the eye walks within a step, so a map of what does not move
// (the terrain) can be kept across frames (render/ShadowPass.cpp).
glm::mat4 fitSunAroundEye(const glm::vec3& lightDir, const glm::vec3& eye, float reach, float yMin, float yMax,
                          const glm::dvec3& origin = glm::dvec3(0.0));

// The width of the cross-fade band at the far end of a cascade [nearDist, farDist] (metres).
inline float cascadeBlendBand(float nearDist, float farDist) { return 0.12f * (farDist - nearDist); }

}  // namespace scene
