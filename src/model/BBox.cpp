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

}  // namespace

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

}  // namespace model
}  // namespace rglvtk
