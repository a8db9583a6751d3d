#pragma once
#include <functional>
#include <memory>
#include <string>

#include "model/Viewpoint.h"

namespace rglvtk {
namespace vtk {

class RenderWindow;
class SceneRenderer;

// What mouse navigation reads and changes in the model, by subscene id.
struct Navigation {
  // The subscene under window pixel (x, y) from the bottom left (0: none).
  std::function<int(int x, int y)> subsceneAt;
  std::function<model::Viewpoint(int id)> viewpoint;
  std::function<void(int id, const model::Viewpoint&)> setViewpoint;
  // One of VTK's styles moved the camera of subscene `id` to `pose`.
  std::function<void(int id, const model::CameraPose& pose)> cameraMoved;
};

// A VTK interactor for a shown window, fed with X events by the device's
// event loop (never Start(), which would block the R prompt). The style is
// rglvtk's own navigation ("rgl") or one of VTK's: "trackball", "joystick",
// "terrain". Each drives the subscene under the pointer, and each writes
// into the model's viewpoint: VTK's styles move VTK's camera, which is read
// back after every step, so the camera always comes from the model.
class WindowInteractor {
 public:
  WindowInteractor(RenderWindow& window, const std::string& style,
                   const SceneRenderer& renderers, Navigation navigation);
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
