#include "model/MouseModes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rglvtk {
namespace model {
namespace {

constexpr double kPi = 3.14159265358979323846;
// rgl's zoom steps: a factor per wheel click, a log step per pixel dragged,
// and the range the zoom is kept in.
constexpr double kZoomStep = 1.05;
constexpr double kZoomPixelLogStep = 0.02;
constexpr double kZoomMin = 1e-4;
constexpr double kZoomMax = 1e4;

struct Named {
  MouseMode mode;
  const char* name;
};
constexpr Named kNames[] = {
    {MouseMode::Nothing, "none"},       {MouseMode::Trackball, "trackball"},
    {MouseMode::XAxis, "xAxis"},     {MouseMode::YAxis, "yAxis"},
    {MouseMode::ZAxis, "zAxis"},     {MouseMode::Polar, "polar"},
    {MouseMode::Selecting, "selecting"}, {MouseMode::Zoom, "zoom"},
    {MouseMode::Fov, "fov"},         {MouseMode::User, "user"},
    {MouseMode::Pull, "pull"},       {MouseMode::Push, "push"}};

// A rotation by `deg` degrees, counter-clockwise looking down `axis`
// towards the origin (OpenGL's glRotate).
Matrix4 rotation(double deg, Vec3 axis) {
  Matrix4 out = Matrix4::identity();
  const double len = norm(axis);
  if (!(len > 0) || deg == 0.0) return out;
  axis = scale(axis, 1.0 / len);
  const double a = deg * kPi / 180.0;
  const double c = std::cos(a), s = std::sin(a), t = 1.0 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  out.at(0, 0) = t * x * x + c;
  out.at(0, 1) = t * x * y - s * z;
  out.at(0, 2) = t * x * z + s * y;
  out.at(1, 0) = t * x * y + s * z;
  out.at(1, 1) = t * y * y + c;
  out.at(1, 2) = t * y * z - s * x;
  out.at(2, 0) = t * x * z - s * y;
  out.at(2, 1) = t * y * z + s * x;
  out.at(2, 2) = t * z * z + c;
  return out;
}

Matrix4 orbit(double theta, double phi) {
  return multiply(rotation(phi, {1, 0, 0}), rotation(-theta, {0, 1, 0}));
}

Matrix4 transposed3(const Matrix4& a) {
  Matrix4 out = Matrix4::identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.at(r, c) = a.at(c, r);
  }
  return out;
}

// rgl's polar position of a pixel: the angles whose sines are its offsets
// from the centre over half the smaller side, clamped to +-90 degrees.
void polarOf(int width, int height, int x, int y, double& theta, double& phi) {
  const double r = std::min(width, height) * 0.5;
  const double dx = std::clamp(x - width * 0.5, -r, r);
  const double dy = std::clamp(y - height * 0.5, -r, r);
  theta = std::asin(dx / r) * 180.0 / kPi;
  phi = std::asin(dy / r) * 180.0 / kPi;
}

double angleBetween(const Vec3& a, const Vec3& b) {
  const double c = std::clamp(dot(a, b) / (norm(a) * norm(b)), -1.0, 1.0);
  return std::acos(c) * 180.0 / kPi;
}

}  // namespace

MouseMode parseMouseMode(const std::string& name) {
  for (const Named& n : kNames) {
    if (name == n.name) return n.mode;
  }
  throw std::invalid_argument("unknown mouse mode '" + name + "'");
}

std::string mouseModeName(MouseMode mode, int button) {
  if (mode == MouseMode::Navigate) {
    static const char* closest[kMouseButtons] = {"none", "polar", "zoom", "fov", "pull"};
    return closest[std::clamp(button, 0, kMouseButtons - 1)];
  }
  for (const Named& n : kNames) {
    if (n.mode == mode) return n.name;
  }
  return "none";
}

Vec3 trackballVector(int width, int height, int x, int y) {
  // rgl's virtual trackball: the pointer's direction from the centre, tilted
  // out of the screen by an angle that falls from 90 degrees at the centre
  // to 0 at sqrt(2) radii (radius: half the larger side).
  const double radius = std::max(width, height) * 0.5;
  double vx = (x - width * 0.5) / radius;
  double vy = (y - height * 0.5) / radius;
  const double len = std::sqrt(vx * vx + vy * vy);
  if (len > 1e-6) {
    vx /= len;
    vy /= len;
  }
  const double maxlen = std::sqrt(2.0);
  const double angle = (maxlen - len) / maxlen * kPi / 2.0;
  const double z = std::sin(angle);
  const double planar = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {vx * planar, vy * planar, z};
}

