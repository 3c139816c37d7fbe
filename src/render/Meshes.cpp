#include "render/Meshes.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace render {

bool Meshes::create(std::string& error) {
  gbuffer_ = gfx::Program("mesh.vert", "mesh.frag");
  shadowSun_ = gfx::Program("mesh.vert", "shadow.frag");
  shadowPoint_ = gfx::Program("mesh.vert", "shadow.frag", {"POINT_SHADOW"});
  created_ = true;
  for (Item& item : items_) upload(item);
  (void)error;  // programs report a failed build when first drawn with (gfx::Program)
  return true;
}

void Meshes::release() {
  for (Item& item : items_) item.mesh.reset();
  gbuffer_ = gfx::Program(gfx::NoCreate);
  shadowSun_ = gfx::Program(gfx::NoCreate);
  shadowPoint_ = gfx::Program(gfx::NoCreate);
  created_ = false;
}

void Meshes::upload(Item& item) const {
  gfx::VertexFormat format;
  format.add<float>(3).add<float>(3);  // position, normal (mesh.vert)
  item.mesh = std::make_unique<gfx::Mesh>("mesh " + std::to_string(item.id));
  item.mesh->addSubmesh(format, item.vertices, item.indices);
}

grass::MeshId Meshes::add(const grass::MeshDesc& d, std::string* error) {
  const auto fail = [&](const std::string& why) -> grass::MeshId {
    error_ = "addMesh: " + why;
    std::fprintf(stderr, "[grass] %s\n", error_.c_str());
    if (error) *error = error_;
    return 0;
  };
  if (!d.positions || !d.normals) return fail("positions and normals are both needed");
  if (d.vertexCount < 3) return fail("a mesh needs at least 3 vertices (got " + std::to_string(d.vertexCount) + ")");
  const int indexCount = d.indices ? d.indexCount : d.vertexCount;
  if (indexCount < 3 || indexCount % 3 != 0)
    return fail("the index count must be a positive multiple of 3 (got " + std::to_string(indexCount) + ")");
  Item item;
  item.vertices.resize(static_cast<std::size_t>(d.vertexCount));
  for (int i = 0; i < d.vertexCount; ++i) {
    const float* p = d.positions + 3 * i;
    const float* n = d.normals + 3 * i;
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p[k]) || !std::isfinite(n[k])) return fail("vertex " + std::to_string(i) + " is not finite");
    item.vertices[static_cast<std::size_t>(i)] = {glm::vec3(p[0], p[1], p[2]), glm::vec3(n[0], n[1], n[2])};
    item.lo = i == 0 ? glm::vec3(p[0], p[1], p[2]) : glm::min(item.lo, glm::vec3(p[0], p[1], p[2]));
    item.hi = i == 0 ? glm::vec3(p[0], p[1], p[2]) : glm::max(item.hi, glm::vec3(p[0], p[1], p[2]));
  }
  item.indices.resize(static_cast<std::size_t>(indexCount));
  for (int i = 0; i < indexCount; ++i) {
    const std::uint32_t v = d.indices ? d.indices[i] : static_cast<std::uint32_t>(i);
    if (v >= static_cast<std::uint32_t>(d.vertexCount))
      return fail("index " + std::to_string(i) + " is " + std::to_string(v) + ", past the " + std::to_string(d.vertexCount) + " vertices");
    item.indices[static_cast<std::size_t>(i)] = v;
  }
  const auto channel = [](float c) { return std::pow(std::clamp(std::isfinite(c) ? c : 0.0f, 0.0f, 1.0f), 2.2f); };
  item.albedo = glm::vec3(channel(d.albedo.x), channel(d.albedo.y), channel(d.albedo.z));
  item.roughness = std::clamp(std::isfinite(d.roughness) ? d.roughness : 0.6f, 0.0f, 1.0f);
  item.drawn = d.drawn;
  item.id = next_++;
  if (created_) upload(item);
  items_.push_back(std::move(item));
  error_.clear();
  return items_.back().id;
}

