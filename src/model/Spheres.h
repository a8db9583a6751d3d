#pragma once
#include <memory>
#include <vector>

#include "model/Shape.h"

namespace rglvtk {
namespace model {

// Spheres (thesis 4.3.3): one centre, radius, colour and alpha per sphere,
// radius, colour and alpha recycled. A sphere with a non-finite centre or
// radius is dropped. The bounds include the radii.
class SphereSet : public Shape {
 public:
  static SphereSet fromCoordinates(const double* x, const double* y, const double* z,
                                   std::size_t n, const std::vector<double>& radius,
                                   const ColorSpec& colors, const Material& material,
                                   std::shared_ptr<const Image> texture);

  std::size_t vertexCount() const override { return radii_.size(); }
  std::size_t primitiveCount() const override { return radii_.size(); }

  const std::vector<double>& centres() const { return centres_; }  // xyz interleaved
  const std::vector<double>& radii() const { return radii_; }
  // RGBA bytes per sphere; empty when all have uniformColor().
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }
  const Color& uniformColor() const { return uniformColor_; }
  const std::shared_ptr<const Image>& texture() const { return texture_; }

 private:
  std::vector<double> centres_;
  std::vector<double> radii_;
  std::vector<std::uint8_t> rgba_;
  Color uniformColor_;
  std::shared_ptr<const Image> texture_;
};

}  // namespace model
}  // namespace rglvtk
