#pragma once
#include <cstddef>
#include <memory>

#include <vtkCellArray.h>
#include <vtkSmartPointer.h>

#include "model/DrawnGeometry.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// A shape's drawn geometry as VTK data: its points, cells, colours (per
// vertex, or per face when flat), normals (per vertex or per face) and
// texture coordinates. VTK reads the model's arrays in place (the drawing
// keeps the geometry alive), unless `owned`: then VTK gets its own copies,
// which a view update may rewrite (sprites).
ShapeDrawing geometryDrawing(std::shared_ptr<const model::DrawnGeometry> geometry,
                             bool owned = false);

// Cells of `per` vertices each over the vertices 0, 1, 2, ... in order
// (points, segments, triangles, quads), with the narrowest index type VTK
// draws fastest.
vtkSmartPointer<vtkCellArray> makeCells(std::size_t vertices, std::size_t per);

}  // namespace vtk
}  // namespace rglvtk
