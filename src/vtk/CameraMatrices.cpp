#include "vtk/CameraMatrices.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include "vtk/SceneRenderer.h"

namespace rglvtk {
namespace vtk {
namespace {

void copy(vtkMatrix4x4* m, std::array<double, 16>& out) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(4 * r + c)] = m->GetElement(r, c);
  }
}

}  // namespace

void cameraMatrices(const SceneRenderer& renderer, std::array<double, 16>& model,
                    std::array<double, 16>& proj) {
  vtkRenderer* r = renderer.renderer();
  vtkCamera* camera = r->GetActiveCamera();
  copy(camera->GetModelViewTransformMatrix(), model);
  // OpenGL's depth range: z from -1 (near) to 1 (far).
  copy(camera->GetProjectionTransformMatrix(r->GetTiledAspectRatio(), -1, 1), proj);
}

}  // namespace vtk
}  // namespace rglvtk
