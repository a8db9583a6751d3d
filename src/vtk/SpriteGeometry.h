#pragma once
#include "model/Sprites.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// Sprites as one quad per sprite whose corners are put parallel to the
// screen before each render (ShapeDrawing::viewUpdate, only when the camera
// turned), with texture coordinates spanning each quad and, when lit, the
// normal pointing at the viewer on every corner (RGL drew them with the
// eye-space normal (0, 0, 1)).
ShapeDrawing spriteDrawing(const model::SpriteSet& sprites);

}  // namespace vtk
}  // namespace rglvtk
