#pragma once
#include <functional>

#include <vtkInteractorStyle.h>

#include "model/Viewpoint.h"
#include "vtk/WindowInteractor.h"

namespace rglvtk {
namespace vtk {

// Mouse navigation of thesis table 4.2: left drag turns the viewpoint (x:
// theta, y: phi), middle drag changes the field of view, right drag the
// zoom; the wheel zooms too. It edits the Viewpoint of the subscene under
// the pointer where the drag began (through `navigation`), so rgl.scene()
// reports what the user did, and the camera follows from the model as
// after any other change.
class NavigationStyle : public vtkInteractorStyle {
 public:
  static NavigationStyle* New();
  vtkTypeMacro(NavigationStyle, vtkInteractorStyle);

  Navigation navigation;

  void OnLeftButtonDown() override { begin(Drag::Turn); }
  void OnMiddleButtonDown() override { begin(Drag::Fov); }
  void OnRightButtonDown() override { begin(Drag::Zoom); }
  void OnLeftButtonUp() override { end(); }
  void OnMiddleButtonUp() override { end(); }
  void OnRightButtonUp() override { end(); }
  void OnMouseMove() override;
  void OnMouseWheelForward() override { wheel(+1); }
  void OnMouseWheelBackward() override { wheel(-1); }
  // No keyboard actions: VTK's defaults would quit, reset the camera or
  // switch actors to wireframe behind the scene's back.
  void OnChar() override {}
  void OnKeyPress() override {}

 protected:
  NavigationStyle() = default;
  ~NavigationStyle() override = default;

 private:
  NavigationStyle(const NavigationStyle&) = delete;
  void operator=(const NavigationStyle&) = delete;

  enum class Drag { Idle, Turn, Fov, Zoom };
  void begin(Drag drag);
  // The subscene under the event's position, if it takes mouse input.
  int targetHere() const;
  void end() { drag_ = Drag::Idle; }
  void wheel(int direction);
  void apply(const model::Viewpoint& vp);

  // The subscene being dragged.
  int target_ = 0;
  Drag drag_ = Drag::Idle;
  int lastX_ = 0;
  int lastY_ = 0;
};

// The viewpoint after dragging by (dx, dy) pixels in a window of the given
// size (pure arithmetic, shared with the tests' expectations):
// a drag across the whole window turns by 180 degrees or changes the field
// of view by 180 degrees; the zoom changes as rgl's zoom drag changes it
// (model::zoomDragged()).
model::Viewpoint dragViewpoint(model::Viewpoint vp, int button, int dx, int dy, int width,
                               int height);

}  // namespace vtk
}  // namespace rglvtk
