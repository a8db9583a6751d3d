#pragma once
#include <functional>
#include <memory>
#include <string>

#include "model/Viewpoint.h"

namespace rglvtk {
namespace vtk {

class RenderWindow;

// A VTK interactor for a shown window, fed with X events by the device's
// event loop (never Start(), which would block the R prompt). The style is
// rglvtk's own navigation ("rgl") or one of VTK's: "trackball", "joystick",
// "terrain" -- those move VTK's camera directly, so rgl.scene() keeps the
// viewpoint last set from R.
class WindowInteractor {
 public:
  WindowInteractor(RenderWindow& window, const std::string& style,
                   std::function<model::Viewpoint()> getViewpoint,
                   std::function<void(const model::Viewpoint&)> setViewpoint);
  ~WindowInteractor();
  WindowInteractor(const WindowInteractor&) = delete;
  WindowInteractor& operator=(const WindowInteractor&) = delete;

  // Hand one input event (an XEvent*) to VTK.
  void dispatch(void* xEvent);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtk
}  // namespace rglvtk
