#include "device/XDisplay.h"

#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "base/Messages.h"
#include "device/ChildProcess.h"

namespace rglvtk {
namespace device {
namespace {

// Displays whose server went away. Written from Xlib's I/O error path.
std::mutex deadMutex;
std::set<Display*> deadDisplays;

int onXError(Display* display, XErrorEvent* event) {
  char text[256] = {0};
  XGetErrorText(display, event->error_code, text, sizeof(text) - 1);
  pushMessage(std::string("X error: ") + text + " (request " +
                   std::to_string(static_cast<int>(event->request_code)) + ")");
  return 0;  // carry on; Xlib's default handler would exit()
}

int onXIOError(Display* display) {
  std::lock_guard<std::mutex> lock(deadMutex);
  deadDisplays.insert(display);
  return 0;
}

#ifdef HAVE_XSETIOERROREXITHANDLER
void onXIOErrorExit(Display* display, void*) {
  // Returning instead of exit(): Xlib marks the display broken and later
  // calls on it fail harmlessly; the device layer checks alive() first.
  onXIOError(display);
}
#endif

bool isDead(Display* display) {
  std::lock_guard<std::mutex> lock(deadMutex);
  return deadDisplays.count(display) > 0;
}

void forget(Display* display) {
  std::lock_guard<std::mutex> lock(deadMutex);
  deadDisplays.erase(display);
}

// "host:D.S" with a host other than unix/localhost-socket means TCP, where a
// connect to an unreachable host can block for minutes: check it first with a
// short timeout.
void checkTcpReachable(const std::string& name) {
  const std::size_t colon = name.rfind(':');
  if (colon == std::string::npos || colon == 0) return;  // local socket
  const std::string host = name.substr(0, colon);
  if (host == "unix" || host.find('/') != std::string::npos) return;
  const int displayNumber = std::atoi(name.c_str() + colon + 1);
  const std::string port = std::to_string(6000 + displayNumber);

  addrinfo hints{};
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), port.c_str(), &hints, &found) != 0 || found == nullptr) {
    throw std::runtime_error("cannot resolve the X display's host '" + host + "'");
  }
  bool reached = false;
  for (addrinfo* a = found; a != nullptr && !reached; a = a->ai_next) {
    const int s = socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC,
                         a->ai_protocol);
    if (s < 0) continue;
    if (connect(s, a->ai_addr, a->ai_addrlen) == 0) {
      reached = true;
    } else if (errno == EINPROGRESS) {
      pollfd p{s, POLLOUT, 0};
      if (poll(&p, 1, 3000) == 1) {
        int err = 0;
        socklen_t len = sizeof(err);
        getsockopt(s, SOL_SOCKET, SO_ERROR, &err, &len);
        reached = (err == 0);
      }
    }
    close(s);
  }
  freeaddrinfo(found);
  if (!reached) {
    throw std::runtime_error("the X display's host '" + host + "' does not answer on port " +
                             port);
  }
}

Display* connectWithRetries(const std::string& name) {
  // Xvfb resets a few percent of fresh connections (ECONNRESET): retry those.
  constexpr int kAttempts = 12;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    Display* d = XOpenDisplay(name.c_str());
    if (d != nullptr) return d;
    std::this_thread::sleep_for(std::chrono::milliseconds(15 * (attempt + 1)));
  }
  return nullptr;
}

// What VTK asks GLX for; if this is missing VTK aborts instead of failing.
void checkGlx(Display* d, const std::string& name) {
  int errorBase = 0, eventBase = 0;
  if (!glXQueryExtension(d, &errorBase, &eventBase)) {
    throw std::runtime_error("the X display '" + name + "' has no GLX extension");
  }
  int major = 0, minor = 0;
  if (!glXQueryVersion(d, &major, &minor) || major < 1 || (major == 1 && minor < 3)) {
    throw std::runtime_error("the X display '" + name + "' offers GLX " +
                             std::to_string(major) + "." + std::to_string(minor) +
                             ", but 1.3 or newer is needed");
  }
  const int attributes[] = {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT,
                            GLX_RED_SIZE,      1,              GLX_GREEN_SIZE,  1,
                            GLX_BLUE_SIZE,     1,              GLX_DEPTH_SIZE,  1,
                            GLX_DOUBLEBUFFER,  True,           None};
  int count = 0;
  GLXFBConfig* configs = glXChooseFBConfig(d, DefaultScreen(d), attributes, &count);
  if (configs != nullptr) XFree(configs);
  if (count <= 0) {
    throw std::runtime_error("the X display '" + name +
                             "' offers no double-buffered RGBA OpenGL visual with depth");
  }
}

