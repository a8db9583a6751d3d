#pragma once
#include <memory>
#include <vector>

#include "model/CentredSet.h"

namespace rglvtk {
namespace model {

// Spheres (thesis 4.3.3): one centre, radius, colour and alpha per sphere,
// radius, colour and alpha recycled. A sphere with a non-finite centre or
// radius is dropped. The bounds include the radii.
class SphereSet : public CentredSet {
 public:
  static SphereSet fromCoordinates(const double* x, const double* y, const double* z,
                                   std::size_t n, const std::vector<double>& radius,
                                   const ColorSpec& colors, const Material& material,
                                   std::shared_ptr<const Image> texture);

  std::size_t vertexCount() const override { return sizes_.size(); }
  std::size_t primitiveCount() const override { return sizes_.size(); }

  const std::vector<double>& radii() const { return sizes_; }

  // Each sphere as a mesh of context.sphereSegments (at least 4) segments
  // around and half as many rings: normals when lit, spherical texture
  // coordinates (u around the equator, v from pole to pole) with a texture,
  // colours per sphere. Quads, counter-clockwise seen from outside; the ones
  // at the poles have two corners there and draw as triangles.
  // (Renderers that ray-cast spheres read centres() and radii() instead.)
  std::shared_ptr<const DrawnGeometry> drawn(const DrawContext& context) const override;
  void accept(ShapeVisitor& visitor) const override { visitor.visit(*this); }
};

}  // namespace model
}  // namespace rglvtk
