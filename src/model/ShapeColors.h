#pragma once
#include <vector>

#include "model/Color.h"
#include "model/DrawnGeometry.h"
#include "model/Shape.h"

namespace rglvtk {
namespace model {

// The colours (with their alphas) a shape is drawn with, as rgl's
// material3d(id = ) reports an object's `color` and `alpha`: one per vertex
// (points, lines, faces, surfaces, meshes), per item (spheres, sprites,
// labels), or a single one when every vertex has the same. Read back from
// what the shape keeps for drawing, so it costs no second copy of the
// colours the user gave. `context` is what drawn() needs (abclines and
// planes are cut to the scene's bounds).
std::vector<Color> shapeColors(const Shape& shape, const DrawContext& context);

}  // namespace model
}  // namespace rglvtk