// XOpenDisplay blocks for ever on a server that accepts the connection but
// never answers (a stopped server, a stalled ssh tunnel); nothing interrupts
// it, and it holds Xlib's global lock meanwhile, so no other connection of
// the process could be opened while a thread waited on it. So a forked
// child tries first: it connects, makes one round trip and says so through
// a pipe, and is killed if it has not said so within `seconds`.
//
// The child keeps its connection until the parent has made its own (the
// Probe's destructor ends it): an X server started without -noreset (Xvfb
// as xvfb-run and most scripts start it) resets itself when its last client
// disconnects, and a probe that hung up first made the parent's connection
// wait for that reset, 80 ms and more. The parent waits on the pipe, not in
// sleeps, so the answer is taken the moment it comes.
class Probe {
 public:
  // False in `answered` if the child did not answer within `seconds`. A
  // child that failed quickly (a refused connection) counts as answered: the
  // connection attempts that follow give the verdict.
  Probe(const std::string& name, double seconds) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) return;  // no probe: connect directly
    const char* display = name.c_str();
    const pid_t pid = fork();
    if (pid < 0) {
      close(fds[0]);
      close(fds[1]);
      return;
    }
    if (pid == 0) {
      // Default dispositions: R's handlers would take the child back into R.
      signal(SIGINT, SIG_DFL);
      signal(SIGPIPE, SIG_DFL);
      signal(SIGTERM, SIG_DFL);
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      close(fds[0]);
      XSetIOErrorHandler([](Display*) -> int { endChild(1); });
      Display* d = XOpenDisplay(display);
      if (d == nullptr) endChild(1);
      XSync(d, False);
      const char yes = 1;
      if (write(fds[1], &yes, 1) != 1) endChild(1);
      // Holding the connection until the parent kills us.
      for (;;) pause();
    }
    pid_ = pid;
    close(fds[1]);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) {
        answered_ = false;
        break;
      }
      pollfd p{fds[0], POLLIN, 0};
      const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
      if (ready < 0 && errno != EINTR) break;  // cannot wait: connect directly
      if (ready > 0) break;  // a byte (answered) or EOF (failed quickly)
    }
    close(fds[0]);
    if (!answered_) end();
  }
  ~Probe() { end(); }
  bool answered() const { return answered_; }

 private:
  void end() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    reap(pid_, 2.0);
    pid_ = -1;
  }
  pid_t pid_ = -1;
  bool answered_ = true;
  Probe(const Probe&) = delete;
  Probe& operator=(const Probe&) = delete;
};

}  // namespace

void installXErrorHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    XSetErrorHandler(onXError);
    XSetIOErrorHandler(onXIOError);
  });
}

