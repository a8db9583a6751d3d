#pragma once
#include "model/Sprites.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// Sprites as the model draws them for the context's view
// (SpriteSet::drawn()), whose corners and normals are turned parallel to the
// screen before each render (ShapeDrawing::viewUpdate, only when the camera
// turned).
ShapeDrawing spriteDrawing(const model::SpriteSet& sprites, const model::DrawContext& context);

}  // namespace vtk
}  // namespace rglvtk
