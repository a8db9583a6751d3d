#include "model/Viewpoint.h"

#include <algorithm>
#include <cmath>

namespace rglvtk {
namespace model {
namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;
}

CameraFrame frameCamera(const Viewpoint& vp, const Bounds& bounds, int width, int height) {
  Vec3 center = {0, 0, 0};
  double r = 1.0;
  if (!bounds.empty) {
    center = bounds.center();
    r = bounds.radius();
    if (!(r > 0) || !std::isfinite(r)) {
      // One point, or identical points: any radius shows them at the centre;
      // scale it with the coordinates so the camera stays distinct from the
      // data in double precision far from the origin.
      const double m = std::max({std::fabs(center[0]), std::fabs(center[1]),
                                 std::fabs(center[2])});
      r = std::max(1.0, m * 1e-9);
    }
  }
  const double magnify = 1.0 + 9.0 * std::clamp(vp.zoom, 0.0, 1.0);
  const double fov = std::clamp(vp.fov, 0.0, 179.0);
  const double phi = std::clamp(vp.phi, -90.0, 90.0);
  const Vec3 dir = orbitDirection(vp.theta, phi);

  CameraFrame f;
  f.focalPoint = center;
  f.viewUp = orbitUp(vp.theta, phi);
  f.horizontalAngle = width < height;
  if (fov <= 0.0) {
    // Orthographic: the same sphere, seen from a distance that keeps the
    // near plane clear of it.
    const double d = 2.0 * r;
    f.orthographic = true;
    f.position = add(center, scale(dir, d));
    f.nearPlane = d - r;
    f.farPlane = f.nearPlane + 2.0 * r;
    f.parallelScale = r / magnify;
    return f;
  }
  const double half = fov / 2.0 * kDegree;
  const double d = r / std::sin(half);
  f.position = add(center, scale(dir, d));
  f.nearPlane = d - r;
  f.farPlane = f.nearPlane + 2.0 * r;
  // Half-width s = near * tan(a), divided by the magnification: the angle
  // that spans it from the eye.
  f.viewAngle = 2.0 * std::atan(std::tan(half) / magnify) / kDegree;
  // A near plane at 0 (fov near 180) would break the depth buffer.
  f.nearPlane = std::max(f.nearPlane, f.farPlane * 1e-6);
  return f;
}

}  // namespace model
}  // namespace rglvtk
