#pragma once
#include <vector>

namespace rglvtk {
namespace device {

// A mouse event for an R callback ("user" mode), queued while VTK handles
// X events and taken by api.cpp after the C++ call has returned: R code
// never runs inside VTK's event processing.
struct MouseEvent {
  enum class Kind { Begin, Update, End, Wheel };
  int device = 0;
  int subscene = 0;  // the subscene whose mouse modes handled it
  int button = 0;    // rgl's numbers: 0 none, 1 left, 2 right, 3 middle, 4 wheel
  Kind kind = Kind::Update;
  // Pixels in the subscene's viewport from its top left, as rgl passes them.
  int x = 0;
  int y = 0;
  int direction = 0;  // Wheel: 1 pushed away, 2 pulled
};

class MouseEvents {
 public:
  // Consecutive updates of one drag are merged into the latest: a callback
  // slower than the pointer sees where it is, not every step it took.
  static void push(const MouseEvent& event);
  static bool pending();
  static std::vector<MouseEvent> take();
  // A closed device's events are dropped.
  static void dropDevice(int device);
  // Called (it must not throw) when an event is queued, so that the host
  // (api.cpp) gets back to it from its own event loop even when no X data
  // is left on the socket; nullptr for none.
  using Wake = void (*)();
  static void setWake(Wake wake);
};

}  // namespace device
}  // namespace rglvtk
