#pragma once
#include "model/ShapeSprites.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

// rgl's 3D sprites (model::ShapeSprites) as VTK draws them: per shape drawn
// as sprites one set of actors (ShapeActors, with that shape's material)
// over one mesh holding all its copies, whose points and normals are placed
// again before a render when the camera moved (ShapeDrawing::cameraUpdate).
//
// Why copies and not an actor per sprite, nor VTK's instanced glyphs: an
// actor per sprite costs a draw call, a shader bind and its own copy of the
// geometry on the GPU each (1e3 sprites: 1e3 VBOs), and vtkGlyph3DMapper's
// instancing colours each glyph by one colour and draws through its own
// shaders, not those the shapes' lighting, fog and clipping are written
// into. Copies are one draw per shape with everything a shape has; placing
// them is a 4 x 4 product per vertex (inst/bench/sprites3d.R).
ShapeDrawing shapeSpritesDrawing(const model::ShapeSprites& sprites,
                                 const model::DrawContext& context);

}  // namespace vtk
}  // namespace rglvtk
