#pragma once
#include <array>

#include "model/Viewpoint.h"

namespace rglvtk {
namespace model {

// What OpenGL's fixed-function pipeline (and classic RGL's rgl.projection())
// calls the modelview and projection matrices, and the viewport in pixels:
// eye = model * (x, y, z, 1); clip = proj * eye; window coordinates are
// ((ndc + 1) / 2) over the viewport, and depth (ndc.z + 1) / 2 in [0, 1].
struct Projection {
  Matrix4 model;
  Matrix4 proj;
  std::array<int, 4> viewport{0, 0, 1, 1};  // x, y, width, height
};

// The camera looking from `eye` at `target` with `up` (gluLookAt).
Matrix4 lookAt(const Vec3& eye, const Vec3& target, const Vec3& up);
// The symmetric frustum with half-extents `halfWidth` x `halfHeight` on the
// near plane (glFrustum), or the box of that size (glOrtho).
Matrix4 frustum(double halfWidth, double halfHeight, double nearPlane, double farPlane);
Matrix4 ortho(double halfWidth, double halfHeight, double nearPlane, double farPlane);

// The matrices of `camera` for a window of width x height pixels: the view
// angle or parallel scale spans the window's smaller side (CameraFrame).
Projection projectionOf(const CameraFrame& camera, int width, int height);

}  // namespace model
}  // namespace rglvtk
