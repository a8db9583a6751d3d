#include "model/Spheres.h"

#include <cmath>
#include <stdexcept>

#include "model/TextureImage.h"

namespace rglvtk {
namespace model {

SphereSet SphereSet::fromCoordinates(const double* x, const double* y, const double* z,
                                     std::size_t n, const std::vector<double>& radius,
                                     const ColorSpec& colors, const Material& material,
                                     std::shared_ptr<const Image> texture) {
  colors.check();
  if (radius.empty()) throw std::invalid_argument("'radius' must have at least one value");
  SphereSet s;
  s.kind_ = ShapeKind::Spheres;
  s.material_ = material;
  s.texture_ = textureImage(texture, material.textype);
  s.translucent_ = colors.translucent() || (s.texture_ && translucentTexels(*s.texture_));
  const bool uniform = colors.uniform();
  for (std::size_t i = 0; i < n; ++i) {
    const double r = radius[i % radius.size()];
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]) ||
        !std::isfinite(r) || r < 0) {
      ++s.dropped_;
      continue;
    }
    s.centres_.insert(s.centres_.end(), {x[i], y[i], z[i]});
    s.radii_.push_back(r);
    if (!uniform) colors.appendBytes(i, s.rgba_);
    const double lo[3] = {x[i] - r, y[i] - r, z[i] - r};
    const double hi[3] = {x[i] + r, y[i] + r, z[i] + r};
    s.bounds_.add(lo);
    s.bounds_.add(hi);
  }
  s.uniformColor_ = colors.at(0);
  return s;
}

}  // namespace model
}  // namespace rglvtk
