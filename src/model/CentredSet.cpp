#include "model/CentredSet.h"

#include <cmath>
#include <stdexcept>

#include "model/TextureImage.h"

namespace rglvtk {
namespace model {

void CentredSet::fill(ShapeKind kind, const double* x, const double* y, const double* z,
                      std::size_t n, const std::vector<double>& size, const ColorSpec& colors,
                      const Material& material, std::shared_ptr<const Image> texture,
                      double extent) {
  colors.check();
  if (size.empty()) throw std::invalid_argument("'radius' must have at least one value");
  kind_ = kind;
  material_ = material;
  texture_ = textureImage(texture, material.textype);
  translucent_ = colors.translucent() || (texture_ && translucentTexels(*texture_));
  const bool uniform = colors.uniform();
  for (std::size_t i = 0; i < n; ++i) {
    const double r = size[i % size.size()];
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]) ||
        !std::isfinite(r) || r < 0) {
      ++dropped_;
      continue;
    }
    centres_.insert(centres_.end(), {x[i], y[i], z[i]});
    sizes_.push_back(r);
    // Recycled by the item's position in the user's data.
    if (!uniform) colors.appendBytes(i, rgba_);
    const double e = r * extent;
    const double lo[3] = {x[i] - e, y[i] - e, z[i] - e};
    const double hi[3] = {x[i] + e, y[i] + e, z[i] + e};
    bounds_.add(lo);
    bounds_.add(hi);
  }
  uniformColor_ = colors.at(0);
}

std::shared_ptr<DrawnGeometry> CentredSet::newQuads() const {
  auto g = std::make_shared<DrawnGeometry>();
  g->primitive = DrawnGeometry::Primitive::Quads;
  g->material = material_;
  g->uniformColor = uniformColor_;
  g->colorsPerPrimitive = true;
  g->texture = texture_;
  return g;
}

}  // namespace model
}  // namespace rglvtk
