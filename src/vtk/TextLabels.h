#pragma once
#include <string>

#include <vtkSmartPointer.h>

#include "model/Texts.h"
#include "vtk/ShapeActors.h"

class vtkBillboardTextActor3D;

namespace rglvtk {
namespace vtk {

// Screen-aligned labels at 3D anchors, drawn by VTK's FreeType text at the
// texts' fixed pixel size (vtkBillboardTextActor3D). Their font file names
// a TrueType font (VTK's built-in font has no Greek); empty: VTK's Arial.
ShapeDrawing textDrawing(const model::TextSet& texts);

// A new screen-aligned label. VTK draws it as a textured quad whose actor is
// lit like any other, so a light away from the viewer greyed white text:
// labels are unlit, as RGL's were.
vtkSmartPointer<vtkBillboardTextActor3D> newLabel();

// Sets a label's pixel size (supersampling scales it) and places it against
// its anchor by `adj`.
void sizeLabel(vtkBillboardTextActor3D* label, int pixels, model::Adjust adj);

}  // namespace vtk
}  // namespace rglvtk
