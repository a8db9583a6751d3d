#include "device/DeviceManager.h"

#include <pthread.h>
#include <unistd.h>

#include <stdexcept>

#include "base/FrameHeap.h"
#include "device/EventLoop.h"

namespace rglvtk {
namespace device {

namespace {
DeviceManager* theManager = nullptr;
}  // namespace

DeviceManager::DeviceManager() : owner_(static_cast<int>(getpid())) {
  pthread_atfork(&DeviceManager::beforeFork, nullptr, nullptr);
}

DeviceManager& DeviceManager::instance() {
  if (theManager == nullptr) theManager = new DeviceManager();  // deliberately never deleted
  if (theManager->owner_ != static_cast<int>(getpid())) theManager->forgetInherited();
  return *theManager;
}

void DeviceManager::beforeFork() {
  // Runs in the forking process; a child that never used rglvtk has only
  // inherited state, which it must not touch.
  DeviceManager* m = theManager;
  if (m == nullptr || m->owner_ != static_cast<int>(getpid()) || !m->display_) return;
  m->display_->releaseCurrentContext();
}

void DeviceManager::forgetInherited() {
  owner_ = static_cast<int>(getpid());
  EventLoop::detach();  // R's watch on the parent's socket (the child's copy of the list)
  // Destroying a device would release its window and GL context through the
  // parent's connection: leak them instead. The connection and the server
  // refuse to act in a process that did not make them (XDisplay, Xvfb).
  for (auto& entry : devices_) {
    entry.second.release();  // NOLINT(bugprone-unused-return-value): deliberate leak
  }
  devices_.clear();
  current_ = 0;
  display_.reset();
  xvfb_.reset();
}

std::string DeviceManager::connect(const std::string& name, double timeoutSeconds) {
  if (connected()) return "";
  try {
    display_ = XDisplay::open(name, timeoutSeconds);
  } catch (const std::exception& e) {
    return e.what();
  }
  EventLoop::attach(*display_);
  return "";
}

void DeviceManager::connectPrivateServer(const std::string& program, const std::string& logFile,
                                         double timeoutSeconds) {
  if (connected()) return;
  releaseDisplay();  // a dead connection or server from before
  std::unique_ptr<Xvfb> server = Xvfb::start(program, logFile, 15.0);
  std::unique_ptr<XDisplay> display;
  try {
    display = XDisplay::open(server->display(), timeoutSeconds, server->cookie());
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("the private Xvfb started but cannot be used: ") +
                             e.what() + "; its log is " + logFile);
  }
  xvfb_ = std::move(server);
  display_ = std::move(display);
  EventLoop::attach(*display_);
}

bool DeviceManager::connected() const { return display_ && display_->alive(); }

std::string DeviceManager::displayName() const { return display_ ? display_->name() : ""; }

int DeviceManager::open(int width, int height, bool offscreen, const std::string& interactor) {
  if (!display_) throw std::runtime_error("no X display is connected");
  if (!display_->alive()) {
    throw std::runtime_error("the connection to the X display '" + display_->name() +
                             "' was lost");
  }
  keepFrameHeap();
  const int id = nextId_;
  auto device = std::make_unique<Device>(id, display_, width, height, offscreen, interactor);
  ++nextId_;
  devices_[id] = std::move(device);
  current_ = id;
  return id;
}

void DeviceManager::close(int id) {
  auto it = devices_.find(id);
  if (it == devices_.end()) {
    throw std::invalid_argument("no device with id " + std::to_string(id) + " is open");
  }
  if (!it->second->alive()) {
    // The GL context and window died with the server; VTK must not talk to
    // a dead connection while releasing them, so they are left unreleased.
    it->second.release();  // NOLINT(bugprone-unused-return-value): deliberate leak
  }
  devices_.erase(it);
  if (current_ == id) current_ = devices_.empty() ? 0 : devices_.rbegin()->first;
}

void DeviceManager::setCurrent(int id) {
  if (devices_.count(id) == 0) {
    throw std::invalid_argument("no device with id " + std::to_string(id) + " is open");
  }
  current_ = id;
}

std::vector<int> DeviceManager::ids() const {
  std::vector<int> out;
  out.reserve(devices_.size());
  for (const auto& entry : devices_) out.push_back(entry.first);
  return out;
}

Device* DeviceManager::find(int id) {
  auto it = devices_.find(id);
  return it == devices_.end() ? nullptr : it->second.get();
}

Device* DeviceManager::findByWindow(unsigned long xWindow) {
  for (auto& entry : devices_) {
    if (entry.second->xWindow() == xWindow) return entry.second.get();
  }
  return nullptr;
}

Device& DeviceManager::currentDevice() {
  Device* device = find(current_);
  if (device == nullptr) throw std::runtime_error("no device is open");
  device->requireAlive();
  return *device;
}

void DeviceManager::quit() {
  while (!devices_.empty()) close(devices_.begin()->first);
  releaseDisplay();
}

void DeviceManager::releaseDisplay() {
  EventLoop::detach();
  display_.reset();
  xvfb_.reset();
}

}  // namespace device
}  // namespace rglvtk
