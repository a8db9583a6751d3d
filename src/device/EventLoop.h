#pragma once

namespace rglvtk {
namespace device {

class XDisplay;

// Serves X events of shown windows from the host's event loop, so the R
// prompt stays live while windows repaint, resize and close: the host calls
// processPending() when the X connection has data; every API call also
// drains what Xlib already queued (PendingEvents). The host (api.cpp, which
// alone knows R) says how it watches a file descriptor through setHooks().
class EventLoop {
 public:
  // `watch(fd)` asks the host to call processPending() whenever fd is
  // readable, replacing any earlier watch; `unwatch()` stops that. Both must
  // not throw. Without hooks, events are served only by API calls.
  using Watch = void (*)(int fd);
  using Unwatch = void (*)();
  static void setHooks(Watch watch, Unwatch unwatch);

  static void attach(XDisplay& display);
  static void detach();
  // Handle every queued X event; never throws.
  static void processPending();
};

// Drains the queued X events when the entry point that holds it returns --
// or throws: an Expose or close request Xlib read during a failed call would
// otherwise wait, unseen by the host's watch on the socket, for the next call.
// Declared first in an entry point, it runs after every other local is gone.
class PendingEvents {
 public:
  PendingEvents() = default;
  PendingEvents(const PendingEvents&) = delete;
  PendingEvents& operator=(const PendingEvents&) = delete;
  ~PendingEvents();
};

}  // namespace device
}  // namespace rglvtk
