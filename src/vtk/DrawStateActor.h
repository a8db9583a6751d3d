#pragma once
#include <vtkActor.h>
#include <vtkOpenGLActor.h>
#include <vtkSmartPointer.h>

#include "model/DrawState.h"

namespace rglvtk {
namespace vtk {

// An actor drawn with rgl's depth_test, depth_mask, blend and polygon_offset
// (model::DrawState).
//
// Why an actor: VTK keeps no per-actor depth function, depth mask or blend
// factors, and its polygon offset (vtkMapper's coincident topology) is a
// process-wide mode that VTK applies by rewriting gl_FragDepth in its shaders
// with its own units. OpenGL's own state, set through the renderer's
// vtkOpenGLState (VTK's cache of it, so that VTK sees the change) just
// around this actor's draw and restored after it, is exactly what rgl sets
// for a shape, for every mapper (imposters, text pages) and every pass.
// vtkOpenGLActor::Render chooses the depth mask itself (on for opaque
// geometry, off for translucent); this does the same, and depth_mask = FALSE
// turns it off for translucent geometry only: rgl 1.0.1 stores the depth of
// every opaque shape whatever its depth_mask (Material::beginUse), and its
// pictures are the reference.
//
// Blend factors apply to translucent drawing only, as in rgl (which enables
// blending only for translucent shapes). Depth peeling composites peels with
// its own operators and ignores them; so a subscene holding a translucent
// shape or a text label with such a state draws its translucent shapes in
// stack order instead (SubsceneRenderer::configurePasses), as rgl does.
class DrawStateActor : public vtkOpenGLActor {
 public:
  static DrawStateActor* New();
  vtkTypeMacro(DrawStateActor, vtkOpenGLActor);

  void setDrawState(const model::DrawState& state) { state_ = state; }
  const model::DrawState& drawState() const { return state_; }

  void Render(vtkRenderer* renderer, vtkMapper* mapper) override;

  DrawStateActor(const DrawStateActor&) = delete;
  DrawStateActor& operator=(const DrawStateActor&) = delete;

 protected:
  DrawStateActor() = default;
  ~DrawStateActor() override = default;

 private:
  model::DrawState state_;
};

// A plain actor for the default state (nothing to set around its draws),
// else a DrawStateActor.
vtkSmartPointer<vtkActor> makeActor(const model::DrawState& state);

}  // namespace vtk
}  // namespace rglvtk
