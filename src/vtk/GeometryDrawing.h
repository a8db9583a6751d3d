#pragma once
#include <cstddef>
#include <memory>

#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "model/DrawnGeometry.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// A shape's drawn geometry as VTK data: its points, colours (per vertex, or
// per face when flat), normals (per vertex or per face) and texture
// coordinates. VTK reads the model's arrays in place (the drawing keeps the
// geometry alive) and the cells are left for addCells() (ShapeDrawing::
// cellsDeferred): a shape drawn by vtk/DirectMapper needs none. With
// `owned`, VTK gets its own copies, which a view update may rewrite
// (sprites), and the cells.
ShapeDrawing geometryDrawing(std::shared_ptr<const model::DrawnGeometry> geometry,
                             bool owned = false);

// The cells of `g` (vertices, segments or polygons) on `data`, which has
// its points.
void addCells(vtkPolyData* data, const model::DrawnGeometry& g);

// Cells of `per` vertices each over the vertices 0, 1, 2, ... in order
// (points, segments, triangles, quads), with the narrowest index type VTK
// draws fastest.
vtkSmartPointer<vtkCellArray> makeCells(std::size_t vertices, std::size_t per);

}  // namespace vtk
}  // namespace rglvtk
