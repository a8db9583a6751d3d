#include "device/EventLoop.h"

// R before VTK/X headers: keep R from defining macros such as length().
#define R_NO_REMAP
#include <R_ext/eventloop.h>
#include <X11/Xlib.h>

#include <vector>

#include "device/DeviceManager.h"
#include "vtk/Messages.h"

namespace rglvtk {
namespace device {
namespace {

constexpr int kActivity = 0x52474C;  // "RGL": tags our handler in R's list
InputHandler* handler = nullptr;
bool processing = false;

void onInput(void*) { EventLoop::processPending(); }

void dispatch(DeviceManager& manager, XDisplay& display, const XEvent& event) {
  switch (event.type) {
    case Expose:
      if (event.xexpose.count == 0) {
        if (Device* d = manager.findByWindow(event.xexpose.window)) d->redraw();
      }
      break;
    case ConfigureNotify:
      if (Device* d = manager.findByWindow(event.xconfigure.window)) {
        d->resized(event.xconfigure.width, event.xconfigure.height);
      }
      break;
    case ClientMessage:
      if (display.isCloseMessage(event.xclient.data.l[0])) {
        // The user closed the window with the window manager.
        if (Device* d = manager.findByWindow(event.xclient.window)) manager.close(d->id());
      }
      break;
    case ButtonPress:
    case ButtonRelease:
    case MotionNotify:
    case KeyPress:
    case KeyRelease:
    case EnterNotify:
    case LeaveNotify:
      if (Device* d = manager.findByWindow(event.xany.window)) {
        d->dispatchInput(const_cast<XEvent*>(&event));
      }
      break;
    default:
      break;
  }
}

}  // namespace

void EventLoop::attach(XDisplay& display) {
  detach();
  handler = addInputHandler(R_InputHandlers, display.fd(), onInput, kActivity);
}

void EventLoop::detach() {
  if (handler != nullptr) {
    removeInputHandler(&R_InputHandlers, handler);
    handler = nullptr;
  }
}

void EventLoop::processPending() {
  if (processing) return;  // a redraw must not re-enter
  processing = true;
  try {
    DeviceManager& manager = DeviceManager::instance();
    XDisplay* display = manager.display();
    if (display != nullptr && display->alive()) {
      Display* d = static_cast<Display*>(display->handle());
      while (display->alive() && XPending(d) > 0) {
        XEvent event;
        XNextEvent(d, &event);
        dispatch(manager, *display, event);
      }
    }
    // A dead connection's socket stays readable (EOF): stop R from polling it.
    if (display != nullptr && !display->alive()) detach();
  } catch (const std::exception& e) {
    vtk::pushMessage(std::string("while handling window events: ") + e.what());
  } catch (...) {
    vtk::pushMessage("while handling window events: unknown error");
  }
  processing = false;
}

}  // namespace device
}  // namespace rglvtk
