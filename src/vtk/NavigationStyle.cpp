#include "vtk/NavigationStyle.h"

#include <algorithm>

#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>

#include "base/Messages.h"
#include "model/MouseModes.h"

namespace rglvtk {
namespace vtk {

vtkStandardNewMacro(NavigationStyle);

model::Viewpoint dragViewpoint(model::Viewpoint vp, int button, int dx, int dy, int width,
                               int height) {
  const double w = std::max(width, 1);
  const double h = std::max(height, 1);
  switch (button) {
    case 1:
      // Grabbing the scene: dragging right turns it right, i.e. the viewer
      // moves left; dragging up tilts its near side up, the viewer moves down.
      vp.theta -= 180.0 * dx / w;
      vp.phi = std::clamp(vp.phi - 180.0 * dy / h, -90.0, 90.0);
      break;
    case 2:
      vp.fov = std::clamp(vp.fov + 180.0 * dy / h, 0.0, 179.0);
      break;
    case 3:
      // VTK's y grows upwards: dragging up magnifies, as the thesis has it.
      vp.zoom = model::zoomDragged(vp.zoom, -dy);
      break;
    default:
      break;
  }
  return vp;
}

int NavigationStyle::targetHere() const {
  if (!this->Interactor || !navigation.subsceneAt || !navigation.viewpoint) return 0;
  const int* p = this->Interactor->GetEventPosition();
  const int id = navigation.subsceneAt(p[0], p[1]);
  if (id == 0 || !navigation.viewpoint(id).interactive) return 0;
  return id;
}

void NavigationStyle::begin(Drag drag) {
  target_ = targetHere();
  if (target_ == 0) return;
  drag_ = drag;
  const int* p = this->Interactor->GetEventPosition();
  lastX_ = p[0];
  lastY_ = p[1];
}

void NavigationStyle::OnMouseMove() {
  if (drag_ == Drag::Idle || !this->Interactor) return;
  const int* p = this->Interactor->GetEventPosition();
  const int dx = p[0] - lastX_;
  const int dy = p[1] - lastY_;
  lastX_ = p[0];
  lastY_ = p[1];
  if (dx == 0 && dy == 0) return;
  const int* size = this->Interactor->GetRenderWindow()->GetSize();
  const int button = drag_ == Drag::Turn ? 1 : (drag_ == Drag::Fov ? 2 : 3);
  apply(dragViewpoint(navigation.viewpoint(target_), button, dx, dy, size[0], size[1]));
}

void NavigationStyle::wheel(int direction) {
  target_ = targetHere();
  if (target_ == 0) return;
  model::Viewpoint vp = navigation.viewpoint(target_);
  vp.zoom = model::zoomWheeled(vp.zoom, direction > 0);
  apply(vp);
}

void NavigationStyle::apply(const model::Viewpoint& vp) {
  // Called from VTK's event dispatch: nothing may escape into VTK or R.
  try {
    if (navigation.setViewpoint) navigation.setViewpoint(target_, vp);
  } catch (const std::exception& e) {
    pushMessage(std::string("navigation failed: ") + e.what());
    drag_ = Drag::Idle;
  } catch (...) {
    pushMessage("navigation failed");
    drag_ = Drag::Idle;
  }
}

}  // namespace vtk
}  // namespace rglvtk
