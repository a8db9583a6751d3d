#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "model/Shape.h"

namespace rglvtk {
namespace model {

std::size_t verticesPerPrimitive(ShapeKind kind);

// A primitive shape as plain geometry: the vertices of its complete, finite
// primitives, interleaved xyz in double precision (the one copy of the
// user's data; VTK draws straight from it).
class PrimitiveShape : public Shape {
 public:
  // Builds from separate coordinate vectors of length n. A primitive with a
  // non-finite coordinate in any of its vertices is dropped (SPEC 10).
  // Throws std::invalid_argument if n is not a multiple of the primitive's
  // vertex count.
  static PrimitiveShape fromCoordinates(ShapeKind kind, const double* x, const double* y, const double* z,
                               std::size_t n, const ColorSpec& colors, const Material& material);

  const std::vector<double>& xyz() const { return xyz_; }
  std::size_t vertexCount() const override { return xyz_.size() / 3; }
  std::size_t primitiveCount() const override {
    return vertexCount() / verticesPerPrimitive(kind_);
  }

  // RGBA bytes per kept vertex; empty when every vertex has uniformColor().
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }
  const Color& uniformColor() const { return uniformColor_; }

 private:
  std::vector<double> xyz_;
  std::vector<std::uint8_t> rgba_;
  Color uniformColor_;
};

}  // namespace model
}  // namespace rglvtk
