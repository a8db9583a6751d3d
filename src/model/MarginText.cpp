#include "model/MarginText.h"

#include <cmath>

namespace rglvtk {
namespace model {

MarginFrame marginFrame(const BBoxDecoration& deco, const Bounds& box,
                        const RglEdgeChoice& choice) {
  MarginFrame f;
  f.box = box;
  f.edge = choice.edge;
  f.marks = markLengths(deco, box);
  return f;
}

int fixedTickAxis(const MarginEdge& edge) {
  switch (edge.coord) {
    case 0: return 2;
    case 1: return edge.signs[0] < 0 && edge.signs[2] < 0 ? 2 : 0;
    default: return 0;
  }
}

bool marginPoint(const MarginEdge& edge, const MarginCoord& c, const MarginFrame& frame,
                 Vec3* out) {
  if (frame.box.empty || edge.coord < 0 || edge.coord > 2) return false;
  const int a = edge.coord;
  std::array<int, 3> side = edge.signs;
  int lineAxis = fixedTickAxis(edge);
  if (edge.floating) {
    const int j = frame.edge[static_cast<std::size_t>(a)];
    if (j < 0) return false;
    const RglEdge& e = rglAxisEdges(a)[static_cast<std::size_t>(j)];
    for (int k = 0; k < 3; ++k) side[k] = edge.signs[k] * e.code[k];
    lineAxis = e.tickAxis;
  }
  const int levelAxis = 3 - a - lineAxis;
  const Bounds& b = frame.box;
  Vec3 p{0, 0, 0};
  if (std::isnan(c.at)) {
    p[a] = (b.lo[a] + b.hi[a]) / 2;
  } else if (std::isinf(c.at)) {
    p[a] = c.at < 0 ? b.lo[a] : b.hi[a];
  } else {
    p[a] = c.at;
  }
  auto place = [&](int axis, double lines) {
    const double end = side[axis] > 0 ? b.hi[axis] : b.lo[axis];
    p[axis] = end + lines * frame.marks[axis] * side[axis];
  };
  place(lineAxis, c.line);
  place(levelAxis, c.level);
  *out = p;
  return true;
}

}  // namespace model
}  // namespace rglvtk
