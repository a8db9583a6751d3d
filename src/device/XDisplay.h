#pragma once
#include <memory>
#include <string>

namespace rglvtk {
namespace device {

// The one X connection of the session, handed to every VTK window.
//
// VTK's X render window calls abort() when the display is unset, unreachable
// or lacks GLX (even its SupportsOpenGL() probe does), and Xlib's default
// handlers call exit() on protocol and I/O errors. So the connection is
// opened and checked here, before VTK sees it, with handlers that report
// instead of exiting. One connection for all windows: Xvfb refuses a few
// percent of new connections, and one per window multiplied those failures.
class XDisplay {
 public:
  // Opens `name`, retrying refused connections, and checks GLX, giving up
  // after `timeoutSeconds` on a server that does not answer. Throws
  // std::runtime_error saying why the display cannot be used.
  // `cookie`: an MIT-MAGIC-COOKIE-1 (raw bytes) to present instead of the
  // one XAUTHORITY holds for `name` (our private Xvfb's); only for this
  // connection.
  static std::unique_ptr<XDisplay> open(const std::string& name, double timeoutSeconds,
                                        const std::string& cookie = "");
  ~XDisplay();
  XDisplay(const XDisplay&) = delete;
  XDisplay& operator=(const XDisplay&) = delete;

  void* handle() const { return display_; }
  int fd() const;
  const std::string& name() const { return name_; }
  // False once the server has gone away: nothing may use the handle then.
  bool alive() const;

  // Ask the window manager to send a message instead of killing the client
  // when the user closes `window`.
  void requestCloseMessages(unsigned long window);
  // Send `window` the message a window manager sends when the user closes it.
  void sendCloseMessage(unsigned long window);
  // Put `window` on top of its siblings (a window manager may refuse).
  void raise(unsigned long window);
  // Whether an X ClientMessage event's first datum is WM_DELETE_WINDOW.
  bool isCloseMessage(long datum) const;
  // Finishes and releases the OpenGL context current on this thread if it
  // is one of ours: before fork(), so that the child never inherits it as
  // current (its first glXMakeCurrent would flush it into Mesa's threads,
  // which the child does not have).
  void releaseCurrentContext();

 private:
  XDisplay(void* display, std::string name);
  void* display_;
  std::string name_;
  int owner_;  // the process that connected: only it may close the connection
  unsigned long wmDeleteWindow_ = 0;
};

// Install the error handlers once per process (idempotent).
void installXErrorHandlers();

}  // namespace device
}  // namespace rglvtk
