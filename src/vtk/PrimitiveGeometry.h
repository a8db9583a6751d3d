#pragma once
#include "model/Primitive.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// VTK data for points, segments, triangles and quads: independent
// primitives, so each face's normal is every one of its vertices' normal.
ShapeDrawing primitiveDrawing(const model::PrimitiveShape& shape);

}  // namespace vtk
}  // namespace rglvtk
