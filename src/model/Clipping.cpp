#include "model/Clipping.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rglvtk {
namespace model {
namespace {

// A length that sets the scale of rounding errors for the box.
double boxScale(const Bounds& box) {
  double m = 0;
  for (int k = 0; k < 3; ++k) m = std::max({m, std::fabs(box.lo[k]), std::fabs(box.hi[k])});
  return std::max(m, box.radius());
}

// Tolerance for the value of `plane` at points of the box.
double planeTolerance(const Plane& plane, double size) {
  return 1e-10 * (norm(plane.normal) * size + std::fabs(plane.offset)) + 1e-300;
}

}  // namespace

bool clipLine(const Vec3& base, const Vec3& dir, const Bounds& box, Vec3& from, Vec3& to) {
  if (box.empty || (dir[0] == 0 && dir[1] == 0 && dir[2] == 0)) return false;
  double smin = -std::numeric_limits<double>::infinity();
  double smax = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (dir[k] == 0) {
      // Parallel to this pair of faces: inside their slab or nowhere.
      if (base[k] < box.lo[k] || base[k] > box.hi[k]) return false;
      continue;
    }
    const double s0 = (box.lo[k] - base[k]) / dir[k];
    const double s1 = (box.hi[k] - base[k]) / dir[k];
    smin = std::max(smin, std::min(s0, s1));
    smax = std::min(smax, std::max(s0, s1));
  }
  if (!(smin <= smax)) return false;
  for (int k = 0; k < 3; ++k) {
    from[k] = std::min(std::max(base[k] + smin * dir[k], box.lo[k]), box.hi[k]);
    to[k] = std::min(std::max(base[k] + smax * dir[k], box.lo[k]), box.hi[k]);
  }
  return true;
}

std::vector<Vec3> planePolygon(const Plane& plane, const Bounds& box) {
  std::vector<Vec3> points;
  const double nn = norm(plane.normal);
  if (box.empty || !(nn > 0)) return points;
  const double size = boxScale(box);
  const double eps = planeTolerance(plane, size);
  Vec3 corner[8];
  double f[8];
  for (int i = 0; i < 8; ++i) {
    corner[i] = {(i & 1) ? box.hi[0] : box.lo[0], (i & 2) ? box.hi[1] : box.lo[1],
                 (i & 4) ? box.hi[2] : box.lo[2]};
    f[i] = plane.at(corner[i]);
    if (std::fabs(f[i]) <= eps) points.push_back(corner[i]);  // on the plane
  }
  // The box's 12 edges join corners that differ in one coordinate.
  for (int i = 0; i < 8; ++i) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int j = i | bit;
      if (j == i) continue;
      if ((f[i] < -eps && f[j] > eps) || (f[i] > eps && f[j] < -eps)) {
        const double t = f[i] / (f[i] - f[j]);
        points.push_back(add(corner[i], scale(sub(corner[j], corner[i]), t)));
      }
    }
  }
  // Corners and crossings may coincide (flat boxes, planes through corners).
  const double close = 1e-9 * size + 1e-300;
  std::vector<Vec3> unique;
  for (const Vec3& p : points) {
    bool seen = false;
    for (const Vec3& q : unique) seen = seen || norm(sub(p, q)) <= close;
    if (!seen) unique.push_back(p);
  }
  if (unique.size() < 3) return {};
  // Counter-clockwise about the normal, in a basis (u, v) of the plane.
  const Vec3 n = scale(plane.normal, 1.0 / nn);
  const int axis = std::fabs(n[0]) < 0.6 ? 0 : (std::fabs(n[1]) < 0.6 ? 1 : 2);
  Vec3 e{0, 0, 0};
  e[axis] = 1;
  Vec3 u = cross(e, n);
  u = scale(u, 1.0 / norm(u));
  const Vec3 v = cross(n, u);
  Vec3 c{0, 0, 0};
  for (const Vec3& p : unique) c = add(c, p);
  c = scale(c, 1.0 / static_cast<double>(unique.size()));
  std::vector<std::pair<double, Vec3>> byAngle;
  for (const Vec3& p : unique) {
    const Vec3 r = sub(p, c);
    byAngle.push_back({std::atan2(dot(r, v), dot(r, u)), p});
  }
  std::sort(byAngle.begin(), byAngle.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec3> polygon;
  for (const auto& entry : byAngle) polygon.push_back(entry.second);
  return polygon;
}

Bounds clipBounds(const Bounds& box, const std::vector<Plane>& planes) {
  if (box.empty || planes.empty()) return box;
  // The clipped box is the polytope of the box's six faces and the planes;
  // its extreme points are vertices where three of the planes meet.
  std::vector<Plane> all = planes;
  for (int k = 0; k < 3; ++k) {
    Plane low, high;
    low.normal = {0, 0, 0};
    low.normal[k] = 1;
    low.offset = -box.lo[k];
    high.normal = {0, 0, 0};
    high.normal[k] = -1;
    high.offset = box.hi[k];
    all.push_back(low);
    all.push_back(high);
  }
  const double size = boxScale(box);
  std::vector<double> eps;
  for (const Plane& p : all) eps.push_back(planeTolerance(p, size));
  Bounds out;
  const std::size_t m = all.size();
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) {
      for (std::size_t k = j + 1; k < m; ++k) {
        const Vec3& a = all[i].normal;
        const Vec3& b = all[j].normal;
        const Vec3& c = all[k].normal;
        const Vec3 bc = cross(b, c);
        const double det = dot(a, bc);
        if (std::fabs(det) <= 1e-12 * norm(a) * norm(b) * norm(c)) continue;
        // Cramer's rule for a.x = -da, b.x = -db, c.x = -dc.
        const Vec3 ca = cross(c, a);
        const Vec3 ab = cross(a, b);
        Vec3 x = scale(add(add(scale(bc, -all[i].offset), scale(ca, -all[j].offset)),
                           scale(ab, -all[k].offset)),
                       1.0 / det);
        bool inside = true;
        for (std::size_t q = 0; q < m && inside; ++q) inside = all[q].at(x) >= -eps[q];
        if (!inside) continue;
        for (int t = 0; t < 3; ++t) x[t] = std::min(std::max(x[t], box.lo[t]), box.hi[t]);
        out.add(x.data());
      }
    }
  }
  return out;
}

}  // namespace model
}  // namespace rglvtk
