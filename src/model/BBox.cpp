#include "model/BBox.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rglvtk {
namespace model {
namespace {

std::vector<double> evenly(double lo, double hi, int len) {
  std::vector<double> v;
  if (len <= 0) return v;
  if (len == 1) return {lo + (hi - lo) / 2};
  for (int i = 0; i < len; ++i) v.push_back(lo + (hi - lo) * i / (len - 1));
  return v;
}

// rgl's tick labels: C's "%.4g".
std::string format4g(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.4g", value == 0 ? 0.0 : value);
  return buffer;
}

}  // namespace

std::vector<double> prettyTicks(double lo, double hi, int n) {
  std::vector<double> out;
  if (n <= 0 || !std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return out;
  // R's R_pretty() with rgl's arguments, from its documented steps: a cell
  // of (hi - lo) / n, rounded to 1, 2, 5 or 10 times a power of ten with a
  // bias towards the larger unit, then widened to at least min_n cells.
  const int minN = 3;
  const double shrink = 0.75, h = 1.5, h5 = 2.75, eps = 1e-10;
  const double dx = hi - lo;
  double cell;
  bool small;
  if (dx == 0 && hi == 0) {
    cell = 1;
    small = true;
  } else {
    cell = std::max(std::fabs(lo), std::fabs(hi));
    double u = 1 + ((h5 >= 1.5 * h + 0.5) ? 1 / (1 + h) : 1.5 / (1 + h5));
    u *= std::max(1, n) * std::numeric_limits<double>::epsilon();
    small = dx < cell * u * 3;
  }
  if (small) {
    if (cell > 10) cell = 9 + cell / 10;
    cell *= shrink;
    cell /= minN;
  } else {
    cell = dx;
    if (n > 1) cell /= n;
  }
  if (!(cell > 20 * std::numeric_limits<double>::min())) return out;
  const double base = std::pow(10.0, std::floor(std::log10(cell)));
  double unit = base;
  if (2 * base - cell < h * (cell - unit)) {
    unit = 2 * base;
    if (5 * base - cell < h5 * (cell - unit)) {
      unit = 5 * base;
      if (10 * base - cell < h * (cell - unit)) unit = 10 * base;
    }
  }
  double ns = std::floor(lo / unit + eps);
  double nu = std::ceil(hi / unit - eps);
  while (ns * unit > lo + eps * unit) ns -= 1;
  while (nu * unit < hi - eps * unit) nu += 1;
  const double k = std::floor(0.5 + nu - ns);
  if (k < minN) {
    const double more = minN - k;
    const double half = std::floor(more / 2), odd = std::fmod(more, 2);
    if (ns >= 0) {
      nu += half;
      ns -= half + odd;
    } else {
      ns -= half;
      nu += half + odd;
    }
  }
  if (nu - ns > 10000) return out;  // a unit tiny against the extent
  for (double i = ns; i <= nu; i += 1) {
    const double v = i * unit;
    if (v >= lo && v <= hi) out.push_back(v);
  }
  return out;
}

std::string formatTick(double value, double step) {
  if (value == 0 || std::fabs(value) < std::fabs(step) * 1e-9) return "0";
  // RGL's 4 significant digits ("%.4g"), or more where ticks `step` apart
  // would otherwise get the same label (data far from 0).
  int digits = 4;
  if (step > 0 && std::isfinite(step)) {
    const double need = std::log10(std::fabs(value) / step) + 2;
    digits = std::clamp(static_cast<int>(std::ceil(need)), 4, 15);
  }
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
  return buffer;
}

std::vector<Tick> ticksFor(const AxisTicks& axis, double lo, double hi, bool* capped) {
  if (capped != nullptr) *capped = false;
  std::vector<double> values;
  std::vector<std::string> labels;
  const double span = hi - lo;
  if (!axis.at.empty()) {
    for (std::size_t i = 0; i < axis.at.size(); ++i) {
      const double v = axis.at[i];
      if (!std::isfinite(v) || v < lo || v > hi) continue;
      if (std::find(values.begin(), values.end(), v) != values.end()) continue;
      values.push_back(v);
      labels.push_back(i < axis.labels.size() ? axis.labels[i] : formatTick(v, span / 10));
    }
  } else if (axis.pretty) {
    for (double v : prettyTicks(lo, hi, std::min(axis.len, static_cast<int>(kMaxTicks)))) {
      values.push_back(v);
      labels.push_back(format4g(v));
    }
  } else {
    bool useLen = true;
    if (axis.unit > 0 && std::isfinite(axis.unit)) {
      const double first = std::ceil(lo / axis.unit);
      const double last = std::floor(hi / axis.unit);
      const double count = last - first + 1;
      if (std::isfinite(count) && count <= static_cast<double>(kMaxTicks)) {
        useLen = false;
        for (double k = first; k <= last; k += 1) values.push_back(k * axis.unit);
        for (double v : values) labels.push_back(formatTick(v, axis.unit));
      } else if (capped != nullptr) {
        *capped = true;
      }
    }
    if (useLen) {
      const int len = std::min(axis.len, static_cast<int>(kMaxTicks));
      for (double v : evenly(lo, hi, len)) {
        if (std::find(values.begin(), values.end(), v) != values.end()) continue;  // zero extent
        values.push_back(v);
        labels.push_back(formatTick(v, len > 1 ? span / (len - 1) : std::fabs(v)));
      }
    }
  }
  std::vector<Tick> out;
  for (std::size_t i = 0; i < values.size(); ++i) out.push_back({values[i], labels[i]});
  return out;
}

double tickLength(const BBoxDecoration& deco, const Bounds& box) {
  if (!deco.marklenRelative) return deco.marklen;
  double r = box.radius();
  if (!(r > 0)) r = 1.0;
  return deco.marklen > 0 ? r / deco.marklen : 0.0;
}

Bounds decoratedBounds(const BBoxDecoration& deco, const Bounds& box) {
  if (box.empty) return box;
  if (deco.rglStyle) {
    // rgl 1.x frames its decoration as the box grown by two tick lengths
    // along each axis, on each side.
    const Vec3 marks = markLengths(deco, box);
    Bounds out = box;
    for (int k = 0; k < 3; ++k) {
      out.lo[k] -= 2 * std::fabs(marks[k]);
      out.hi[k] += 2 * std::fabs(marks[k]);
    }
    return out;
  }
  // Ticks reach out by one tick length, their labels by about three.
  const double room = 3.0 * std::fabs(tickLength(deco, box));
  Bounds out = box;
  for (int k = 0; k < 3; ++k) {
    out.lo[k] -= room;
    out.hi[k] += room;
  }
  return out;
}

std::array<int, 4> boxFace(int axis, int side) {
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  const int cycle[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::array<int, 4> face;
  for (int k = 0; k < 4; ++k) face[k] = (side << axis) | (cycle[k][0] << b) | (cycle[k][1] << c);
  // (b, c, axis) is right-handed: this cycle is counter-clockwise seen from
  // +axis, i.e. from outside the hi face; reversed for the lo face.
  if (side == 0) std::reverse(face.begin(), face.end());
  return face;
}

Vec3 boxCorner(const Bounds& box, int k) {
  return {(k & 1) ? box.hi[0] : box.lo[0], (k & 2) ? box.hi[1] : box.lo[1],
          (k & 4) ? box.hi[2] : box.lo[2]};
}

EdgeChoice chooseEdges(const Bounds& box, const Vec3& eye, bool orthographic,
                       const Vec3& towardsEye) {
  EdgeChoice choice;
  // 1. The faces whose inside the eye sees: those it is on the inner side of.
  for (int a = 0; a < 3; ++a) {
    if (orthographic) {
      // An exact tie (a face edge-on) draws the lo face, as RGL does.
      choice.visibleFaces[2 * a] = towardsEye[a] >= 0;     // lo face, seen from +a
      choice.visibleFaces[2 * a + 1] = towardsEye[a] < 0;  // hi face, seen from -a
    } else {
      choice.visibleFaces[2 * a] = eye[a] > box.lo[a];
      choice.visibleFaces[2 * a + 1] = eye[a] < box.hi[a];
    }
  }
  // 2. Directed edges of the seen faces into an 8 x 8 adjacency matrix. All
  // faces run counter-clockwise seen from outside, so an edge shared by two
  // seen faces appears once in each direction.
  std::array<std::array<int, 8>, 8> adjacent{};
  for (int a = 0; a < 3; ++a) {
    for (int s = 0; s < 2; ++s) {
      if (!choice.visibleFaces[2 * a + s]) continue;
      const std::array<int, 4> face = boxFace(a, s);
      for (int k = 0; k < 4; ++k) adjacent[face[k]][face[(k + 1) % 4]] = 1;
    }
  }
  // 3. Contour edges: those without a counterpart in the other direction.
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      if (adjacent[i][j] && !adjacent[j][i]) choice.contour.push_back({i, j});
    }
  }
  // 4. Per axis, the contour edge along it nearest the eye.
  for (int a = 0; a < 3; ++a) {
    choice.axisEdge[a] = {-1, -1};
    double best = std::numeric_limits<double>::infinity();
    for (const auto& e : choice.contour) {
      if ((e[0] ^ e[1]) != (1 << a)) continue;
      const Vec3 mid = scale(add(boxCorner(box, e[0]), boxCorner(box, e[1])), 0.5);
      const double score =
          orthographic ? -dot(mid, towardsEye) : dot(sub(mid, eye), sub(mid, eye));
      if (score < best) {
        best = score;
        choice.axisEdge[a] = e;
      }
    }
  }
  return choice;
}

Vec3 markLengths(const BBoxDecoration& deco, const Bounds& box) {
  Vec3 out{deco.marklen, deco.marklen, deco.marklen};
  if (!deco.marklenRelative) return out;
  for (int a = 0; a < 3; ++a) out[a] = deco.marklen > 0 ? (box.hi[a] - box.lo[a]) / deco.marklen : 0;
  return out;
}

const std::vector<RglEdge>& rglAxisEdges(int axis) {
  // rgl's tables (BBoxDeco.cpp), corners numbered as boxCorner() numbers them.
  static const std::vector<RglEdge> edges[3] = {
      {{5, 4, 2, +1, {0, -1, +1}},
       {0, 1, 2, -1, {0, -1, -1}},
       {6, 7, 2, +1, {0, +1, +1}},
       {3, 2, 2, -1, {0, +1, -1}}},
      {{5, 7, 0, +1, {+1, 0, +1}},
       {7, 5, 2, +1, {+1, 0, +1}},
       {6, 4, 0, -1, {-1, 0, +1}},
       {4, 6, 2, +1, {-1, 0, +1}},
       {2, 0, 2, -1, {-1, 0, -1}},
       {0, 2, 0, -1, {-1, 0, -1}},
       {3, 1, 0, +1, {+1, 0, -1}},
       {1, 3, 2, -1, {+1, 0, -1}}},
      {{1, 5, 0, +1, {+1, -1, 0}},
       {4, 0, 0, -1, {-1, -1, 0}},
       {7, 3, 0, +1, {+1, +1, 0}},
       {2, 6, 0, -1, {-1, +1, 0}}}};
  return edges[std::clamp(axis, 0, 2)];
}

RglEdgeChoice chooseRglEdges(const Bounds& box, const Vec3& depth, const Vec3& right,
                             double expand, bool drawFront) {
  // Edge-on within rounding: the view's axes come from a camera whose
  // position carries rounding errors, where rgl's matrices have exact zeros.
  const double tie = 1e-9 * std::max(norm(depth), 1e-300);
  RglEdgeChoice choice;
  // rgl's faces with their corner order (which fixes the orientation of
  // their edges): face index 2a + s as boxFace() numbers them.
  struct Side {
    int face;
    std::array<int, 4> corners;
  };
  static const Side sides[6] = {{4, {0, 2, 3, 1}}, {5, {4, 5, 7, 6}}, {0, {4, 6, 2, 0}},
                                {1, {5, 1, 3, 7}}, {2, {0, 1, 5, 4}}, {3, {6, 7, 3, 2}}};
  std::array<std::array<int, 8>, 8> adjacent{};
  for (const Side& side : sides) {
    const int a = side.face / 2;
    double outward = (side.face % 2) ? depth[a] : -depth[a];
    if (std::fabs(outward) <= tie) outward = (side.face % 2) ? right[a] : -right[a];
    const bool front = outward >= 0;
    choice.drawnFaces[side.face] = drawFront || !front;
    if (front) continue;
    for (int k = 0; k < 4; ++k) adjacent[side.corners[k]][side.corners[(k + 1) % 4]] = 1;
  }
  Bounds wide = box;
  const Vec3 c = box.center();
  for (int a = 0; a < 3; ++a) {
    wide.lo[a] = c[a] + (box.lo[a] - c[a]) * expand;
    wide.hi[a] = c[a] + (box.hi[a] - c[a]) * expand;
  }
  for (int a = 0; a < 3; ++a) {
    const std::vector<RglEdge>& edges = rglAxisEdges(a);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < edges.size(); ++j) {
      const RglEdge& e = edges[j];
      if (!adjacent[e.from][e.to] || adjacent[e.to][e.from]) continue;
      const double d =
          -(dot(depth, boxCorner(wide, e.from)) + dot(depth, boxCorner(wide, e.to))) / 2;
      if (d < best) {
        best = d;
        choice.edge[a] = static_cast<int>(j);
      }
    }
  }
  return choice;
}

}  // namespace model
}  // namespace rglvtk
