#pragma once
#include <array>
#include <string>

#include "model/Viewpoint.h"

namespace rglvtk {
namespace model {

// What a mouse button or the wheel does, with rgl 1.x's names, plus
// Navigate: the device's own navigation (the thesis's drags of an
// rgl.open() device, or the VTK style it was opened with).
enum class MouseMode {
  Navigate,
  Nothing,  // rgl's "none" (X11 defines None as a macro)
  Trackball,
  XAxis,
  YAxis,
  ZAxis,
  Polar,
  Selecting,
  Zoom,
  Fov,
  User,
  Pull,
  Push
};

// rgl's button numbers: 0 no button (motion), 1 left, 2 right, 3 middle, 4 wheel.
constexpr int kMouseButtons = 5;
using MouseModes = std::array<MouseMode, kMouseButtons>;

// Throws std::invalid_argument for a name that is not one of rgl's modes.
MouseMode parseMouseMode(const std::string& name);
// rgl's name; Navigate reads as the rgl mode that is closest to what the
// thesis's navigation does with that button (left "polar", right "zoom",
// middle "fov", wheel "pull", no button "none").
std::string mouseModeName(MouseMode mode, int button);

// One drag with a camera mode, in pixels of the subscene's viewport from
// its bottom-left corner, as rgl's modes compute them: trackball, the axis
// modes and polar relative to where the drag began (the viewpoint then),
// zoom and fov step by step from the last position.
struct CameraDrag {
  MouseMode mode = MouseMode::Nothing;
  int width = 1;
  int height = 1;
  int startX = 0;
  int startY = 0;
  int lastX = 0;
  int lastY = 0;
  Viewpoint start;
  // "polar": rgl keeps a polar position per subscene (from (0, 0)), which
  // each drag moves on from; the handler passes it in and keeps the result.
  double polarTheta = 0.0;
  double polarPhi = 0.0;
  double polarThetaNow = 0.0;
  double polarPhiNow = 0.0;
};

// The viewpoint `current` after the pointer of `drag` moved to (x, y);
// updates drag.last*. Modes that do not move the camera return `current`.
Viewpoint dragTo(CameraDrag& drag, const Viewpoint& current, int x, int y);

// The viewpoint after one wheel click with the "pull" or "push" mode:
// `away` is rgl's direction 1 (pushed away, X button 4), else 2.
Viewpoint wheelZoom(const Viewpoint& vp, MouseMode mode, bool away);

// The zoom factor after a zoom drag of `dy` pixels downwards (negative:
// upwards; rgl's step, the factor times e^(0.02 dy)), and after a wheel click
// that magnifies (`in`) or not by 5 percent, each kept in [1e-4, 1e4]. The
// thesis's navigation and rgl's mouse modes share them (SPEC 4).
double zoomDragged(double zoom, int dy);
double zoomWheeled(double zoom, bool in);

// rgl's trackball point on the unit sphere for a pixel of a w x h viewport
// (exposed for tests of the camera arithmetic).
Vec3 trackballVector(int width, int height, int x, int y);

// The rotation rgl calls the user matrix: orbit(theta, phi) * userMatrix.
Matrix4 fullRotation(const Viewpoint& vp);
// Sets vp's user matrix so that fullRotation(vp) == r, keeping theta and phi.
void setFullRotation(Viewpoint& vp, const Matrix4& r);

}  // namespace model
}  // namespace rglvtk
