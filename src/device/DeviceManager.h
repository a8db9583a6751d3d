#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "device/Device.h"
#include "device/XDisplay.h"
#include "device/Xvfb.h"

namespace rglvtk {
namespace device {

// All devices of the session, the current one, and the X connection (and
// private Xvfb) they share (thesis 5.7.2). Ids count up from 1 and are never
// reused within a session.
//
// The state belongs to one process. A forked child (parallel::mclapply)
// inherits a copy of it, but the X socket, the GL contexts and the private
// Xvfb are the parent's: touching them from the child corrupts the parent's
// connection. So the first call in a child forgets the inherited devices,
// connection and server without releasing them (leaking them in the child)
// and starts afresh: rgl.open() there makes its own connection.
class DeviceManager {
 public:
  // Never destroyed by static destruction: at process exit VTK's own statics
  // may already be gone. rgl.quit() and the package's unload release all.
  // In a forked child, forgets what the parent owns first.
  static DeviceManager& instance();

  // --- the display ---------------------------------------------------------
  // Connects to `name` unless a connection exists; returns "" on success or
  // the reason the display cannot be used.
  // `timeoutSeconds` bounds the wait for a server that does not answer.
  std::string connect(const std::string& name, double timeoutSeconds);
  // Starts a private Xvfb and connects to it; throws on failure.
  void connectPrivateServer(const std::string& program, const std::string& logFile,
                            double timeoutSeconds);
  bool connected() const;
  std::string displayName() const;
  bool privateServer() const { return static_cast<bool>(xvfb_); }
  int privateServerPid() const { return xvfb_ ? xvfb_->pid() : 0; }
  std::string privateServerAuthority() const { return xvfb_ ? xvfb_->authorityFile() : ""; }
  XDisplay* display() { return display_.get(); }

  // --- devices -------------------------------------------------------------
  int open(int width, int height, bool offscreen, const std::string& interactor);
  void close(int id);
  int current() const { return current_; }
  void setCurrent(int id);
  std::vector<int> ids() const;
  Device* find(int id);
  Device* findByWindow(unsigned long xWindow);
  // The current device, or an error that says none is open.
  Device& currentDevice();

  // Closes every device and releases the X connection and private server.
  void quit();

 private:
  DeviceManager();
  void releaseDisplay();
  void forgetInherited();
  static void beforeFork();

  int owner_;  // the process whose devices these are

  std::map<int, std::unique_ptr<Device>> devices_;
  int current_ = 0;
  int nextId_ = 1;
  std::unique_ptr<Xvfb> xvfb_;          // declared before display_: outlives it
  std::shared_ptr<XDisplay> display_;  // shared with the devices opened on it
};

}  // namespace device
}  // namespace rglvtk
