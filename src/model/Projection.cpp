#include "model/Projection.h"

#include <cmath>
#include <stdexcept>

namespace rglvtk {
namespace model {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

Vec3 normalized(const Vec3& v) {
  const double n = norm(v);
  if (!(n > 0) || !std::isfinite(n)) throw std::invalid_argument("degenerate camera vector");
  return scale(v, 1.0 / n);
}

}  // namespace


Matrix4 lookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  // Rows: the camera's right, up and backward axes; then the eye moved to 0.
  const Vec3 back = normalized(sub(eye, target));
  const Vec3 right = normalized(cross(up, back));
  const Vec3 trueUp = cross(back, right);
  const Vec3* axes[3] = {&right, &trueUp, &back};
  Matrix4 out = Matrix4::identity();
  for (int r = 0; r < 3; ++r) {
    const Vec3& a = *axes[r];
    for (int c = 0; c < 3; ++c) out.at(r, c) = a[static_cast<std::size_t>(c)];
    out.at(r, 3) = -dot(a, eye);
  }
  return out;
}

Matrix4 frustum(double halfWidth, double halfHeight, double nearPlane, double farPlane) {
  Matrix4 out;
  out.at(0, 0) = nearPlane / halfWidth;
  out.at(1, 1) = nearPlane / halfHeight;
  out.at(2, 2) = -(farPlane + nearPlane) / (farPlane - nearPlane);
  out.at(2, 3) = -2.0 * farPlane * nearPlane / (farPlane - nearPlane);
  out.at(3, 2) = -1.0;
  return out;
}

Matrix4 ortho(double halfWidth, double halfHeight, double nearPlane, double farPlane) {
  Matrix4 out;
  out.at(0, 0) = 1.0 / halfWidth;
  out.at(1, 1) = 1.0 / halfHeight;
  out.at(2, 2) = -2.0 / (farPlane - nearPlane);
  out.at(2, 3) = -(farPlane + nearPlane) / (farPlane - nearPlane);
  out.at(3, 3) = 1.0;
  return out;
}

Projection projectionOf(const CameraFrame& camera, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("the window has no pixels");
  Projection p;
  p.viewport = {0, 0, width, height};
  p.model = multiply(lookAt(camera.position, camera.focalPoint, camera.viewUp), camera.modelMatrix);
  // Half of the smaller side, on the near plane (perspective) or in world
  // units (orthographic); the larger side follows the window's aspect.
  const double smaller = camera.orthographic
                             ? camera.parallelScale
                             : camera.nearPlane * std::tan(camera.viewAngle / 2.0 * kDegree);
  const double w = static_cast<double>(width);
  const double h = static_cast<double>(height);
  const double halfWidth = width >= height ? smaller * w / h : smaller;
  const double halfHeight = width >= height ? smaller : smaller * h / w;
  p.proj = camera.orthographic
               ? ortho(halfWidth, halfHeight, camera.nearPlane, camera.farPlane)
               : frustum(halfWidth, halfHeight, camera.nearPlane, camera.farPlane);
  // An observer off the axis: the view window shifted (glFrustum's and
  // glOrtho's off-centre terms).
  if (camera.orthographic) {
    p.proj.at(0, 3) = -camera.windowCenterX;
    p.proj.at(1, 3) = -camera.windowCenterY;
  } else {
    p.proj.at(0, 2) = camera.windowCenterX;
    p.proj.at(1, 2) = camera.windowCenterY;
  }
  p.proj = multiply(camera.projectionChange, p.proj);
  return p;
}

}  // namespace model
}  // namespace rglvtk
