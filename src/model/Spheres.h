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
  // Each sphere's centre +- its radius over the scale, axis by axis.
  Bounds boundsAt(const Vec3& scale) const override;

  // Each sphere as a mesh of context.sphereSegments (at least 4) segments
  // around and half as many rings, round after context.scale: normals when lit, spherical texture
  // coordinates (u around the equator, v from pole to pole) with a texture,
  // colours per sphere. Quads, counter-clockwise seen from outside; the ones
  // at the poles have two corners there and draw as triangles.
  // (Renderers that ray-cast spheres read centres() and radii() instead.)
  // Throws (base/Memory.h) when the meshes cannot fit in memory.
  std::shared_ptr<const DrawnGeometry> drawn(const DrawContext& context) const override;
  // What n spheres drawn as meshes of `segments` cost at their peak, in
  // bytes: the model's mesh, VTK's copy and the GL's buffers.
  static double meshBytes(std::size_t n, int segments, bool lit, bool textured, bool coloured);
  void accept(ShapeVisitor& visitor) const override { visitor.visit(*this); }
};

}  // namespace model
}  // namespace rglvtk
