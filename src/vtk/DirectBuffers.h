#pragma once
#include <cstddef>
#include <functional>

#include <vtkOpenGLIndexBufferObject.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkOpenGLVertexBufferObjectGroup.h>

namespace rglvtk {
namespace vtk {

// A vertex buffer VTK's shaders read like one of its own (type, components,
// stride, shift and scale), filled by the caller straight into the GL's
// memory: no packed copy on the CPU (VTK keeps one of 12 bytes a point, and
// converts the whole array before uploading it).
class DirectVertexBuffer : public vtkOpenGLVertexBufferObject {
 public:
  static DirectVertexBuffer* New();
  vtkTypeMacro(DirectVertexBuffer, vtkOpenGLVertexBufferObject);

  // Makes room for `tuples` tuples of `components` values of `vtkType`
  // (VTK_FLOAT or VTK_UNSIGNED_CHAR) and calls `fill` with the GL's memory
  // for `chunk` tuples at a time (first tuple, count, destination). False
  // when the GL refused.
  using Fill = std::function<void(std::size_t first, std::size_t count, void* out)>;
  bool upload(int vtkType, unsigned components, std::size_t tuples, const Fill& fill);
  // The same from memory already in the GL's form.
  bool uploadRaw(int vtkType, unsigned components, std::size_t tuples, const void* data);

  std::size_t bytes() const { return bytes_; }

 protected:
  DirectVertexBuffer() = default;
  ~DirectVertexBuffer() override = default;

 private:
  bool allocate(int vtkType, unsigned components, std::size_t tuples, const void* data);
  std::size_t bytes_ = 0;
  DirectVertexBuffer(const DirectVertexBuffer&) = delete;
  void operator=(const DirectVertexBuffer&) = delete;
};

// VTK's attribute group with buffers set directly by name (VTK's own fills
// them from data arrays through its buffer cache).
class DirectBufferGroup : public vtkOpenGLVertexBufferObjectGroup {
 public:
  static DirectBufferGroup* New();
  vtkTypeMacro(DirectBufferGroup, vtkOpenGLVertexBufferObjectGroup);

  // `buffer` (or null: none) is the attribute `name` ("vertexMC",
  // "normalMC", "scalarColor", "tcoord").
  void set(const char* name, vtkOpenGLVertexBufferObject* buffer);
  // GL memory of the buffers, in bytes.
  std::size_t bytes() const;

 protected:
  DirectBufferGroup() = default;
  ~DirectBufferGroup() override = default;

 private:
  DirectBufferGroup(const DirectBufferGroup&) = delete;
  void operator=(const DirectBufferGroup&) = delete;
};

// Uploads `count` 32-bit indices to `ibo` and sets its count (0: frees the
// GL's copy). Returns the bytes now held.
std::size_t uploadIndices(vtkOpenGLIndexBufferObject* ibo, const unsigned* indices,
                          std::size_t count);

}  // namespace vtk
}  // namespace rglvtk
