#include "model/AbcLines.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/Clipping.h"

namespace rglvtk {
namespace model {

AbcLineSet AbcLineSet::fromCoordinates(const double* x, const double* y, const double* z,
                                       std::size_t nBase, const double* a, const double* b,
                                       const double* c, std::size_t nDirection,
                                       const ColorSpec& colors, const Material& material) {
  AbcLineSet s;
  s.style(ShapeKind::AbcLines, colors, material);
  s.colors_ = colors;
  if (nBase == 0 || nDirection == 0) return s;
  const std::size_t n = std::max(nBase, nDirection);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t p = i % nBase, q = i % nDirection;
    const double base[3] = {x[p], y[p], z[p]};
    const double dir[3] = {a[q], b[q], c[q]};
    bool ok = !(dir[0] == 0 && dir[1] == 0 && dir[2] == 0);
    for (int k = 0; k < 3; ++k) ok = ok && std::isfinite(base[k]) && std::isfinite(dir[k]);
    if (!ok) {
      ++s.dropped_;
      continue;
    }
    s.bases_.insert(s.bases_.end(), base, base + 3);
    s.directions_.insert(s.directions_.end(), dir, dir + 3);
    s.index_.push_back(i);
  }
  return s;  // empty bounds: the lines follow the scene, they do not frame it
}

PrimitiveShape AbcLineSet::segments(const Bounds& box) const {
  const std::size_t n = lineCount();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> x(2 * n, nan), y(2 * n, nan), z(2 * n, nan);
  ColorSpec perVertex;
  if (colors_.uniform()) {
    perVertex = colors_;
  } else {
    perVertex.colors.reserve(2 * n);
    perVertex.alphas.reserve(2 * n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 from, to;
    const Vec3 base = {bases_[3 * i], bases_[3 * i + 1], bases_[3 * i + 2]};
    const Vec3 dir = {directions_[3 * i], directions_[3 * i + 1], directions_[3 * i + 2]};
    if (clipLine(base, dir, box, from, to)) {
      x[2 * i] = from[0], y[2 * i] = from[1], z[2 * i] = from[2];
      x[2 * i + 1] = to[0], y[2 * i + 1] = to[1], z[2 * i + 1] = to[2];
    }
    if (!colors_.uniform()) {
      const Color c = colors_.at(index_[i]);
      for (int v = 0; v < 2; ++v) {
        perVertex.colors.push_back(c);
        perVertex.alphas.push_back(c.a);
      }
    }
  }
  if (n == 0) perVertex = colors_;
  return PrimitiveShape::fromCoordinates(ShapeKind::Lines, x.data(), y.data(), z.data(), 2 * n,
                                         perVertex, material_);
}

std::shared_ptr<const DrawnGeometry> AbcLineSet::drawn(const DrawContext& context) const {
  return segments(context.sceneBounds).drawn(context);
}

}  // namespace model
}  // namespace rglvtk