Matrix4 fullRotation(const Viewpoint& vp) { return multiply(orbit(vp.theta, vp.phi), vp.userMatrix); }

void setFullRotation(Viewpoint& vp, const Matrix4& r) {
  // The orbit is a rotation: its inverse is its transpose.
  vp.userMatrix = multiply(transposed3(orbit(vp.theta, vp.phi)), r);
}

Viewpoint dragTo(CameraDrag& drag, const Viewpoint& current, int x, int y) {
  Viewpoint vp = current;
  const int w = std::max(drag.width, 1);
  const int h = std::max(drag.height, 1);
  switch (drag.mode) {
    case MouseMode::Trackball: {
      const Vec3 from = trackballVector(w, h, drag.startX, drag.startY);
      const Vec3 to = trackballVector(w, h, x, y);
      const Vec3 axis = cross(from, to);
      vp = drag.start;
      if (norm(axis) > 0) {
        setFullRotation(vp, multiply(rotation(angleBetween(from, to), axis), fullRotation(vp)));
      }
      break;
    }
    case MouseMode::XAxis:
    case MouseMode::YAxis:
    case MouseMode::ZAxis: {
      // rgl turns about the data's axis as it is seen now, by the change in
      // the x component of the trackball vector along the middle row, taken
      // as radians and used as degrees (rgl's own scale).
      const double from = trackballVector(w, h, drag.startX, h / 2)[0];
      const double to = trackballVector(w, h, x, h / 2)[0];
      const double deg = (to - from) * 180.0 / kPi;
      const Vec3 axis = drag.mode == MouseMode::XAxis   ? Vec3{1, 0, 0}
                        : drag.mode == MouseMode::YAxis ? Vec3{0, 1, 0}
                                                        : Vec3{0, 0, 1};
      vp = drag.start;
      const Matrix4 t = fullRotation(vp);
      setFullRotation(vp, multiply(rotation(deg, transformDirection(t, axis)), t));
      break;
    }
    case MouseMode::Polar: {
      // rgl 1.0.1 (as measured under xdotool): the rotation is the one
      // without the polar part, times the polar rotation orbit(theta, phi)
      // on the right -- in the data's frame -- with the polar position moved
      // by the pointer's polar angles (azimuth against the drag, elevation
      // with it).
      double t0 = 0, p0 = 0, t1 = 0, p1 = 0;
      polarOf(w, h, drag.startX, drag.startY, t0, p0);
      polarOf(w, h, x, y, t1, p1);
      drag.polarThetaNow = drag.polarTheta - (t1 - t0);
      drag.polarPhiNow = std::clamp(drag.polarPhi + (p1 - p0), -90.0, 90.0);
      vp = drag.start;
      const Matrix4 base =
          multiply(fullRotation(vp), transposed3(orbit(drag.polarTheta, drag.polarPhi)));
      setFullRotation(vp, multiply(base, orbit(drag.polarThetaNow, drag.polarPhiNow)));
      break;
    }
    case MouseMode::Zoom: {
      const int dy = y - drag.lastY;
      vp.zoom = zoomDragged(vp.zoom, dy);
      break;
    }
    case MouseMode::Fov: {
      const int dy = y - drag.lastY;
      vp.fov = std::clamp(vp.fov - 180.0 * dy / h, 0.0, 179.0);
      break;
    }
    default:
      break;
  }
  drag.lastX = x;
  drag.lastY = y;
  return vp;
}

double zoomDragged(double zoom, int dy) {
  return std::clamp(zoom * std::exp(dy * kZoomPixelLogStep), kZoomMin, kZoomMax);
}

double zoomWheeled(double zoom, bool in) {
  return std::clamp(in ? zoom / kZoomStep : zoom * kZoomStep, kZoomMin, kZoomMax);
}

Viewpoint wheelZoom(const Viewpoint& vp, MouseMode mode, bool away) {
  Viewpoint out = vp;
  const bool grow = (mode == MouseMode::Pull) == away;
  const double f = grow ? kZoomStep : 1.0 / kZoomStep;
  out.zoom = std::clamp(out.zoom * f, kZoomMin, kZoomMax);
  return out;
}

}  // namespace model
}  // namespace rglvtk
