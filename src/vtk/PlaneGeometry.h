#pragma once
#include "model/AbcLines.h"
#include "model/Planes.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// Abclines and planes as drawn for the scene's bounds `box`: the model's
// clipped segments or triangles, drawn as rgl.lines() and rgl.triangles()
// draw theirs. The scene renderer builds them again when the bounds change.
ShapeDrawing abclineDrawing(const model::AbcLineSet& lines, const model::Bounds& box);
ShapeDrawing planeDrawing(const model::PlaneSet& planes, const model::Bounds& box);

}  // namespace vtk
}  // namespace rglvtk
