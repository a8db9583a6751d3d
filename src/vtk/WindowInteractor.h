#pragma once
#include <functional>
#include <memory>
#include <string>

#include "model/MouseModes.h"
#include "model/Subscene.h"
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

  // --- rgl's mouse modes (model/MouseModes.h), by the subscene whose mouse
  // handlers take the event (subsceneAt's answer) ---
  std::function<model::MouseMode(int id, int button)> modeOf;
  std::function<model::PixelRect(int id)> pixelViewport;
  // A "user" mode event for an R callback; (x, y) from the viewport's top left.
  std::function<void(int id, int button, int kind, int x, int y, int direction)> userEvent;
  // A "selecting" drag: kind 0 begins, 1 moves, 2 ends it; (x, y) are
  // fractions of the viewport from its bottom left. Escape aborts (kind 3).
  std::function<void(int id, int kind, double x, double y)> selection;
};

// MouseEvent::Kind's order, for userEvent's `kind`.
enum UserEventKind { kUserBegin = 0, kUserUpdate = 1, kUserEnd = 2, kUserWheel = 3 };

// A VTK interactor for a shown window, fed with X events by the device's
// event loop (never Start(), which would block the R prompt). rgl's mouse
// modes come first: an observer of the interactor handles every button
// whose mode (par3d("mouseMode")) is one of rgl's and keeps the event from
// the style (vtk/MouseModeHandler). Buttons left to the device's own
// navigation reach the style: rglvtk's own navigation ("rgl") or one of
// VTK's, "trackball", "joystick", "terrain". Each drives the subscene under the pointer, and each writes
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
