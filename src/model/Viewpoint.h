#pragma once
#include "model/geom.h"

namespace rglvtk {
namespace model {

// The viewpoint slot (thesis 4.3.4, SPEC 4): an orbit around the data's
// bounding sphere.
struct Viewpoint {
  double theta = 0.0;  // azimuth, degrees, any value
  double phi = 15.0;   // elevation, degrees, [-90, 90]
  double fov = 60.0;   // field of view, degrees, [0, 179]; 0 = orthographic
  // SPEC 4: a factor on the frustum's extent (> 0; 0.5 magnifies twice), as
  // RGL has read it since 0.65 and rgl 1.x reads it: rgl.viewpoint(),
  // par3d(), view3d() and the mouse all set this one number.
  double zoom = 1.0;
  bool interactive = true;
  // rgl 1.x's user matrix and scale: the data is scaled, then transformed
  // by the matrix, about the centre of what the view frames.
  Matrix4 userMatrix = Matrix4::identity();
  Vec3 scale{1.0, 1.0, 1.0};
  // rgl's observer (observer3d()), part of the projection like fov and
  // zoom: the camera's place in the rotated scene's coordinates, whose
  // origin is the framed centre. Automatic: (0, 0, the distance at which
  // the field of view encloses the bounding sphere), recomputed as the
  // bounds change; otherwise `observer`, kept as the bounds change.
  bool observerAuto = true;
  Vec3 observer{0.0, 0.0, 0.0};
  // rgl's par3d("userProjection"), also part of the projection, as given.
  // rgl applies it in its row-vector convention (its translationMatrix()
  // puts the shift in the last row): the projection is t(U) %*% frustum.
  Matrix4 userProjection = Matrix4::identity();
};

// Where the camera is and what it sees, ready for any renderer.
struct CameraFrame {
  Vec3 position{0, 0, 1};
  Vec3 focalPoint{0, 0, 0};
  Vec3 viewUp{0, 1, 0};
  double nearPlane = 0.1;
  double farPlane = 10.0;
  bool orthographic = false;
  // Perspective: the full view angle (degrees) across the window's smaller
  // side; orthographic: half the height of that side in world units.
  double viewAngle = 60.0;
  double parallelScale = 1.0;
  // True when the smaller side is the width, so the angle is horizontal.
  bool horizontalAngle = false;
  // Data coordinates to the world the camera above looks at: the
  // viewpoint's scale and user matrix about the framed centre.
  Matrix4 modelMatrix = Matrix4::identity();
  // The observer, in the rotated scene's coordinates (Viewpoint::observer;
  // automatic: (0, 0, distance)).
  Vec3 observer{0.0, 0.0, 1.0};
  // Where the centre of the view window lies, in normalised device
  // coordinates (VTK's window centre): (0, 0) but for an observer moved off
  // the axis, whose frustum rgl shifts by the observer's x and y.
  double windowCenterX = 0.0;
  double windowCenterY = 0.0;
  // What multiplies the frustum's matrix from the left: the transpose of
  // Viewpoint::userProjection.
  Matrix4 projectionChange = Matrix4::identity();
};

// The viewpoint's data-to-world matrix about `center` (CameraFrame::modelMatrix).
Matrix4 modelMatrixOf(const Viewpoint& viewpoint, const Vec3& center);

// The frustum that encloses the bounding sphere of `bounds` (an empty scene
// uses the unit sphere; zero extent a small positive radius): with
// a = fov/2, d = r / sin a, near = d - r, far = near + 2r. As in rgl, r is
// half the diagonal of the box scaled by the viewpoint's scale.
CameraFrame frameCamera(const Viewpoint& viewpoint, const Bounds& bounds, int width, int height);

// Where a camera is, as a renderer's own navigation left it.
struct CameraPose {
  Vec3 position{0, 0, 1};
  Vec3 focalPoint{0, 0, 0};
  Vec3 viewUp{0, 1, 0};
  double parallelScale = 1.0;  // orthographic: half the smaller side
};

// The viewpoint that frames `bounds` the way `pose` looks at it, keeping
// the orbit, fov and scale of `vp`: a changed distance (dolly) becomes zoom
// (clamped to [0, 1]), every turn or shift of the camera the user matrix.
// The inverse of frameCamera for any camera a navigation style can make,
// so that such a style writes into the model instead of around it.
Viewpoint viewpointForPose(const Viewpoint& vp, const Bounds& bounds, int width, int height,
                           const CameraPose& pose);

}  // namespace model
}  // namespace rglvtk
