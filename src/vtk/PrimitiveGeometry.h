#pragma once
#include <cstddef>

#include <vtkCellArray.h>
#include <vtkSmartPointer.h>

#include "model/Primitive.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// VTK data for points, segments, triangles and quads: independent
// primitives, so each face's normal is every one of its vertices' normal.
ShapeDrawing primitiveDrawing(const model::PrimitiveShape& shape);

// Cells of `per` vertices each over the vertices 0, 1, 2, ... in order
// (points, segments, triangles, quads), with the narrowest index type VTK
// draws fastest.
vtkSmartPointer<vtkCellArray> makeCells(std::size_t vertices, std::size_t per);

}  // namespace vtk
}  // namespace rglvtk