std::unique_ptr<XDisplay> XDisplay::open(const std::string& name, double timeoutSeconds,
                                         const std::string& cookie) {
  installXErrorHandlers();
  // XSetAuthorization() holds for every later XOpenDisplay() of the process
  // (the probe's forked child too), so it is undone when this one is made:
  // connections to the user's own display look their cookie up as usual.
  struct Authorization {
    bool set = false;
    ~Authorization() {
      if (set) XSetAuthorization(nullptr, 0, nullptr, 0);
    }
  } authorization;
  if (!cookie.empty()) {
    static char protocol[] = "MIT-MAGIC-COOKIE-1";
    XSetAuthorization(protocol, static_cast<int>(sizeof(protocol) - 1),
                      const_cast<char*>(cookie.data()), static_cast<int>(cookie.size()));
    authorization.set = true;
  }
  if (name.empty()) throw std::runtime_error("DISPLAY is not set");
  if (!(timeoutSeconds > 0)) {
    throw std::invalid_argument(
        "options(rglvtk.display.timeout) must be a positive number of seconds");
  }
  checkTcpReachable(name);
  Probe probe(name, timeoutSeconds);
  if (!probe.answered()) {
    char shown[32];
    std::snprintf(shown, sizeof(shown), "%g", timeoutSeconds);
    throw std::runtime_error("the X display '" + name +
                             "' accepted the connection but did not answer within " + shown +
                             " s (options(rglvtk.display.timeout) sets the time)");
  }
  Display* d = connectWithRetries(name);
  if (d == nullptr) throw std::runtime_error("cannot connect to the X display '" + name + "'");
#ifdef HAVE_XSETIOERROREXITHANDLER
  XSetIOErrorExitHandler(d, onXIOErrorExit, nullptr);
#endif
  try {
    checkGlx(d, name);
  } catch (...) {
    XCloseDisplay(d);
    throw;
  }
  // Our connection must not leak into programs R starts (system(), Xvfb).
  fcntl(ConnectionNumber(d), F_SETFD, FD_CLOEXEC);
  return std::unique_ptr<XDisplay>(new XDisplay(d, name));
}

XDisplay::XDisplay(void* display, std::string name)
    : display_(display), name_(std::move(name)), owner_(static_cast<int>(getpid())) {
  wmDeleteWindow_ = XInternAtom(static_cast<Display*>(display_), "WM_DELETE_WINDOW", False);
}

XDisplay::~XDisplay() {
  Display* d = static_cast<Display*>(display_);
  // A forked child shares the parent's socket: it must never write to it.
  if (owner_ != static_cast<int>(getpid())) return;
  // XCloseDisplay on a dead connection would only hit the I/O error path
  // again; release what we can without talking to the server.
  if (!isDead(d)) XCloseDisplay(d);
  forget(d);
}

int XDisplay::fd() const { return ConnectionNumber(static_cast<Display*>(display_)); }

bool XDisplay::alive() const { return !isDead(static_cast<Display*>(display_)); }

void XDisplay::requestCloseMessages(unsigned long window) {
  if (window == 0 || !alive()) return;
  Atom atom = static_cast<Atom>(wmDeleteWindow_);
  XSetWMProtocols(static_cast<Display*>(display_), static_cast<Window>(window), &atom, 1);
  XFlush(static_cast<Display*>(display_));
}

void XDisplay::sendCloseMessage(unsigned long window) {
  if (window == 0 || !alive()) return;
  Display* d = static_cast<Display*>(display_);
  XEvent event{};
  event.xclient.type = ClientMessage;
  event.xclient.window = static_cast<Window>(window);
  event.xclient.message_type = XInternAtom(d, "WM_PROTOCOLS", False);
  event.xclient.format = 32;
  event.xclient.data.l[0] = static_cast<long>(wmDeleteWindow_);
  event.xclient.data.l[1] = CurrentTime;
  XSendEvent(d, static_cast<Window>(window), False, NoEventMask, &event);
  XSync(d, False);
}

void XDisplay::raise(unsigned long window) {
  if (window == 0 || !alive()) return;
  Display* d = static_cast<Display*>(display_);
  XRaiseWindow(d, static_cast<Window>(window));
  XSync(d, False);
}

bool XDisplay::isCloseMessage(long datum) const {
  return static_cast<unsigned long>(datum) == wmDeleteWindow_;
}

void XDisplay::releaseCurrentContext() {
  if (!alive() || owner_ != static_cast<int>(getpid())) return;
  Display* d = static_cast<Display*>(display_);
  if (glXGetCurrentContext() == nullptr || glXGetCurrentDisplay() != d) return;
  glFinish();
  glXMakeCurrent(d, None, nullptr);
}

}  // namespace device
}  // namespace rglvtk
