#pragma once
#include <cstddef>

#include "model/geom.h"

namespace rglvtk {
namespace model {

// Selection by projection (R/picking.R): m is proj * model (row-major), a
// point's window position is ((m p) / w + 1) / 2 in x, y and depth, and the
// rectangle [lo, hi] is in window fractions. One pass over the points.

// inside[i]: whether point i projects into the rectangle with depth in [0, 1].
void pointsInWindow(const Matrix4& m, const double* x, const double* y, const double* z,
                    std::size_t n, const double lo[2], const double hi[2], int* inside);

// distance2[i]: squared window distance of point i to the rectangle (0
// inside), infinite outside the depth range or for non-finite points.
void windowDistances(const Matrix4& m, const double* x, const double* y, const double* z,
                     std::size_t n, const double lo[2], const double hi[2], double* distance2);

}  // namespace model
}  // namespace rglvtk
