#include "vtk/DirectBuffers.h"

#include <algorithm>
#include <vector>

#include <vtkObjectFactory.h>
#include <vtk_glew.h>

namespace rglvtk {
namespace vtk {

vtkStandardNewMacro(DirectVertexBuffer);
vtkStandardNewMacro(DirectBufferGroup);

bool DirectVertexBuffer::allocate(int vtkType, unsigned components, std::size_t tuples,
                                  const void* data) {
  this->SetDataType(vtkType);
  this->NumberOfComponents = components;
  this->NumberOfTuples = static_cast<unsigned>(tuples);
  // Tuples of 4, 8 or 12 bytes: no padding, the stride is the tuple.
  this->Stride = components * this->DataTypeSize;
  this->PackedVBO.clear();
  this->PackedVBO.shrink_to_fit();
  if (!this->GenerateBuffer(vtkOpenGLBufferObject::ArrayBuffer)) return false;
  this->Bind();
  bytes_ = tuples * this->Stride;
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes_), data, GL_STATIC_DRAW);
  return glGetError() == GL_NO_ERROR;
}

bool DirectVertexBuffer::upload(int vtkType, unsigned components, std::size_t tuples,
                                const Fill& fill) {
  while (glGetError() != GL_NO_ERROR) {
  }
  if (!allocate(vtkType, components, tuples, nullptr)) return false;
  // Written where the GL keeps it: llvmpipe maps its own copy, so the
  // conversion needs no buffer of its own.
  void* out = glMapBufferRange(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes_),
                               GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
  if (out != nullptr) {
    fill(0, tuples, out);
    if (glUnmapBuffer(GL_ARRAY_BUFFER) != GL_TRUE) return false;
  } else {
    // A driver that cannot map: in pieces of 64k tuples.
    const std::size_t chunk = 65536;
    std::vector<unsigned char> piece(std::min(chunk, tuples) * this->Stride);
    for (std::size_t first = 0; first < tuples; first += chunk) {
      const std::size_t count = std::min(chunk, tuples - first);
      fill(first, count, piece.data());
      glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first * this->Stride),
                      static_cast<GLsizeiptr>(count * this->Stride), piece.data());
    }
  }
  this->Dirty = false;
  this->Modified();
  this->UploadTime.Modified();
  return glGetError() == GL_NO_ERROR;
}

bool DirectVertexBuffer::uploadRaw(int vtkType, unsigned components, std::size_t tuples,
                                   const void* data) {
  while (glGetError() != GL_NO_ERROR) {
  }
  if (!allocate(vtkType, components, tuples, data)) return false;
  this->Dirty = false;
  this->Modified();
  this->UploadTime.Modified();
  return true;
}

void DirectBufferGroup::set(const char* name, vtkOpenGLVertexBufferObject* buffer) {
  auto at = this->UsedVBOs.find(name);
  if (at != this->UsedVBOs.end()) {
    if (at->second == buffer) return;
    at->second->UnRegister(this);
    this->UsedVBOs.erase(at);
  }
  if (buffer != nullptr) {
    buffer->Register(this);
    this->UsedVBOs[name] = buffer;
  }
  this->Modified();
}

std::size_t DirectBufferGroup::bytes() const {
  std::size_t n = 0;
  for (const auto& entry : this->UsedVBOs) {
    if (auto* b = DirectVertexBuffer::SafeDownCast(entry.second)) n += b->bytes();
  }
  return n;
}

std::size_t uploadIndices(vtkOpenGLIndexBufferObject* ibo, const unsigned* indices,
                          std::size_t count) {
  if (count == 0) {
    ibo->ReleaseGraphicsResources();
    ibo->IndexCount = 0;
    return 0;
  }
  ibo->Upload(indices, count, vtkOpenGLBufferObject::ElementArrayBuffer);
  ibo->IndexCount = count;
  return count * sizeof(unsigned);
}

}  // namespace vtk
}  // namespace rglvtk
