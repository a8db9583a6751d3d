#include "model/SurfaceOrder.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace rglvtk {
namespace model {
namespace {

// The cell index (-1 .. n-1; -1 and n-1 lie outside the grid) holding the
// coordinate `c` along an axis of `n` strictly monotone node values.
long footprintCell(const std::vector<double>& axis, double c) {
  const bool increasing = axis.back() > axis.front();
  // Number of nodes at or before c in the axis's own direction, minus one.
  const auto it = increasing
                      ? std::upper_bound(axis.begin(), axis.end(), c)
                      : std::upper_bound(axis.begin(), axis.end(), c, std::greater<double>());
  return static_cast<long>(it - axis.begin()) - 1;
}

double cross2(double ax, double az, double bx, double bz) { return ax * bz - az * bx; }

}  // namespace

void surfaceTrianglesFarToNear(const Surface& s, const Vec3& eye, const Vec3& towardsEye,
                               bool orthographic, std::int32_t* triangles) {
  if (!s.heightField()) throw std::logic_error("the surface's grid axes are not monotone");
  const std::size_t nx = s.nx(), nz = s.nz();
  const std::vector<double>& xyz = s.xyz();
  std::vector<double> xs(nx), zs(nz);
  for (std::size_t i = 0; i < nx; ++i) xs[i] = xyz[3 * i];
  // The grid's second axis: z, or y for rgl 1.x's z-up surfaces.
  const std::size_t k2 = s.secondAxis();
  for (std::size_t j = 0; j < nz; ++j) zs[j] = xyz[3 * nx * j + k2];

  // The sort key of cell (i, j): larger is farther from the eye.
  const long range = static_cast<long>(nx + nz);
  long fi = 0, fj = 0, si = 0, sj = 0;
  if (orthographic) {
    // +1: the cell index grows towards the eye along that axis.
    auto towards = [](const std::vector<double>& axis, double d) -> long {
      if (d == 0) return 0;
      const bool increasing = axis.back() > axis.front();
      return (d > 0) == increasing ? 1 : -1;
    };
    si = towards(xs, towardsEye[0]);
    sj = towards(zs, towardsEye[k2]);
  } else {
    fi = footprintCell(xs, eye[0]);
    fj = footprintCell(zs, eye[k2]);
  }
  auto key = [&](long i, long j) -> long {
    if (orthographic) return -(si * i + sj * j);  // in [-range, range]
    return std::labs(i - fi) + std::labs(j - fj);  // in [0, 2 * range]
  };
  const long offset = orthographic ? range : 0;
  const std::size_t buckets = static_cast<std::size_t>(2 * range + 1);

  // Counting sort of the kept quads by key, far (large) first.
  const std::vector<std::uint32_t>& corners = s.quads();
  const std::size_t quads = corners.size() / 4;
  std::vector<std::uint32_t> count(buckets + 1, 0);
  std::vector<std::uint32_t> keys(quads);
  for (std::size_t q = 0; q < quads; ++q) {
    const long i = static_cast<long>(corners[4 * q] % nx);
    const long j = static_cast<long>(corners[4 * q] / nx);
    keys[q] = static_cast<std::uint32_t>(key(i, j) + offset);
  }
  for (std::uint32_t k : keys) ++count[buckets - 1 - k];  // reversed: far first
  std::uint32_t start = 0;
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::uint32_t c = count[b];
    count[b] = start;
    start += c;
  }
  std::vector<std::uint32_t> order(quads);
  for (std::size_t q = 0; q < quads; ++q) {
    order[count[buckets - 1 - keys[q]]++] = static_cast<std::uint32_t>(q);
  }

  std::int32_t* out = triangles;
  for (std::uint32_t q : order) {
    const std::uint32_t* v = &corners[4 * q];
    // The cell's two triangles as the GPU draws them (DrawnGeometry::
    // faceTriangles()): (v0, v1, v3) and (v1, v2, v3), cut along v1-v3.
    const double* a = &xyz[3 * v[1]];
    const double* c = &xyz[3 * v[3]];
    const double* b = &xyz[3 * v[0]];
    const double dx = c[0] - a[0], dz = c[k2] - a[k2];
    // Which side of the diagonal a-c the eye's footprint is on, and b.
    const double eyeSide = orthographic ? cross2(dx, dz, towardsEye[0], towardsEye[k2])
                                        : cross2(dx, dz, eye[0] - a[0], eye[k2] - a[k2]);
    const double bSide = cross2(dx, dz, b[0] - a[0], b[k2] - a[k2]);
    const bool bTriangleNear = eyeSide * bSide > 0;
    const std::int32_t t1[3] = {static_cast<std::int32_t>(v[0]), static_cast<std::int32_t>(v[1]),
                                static_cast<std::int32_t>(v[3])};
    const std::int32_t t2[3] = {static_cast<std::int32_t>(v[1]), static_cast<std::int32_t>(v[2]),
                                static_cast<std::int32_t>(v[3])};
    const std::int32_t* first = bTriangleNear ? t2 : t1;
    const std::int32_t* second = bTriangleNear ? t1 : t2;
    out = std::copy_n(first, 3, out);
    out = std::copy_n(second, 3, out);
  }
}

}  // namespace model
}  // namespace rglvtk
