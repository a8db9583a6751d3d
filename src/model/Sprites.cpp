#include "model/Sprites.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>


namespace rglvtk {
namespace model {

Matrix4 inverse(const Matrix4& a) {
  double m[4][8];
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      m[r][c] = a.at(r, c);
      m[r][c + 4] = r == c ? 1 : 0;
    }
  }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r) {
      if (std::fabs(m[r][c]) > std::fabs(m[pivot][c])) pivot = r;
    }
    if (!(std::fabs(m[pivot][c]) > 0)) throw std::invalid_argument("the camera is singular");
    if (pivot != c) {
      for (int k = 0; k < 8; ++k) std::swap(m[c][k], m[pivot][k]);
    }
    const double d = m[c][c];
    for (int k = 0; k < 8; ++k) m[c][k] /= d;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double f = m[r][c];
      if (f == 0) continue;
      for (int k = 0; k < 8; ++k) m[r][k] -= f * m[c][k];
    }
  }
  Matrix4 out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out.at(r, c) = m[r][c + 4];
  }
  return out;
}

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
  s.fixedSize_ = placement.fixedSize;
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

void SpriteSet::fixedCorners(const SpriteCamera& camera, double* out,
                             const std::uint32_t* order) const {
  const double w = std::max(camera.width, 1), h = std::max(camera.height, 1);
  const double sx = kFixedSpritePixels / w, sy = kFixedSpritePixels / h;
  if (rotating_) {
    cornersScaled({1, 0, 0}, {0, 1, 0}, camera.zoom * std::sqrt(sx * sy) * 4, out, order);
    return;
  }
  static const double kSigns[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const Matrix4 dataToClip = multiply(camera.eyeToClip, camera.dataToEye);
  const Matrix4 clipToData = inverse(dataToClip);
  auto apply = [](const Matrix4& m, const Vec3& p, double* to) {
    double q[4];
    for (int k = 0; k < 4; ++k) {
      q[k] = m.at(k, 0) * p[0] + m.at(k, 1) * p[1] + m.at(k, 2) * p[2] + m.at(k, 3);
    }
    const double wk = std::fabs(q[3]) > 0 ? q[3] : 1;
    for (int k = 0; k < 3; ++k) to[k] = q[k] / wk;
  };
  const std::size_t n = sizes_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order != nullptr ? order[k] : k;
    const double size = sizes_[i];
    double ndc[3];
    apply(dataToClip, {centres_[3 * i], centres_[3 * i + 1], centres_[3 * i + 2]}, ndc);
    const double half[3] = {sx * size, sy * size, (sx + sy) / 2 * size};
    if (!shifts_.empty()) {
      for (int a = 0; a < 3; ++a) ndc[a] += half[a] * shifts_[3 * i + static_cast<std::size_t>(a)];
    }
    for (const auto& sign : kSigns) {
      apply(clipToData, {ndc[0] + half[0] * sign[0], ndc[1] + half[1] * sign[1], ndc[2]}, out);
      out += 3;
    }
  }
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
