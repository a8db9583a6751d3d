#pragma once
#include <string>

#include "model/Texts.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// Screen-aligned labels at 3D anchors, drawn by VTK's FreeType text at a
// fixed pixel size (vtkBillboardTextActor3D). `fontFile` names a TrueType
// font (VTK's built-in font has no Greek); empty: VTK's Arial.
ShapeDrawing textDrawing(const model::TextSet& texts, const std::string& fontFile, int pixels);

}  // namespace vtk
}  // namespace rglvtk
