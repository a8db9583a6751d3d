#include "model/geom.h"

#include <algorithm>

namespace rglvtk {
namespace model {
namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;

Vec3 rotate(const Vec3& v, double thetaDeg, double phiDeg) {
  // about x by -phi
  const double a = -phiDeg * kDegree;
  const Vec3 r1 = {v[0], v[1] * std::cos(a) - v[2] * std::sin(a),
                   v[1] * std::sin(a) + v[2] * std::cos(a)};
  // about y by theta
  const double t = thetaDeg * kDegree;
  return {r1[0] * std::cos(t) + r1[2] * std::sin(t), r1[1],
          -r1[0] * std::sin(t) + r1[2] * std::cos(t)};
}
}  // namespace

void Bounds::add(const double* p) {
  if (empty) {
    lo = {p[0], p[1], p[2]};
    hi = lo;
    empty = false;
    return;
  }
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::min(lo[k], p[k]);
    hi[k] = std::max(hi[k], p[k]);
  }
}

void Bounds::add(const Bounds& other) {
  if (other.empty) return;
  add(other.lo.data());
  add(other.hi.data());
}

Vec3 Bounds::center() const {
  if (empty) return {0, 0, 0};
  // lo + half the extent: no overflow for huge coordinates of either sign.
  return {lo[0] + (hi[0] - lo[0]) / 2, lo[1] + (hi[1] - lo[1]) / 2, lo[2] + (hi[2] - lo[2]) / 2};
}

double Bounds::radius() const {
  if (empty) return 0.0;
  return norm(sub(hi, lo)) / 2;
}

Vec3 orbitDirection(double thetaDeg, double phiDeg) { return rotate({0, 0, 1}, thetaDeg, phiDeg); }

Vec3 orbitUp(double thetaDeg, double phiDeg) { return rotate({0, 1, 0}, thetaDeg, phiDeg); }

Vec3 polygonNormal(const double* xyz, std::size_t n) {
  Vec3 sum{0, 0, 0};
  // Relative to the first vertex: keeps precision for data far from 0.
  const Vec3 origin = {xyz[0], xyz[1], xyz[2]};
  for (std::size_t i = 0; i < n; ++i) {
    const double* a = xyz + 3 * i;
    const double* b = xyz + 3 * ((i + 1) % n);
    const Vec3 p = {a[0] - origin[0], a[1] - origin[1], a[2] - origin[2]};
    const Vec3 q = {b[0] - origin[0], b[1] - origin[1], b[2] - origin[2]};
    sum[0] += (p[1] - q[1]) * (p[2] + q[2]);
    sum[1] += (p[2] - q[2]) * (p[0] + q[0]);
    sum[2] += (p[0] - q[0]) * (p[1] + q[1]);
  }
  const double length = norm(sum);
  if (!(length > 0) || !std::isfinite(length)) return {0, 0, 1};
  return scale(sum, 1.0 / length);
}

Vec3 quadNormal(const double* a, const double* b, const double* c, const double* d) {
  const Vec3 p = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec3 q = {d[0] - b[0], d[1] - b[1], d[2] - b[2]};
  const Vec3 n = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
  const double length = norm(n);
  if (!(length > 0) || !std::isfinite(length)) return {0, 0, 1};
  return scale(n, 1.0 / length);
}

}  // namespace model
}  // namespace rglvtk
