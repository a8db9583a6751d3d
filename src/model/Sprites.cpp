#include "model/Sprites.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>


namespace rglvtk {
namespace model {

Vec3 spriteShift(const Vec3& adj, int pos, double offset) {
  Vec3 a = adj;
  if (pos >= 0) {
    a = {0.5, 0.5, 0.5};
    if (pos == 2) a[0] = 1 + offset;
    if (pos == 4) a[0] = -offset;
    if (pos == 1) a[1] = 1 + offset;
    if (pos == 3) a[1] = -offset;
    if (pos == 5) a[2] = -offset;
    if (pos == 6) a[2] = 1 + offset;
  }
  return {1 - 2 * a[0], 1 - 2 * a[1], 1 - 2 * a[2]};
}

SpriteSet SpriteSet::fromCoordinates(const double* x, const double* y, const double* z,
                                     std::size_t n, const std::vector<double>& radius,
                                     const ColorSpec& colors, const Material& material,
                                     std::shared_ptr<const Image> texture,
                                     const Placement& placement) {
  for (int p : placement.pos) {
    if (p < 0 || p > 6) throw std::invalid_argument("'pos' must be integers from 0 to 6");
  }
  // The bounds: a sphere of half the square's diagonal holds it however it
  // turns (rgl's, whatever adj says).
  SpriteSet s;
  s.fill(ShapeKind::Sprites, x, y, z, n, radius, colors, material, std::move(texture),
         0.5 * std::sqrt(2.0));
  s.rotating_ = placement.rotating;
  const Vec3& a = placement.adj;
  const bool centred = placement.pos.empty() && a[0] == 0.5 && a[1] == 0.5 && a[2] == 0.5;
  if (centred || radius.empty()) return s;
  s.shifts_.reserve(3 * s.sizes_.size());
  for (std::size_t i = 0; i < n; ++i) {
    // The sprites fill() kept, by the same test.
    const double r = radius[i % radius.size()];
    if (!drawable(x[i]) || !drawable(y[i]) || !drawable(z[i]) || !drawable(r) || r < 0) continue;
    const int p = placement.pos.empty() ? -1 : placement.pos[i % placement.pos.size()];
    for (double v : spriteShift(a, p, placement.offset)) s.shifts_.push_back(v);
  }
  return s;
}

std::shared_ptr<const DrawnGeometry> SpriteSet::drawn(const DrawContext& context) const {
  const std::size_t n = sizes_.size();
  const std::shared_ptr<DrawnGeometry> g = newQuads();
  g->positions.resize(12 * n);
  const Vec3 right = rotating_ ? Vec3{1, 0, 0} : context.right;
  const Vec3 up = rotating_ ? Vec3{0, 1, 0} : context.up;
  corners(right, up, g->positions.data());
  if (material_.lit) {
    const Vec3 towardsViewer = cross(right, up);
    g->normals.reserve(12 * n);
    for (std::size_t v = 0; v < 4 * n; ++v) {
      for (double c : towardsViewer) g->normals.push_back(static_cast<float>(c));
    }
  }
  if (texture_) {
    static const float kCorner[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    g->tcoords.reserve(8 * n);
    for (std::size_t i = 0; i < n; ++i) g->tcoords.insert(g->tcoords.end(), kCorner, kCorner + 8);
  }
  if (!rgba_.empty()) {
    g->rgba.reserve(16 * n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int corner = 0; corner < 4; ++corner) {
        g->rgba.insert(g->rgba.end(), &rgba_[4 * i], &rgba_[4 * i] + 4);
      }
    }
  }
  return g;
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
