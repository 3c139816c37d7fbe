// A mesh of submeshes, each plain or instanced, as the report's Mesh::AddSubmesh overloads:
//  - plain:     a vertex format, vertices and indices, drawn with glDrawElements;
//  - instanced: also an instance format and per-instance data; the instance attributes get
//               glVertexAttribDivisor(location, 1) and the submesh draws with glDrawElementsInstanced.
#pragma once

#include "gfx/Buffer.h"
#include "gfx/VertexArray.h"
#include "gfx/VertexFormat.h"

#include <cstdint>
#include <string>
#include <vector>

namespace gfx {

class Mesh {
 public:
  explicit Mesh(std::string label) : label_(std::move(label)) {}

  template <typename V, typename I>
  std::size_t addSubmesh(const VertexFormat& vf, const std::vector<V>& vertices, const std::vector<I>& indices) {
    checkStride(vf, sizeof(V));
    return addRaw(vf, vertices.data(), vertices.size() * sizeof(V), indices.data(), indices.size(), sizeof(I), nullptr,
                  nullptr, 0, 0);
  }

  template <typename V, typename I, typename Inst>
  std::size_t addSubmesh(const VertexFormat& vf, const std::vector<V>& vertices, const std::vector<I>& indices,
                         const VertexFormat& instanceFormat, const std::vector<Inst>& instances) {
    checkStride(vf, sizeof(V));
    checkStride(instanceFormat, sizeof(Inst));
    return addRaw(vf, vertices.data(), vertices.size() * sizeof(V), indices.data(), indices.size(), sizeof(I),
                  &instanceFormat, instances.data(), instances.size() * sizeof(Inst), instances.size());
  }

  // Replaces an instanced submesh's per-instance data. Returns false if the buffer could not grow.
  template <typename Inst>
  bool setInstances(std::size_t submesh, const std::vector<Inst>& instances) {
    return setInstancesRaw(submesh, instances.data(), instances.size() * sizeof(Inst), instances.size());
  }

  // Sizes an instanced submesh's per-instance buffer for `count` instances of `bytes` in all, its
  // contents undefined until written with writeInstances. Returns false if the GPU refused.
  bool reserveInstances(std::size_t submesh, std::size_t bytes, std::size_t count);
  void writeInstances(std::size_t submesh, std::size_t offset, const void* data, std::size_t bytes);

  // Draws a submesh; instanced ones draw `instanceCount` instances (-1: all of them).
  void draw(std::size_t submesh, long instanceCount = -1) const;
  // Draws `count` indices from `first` of a plain submesh.
  void drawRange(std::size_t submesh, std::size_t first, std::size_t count) const;
  // Draws `instances` instances of any submesh (per-instance buffer or not): the GPU-placement path
  // builds each instance from gl_InstanceID.
  void drawInstances(std::size_t submesh, std::size_t instances) const;

  // For callers that issue their own draws (multi-draw): bind a submesh's vertex array.
  void bind(std::size_t submesh) const { submeshes_.at(submesh).vao.bind(); }
  GLenum indexType(std::size_t submesh) const { return submeshes_.at(submesh).indexType; }

  std::size_t submeshCount() const { return submeshes_.size(); }
  std::size_t indexCount(std::size_t submesh) const { return submeshes_.at(submesh).indexCount; }
  std::size_t instanceCount(std::size_t submesh) const { return submeshes_.at(submesh).instanceCount; }
  std::size_t instanceBytes(std::size_t submesh) const;

 private:
  struct Submesh {
    VertexArray vao{NoCreate};
    Buffer vertices{NoCreate};
    Buffer indices{NoCreate};
    Buffer instances{NoCreate};
    std::size_t indexCount = 0;
    GLenum indexType = GL_UNSIGNED_SHORT;
    bool instanced = false;
    std::size_t instanceCount = 0;
    std::vector<AttributeBinding> bindings;
  };

  void checkStride(const VertexFormat& f, std::size_t structSize) const;
  std::size_t addRaw(const VertexFormat& vf, const void* v, std::size_t vBytes, const void* idx, std::size_t nIdx,
                     std::size_t idxSize, const VertexFormat* instFormat, const void* inst, std::size_t instBytes,
                     std::size_t nInst);
  bool setInstancesRaw(std::size_t submesh, const void* data, std::size_t bytes, std::size_t count);

  std::string label_;
  std::vector<Submesh> submeshes_;
};

}  // namespace gfx
