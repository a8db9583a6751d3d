#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/Shape.h"

namespace rglvtk {
namespace model {

std::size_t verticesPerPrimitive(ShapeKind kind);

// A primitive shape as plain geometry: the vertices of its complete, finite
// primitives, interleaved xyz in double precision, and for lit faces each
// face's normal, held once in its drawn geometry (the one copy of the
// user's data; VTK draws straight from it).
class PrimitiveShape : public Shape {
 public:
  // Builds from separate coordinate vectors of length n. A primitive with a
  // non-finite coordinate in any of its vertices is dropped (SPEC 10).
  // Throws std::invalid_argument if n is not a multiple of the primitive's
  // vertex count.
  static PrimitiveShape fromCoordinates(ShapeKind kind, const double* x, const double* y, const double* z,
                               std::size_t n, const ColorSpec& colors, const Material& material);

  const std::vector<double>& xyz() const { return geometry_->positions; }
  std::size_t vertexCount() const override { return geometry_->vertexCount(); }
  std::size_t primitiveCount() const override { return geometry_->primitiveCount(); }

  // RGBA bytes per kept vertex; empty when every vertex has uniformColor().
  const std::vector<std::uint8_t>& rgba() const { return geometry_->rgba; }
  const Color& uniformColor() const { return geometry_->uniformColor; }

  // Built with the shape; the same whatever the context. It outlives the
  // shape (shared), so a shape made only to be drawn may go.
  std::shared_ptr<const DrawnGeometry> drawn(const DrawContext&) const override {
    return geometry_;
  }

 private:
  std::shared_ptr<const DrawnGeometry> geometry_;
};

}  // namespace model
}  // namespace rglvtk
