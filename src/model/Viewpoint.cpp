#include "model/Viewpoint.h"

#include "model/Projection.h"

#include <algorithm>
#include <cmath>

namespace rglvtk {
namespace model {
namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;
// Below this field of view (degrees) the perspective frame is drawn as its
// limit, the orthographic one: the eye would be so far (r / sin(fov / 2))
// that the near and far planes could not be told apart in single
// precision, while the picture differs from the orthographic one by at most
// sin(fov / 2) of the half-window (0.17 pixels of a 4000-pixel window).
constexpr double kOrthographicBelow = 0.01;
}

namespace {

// rgl's observer moved by observer3d(): the camera at `vp.observer` in the
// rotated scene (origin at the framed centre, z towards the automatic
// observer at distance `d`), looking down -z. As rgl, the near and far
// planes move with it (near kept at least far / 100), the view keeps its
// angle, and the view window is shifted by the observer's x and y:
// `halfExtent` is the automatic frustum's half of the smaller side on its
// near plane (orthographic: of the box).
void placeObserver(const Viewpoint& vp, const Vec3& center, const Vec3& dir, double d,
                   double halfExtent, int width, int height, CameraFrame& f) {
  if (vp.observerAuto) {
    f.observer = {0.0, 0.0, d};
    return;
  }
  const Vec3& e = vp.observer;
  const Vec3 right = cross(f.viewUp, dir);
  const double shift = d - e[2];
  const double oldNear = f.nearPlane;
  double nearPlane = f.nearPlane - shift;
  double farPlane = f.farPlane - shift;
  if (farPlane < 0) farPlane = 1.0;
  if (nearPlane < farPlane / 100.0) nearPlane = farPlane / 100.0;
  const double ratio = oldNear > 0 ? nearPlane / oldNear : 1.0;
  const Vec3 lateral = add(scale(right, e[0]), scale(f.viewUp, e[1]));
  f.position = add(center, add(lateral, scale(dir, e[2])));
  // Only the direction matters: the focal point at the automatic distance.
  f.focalPoint = sub(f.position, scale(dir, d));
  f.nearPlane = nearPlane;
  f.farPlane = farPlane;
  f.observer = e;
  const double w = width > 0 ? static_cast<double>(width) : 1.0;
  const double h = height > 0 ? static_cast<double>(height) : 1.0;
  const double halfWidth = w >= h ? halfExtent * w / h : halfExtent;
  const double halfHeight = w >= h ? halfExtent : halfExtent * h / w;
  if (halfWidth > 0 && ratio > 0) {
    f.windowCenterX = e[0] / (halfWidth * ratio);
    f.windowCenterY = e[1] / (halfHeight * ratio);
  }
  if (f.orthographic) f.parallelScale *= ratio;
}

}  // namespace

Matrix4 modelMatrixOf(const Viewpoint& vp, const Vec3& center) {
  // T(c) U S T(-c): scale and transform about the centre, so that the
  // identity leaves the thesis's orbit exactly as it was.
  const Matrix4 toOrigin = translation(scale(center, -1.0));
  return multiply(translation(center),
                  multiply(vp.userMatrix, multiply(scaling(vp.scale), toOrigin)));
}

CameraFrame frameCamera(const Viewpoint& vp, const Bounds& bounds, int width, int height) {
  Vec3 center = {0, 0, 0};
  double r = 1.0;
  if (!bounds.empty) {
    center = bounds.center();
    // rgl frames the scaled box: half its diagonal after the scale.
    const Vec3 half = scale(sub(bounds.hi, bounds.lo), 0.5);
    r = norm(Vec3{half[0] * vp.scale[0], half[1] * vp.scale[1], half[2] * vp.scale[2]});
    if (!(r > 0) || !std::isfinite(r)) {
      // One point, or identical points: any radius shows them at the centre;
      // scale it with the coordinates so the camera stays distinct from the
      // data in double precision far from the origin.
      const double m = std::max({std::fabs(center[0]), std::fabs(center[1]),
                                 std::fabs(center[2])});
      r = std::max(1.0, m * 1e-9);
    }
  }
  const double magnify = vp.zoom > 0 && std::isfinite(vp.zoom) ? 1.0 / vp.zoom : 1.0;
  const double fov = std::clamp(vp.fov, 0.0, 179.0);
  const double phi = std::clamp(vp.phi, -90.0, 90.0);
  const Vec3 dir = orbitDirection(vp.theta, phi);

  CameraFrame f;
  f.focalPoint = center;
  f.modelMatrix = modelMatrixOf(vp, center);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) f.projectionChange.at(r, c) = vp.userProjection.at(c, r);
  }
  f.viewUp = orbitUp(vp.theta, phi);
  f.horizontalAngle = width < height;
  if (fov < kOrthographicBelow) {
    // Orthographic: the same sphere, seen from a distance that keeps the
    // near plane clear of it. The perspective frame's half-width at the
    // centre, r / cos(fov / 2), tends to r as fov goes to 0.
    const double d = 2.0 * r;
    f.orthographic = true;
    f.position = add(center, scale(dir, d));
    f.nearPlane = d - r;
    f.farPlane = f.nearPlane + 2.0 * r;
    f.parallelScale = r / magnify;
    placeObserver(vp, center, dir, d, r, width, height, f);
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
  placeObserver(vp, center, dir, d, std::tan(half) * f.nearPlane, width, height, f);
  return f;
}

