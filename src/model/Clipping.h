#pragma once
#include <vector>

#include "model/geom.h"

// Lines and planes against boxes: what classic RGL's abclines, planes and
// clip planes need (model/AbcLines.h, model/Planes.h, Scene's bounds).

namespace rglvtk {
namespace model {

// The plane a x + b y + c z + d = 0 with normal (a, b, c) and offset d; its
// "inside" is where a x + b y + c z + d >= 0.
struct Plane {
  Vec3 normal{0, 0, 1};
  double offset = 0;
  double at(const Vec3& p) const { return dot(normal, p) + offset; }
  bool operator==(const Plane& o) const { return normal == o.normal && offset == o.offset; }
};

// The part of the line base + s * dir (all s) inside the closed box: false
// when it misses the box, the box is empty or dir is zero.
bool clipLine(const Vec3& base, const Vec3& dir, const Bounds& box, Vec3& from, Vec3& to);

// The convex polygon where the plane cuts the closed box, counter-clockwise
// as seen from the side the normal points to (that is its front); empty
// when the plane misses the box or only touches it at an edge or a corner.
std::vector<Vec3> planePolygon(const Plane& plane, const Bounds& box);

// The bounding box of the part of `box` on the inside of every plane (exact:
// the extreme vertices of the clipped box); empty when nothing is left.
Bounds clipBounds(const Bounds& box, const std::vector<Plane>& planes);

}  // namespace model
}  // namespace rglvtk
