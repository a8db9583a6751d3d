#pragma once
#include <array>
#include <string>
#include <vector>

#include "model/Color.h"
#include "model/Material.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// Tick marks of one axis (thesis 4.3.7, SPEC 7): user values `at` (with
// labels), else multiples of `unit` > 0, else `len` ticks evenly over the
// extent.
struct AxisTicks {
  std::vector<double> at;
  std::vector<std::string> labels;  // for `at`; empty: formatted values
  double unit = 0.0;
  int len = 5;
  // rgl 1.x's unit = "pretty": about `len` ticks at R's pretty() values
  // (prettyTicks()), when there are no `at` values.
  bool pretty = false;
};

struct Tick {
  double value;
  std::string label;
};

// At most this many ticks per axis; more (a unit tiny against the extent)
// fall back to `len` ticks, with a warning from ticksFor().
constexpr std::size_t kMaxTicks = 100;

// The ticks of one axis over [lo, hi]: values outside it, NA and duplicates
// are dropped. `capped` is set when the unit method asked for more than
// kMaxTicks.
std::vector<Tick> ticksFor(const AxisTicks& axis, double lo, double hi, bool* capped);

// R's pretty() as rgl's bbox uses it (min.n = 3, shrink.sml = 0.75,
// high.u.bias = 1.5, u5.bias = 2.75): the multiples of the pretty unit for
// about `n` intervals over [lo, hi], those inside [lo, hi].
std::vector<double> prettyTicks(double lo, double hi, int n);

// Labels for computed ticks: shortest decimal form that tells neighbours apart.
std::string formatTick(double value, double step);

// The bounding-box decoration (thesis 4.3.7): a box around all shapes of
// which only the inside of the far faces is drawn, in colors[0], with ticks
// and labels in colors[1] on one contour edge per axis.
struct BBoxDecoration {
  std::array<AxisTicks, 3> axes;
  double marklen = 15.0;
  bool marklenRelative = true;
  Color boxColor{0.4, 0.4, 0.6, 1.0};
  Color tickColor{1, 1, 1, 1};
  Material material;
  std::string fontFile;  // TrueType file for the labels; empty: built-in
  int fontSize = 14;
  // rgl 1.x's bbox3d(): the edges of rgl's oriented contour rule
  // (chooseRglEdges()), ticks along one axis, tick length per axis, the
  // faces in the material's face styles, pretty labels as "%.4g".
  bool rglStyle = false;
  // bbox3d(expand): the box the edges are chosen on, about its centre.
  double expand = 1.0;
  // bbox3d(draw_front): the faces towards the viewer are drawn too.
  bool drawFront = false;
};

// rgl 1.x's tick length of each axis: the box's extent along it divided by
// marklen when relative, else marklen.
Vec3 markLengths(const BBoxDecoration& deco, const Bounds& box);

// One of rgl's axis edges: corners from and to, the axis the ticks point
// along (0, 1, 2) with its sign, and the edge's side of the other two axes
// (+1 hi, -1 lo; 0 for the edge's own axis).
struct RglEdge {
  int from;
  int to;
  int tickAxis;
  int tickSign;
  std::array<int, 3> code;
};

// rgl 1.x's bbox edge rule (rgl's BBoxDeco): faces whose outward normal
// points away from the viewer (`depth` is the eye-space z axis as a
// covector in data coordinates: eye z = dot(depth, p) + const) are the back
// faces, drawn (with drawFront, all faces); an axis edge qualifies when a
// back face runs along it in the edge's orientation and none the other way,
// and of those the one nearest the viewer on the box expanded by `expand`
// is chosen: an index into rglAxisEdges(axis), or -1.
struct RglEdgeChoice {
  std::array<bool, 6> drawnFaces{};  // face 2a + s, as boxFace()
  std::array<int, 3> edge{{-1, -1, -1}};
};
// A face exactly edge-on (its normal across the view, as axis-aligned views
// make them) is a back face when its normal points left on the screen
// (`right`: the eye-space x axis as a covector), as in rgl.
RglEdgeChoice chooseRglEdges(const Bounds& box, const Vec3& depth, const Vec3& right,
                             double expand, bool drawFront);
const std::vector<RglEdge>& rglAxisEdges(int axis);

// Tick length in data units: the bounding sphere radius of `box` divided by
// marklen when relative, else marklen.
double tickLength(const BBoxDecoration& deco, const Bounds& box);

// The box with room for its ticks and labels, which the view frames.
Bounds decoratedBounds(const BBoxDecoration& deco, const Bounds& box);

// Corner k of the box: bit 0 of k selects x hi, bit 1 y hi, bit 2 z hi (the
// thesis's vertex k + 1 in figure 5.11).
Vec3 boxCorner(const Bounds& box, int k);

// The corners of face 2a + s (axis a, side s = 0 lo, 1 hi), counter-clockwise
// seen from outside the box.
std::array<int, 4> boxFace(int axis, int side);

// Thesis 5.5.2: which faces' insides the eye sees (face 2a + s: axis a,
// side s = 0 lo, 1 hi), the contour edges between seen and unseen faces, and
// for each axis the contour edge parallel to it nearest the eye (corner
// indices), or {-1, -1} when there is none (the eye inside the box).
struct EdgeChoice {
  std::array<bool, 6> visibleFaces{};
  std::vector<std::array<int, 2>> contour;
  std::array<std::array<int, 2>, 3> axisEdge{};
};
EdgeChoice chooseEdges(const Bounds& box, const Vec3& eye, bool orthographic,
                       const Vec3& towardsEye);

}  // namespace model
}  // namespace rglvtk