Viewpoint viewpointForPose(const Viewpoint& vp, const Bounds& bounds, int width, int height,
                           const CameraPose& pose) {
  const CameraFrame f = frameCamera(vp, bounds, width, height);
  Viewpoint out = vp;
  // The dolly: how much nearer (or, orthographic, how much smaller the
  // view) the camera came, as a magnification, which divides the zoom.
  const double modelDistance = norm(sub(f.position, f.focalPoint));
  const double poseDistance = norm(sub(pose.position, pose.focalPoint));
  if (!(poseDistance > 0) || !std::isfinite(poseDistance)) return out;
  double ratio = 1.0;
  if (f.orthographic) {
    const double modelScale = f.parallelScale;
    if (pose.parallelScale > 0 && std::isfinite(pose.parallelScale)) {
      // VTK's parallel scale is half the height; the model's half the
      // smaller side: the ratio of the two is what changed.
      const double aspect = width < height && width > 0 ? static_cast<double>(height) / width : 1.0;
      ratio = modelScale * aspect / pose.parallelScale;
    }
  } else {
    ratio = modelDistance / poseDistance;
  }
  const double zoom = vp.zoom / ratio;
  if (zoom > 0 && std::isfinite(zoom)) out.zoom = zoom;

  // The camera at the model's distance, looking as the pose looks.
  const Vec3 back = scale(sub(pose.position, pose.focalPoint), modelDistance / poseDistance);
  const Vec3 eye = add(pose.focalPoint, back);
  // modelview = V M = V' M_old, so M = V^-1 V' M_old; then the user matrix
  // from M = T(c) U S T(-c).
  const Matrix4 v = lookAt(f.position, f.focalPoint, f.viewUp);
  const Matrix4 vPose = lookAt(eye, pose.focalPoint, pose.viewUp);
  const Matrix4 m = multiply(inverseAffine(v), multiply(vPose, f.modelMatrix));
  Vec3 unscale{};
  for (std::size_t k = 0; k < 3; ++k) unscale[k] = vp.scale[k] != 0 ? 1.0 / vp.scale[k] : 1.0;
  out.userMatrix = multiply(translation(scale(f.focalPoint, -1.0)),
                            multiply(m, multiply(translation(f.focalPoint), scaling(unscale))));
  return out;
}

}  // namespace model
}  // namespace rglvtk
