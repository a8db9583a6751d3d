#pragma once
#include "model/Surface.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// VTK data of a height field: shared grid nodes (smooth normals from the
// model), one quad per kept grid cell; flat shading colours each quad with
// its (i, j) corner.
ShapeDrawing surfaceDrawing(const model::Surface& surface);

}  // namespace vtk
}  // namespace rglvtk
