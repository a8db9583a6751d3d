#pragma once
#include <array>
#include <cstdint>
#include <memory>

#include "model/Scene.h"

class vtkRenderer;
class vtkRenderWindow;

namespace rglvtk {
namespace vtk {

// Keeps one vtkRenderer in step with one model::Scene: adds and removes
// exactly the actors of shapes that came or went, rebuilds the (at most 8)
// lights when they changed, and frames the camera (SPEC 4) for the window.
class SceneRenderer {
 public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Bring the VTK objects up to date; cheap when nothing changed.
  void sync(const model::Scene& scene, int width, int height);

  vtkRenderer* renderer() const;
  // Adds the scene's renderer(s) to the window.
  void attach(vtkRenderWindow* window);

  // What runs, for rgl.scene(): only what the scene calls for.
  struct Pipeline {
    bool backgroundSphere = false;
    std::size_t foggedShapes = 0;
  };
  Pipeline pipeline() const;
  // Number of VTK actors drawing shapes (two for faces whose sides differ).
  std::size_t actorCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtk
}  // namespace rglvtk
