#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "model/Color.h"
#include "model/Material.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

enum class ShapeKind { Points, Lines, Triangles, Quads };

const char* shapeKindName(ShapeKind kind);
std::size_t verticesPerPrimitive(ShapeKind kind);

// Per-vertex colours as R gave them: a palette of colours and a vector of
// alphas, each recycled over the vertices (SPEC 8).
struct ColorSpec {
  std::vector<Color> colors;   // at least one; alpha ignored
  std::vector<double> alphas;  // at least one
  bool uniform() const { return colors.size() == 1 && alphas.size() == 1; }
};

// A primitive shape as plain geometry: the vertices of its complete, finite
// primitives, interleaved xyz in double precision (the one copy of the
// user's data; VTK draws straight from it).
class Shape {
 public:
  // Builds from separate coordinate vectors of length n. A primitive with a
  // non-finite coordinate in any of its vertices is dropped (SPEC 10).
  // Throws std::invalid_argument if n is not a multiple of the primitive's
  // vertex count.
  static Shape fromCoordinates(ShapeKind kind, const double* x, const double* y, const double* z,
                               std::size_t n, const ColorSpec& colors, const Material& material);

  ShapeKind kind() const { return kind_; }
  const Material& material() const { return material_; }
  const std::vector<double>& xyz() const { return xyz_; }
  std::size_t vertexCount() const { return xyz_.size() / 3; }
  std::size_t primitiveCount() const { return vertexCount() / verticesPerPrimitive(kind_); }
  std::size_t droppedPrimitives() const { return dropped_; }
  const Bounds& bounds() const { return bounds_; }

  // RGBA bytes per kept vertex; empty when every vertex has uniformColor().
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }
  const Color& uniformColor() const { return uniformColor_; }
  bool translucent() const { return translucent_; }

 private:
  ShapeKind kind_ = ShapeKind::Points;
  Material material_;
  std::vector<double> xyz_;
  std::vector<std::uint8_t> rgba_;
  Color uniformColor_;
  bool translucent_ = false;
  std::size_t dropped_ = 0;
  Bounds bounds_;
};

}  // namespace model
}  // namespace rglvtk
