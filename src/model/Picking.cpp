#include "model/Picking.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rglvtk {
namespace model {
namespace {

// Window fractions (x, y, depth) of one point; false when it has none.
bool project(const Matrix4& m, double x, double y, double z, double out[3]) {
  const double w = m.at(3, 0) * x + m.at(3, 1) * y + m.at(3, 2) * z + m.at(3, 3);
  if (!(w != 0.0) || !std::isfinite(w)) return false;
  for (int r = 0; r < 3; ++r) {
    out[r] = ((m.at(r, 0) * x + m.at(r, 1) * y + m.at(r, 2) * z + m.at(r, 3)) / w + 1.0) / 2.0;
    if (!std::isfinite(out[r])) return false;
  }
  return true;
}

}  // namespace

void pointsInWindow(const Matrix4& m, const double* x, const double* y, const double* z,
                    std::size_t n, const double lo[2], const double hi[2], int* inside) {
  for (std::size_t i = 0; i < n; ++i) {
    double p[3];
    inside[i] = project(m, x[i], y[i], z[i], p) && lo[0] <= p[0] && p[0] <= hi[0] &&
                lo[1] <= p[1] && p[1] <= hi[1] && 0.0 <= p[2] && p[2] <= 1.0;
  }
}

void windowDistances(const Matrix4& m, const double* x, const double* y, const double* z,
                     std::size_t n, const double lo[2], const double hi[2], double* distance2) {
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    double p[3];
    if (!project(m, x[i], y[i], z[i], p) || p[2] < 0.0 || p[2] > 1.0) {
      distance2[i] = inf;
      continue;
    }
    const double dx = std::max({lo[0] - p[0], 0.0, p[0] - hi[0]});
    const double dy = std::max({lo[1] - p[1], 0.0, p[1] - hi[1]});
    distance2[i] = dx * dx + dy * dy;
  }
}

}  // namespace model
}  // namespace rglvtk
