#pragma once
#include <array>

#include "model/BBox.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// rgl 1.x's margin text (mtext3d(), text3d(margin = )): a label placed
// against an edge of the data's box in margin coordinates: `at` along the
// edge (NaN: the middle, -Inf and Inf: its ends), `line` tick lengths out
// the way the bbox decoration's ticks point and `level` tick lengths out in
// the third direction.
struct MarginEdge {
  int coord = 0;                   // the axis the edge runs along (0, 1, 2)
  std::array<int, 3> signs{};      // -1 low, +1 high end of the other two axes; 0 at coord
  // On the edge the decoration puts its ticks on for this view, `signs`
  // saying the same side as the ticks (+1) or the opposite one (-1).
  bool floating = false;
};

struct MarginCoord {
  double at;
  double line;
  double level;
};

// What margin text is placed by for one view: the data's box, the rgl
// bbox edge chosen per axis (an index into rglAxisEdges(), or -1) and the
// decoration's tick lengths. The bbox decoration (vtk/BBoxActor) and the
// margin text (vtk/TextLabels) both take it from marginFrame(), so the text
// follows the ticks as the view turns.
struct MarginFrame {
  Bounds box;
  std::array<int, 3> edge{{-1, -1, -1}};
  Vec3 marks{0, 0, 0};
};
MarginFrame marginFrame(const BBoxDecoration& deco, const Bounds& box,
                        const RglEdgeChoice& choice);

// The point of `c` against `edge` in `frame`. False (and `out` unchanged)
// when the box is empty, or the edge floats and the view gives its axis no
// tick edge.
bool marginPoint(const MarginEdge& edge, const MarginCoord& c, const MarginFrame& frame,
                 Vec3* out);

// The axis the ticks of a fixed edge point along, by rgl's tables: x's
// along z, z's along x, y's along x except on the edge at low x and low z.
int fixedTickAxis(const MarginEdge& edge);

}  // namespace model
}  // namespace rglvtk
