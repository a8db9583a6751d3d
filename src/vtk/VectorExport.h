#pragma once
#include <string>

#include "model/VectorFormat.h"

namespace rglvtk {
namespace vtk {

class RenderWindow;
class SceneRenderer;

using model::VectorFormat;

// The file name extension the exporter appends: "ps", "eps", "pdf", ...
const char* vectorExtension(VectorFormat format);

// Writes the scene of `renderer` in `window` through VTK's GL2PS exporter to
// `prefix` + "." + vectorExtension(format).
//
// VTK 9's OpenGL2 exporter writes only text as vector primitives and
// rasterises every 3D prop into its background image. Here the shapes'
// actors are taken out of that raster and go in as GL2PS primitives instead:
// their triangles, lines and points are projected with VTK's camera and lit
// on the CPU per vertex with the renderer's lights as VTK's shaders light
// them (directional lights, two-sided), and GL2PS sorts them back to front
// (BSP, with occlusion culling, as classic RGL asked it). What stays raster:
// the clear colour and the background sphere (PS, EPS and PDF only: Debian's
// GL2PS has no PNG support for SVG images, so SVG gets a background polygon
// in the clear colour). Not exported: translucency (GL2PS draws without
// blending), textures (their shapes show their colours) and fog. Text is
// written as text when `text` is true and left out otherwise. The geometry
// is taken as last rendered: render the window first. VTK's complaints
// become warnings.
void exportVector(RenderWindow& window, const SceneRenderer& renderer, const std::string& prefix,
                  VectorFormat format, bool text);

}  // namespace vtk
}  // namespace rglvtk
