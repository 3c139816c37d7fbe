#include "gfx/Mesh.h"

#include <algorithm>
#include <stdexcept>

namespace gfx {

void Mesh::checkStride(const VertexFormat& f, std::size_t structSize) const {
  if (f.stride() != structSize)
    throw std::logic_error("mesh '" + label_ + "': vertex format stride " + std::to_string(f.stride()) +
                           " does not match the struct size " + std::to_string(structSize));
}

std::size_t Mesh::addRaw(const VertexFormat& vf, const void* v, std::size_t vBytes, const void* idx, std::size_t nIdx,
                         std::size_t idxSize, const VertexFormat* instFormat, const void* inst, std::size_t instBytes,
                         std::size_t nInst) {
  const std::string name = label_ + "#" + std::to_string(submeshes_.size());
  Submesh s;
  s.vao = VertexArray(name + " vao");
  s.vertices = Buffer(GL_ARRAY_BUFFER, name + " vertices");
  s.indices = Buffer(GL_ELEMENT_ARRAY_BUFFER, name + " indices");
  s.bindings = layoutAttributes(vf, instFormat);
  s.indexCount = nIdx;
  s.indexType = idxSize == 1 ? GL_UNSIGNED_BYTE : idxSize == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;

  s.vertices.setData(v, vBytes);
  s.vao.setAttributes(s.bindings, 0, s.vertices);
  if (instFormat) {
    s.instanced = true;
    s.instances = Buffer(GL_ARRAY_BUFFER, name + " instances");
    s.instances.setData(inst, instBytes, GL_DYNAMIC_DRAW);
    s.instanceCount = nInst;
    s.vao.setAttributes(s.bindings, 1, s.instances);
  }
  // The element buffer binding is VAO state: bind it while the VAO is bound.
  s.vao.bind();
  s.indices.setData(idx, nIdx * idxSize);
  VertexArray::unbind();
  submeshes_.push_back(std::move(s));
  return submeshes_.size() - 1;
}

bool Mesh::setInstancesRaw(std::size_t submesh, const void* data, std::size_t bytes, std::size_t count) {
  Submesh& s = submeshes_.at(submesh);
  if (!s.instanced) throw std::logic_error("mesh '" + label_ + "': submesh is not instanced");
  if (!s.instances.setData(data, bytes, GL_DYNAMIC_DRAW)) {
    s.instanceCount = 0;
    return false;
  }
  s.instanceCount = count;
  return true;
}

bool Mesh::reserveInstances(std::size_t submesh, std::size_t bytes, std::size_t count) {
  return setInstancesRaw(submesh, nullptr, bytes, count);
}

void Mesh::writeInstances(std::size_t submesh, std::size_t offset, const void* data, std::size_t bytes) {
  Submesh& s = submeshes_.at(submesh);
  if (offset + bytes > s.instances.size())
    throw std::logic_error("mesh '" + label_ + "': instance write past the end of the buffer");
  s.instances.setSubData(offset, data, bytes);
}

std::size_t Mesh::instanceBytes(std::size_t submesh) const { return submeshes_.at(submesh).instances.size(); }

void Mesh::draw(std::size_t submesh, long instanceCount) const {
  const Submesh& s = submeshes_.at(submesh);
  s.vao.bind();
  if (s.instanced) {
    std::size_t n = instanceCount < 0 ? s.instanceCount : std::min<std::size_t>(instanceCount, s.instanceCount);
    if (n > 0) glDrawElementsInstanced(GL_TRIANGLES, static_cast<GLsizei>(s.indexCount), s.indexType, nullptr,
                                       static_cast<GLsizei>(n));
  } else {
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(s.indexCount), s.indexType, nullptr);
  }
  GL_CHECK("Mesh::draw");
  VertexArray::unbind();
}

void Mesh::drawRange(std::size_t submesh, std::size_t first, std::size_t count) const {
  const Submesh& s = submeshes_.at(submesh);
  const std::size_t indexSize = s.indexType == GL_UNSIGNED_BYTE ? 1 : s.indexType == GL_UNSIGNED_SHORT ? 2 : 4;
  s.vao.bind();
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(count), s.indexType, reinterpret_cast<const void*>(first * indexSize));
  GL_CHECK("Mesh::drawRange");
  VertexArray::unbind();
}

void Mesh::drawInstances(std::size_t submesh, std::size_t instances) const {
  const Submesh& s = submeshes_.at(submesh);
  if (instances == 0) return;
  s.vao.bind();
  glDrawElementsInstanced(GL_TRIANGLES, static_cast<GLsizei>(s.indexCount), s.indexType, nullptr,
                          static_cast<GLsizei>(instances));
  GL_CHECK("Mesh::drawInstances");
  VertexArray::unbind();
}

}  // namespace gfx
