#include "vtk/PointCulling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rglvtk {
namespace vtk {

namespace {

// Single precision's unit roundoff.
constexpr double kUnit = 1.0 / (1 << 24);
// The GL's error in a clip coordinate, over the sum of the absolute products
// that make it: the inputs' rounding to floats (matrix and position), three
// products and three sums, with a factor of 2 to spare.
constexpr double kClipError = 16 * kUnit;
// llvmpipe snaps window positions to 1/256 pixel (its FIXED_ORDER).
constexpr double kSnap = 1.0 / 256;
// A depth buffer step (24 bits of window depth, 2^-24) in normalised device
// depth (twice as long), twice over, and the depth table's rounding to
// floats.
constexpr double kDepthStep = 4.0 / (1 << 24) + 1.0 / (1 << 23);
// A point this far outside the view volume in normalised coordinates is out
// whatever the GL's error (which is below 1e-5 of it where culling is on).
constexpr double kFarOut = 2;

}  // namespace

bool visiblePoints(const double* xyz, std::size_t n, const PointCullView& view,
                   std::size_t maxKept, std::vector<std::uint32_t>* kept,
                   std::vector<float>* nearest) {
  kept->clear();
  if (view.width <= 0 || view.height <= 0) return false;
  // The depth table costs 4 bytes a pixel: more pixels than a few per point
  // (an 8192 x 8192 window is 256 MB) would cost more than the points, and
  // so sparse a set has few points to leave out.
  const std::size_t pixels = static_cast<std::size_t>(view.width) * static_cast<std::size_t>(view.height);
  if (pixels > 4 * n) return false;
  const double* g = view.gl;
  // Bounds on the GL's error in each clip coordinate, for any of the points
  // (from their largest coordinates).
  double error[4];
  for (int r = 0; r < 4; ++r) {
    const double* m = g + 4 * r;
    error[r] = kClipError * (std::fabs(m[0]) * view.largest[0] + std::fabs(m[1]) * view.largest[1] +
                             std::fabs(m[2]) * view.largest[2] + std::fabs(m[3]));
  }
  // The smallest clip w of the points: w is linear, so that of a corner of
  // the box around them. Near the eye the errors grow without bound; there
  // the points are drawn as they are.
  double smallestW = std::numeric_limits<double>::infinity();
  for (int corner = 0; corner < 8; ++corner) {
    double w = g[15];
    for (int k = 0; k < 3; ++k) w += g[12 + k] * ((corner >> k) & 1 ? view.largest[k] : -view.largest[k]);
    smallestW = std::min(smallestW, w);
  }
  if (!(smallestW > 64 * error[3])) return false;
  const double inv = 1.0 / smallestW;
  const double w = view.width, h = view.height;
  // The errors in pixels and depth of a point inside (or near) the view
  // volume, |ndc| <= kFarOut.
  const double ex = ((error[0] + kFarOut * error[3]) * inv + 2 * kUnit * kFarOut) * 0.5 * w + kSnap +
                    4 * kUnit * (w + std::fabs(double(view.x0)));
  const double ey = ((error[1] + kFarOut * error[3]) * inv + 2 * kUnit * kFarOut) * 0.5 * h + kSnap +
                    4 * kUnit * (h + std::fabs(double(view.y0)));
  const double ez = (error[2] + kFarOut * error[3]) * inv + 2 * kUnit * kFarOut + kDepthStep;
  if (ex >= 0.25 || ey >= 0.25 || ez >= 0.25) return false;
  // A point left out is farther than a drawn one of its pixel by more than
  // both points' depth errors.
  const double margin = 2 * ez;

  const double m0 = g[0], m1 = g[1], m2 = g[2], m3 = g[3];
  const double m4 = g[4], m5 = g[5], m6 = g[6], m7 = g[7];
  const double m8 = g[8], m9 = g[9], m10 = g[10], m11 = g[11];
  const double m12 = g[12], m13 = g[13], m14 = g[14], m15 = g[15];
  const double s0 = view.shift[0], s1 = view.shift[1], s2 = view.shift[2];
  const double k0 = view.scale[0], k1 = view.scale[1], k2 = view.scale[2];
  const double hw = 0.5 * w, hh = 0.5 * h;
  const std::size_t stride = static_cast<std::size_t>(view.width);
  // Out: -1; uncertain (within the errors of a pixel's or the view volume's
  // border): -2; else the pixel, with its normalised depth in `depth`.
  auto place = [&](const double* p, double* depth) -> std::ptrdiff_t {
    const double q0 = (p[0] - s0) * k0, q1 = (p[1] - s1) * k1, q2 = (p[2] - s2) * k2;
    const double cw = m12 * q0 + m13 * q1 + m14 * q2 + m15;
    const double cx = m0 * q0 + m1 * q1 + m2 * q2 + m3;
    const double cy = m4 * q0 + m5 * q1 + m6 * q2 + m7;
    const double cz = m8 * q0 + m9 * q1 + m10 * q2 + m11;
    // Every point is in front of the eye (smallestW above).
    const double r = 1.0 / cw;
    const double nx = cx * r, ny = cy * r, nz = cz * r;
    if (nx < -kFarOut || nx > kFarOut || ny < -kFarOut || ny > kFarOut || nz < -kFarOut ||
        nz > kFarOut) {
      return -1;
    }
    const double lx = (nx + 1) * hw, ly = (ny + 1) * hh;
    if (lx < -ex || lx > w + ex || ly < -ey || ly > h + ey || nz < -1 - ez || nz > 1 + ez) return -1;
    if (lx <= ex || lx >= w - ex || ly <= ey || ly >= h - ey || nz <= -1 + ez || nz >= 1 - ez) {
      return -2;
    }
    const std::size_t ix = static_cast<std::size_t>(lx), iy = static_cast<std::size_t>(ly);
    const double fx = lx - double(ix), fy = ly - double(iy);
    if (fx <= ex || fx >= 1 - ex || fy <= ey || fy >= 1 - ey) return -2;
    *depth = nz;
    return static_cast<std::ptrdiff_t>(ix + stride * iy);
  };

  nearest->assign(pixels, std::numeric_limits<float>::infinity());
  float* table = nearest->data();
  // One pass keeps every point that is uncertain or within `margin` of the
  // nearest certain point its pixel has had so far (the others can never
  // show); uncertain points never count against another.
  std::vector<std::uint32_t>& candidates = *kept;
  for (std::size_t i = 0; i < n; ++i) {
    double depth = 0;
    const std::ptrdiff_t pixel = place(xyz + 3 * i, &depth);
    if (pixel == -1) continue;
    if (pixel >= 0) {
      float& nearestHere = table[pixel];
      if (depth > nearestHere + margin) continue;
      nearestHere = std::min(nearestHere, static_cast<float>(depth));
    }
    if (candidates.size() == maxKept) {
      candidates.clear();
      return false;
    }
    candidates.push_back(static_cast<std::uint32_t>(i));
  }
  // Then against the final nearest of each pixel.
  std::size_t out = 0;
  for (std::uint32_t i : candidates) {
    double depth = 0;
    const std::ptrdiff_t pixel = place(xyz + 3 * static_cast<std::size_t>(i), &depth);
    if (pixel >= 0 && depth > table[pixel] + margin) continue;
    candidates[out++] = i;
  }
  candidates.resize(out);
  return true;
}

namespace {
// Draws happen on R's thread only.
PointCullingCounts counts;
}  // namespace

void countVisiblePointsDraw(std::size_t points, std::size_t kept) {
  counts.draws += 1;
  counts.points += static_cast<double>(points);
  counts.kept += static_cast<double>(kept);
}

PointCullingCounts pointCullingCounts() { return counts; }

}  // namespace vtk
}  // namespace rglvtk
