#pragma once
#include <vector>

#include "model/Scene.h"
#include "model/Shape.h"

namespace rglvtk {
namespace model {

// The shape with object id `id` in any subscene of `scene`; null if none.
const Shape* findShape(const Scene& scene, int id);

// The points picking tests for a shape, xyz interleaved, in the order the
// shape keeps them: the kept vertices of primitives, meshes and surfaces, the
// centres of spheres and sprites, the anchors of texts. Shapes drawn from
// the scene's bounds (abclines, planes) have none.
std::vector<double> shapeVertices(const Shape& shape);

}  // namespace model
}  // namespace rglvtk
