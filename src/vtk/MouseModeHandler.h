#pragma once
#include <functional>
#include <map>
#include <utility>

#include "model/MouseModes.h"
#include "vtk/WindowInteractor.h"

namespace rglvtk {
namespace vtk {

// rgl's mouse modes for one window: what a press, motion, release or wheel
// click does in the subscene under the pointer. Positions are window pixels
// from the bottom left (VTK's event positions). Each method returns whether
// it took the event; events it leaves (buttons in the Navigate mode) go on
// to the interactor's style. Plain C++: the hooks reach the model.
class MouseModeHandler {
 public:
  explicit MouseModeHandler(const Navigation& navigation) : nav_(navigation) {}

  // Draws (show) or removes the selection rectangle of subscene `id`, in
  // fractions of its viewport; set by the interactor.
  std::function<void(int id, bool show, double x0, double y0, double x1, double y1)> band;

  bool press(int button, int x, int y);
  bool release(int button, int x, int y);
  bool move(int x, int y);
  bool wheel(bool away, int x, int y);
  void escape();

 private:
  struct Local {
    int x = 0;
    int y = 0;
    int width = 1;
    int height = 1;
  };
  // (x, y) in subscene `id`'s viewport, clamped into it as rgl does.
  Local local(int id, int x, int y) const;
  bool interactive(int id) const;
  void begin(int id, int button, model::MouseMode mode, int x, int y);
  void update(int x, int y);
  void end();
  void apply(int id, const model::Viewpoint& vp);

  const Navigation& nav_;
  // The drag in progress (button 0: none).
  int button_ = 0;
  int target_ = 0;
  model::MouseMode mode_ = model::MouseMode::Nothing;
  model::CameraDrag drag_;
  // Where the selection rectangle began (viewport fractions).
  double bandX_ = 0.0;
  double bandY_ = 0.0;
  // rgl's polar position (theta, phi) of each subscene, from (0, 0).
  std::map<int, std::pair<double, double>> polar_;
  // The subscene whose no-button "user" callbacks have begun.
  int hover_ = 0;
};

}  // namespace vtk
}  // namespace rglvtk
