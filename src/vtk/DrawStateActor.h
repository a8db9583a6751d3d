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
// geometry, off for translucent); this follows rgl 1.0.1 instead
// (Material::beginUse): translucent geometry stores its depth unless
// depth_mask = FALSE, opaque geometry whatever its depth_mask, and a pass
// that sets its own mask (depth peeling) keeps it.
//
// Blend factors apply to translucent drawing only, as in rgl (which enables
// blending only for translucent shapes). Depth peeling composites peels with
// its own operators and ignores them; so a subscene holding a translucent
// shape or a text label with such a state draws its translucent shapes in
// stack order instead, each shape's faces back to front
// (SubsceneRenderer::configurePasses, model/FaceOrder.h), as rgl does.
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
