#pragma once
#include <array>

namespace rglvtk {
namespace vtk {

class SceneRenderer;

// VTK's own modelview and projection matrices (row-major) of the camera
// `renderer` draws with, for the window's aspect ratio: what the tests hold
// model::projectionOf() against.
void cameraMatrices(const SceneRenderer& renderer, std::array<double, 16>& model,
                    std::array<double, 16>& proj);

}  // namespace vtk
}  // namespace rglvtk
