#include "model/Sprites.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "model/TextureImage.h"

namespace rglvtk {
namespace model {

SpriteSet SpriteSet::fromCoordinates(const double* x, const double* y, const double* z,
                                     std::size_t n, const std::vector<double>& radius,
                                     const ColorSpec& colors, const Material& material,
                                     std::shared_ptr<const Image> texture) {
  colors.check();
  if (radius.empty()) throw std::invalid_argument("'radius' must have at least one value");
  SpriteSet s;
  s.kind_ = ShapeKind::Sprites;
  s.material_ = material;
  s.texture_ = textureImage(texture, material.textype);
  s.translucent_ = colors.translucent() || (s.texture_ && translucentTexels(*s.texture_));
  const bool uniform = colors.uniform();
  const double halfDiagonal = 0.5 * std::sqrt(2.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = radius[i % radius.size()];
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]) ||
        !std::isfinite(r) || r < 0) {
      ++s.dropped_;
      continue;
    }
    s.centres_.insert(s.centres_.end(), {x[i], y[i], z[i]});
    s.sizes_.push_back(r);
    // Recycled by the sprite's position in the user's data.
    if (!uniform) colors.appendBytes(i, s.rgba_);
    const double e = r * halfDiagonal;
    const double lo[3] = {x[i] - e, y[i] - e, z[i] - e};
    const double hi[3] = {x[i] + e, y[i] + e, z[i] + e};
    s.bounds_.add(lo);
    s.bounds_.add(hi);
  }
  s.uniformColor_ = colors.at(0);
  return s;
}

std::vector<std::uint32_t> SpriteSet::farToNear(const Vec3& towardsEye) const {
  const std::size_t n = sizes_.size();
  std::vector<double> depth(n);  // larger: nearer the eye
  for (std::size_t i = 0; i < n; ++i) {
    const double* c = &centres_[3 * i];
    depth[i] = c[0] * towardsEye[0] + c[1] * towardsEye[1] + c[2] * towardsEye[2];
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&depth](std::uint32_t a, std::uint32_t b) { return depth[a] < depth[b]; });
  return order;
}

bool screenAxes(const Vec3& towardsEye, const Vec3& up, Vec3& right, Vec3& screenUp) {
  const double t = norm(towardsEye);
  if (!(t > 0)) return false;
  const Vec3 back = scale(towardsEye, 1.0 / t);
  const Vec3 r = cross(up, back);
  const double rn = norm(r);
  if (!(rn > 0)) return false;
  right = scale(r, 1.0 / rn);
  screenUp = cross(back, right);
  return true;
}

}  // namespace model
}  // namespace rglvtk
