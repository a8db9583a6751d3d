#include "model/geom.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/Messages.h"

namespace rglvtk {
namespace model {

void warnBeyondRange(std::size_t count, const std::string& items, const std::string& arguments) {
  if (count == 0) return;
  pushMessage(std::to_string(count) + " " + items + " beyond +-1e35 in " + arguments +
              " dropped (the GL draws in single precision)");
}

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

Matrix4 Matrix4::identity() {
  Matrix4 out;
  for (int i = 0; i < 4; ++i) out.at(i, i) = 1.0;
  return out;
}

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += a.at(r, k) * b.at(k, c);
      out.at(r, c) = s;
    }
  }
  return out;
}

Matrix4 translation(const Vec3& v) {
  Matrix4 out = Matrix4::identity();
  for (int i = 0; i < 3; ++i) out.at(i, 3) = v[static_cast<std::size_t>(i)];
  return out;
}

Matrix4 scaling(const Vec3& v) {
  Matrix4 out = Matrix4::identity();
  for (int i = 0; i < 3; ++i) out.at(i, i) = v[static_cast<std::size_t>(i)];
  return out;
}

Vec3 transformPoint(const Matrix4& a, const Vec3& p) {
  Vec3 out{};
  for (int r = 0; r < 3; ++r) {
    out[static_cast<std::size_t>(r)] =
        a.at(r, 0) * p[0] + a.at(r, 1) * p[1] + a.at(r, 2) * p[2] + a.at(r, 3);
  }
  return out;
}

Vec3 transformDirection(const Matrix4& a, const Vec3& v) {
  Vec3 out{};
  for (int r = 0; r < 3; ++r) {
    out[static_cast<std::size_t>(r)] = a.at(r, 0) * v[0] + a.at(r, 1) * v[1] + a.at(r, 2) * v[2];
  }
  return out;
}

Matrix4 inverseAffine(const Matrix4& a) {
  // The 3 x 3 part by its adjugate, then the translation through it.
  const double m00 = a.at(0, 0), m01 = a.at(0, 1), m02 = a.at(0, 2);
  const double m10 = a.at(1, 0), m11 = a.at(1, 1), m12 = a.at(1, 2);
  const double m20 = a.at(2, 0), m21 = a.at(2, 1), m22 = a.at(2, 2);
  const double c00 = m11 * m22 - m12 * m21, c01 = m02 * m21 - m01 * m22,
               c02 = m01 * m12 - m02 * m11;
  const double det = m00 * c00 + m10 * c01 + m20 * c02;
  if (!std::isfinite(det) || std::fabs(det) < 1e-300) {
    throw std::invalid_argument("the matrix is singular");
  }
  Matrix4 inv = Matrix4::identity();
  inv.at(0, 0) = c00 / det;
  inv.at(0, 1) = c01 / det;
  inv.at(0, 2) = c02 / det;
  inv.at(1, 0) = (m12 * m20 - m10 * m22) / det;
  inv.at(1, 1) = (m00 * m22 - m02 * m20) / det;
  inv.at(1, 2) = (m02 * m10 - m00 * m12) / det;
  inv.at(2, 0) = (m10 * m21 - m11 * m20) / det;
  inv.at(2, 1) = (m01 * m20 - m00 * m21) / det;
  inv.at(2, 2) = (m00 * m11 - m01 * m10) / det;
  for (int r = 0; r < 3; ++r) {
    inv.at(r, 3) = -(inv.at(r, 0) * a.at(0, 3) + inv.at(r, 1) * a.at(1, 3) +
                     inv.at(r, 2) * a.at(2, 3));
  }
  return inv;
}

}  // namespace model
}  // namespace rglvtk
