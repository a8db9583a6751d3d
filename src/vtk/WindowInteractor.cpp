#include "vtk/WindowInteractor.h"

#include <stdexcept>

#include <X11/Xlib.h>  // before VTK's X interactor header, which uses XEvent

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleJoystickCamera.h>
#include <vtkInteractorStyleTerrain.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkXRenderWindowInteractor.h>

#include "vtk/NavigationStyle.h"
#include "vtk/RenderWindow.h"

namespace rglvtk {
namespace vtk {

struct WindowInteractor::Impl {
  vtkSmartPointer<vtkXRenderWindowInteractor> interactor;
  vtkSmartPointer<vtkInteractorStyle> style;
  vtkNew<vtkCallbackCommand> ignoreExit;
};

WindowInteractor::WindowInteractor(RenderWindow& window, const std::string& style,
                                   std::function<model::Viewpoint()> getViewpoint,
                                   std::function<void(const model::Viewpoint&)> setViewpoint)
    : impl_(std::make_unique<Impl>()) {
  if (style == "rgl") {
    auto own = vtkSmartPointer<NavigationStyle>::New();
    own->getViewpoint = std::move(getViewpoint);
    own->setViewpoint = std::move(setViewpoint);
    impl_->style = own;
  } else if (style == "trackball") {
    impl_->style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  } else if (style == "joystick") {
    impl_->style = vtkSmartPointer<vtkInteractorStyleJoystickCamera>::New();
  } else if (style == "terrain") {
    impl_->style = vtkSmartPointer<vtkInteractorStyleTerrain>::New();
  } else {
    throw std::invalid_argument("unknown interactor style '" + style + "'");
  }
  impl_->interactor = vtkSmartPointer<vtkXRenderWindowInteractor>::New();
  impl_->interactor->SetRenderWindow(window.vtkWindow());
  impl_->interactor->SetInteractorStyle(impl_->style);
  // 'q' and 'e' in VTK's styles ask the interactor to end the application;
  // a device ends only through rgl.close() or the window's close button.
  impl_->interactor->AddObserver(vtkCommand::ExitEvent, impl_->ignoreExit);
  impl_->interactor->Initialize();
}

WindowInteractor::~WindowInteractor() {
  if (impl_ && impl_->interactor) {
    impl_->interactor->SetInteractorStyle(nullptr);
    impl_->interactor->SetRenderWindow(nullptr);
  }
}

void WindowInteractor::dispatch(void* xEvent) {
  impl_->interactor->DispatchEvent(static_cast<XEvent*>(xEvent));
}

}  // namespace vtk
}  // namespace rglvtk
