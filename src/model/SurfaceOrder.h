#pragma once
#include <cstdint>

#include "model/Surface.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// A height field's triangles in an order in which none can hide one drawn
// before it: back to front for any eye, so blending them in this order with
// a read-only depth buffer is as exact as depth peeling, in one pass.
//
// Why it holds: whatever hides a point Q of the surface lies on the segment
// from the eye to Q, whose projection onto the grid's (x, z) plane runs from
// the eye's footprint F to Q, monotonically in x and in z. The grid cells it
// crosses are therefore between F's cell and Q's cell in both indices, so
// they are strictly nearer to F's cell in |di| + |dj|. Cells are drawn by
// that distance, far to near; of a cell's two triangles (split along its
// first corner's diagonal, as VTK splits quads) the one on F's side of the
// diagonal goes last. For an orthographic view F is at infinity in the
// horizontal direction of the view, and the distance becomes a projection.
//
// Needs strictly monotone, finite grid axes (Surface::heightField()).
// `towardsEye` is the direction from the scene to the eye (used when
// orthographic). Writes three node indices per triangle to `triangles`,
// which has room for six per quad (surface.quads() holds four a quad).
void surfaceTrianglesFarToNear(const Surface& surface, const Vec3& eye, const Vec3& towardsEye,
                               bool orthographic, std::int32_t* triangles);

}  // namespace model
}  // namespace rglvtk