void Meshes::setTransform(grass::MeshId id, const double m[16]) {
  if (!m) return;
  for (int i = 0; i < 16; ++i)
    if (!std::isfinite(m[i])) {
      std::fprintf(stderr, "[grass] setMeshTransform: mesh %u's matrix holds a value that is not finite; kept the last\n", id);
      return;
    }
  for (Item& item : items_)
    if (item.id == id)
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) item.model[c][r] = m[c * 4 + r];
}

void Meshes::setVisible(grass::MeshId id, bool visible) {
  for (Item& item : items_)
    if (item.id == id) item.visible = visible;
}

void Meshes::remove(grass::MeshId id) {
  items_.erase(std::remove_if(items_.begin(), items_.end(), [&](const Item& i) { return i.id == id; }), items_.end());
}

bool Meshes::anyVisible() const {
  return std::any_of(items_.begin(), items_.end(), [](const Item& i) { return i.visible; });
}

float Meshes::top(const glm::dvec3& origin) const {
  double top = -1e30;
  for (const Item& item : items_) {
    if (!item.visible) continue;
    for (int c = 0; c < 8; ++c) {
      const glm::dvec4 corner((c & 1) ? item.hi.x : item.lo.x, (c & 2) ? item.hi.y : item.lo.y, (c & 4) ? item.hi.z : item.lo.z, 1.0);
      top = std::max(top, (item.model * corner).y - origin.y);
    }
  }
  return top < -1e29 ? -1e30f : static_cast<float>(std::ceil(top / 2.0) * 2.0);
}

void Meshes::listPrograms(bool point, gfx::ProgramList& out) const {
  if (!created_ || !anyVisible()) return;
  out.push_back(&gbuffer_);
  out.push_back(point ? &shadowPoint_ : &shadowSun_);
}

glm::mat4 Meshes::modelInRenderSpace(const Item& item, const glm::dvec3& origin) const {
  return glm::mat4(glm::translate(glm::dmat4(1.0), -origin) * item.model);
}

void Meshes::drawGBuffer(FrameContext& ctx) const {
  if (!created_ || !anyVisible()) return;
  // Two-sided: an open mesh (a plane, a roofless box) shows from behind, its normal turned to the
  // camera (mesh.frag), as it casts from both sides.
  glDisable(GL_CULL_FACE);
  gbuffer_.use();
  gbuffer_.set("uViewProj", ctx.viewProj);
  for (const Item& item : items_) {
    if (!item.visible || !item.drawn || !item.mesh) continue;
    const glm::mat4 model = modelInRenderSpace(item, ctx.origin);
    gbuffer_.set("uModel", model);
    gbuffer_.set("uNormalMatrix", glm::inverseTranspose(glm::mat3(model)));
    gbuffer_.set("uAlbedo", item.albedo);
    gbuffer_.set("uRoughness", item.roughness);
    item.mesh->draw(0);
    ctx.counters.add(1, item.indices.size());
  }
}

void Meshes::drawShadow(FrameContext& ctx, const glm::mat4& viewProj, bool point, float far) const {
  if (!created_ || !anyVisible()) return;
  // Both faces cast: a thin or open mesh still shadows.
  glDisable(GL_CULL_FACE);
  const gfx::Program& p = point ? shadowPoint_ : shadowSun_;
  p.use();
  p.set("uViewProj", viewProj);
  if (point) {
    p.set("uLightPos", ctx.light.position);
    p.set("uLightFar", far);
  }
  for (const Item& item : items_) {
    if (!item.visible || !item.mesh) continue;
    const glm::mat4 model = modelInRenderSpace(item, ctx.origin);
    p.set("uModel", model);
    p.set("uNormalMatrix", glm::inverseTranspose(glm::mat3(model)));
    item.mesh->draw(0);
    ctx.counters.add(1, item.indices.size());
  }
}

}  // namespace render
