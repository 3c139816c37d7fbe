// The embedding program's opaque meshes (grass::Meadow::addMesh): kept on the CPU as given, so they
// come back after a lost context, and drawn by the passes like the ground. The G-buffer pass writes
// their albedo, normal and material (mesh.frag): albedo sqrt-encoded with alpha 1, the normal with
// indirect specular on, roughness, ambient occlusion 1 and no translucency, and their depth, so the
// lighting pass lights them with the sun, the sky and the contact shadows. The shadow pass writes
// their depth into every shadow map the light draws (each sun cascade, the point light's six faces),
// so they cast shadows onto the ground and the grass and receive theirs. Positions go to render
// space in double (the world is 2,000 km wide).
#pragma once

#include <grass/Meadow.h>

#include "gfx/Mesh.h"
#include "gfx/Program.h"
#include "render/FrameContext.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace render {

class Meshes {
 public:
  // Builds the programs and uploads every mesh kept (after a context was lost too).
  bool create(std::string& error);
  void release();

  grass::MeshId add(const grass::MeshDesc& desc, std::string* error);
  void setTransform(grass::MeshId id, const double objectToWorld[16]);
  void setVisible(grass::MeshId id, bool visible);
  void remove(grass::MeshId id);
  std::size_t count() const { return items_.size(); }
  bool anyVisible() const;
  // The highest point of the visible meshes in render space (world minus `origin`), rounded up to
  // whole steps of 2 m (so a mesh that bobs does not move the shadow maps' depth range every frame);
  // -1e30 with none. The shadow pass raises its casters' box to it.
  float top(const glm::dvec3& origin) const;
  const std::string& error() const { return error_; }

  // Adds the programs a frame draws with (only while a mesh is visible).
  void listPrograms(bool point, gfx::ProgramList& out) const;
  // Into the bound G-buffer (depth test and writes on, as the pass set them).
  void drawGBuffer(FrameContext& ctx) const;
  // Depth into the bound shadow map face, from `viewProj` (a point light: distance over `far`).
  void drawShadow(FrameContext& ctx, const glm::mat4& viewProj, bool point, float far) const;

 private:
  struct Vertex {
    glm::vec3 position, normal;
  };
  struct Item {
    grass::MeshId id = 0;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    glm::vec3 albedo{0.6f};  // linear
    float roughness = 0.6f;
    glm::dmat4 model{1.0};
    glm::vec3 lo{0.0f}, hi{0.0f};  // object-space bounds
    bool visible = true;
    bool drawn = true;  // in the G-buffer (false: a shadow caster only, grass::MeshDesc::drawn)
    std::unique_ptr<gfx::Mesh> mesh;  // while created
  };
  void upload(Item& item) const;
  glm::mat4 modelInRenderSpace(const Item& item, const glm::dvec3& origin) const;

  std::vector<Item> items_;
  grass::MeshId next_ = 1;
  bool created_ = false;
  std::string error_;
  gfx::Program gbuffer_{gfx::NoCreate}, shadowSun_{gfx::NoCreate}, shadowPoint_{gfx::NoCreate};
};

}  // namespace render
