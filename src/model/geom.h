#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

// Small geometry helpers of the model: bounds, vectors, rotations, normals.

namespace rglvtk {
namespace model {

using Vec3 = std::array<double, 3>;

// The largest |coordinate| (and size: radius, sprite size) the model draws.
// Far beyond it the squares of distances, and with them the camera's
// frustum and the bounds' radius, overflow a double: a point at 1e308 took
// the camera, and every shape, with it. Before that the GL, which draws in
// single precision (at most 3.4e38), draws nothing: a scene 1e37 across
// still renders, a mesh sphere of radius 1e100 rendered black. Such
// vertices and items are dropped like non-finite ones, with a warning.
constexpr double kMaxCoordinate = 1e35;
// Finite and within +-kMaxCoordinate.
inline bool drawable(double v) { return std::fabs(v) <= kMaxCoordinate; }
// Finite but beyond +-kMaxCoordinate: dropped with a warning (non-finite
// values, R's NA, are dropped silently, as in RGL).
inline bool beyondRange(double v) { return std::isfinite(v) && !drawable(v); }
// Queues the warning "<count> <items> beyond +-1e35 in <arguments> dropped"
// (raised in R after the call) when count > 0.
void warnBeyondRange(std::size_t count, const std::string& items, const std::string& arguments);

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// A 4 x 4 matrix of doubles, row-major: at(row, column).
struct Matrix4 {
  std::array<double, 16> m{};
  double& at(int row, int column) { return m[static_cast<std::size_t>(4 * row + column)]; }
  double at(int row, int column) const { return m[static_cast<std::size_t>(4 * row + column)]; }
  static Matrix4 identity();
};

Matrix4 multiply(const Matrix4& a, const Matrix4& b);
// The translation by v, and the scaling by v's components.
Matrix4 translation(const Vec3& v);
Matrix4 scaling(const Vec3& v);

// a * (x, y, z, 1), without the division by w.
Vec3 transformPoint(const Matrix4& a, const Vec3& p);
// a's 3 x 3 part times v: a direction, which a translation does not move.
Vec3 transformDirection(const Matrix4& a, const Vec3& v);
// The inverse of a rigid or scaling transform (any invertible affine one);
// throws std::invalid_argument when it is singular.
Matrix4 inverseAffine(const Matrix4& a);

// Axis-aligned bounds; empty until a point is added.
struct Bounds {
  Vec3 lo{0, 0, 0};
  Vec3 hi{0, 0, 0};
  bool empty = true;

  void add(const double* p);
  void add(const Bounds& other);
  Vec3 center() const;
  // Half the diagonal: the radius of the bounding sphere.
  double radius() const;
};

// (0, 0, 1) rotated by -phi about x, then by theta about y (degrees): the
// direction from the centre towards the viewer (SPEC 4) or a light (SPEC 5).
Vec3 orbitDirection(double thetaDeg, double phiDeg);
// The matching "up" vector: (0, 1, 0) under the same rotation. Never
// parallel to orbitDirection, so the poles phi = +-90 are well defined.
Vec3 orbitUp(double thetaDeg, double phiDeg);

// Unit normal of the planar polygon p[0..n-1] (xyz interleaved), counter-
// clockwise = front, by Newell's method (robust for non-planar quads).
// Degenerate polygons get (0, 0, 1) rather than NaN.
Vec3 polygonNormal(const double* xyz, std::size_t n);
// The same for the quad a, b, c, d in one step: Newell's normal of a quad is
// exactly half the cross product of its diagonals, (c - a) x (d - b).
Vec3 quadNormal(const double* a, const double* b, const double* c, const double* d);

}  // namespace model
}  // namespace rglvtk
