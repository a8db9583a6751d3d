#include "vtk/WindowInteractor.h"

#include <stdexcept>
#include <string>

#include <X11/Xlib.h>  // before VTK's X interactor header, which uses XEvent

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleJoystickCamera.h>
#include <vtkInteractorStyleTerrain.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkXRenderWindowInteractor.h>

#include "vtk/MouseModeHandler.h"
#include "vtk/NavigationStyle.h"
#include "vtk/SelectionBand.h"
#include "base/Messages.h"
#include "vtk/RenderWindow.h"
#include "vtk/SceneRenderer.h"

namespace rglvtk {
namespace vtk {

struct WindowInteractor::Impl {
  vtkSmartPointer<vtkXRenderWindowInteractor> interactor;
  vtkSmartPointer<vtkInteractorStyle> style;
  vtkNew<vtkCallbackCommand> ignoreExit;
  vtkNew<vtkCallbackCommand> cameraMoved;
  vtkNew<vtkCallbackCommand> mouseModes;
  const SceneRenderer* renderers = nullptr;
  Navigation navigation;
  std::unique_ptr<MouseModeHandler> handler;
  SelectionBand band;

  // An input event, for rgl's mouse modes first: true when they took it.
  bool modeEvent(unsigned long event) {
    const int* p = interactor->GetEventPosition();
    const int x = p[0], y = p[1];
    switch (event) {
      case vtkCommand::LeftButtonPressEvent: return handler->press(1, x, y);
      case vtkCommand::RightButtonPressEvent: return handler->press(2, x, y);
      case vtkCommand::MiddleButtonPressEvent: return handler->press(3, x, y);
      case vtkCommand::LeftButtonReleaseEvent: return handler->release(1, x, y);
      case vtkCommand::RightButtonReleaseEvent: return handler->release(2, x, y);
      case vtkCommand::MiddleButtonReleaseEvent: return handler->release(3, x, y);
      case vtkCommand::MouseMoveEvent: return handler->move(x, y);
      case vtkCommand::MouseWheelForwardEvent: return handler->wheel(true, x, y);
      case vtkCommand::MouseWheelBackwardEvent: return handler->wheel(false, x, y);
      case vtkCommand::KeyPressEvent: {
        const char* key = interactor->GetKeySym();
        if (key != nullptr && std::string(key) == "Escape") handler->escape();
        return false;
      }
      default:
        return false;
    }
  }

  // After a step of one of VTK's styles: its camera back into the model.
  void writeBack() {
    vtkRenderer* r = style->GetCurrentRenderer();
    if (r == nullptr || !navigation.cameraMoved) return;
    const int id = renderers->subsceneOf(r);
    if (id == 0) return;
    vtkCamera* cam = r->GetActiveCamera();
    model::CameraPose pose;
    double v[3];
    cam->GetPosition(v);
    pose.position = {v[0], v[1], v[2]};
    cam->GetFocalPoint(v);
    pose.focalPoint = {v[0], v[1], v[2]};
    cam->GetViewUp(v);
    pose.viewUp = {v[0], v[1], v[2]};
    pose.parallelScale = cam->GetParallelScale();
    navigation.cameraMoved(id, pose);
  }
};

WindowInteractor::WindowInteractor(RenderWindow& window, const std::string& style,
                                   const SceneRenderer& renderers, Navigation navigation)
    : impl_(std::make_unique<Impl>()) {
  impl_->renderers = &renderers;
  impl_->navigation = navigation;
  if (style == "rgl") {
    auto own = vtkSmartPointer<NavigationStyle>::New();
    own->navigation = std::move(navigation);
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
  if (style != "rgl") {
    impl_->cameraMoved->SetClientData(impl_.get());
    impl_->cameraMoved->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      // Inside VTK's event dispatch: nothing may escape.
      try {
        static_cast<Impl*>(self)->writeBack();
      } catch (const std::exception& e) {
        pushMessage(std::string("navigation failed: ") + e.what());
      } catch (...) {
        pushMessage("navigation failed");
      }
    });
    impl_->style->AddObserver(vtkCommand::InteractionEvent, impl_->cameraMoved);
    impl_->style->AddObserver(vtkCommand::EndInteractionEvent, impl_->cameraMoved);
  }
  impl_->interactor = vtkSmartPointer<vtkXRenderWindowInteractor>::New();
  impl_->interactor->SetRenderWindow(window.vtkWindow());
  impl_->interactor->SetInteractorStyle(impl_->style);
  // rgl's mouse modes observe the interactor before the style does (a
  // higher priority) and abort the events they take.
  impl_->handler = std::make_unique<MouseModeHandler>(impl_->navigation);
  Impl* self = impl_.get();
  impl_->handler->band = [self](int id, bool show, double x0, double y0, double x1, double y1) {
    if (show) {
      self->band.show(self->renderers->rendererOf(id), x0, y0, x1, y1);
    } else {
      self->band.hide();
    }
    // Nothing in the scene changed: the window is drawn again as it is.
    self->interactor->Render();
  };
  impl_->mouseModes->SetClientData(impl_.get());
  impl_->mouseModes->SetCallback([](vtkObject*, unsigned long event, void* self, void*) {
    Impl* impl = static_cast<Impl*>(self);
    impl->mouseModes->SetAbortFlag(0);
    // Inside VTK's event dispatch: nothing may escape.
    try {
      if (impl->modeEvent(event)) impl->mouseModes->SetAbortFlag(1);
    } catch (const std::exception& e) {
      pushMessage(std::string("mouse mode failed: ") + e.what());
      impl->mouseModes->SetAbortFlag(1);
    } catch (...) {
      pushMessage("mouse mode failed");
      impl->mouseModes->SetAbortFlag(1);
    }
  });
  for (unsigned long event :
       {vtkCommand::LeftButtonPressEvent, vtkCommand::RightButtonPressEvent,
        vtkCommand::MiddleButtonPressEvent, vtkCommand::LeftButtonReleaseEvent,
        vtkCommand::RightButtonReleaseEvent, vtkCommand::MiddleButtonReleaseEvent,
        vtkCommand::MouseMoveEvent, vtkCommand::MouseWheelForwardEvent,
        vtkCommand::MouseWheelBackwardEvent, vtkCommand::KeyPressEvent}) {
    impl_->interactor->AddObserver(event, impl_->mouseModes, 10.0f);
  }
  // 'q' and 'e' in VTK's styles ask the interactor to end the application;
  // a device ends only through rgl.close() or the window's close button.
  impl_->interactor->AddObserver(vtkCommand::ExitEvent, impl_->ignoreExit);
  impl_->interactor->Initialize();
}

WindowInteractor::~WindowInteractor() {
  if (impl_ && impl_->interactor) {
    impl_->interactor->RemoveObserver(impl_->mouseModes);
    impl_->interactor->SetInteractorStyle(nullptr);
    impl_->interactor->SetRenderWindow(nullptr);
  }
}

void WindowInteractor::dispatch(void* xEvent) {
  impl_->interactor->DispatchEvent(static_cast<XEvent*>(xEvent));
}

}  // namespace vtk
}  // namespace rglvtk
