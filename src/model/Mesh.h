#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "model/Shape.h"

namespace rglvtk {
namespace model {

// The faces of an rgl mesh3d object (its `it` triangles or `ib` quads) over
// the mesh's shared vertices: the vertices are copied once from R's `vb`
// (homogeneous, 4 x n, or 3 x n) into the drawn geometry, the faces become
// an index list, and VTK draws straight from both.
//
// Colours follow rgl's meshColor: per vertex (recycled over the vertex
// numbers, the geometry stays shared), per face or per face corner (rgl's
// "legacy": recycled over the corners in `it` order). Per-face and per-corner
// colours that are not all one colour need a colour per corner, so only
// then are the faces' corners given vertices of their own.
class MeshShape : public Shape {
 public:
  enum class ColorMode { Vertices, Faces, Corners };

  struct Input {
    ShapeKind kind = ShapeKind::Triangles;  // Triangles or Quads
    const double* vb = nullptr;             // `vbRows` values per vertex
    std::size_t vbRows = 4;                 // 3 (euclidean) or 4 (homogeneous)
    std::size_t vertices = 0;
    const int* faces = nullptr;             // 1-based vertex numbers, per per face
    std::size_t faceCount = 0;
    const double* normals = nullptr;        // `normalRows` (3 or 4) per vertex, or null
    std::size_t normalRows = 3;
    const double* texcoords = nullptr;      // 2 per vertex, or null
    ColorMode colorMode = ColorMode::Vertices;
  };

  // Throws std::invalid_argument for a vertex number outside 1..vertices or
  // a kind other than triangles and quads. A face using a vertex with a
  // non-finite coordinate (or w = 0) is dropped.
  static MeshShape fromIndexed(const Input& input, const ColorSpec& colors,
                               const Material& material, std::shared_ptr<const Image> texture);

  std::size_t vertexCount() const override { return geometry_->vertexCount(); }
  std::size_t primitiveCount() const override { return geometry_->primitiveCount(); }
  const DrawnGeometry& geometry() const { return *geometry_; }
  std::shared_ptr<const DrawnGeometry> drawn(const DrawContext&) const override {
    return geometry_;
  }

 private:
  std::shared_ptr<const DrawnGeometry> geometry_;
};

}  // namespace model
}  // namespace rglvtk
