#include "device/EventLoop.h"

#include <X11/Xlib.h>

#include <vector>

#include "device/DeviceManager.h"
#include "base/Messages.h"

namespace rglvtk {
namespace device {
namespace {

EventLoop::Watch watchHook = nullptr;
EventLoop::Unwatch unwatchHook = nullptr;
bool processing = false;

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

void EventLoop::setHooks(Watch watch, Unwatch unwatch) {
  watchHook = watch;
  unwatchHook = unwatch;
}

void EventLoop::attach(XDisplay& display) {
  detach();
  if (watchHook != nullptr) watchHook(display.fd());
}

void EventLoop::detach() {
  if (unwatchHook != nullptr) unwatchHook();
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
    pushMessage(std::string("while handling window events: ") + e.what());
  } catch (...) {
    pushMessage("while handling window events: unknown error");
  }
  processing = false;
}

PendingEvents::~PendingEvents() {
  // A destructor may run while an exception unwinds: nothing may escape.
  try {
    EventLoop::processPending();
  } catch (...) {
  }
}

}  // namespace device
}  // namespace rglvtk
