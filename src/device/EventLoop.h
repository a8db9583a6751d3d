#pragma once

namespace rglvtk {
namespace device {

class XDisplay;

// Serves X events of shown windows from R's own event loop, so the prompt
// stays live while windows repaint, resize and close: R calls us when the X
// connection has data; every API call also drains what Xlib already queued.
class EventLoop {
 public:
  static void attach(XDisplay& display);
  static void detach();
  // Handle every queued X event; never throws.
  static void processPending();
};

}  // namespace device
}  // namespace rglvtk
