#pragma once
#include <cstdint>
#include <memory>

#include "model/Scene.h"

class vtkRenderer;

namespace rglvtk {
namespace vtk {

// Keeps one vtkRenderer in step with one model::Scene. Only this layer knows
// VTK; the device hands it the scene after every change.
class SceneRenderer {
 public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Bring the VTK objects up to date; cheap when nothing changed.
  void sync(const model::Scene& scene);

  vtkRenderer* renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtk
}  // namespace rglvtk
