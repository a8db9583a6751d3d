#include "model/Spheres.h"

#include <utility>

namespace rglvtk {
namespace model {

SphereSet SphereSet::fromCoordinates(const double* x, const double* y, const double* z,
                                     std::size_t n, const std::vector<double>& radius,
                                     const ColorSpec& colors, const Material& material,
                                     std::shared_ptr<const Image> texture) {
  SphereSet s;
  s.fill(ShapeKind::Spheres, x, y, z, n, radius, colors, material, std::move(texture), 1.0);
  return s;
}

}  // namespace model
}  // namespace rglvtk
