#include "vtk/SceneRenderer.h"

#include <vtkNew.h>
#include <vtkRenderer.h>

namespace rglvtk {
namespace vtk {

struct SceneRenderer::Impl {
  vtkNew<vtkRenderer> renderer;
  std::uint64_t syncedRevision = 0;
};

SceneRenderer::SceneRenderer() : impl_(std::make_unique<Impl>()) {
  // An opaque clear: PNGs are written without alpha and must show the colour.
  impl_->renderer->SetBackgroundAlpha(1.0);
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::sync(const model::Scene& scene) {
  if (impl_->syncedRevision == scene.revision()) return;
  const model::Color& c = scene.background().color;
  impl_->renderer->SetBackground(c.r, c.g, c.b);
  impl_->syncedRevision = scene.revision();
}

vtkRenderer* SceneRenderer::renderer() const { return impl_->renderer; }

}  // namespace vtk
}  // namespace rglvtk
