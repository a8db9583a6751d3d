#include "model/CameraLimits.h"

#include <cmath>

namespace rglvtk {
namespace model {
namespace {

// Below FLT_MAX (3.4e38) with room for the GL's own products.
constexpr double kFloatLimit = 1e37;
// The thinnest depth range, relative to the far plane, that single
// precision depth arithmetic still resolves (2^-24 is 6e-8; the
// perspective division loses more).
constexpr double kThinnestDepth = 1e-5;
// Single precision's relative rounding (2^-24), and the largest error in
// normalised device coordinates it may cause: 1e-3 is half a pixel of a
// 4000-pixel window. A view magnified a billion times (zoom = 1e-9) put
// the sphere it was inside at random places.
constexpr double kFloatRounding = 6e-8;
constexpr double kNdcPrecision = 1e-3;

bool usable(double x) { return std::isfinite(x) && std::fabs(x) <= kFloatLimit; }

bool usable(const Matrix4& m) {
  for (double x : m.m) {
    if (!usable(x)) return false;
  }
  return true;
}

// m * (x, y, z, w) in full homogeneous form.
std::array<double, 4> apply(const Matrix4& m, const std::array<double, 4>& v) {
  std::array<double, 4> out{};
  for (int r = 0; r < 4; ++r) {
    double s = 0;
    for (int c = 0; c < 4; ++c) s += m.at(r, c) * v[static_cast<std::size_t>(c)];
    out[static_cast<std::size_t>(r)] = s;
  }
  return out;
}

}  // namespace

std::string cameraTrouble(const CameraFrame& frame, const Projection& p, const Bounds& bounds) {
  if (!usable(p.model) || !usable(p.proj)) {
    return "the camera's matrices would overflow what the GL's single precision can hold";
  }
  // The renderer inverts the data-to-world matrix (for normals and
  // picking) as inverseAffine() does, with the same threshold.
  const Matrix4& m = frame.modelMatrix;
  const double det = m.at(0, 0) * (m.at(1, 1) * m.at(2, 2) - m.at(1, 2) * m.at(2, 1)) -
                     m.at(0, 1) * (m.at(1, 0) * m.at(2, 2) - m.at(1, 2) * m.at(2, 0)) +
                     m.at(0, 2) * (m.at(1, 0) * m.at(2, 1) - m.at(1, 1) * m.at(2, 0));
  if (!std::isfinite(det) || std::fabs(det) < 1e-300) {
    return "the data-to-view matrix would be singular (the data flattened to a plane, a line "
           "or a point)";
  }
  const Vec3 lo = bounds.empty ? Vec3{-1, -1, -1} : bounds.lo;
  const Vec3 hi = bounds.empty ? Vec3{1, 1, 1} : bounds.hi;
  double worstNdcError = 0;
  for (int k = 0; k < 8; ++k) {
    const std::array<double, 4> corner{(k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1],
                                       (k & 4) ? hi[2] : lo[2], 1.0};
    const std::array<double, 4> eye = apply(p.model, corner);
    for (int c = 0; c < 3; ++c) {
      const double cartesian = eye[static_cast<std::size_t>(c)] / eye[3];
      if (!(eye[3] != 0) || !usable(cartesian)) {
        return "the data's box would go to infinity or beyond the GL's single precision";
      }
    }
    const std::array<double, 4> clip = apply(p.proj, eye);
    for (double x : clip) {
      if (!usable(x)) return "the data's box would go beyond the GL's single precision";
    }
    // The rounding of the eye's x and y (a float's error in each term of
    // their sums), magnified by the projection and divided by w.
    if (clip[3] > 0) {
      for (int row = 0; row < 2; ++row) {
        double terms = 0;
        for (int c = 0; c < 4; ++c) terms += std::fabs(p.model.at(row, c) * corner[static_cast<std::size_t>(c)]);
        const double error = kFloatRounding * terms * std::fabs(p.proj.at(row, row)) / clip[3];
        worstNdcError = std::fmax(worstNdcError, error);
      }
    }
  }
  if (!(worstNdcError <= kNdcPrecision)) {
    return "the view would be magnified beyond what the GL's single precision can place "
           "(shapes would jump by pixels)";
  }
  const double n = frame.nearPlane, f = frame.farPlane;
  const double depth = std::fabs(f - n) / std::fmax(std::fabs(f), std::fabs(n));
  if (!(f > n) || (!frame.orthographic && !(n > 0)) || !(depth >= kThinnestDepth)) {
    return "the near and far planes would be too close together for the GL's depth "
           "(single precision) to tell apart (FOV = 0 gives an orthographic view)";
  }
  return "";
}

}  // namespace model
}  // namespace rglvtk
