#pragma once
#include <cstddef>
#include <cstdint>

#include "model/DrawnGeometry.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// rgl's drawing order for translucent faces: back to front by the depth of
// each face's centre along the view. rgl 1.0.1 sorts every translucent face
// so before drawing it (Subscene::renderZsort), and the face stores its depth
// unless depth_mask = FALSE; so a face drawn early hides the parts of later
// ones behind it. Not exact where faces cross or where a big face's centre
// lies behind a small one it covers (depth peeling would be), but it is the
// order rgl's pictures come from. (A height field has an exact order of its
// own: model/SurfaceOrder.h.)

// The triangles facesFarToNear() writes for `g`: one per triangle, two per
// quad; 0 for points and segments.
std::size_t faceTriangleCount(const DrawnGeometry& g);

// Writes 3 vertex indices per triangle of `g`'s faces, the faces from the
// farthest to the nearest for a viewer looking along -towardsEye (any
// length), each face's triangles in DrawnGeometry::triangles()' split (0 1 2,
// 0 2 3). Ties keep the data's order, as rgl's sort does. `triangles` has
// room for faceTriangleCount(g) of them.
void facesFarToNear(const DrawnGeometry& g, const Vec3& towardsEye, std::int32_t* triangles);

}  // namespace model
}  // namespace rglvtk
