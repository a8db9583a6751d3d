#include "model/CentredSet.h"

#include <cmath>
#include <stdexcept>

#include "base/Memory.h"
#include "model/TextureImage.h"

namespace rglvtk {
namespace model {

void CentredSet::fill(ShapeKind kind, const double* x, const double* y, const double* z,
                      std::size_t n, const std::vector<double>& size, const ColorSpec& colors,
                      const Material& material, std::shared_ptr<const Image> texture,
                      double extent) {
  colors.check();
  if (size.empty()) throw std::invalid_argument("'radius' must have at least one value");
  // What one item costs once drawn, at its peak during the first render
  // (measured with 3e6: 258 B a sphere imposter, 409 B a sprite, whose
  // quads are turned to the view on the CPU).
  const double perItem = kind == ShapeKind::Sprites ? 420 : 270;
  requireMemory(perItem * static_cast<double>(n),
                formatCount(static_cast<double>(n)) +
                    (kind == ShapeKind::Sprites ? " sprites" : " spheres") + " ('x', 'y', 'z')");
  kind_ = kind;
  material_ = material;
  texture_ = textureImage(texture, material.textype);
  translucent_ = colors.translucent() || (texture_ && translucentTexels(*texture_));
  const bool uniform = colors.uniform();
  std::size_t beyond = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = size[i % size.size()];
    // Centres and sizes beyond +-kMaxCoordinate (model/geom.h) too: a
    // radius of 1e300 would take the view, and every shape, with it.
    if (!drawable(x[i]) || !drawable(y[i]) || !drawable(z[i]) || !drawable(r) || r < 0) {
      ++dropped_;
      beyond += beyondRange(x[i]) || beyondRange(y[i]) || beyondRange(z[i]) ||
                        (beyondRange(r) && r > 0)
                    ? 1
                    : 0;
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
  const bool sprites = kind == ShapeKind::Sprites;
  warnBeyondRange(beyond,
                  beyond == 1 ? (sprites ? "sprite" : "sphere") : (sprites ? "sprites" : "spheres"),
                  "'x', 'y', 'z' or 'radius'");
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
