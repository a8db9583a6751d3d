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
  double zoom = 0.0;   // [0, 1]; the frustum's extent is divided by 1 + 9 zoom
  bool interactive = true;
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
};

// The frustum that encloses the bounding sphere of `bounds` (an empty scene
// uses the unit sphere; zero extent a small positive radius): with
// a = fov/2, d = r / sin a, near = d - r, far = near + 2r.
CameraFrame frameCamera(const Viewpoint& viewpoint, const Bounds& bounds, int width, int height);

}  // namespace model
}  // namespace rglvtk
