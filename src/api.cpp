// The only C++ file that knows R. Every function converts its arguments,
// calls the device layer and returns; Rcpp's generated wrappers catch every
// C++ exception (std::bad_alloc included) and turn it into an R error.
// Arguments arrive checked by R/checks.R; the checks here only guard the C++
// layer against misuse of the internal functions.
#include <Rcpp.h>

#include <string>

#include "device/DeviceManager.h"
#include "device/EventLoop.h"
#include "device/XDisplay.h"
#include "vtk/Messages.h"

using rglvtk::device::DeviceManager;
using rglvtk::device::EventLoop;

namespace {

DeviceManager& manager() { return DeviceManager::instance(); }

}  // namespace

// [[Rcpp::export(rng = false)]]
void rglvtk_init() {
  rglvtk::vtk::installMessageSink();
  rglvtk::device::installXErrorHandlers();
}

// [[Rcpp::export(rng = false)]]
void rglvtk_shutdown() {
  manager().quit();
  rglvtk::vtk::removeMessageSink();
}

// [[Rcpp::export(rng = false)]]
Rcpp::CharacterVector rglvtk_messages() {
  const std::vector<std::string> messages = rglvtk::vtk::takeMessages();
  return Rcpp::CharacterVector(messages.begin(), messages.end());
}

// [[Rcpp::export(rng = false)]]
std::string rglvtk_display_connect(std::string name) { return manager().connect(name); }

// [[Rcpp::export(rng = false)]]
void rglvtk_display_start_private(std::string program, std::string logFile) {
  manager().connectPrivateServer(program, logFile);
}

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_display_info() {
  DeviceManager& m = manager();
  return Rcpp::List::create(Rcpp::Named("connected") = m.connected(),
                            Rcpp::Named("name") = m.displayName(),
                            Rcpp::Named("private") = m.privateServer(),
                            Rcpp::Named("pid") = m.privateServerPid());
}

// [[Rcpp::export(rng = false)]]
int rglvtk_device_open(int width, int height, bool offscreen) {
  const int id = manager().open(width, height, offscreen);
  EventLoop::processPending();
  return id;
}

// [[Rcpp::export(rng = false)]]
void rglvtk_device_close(int id) {
  manager().close(id);
  EventLoop::processPending();
}

// [[Rcpp::export(rng = false)]]
int rglvtk_device_cur() {
  EventLoop::processPending();  // a window closed by the user counts now
  return manager().current();
}

// [[Rcpp::export(rng = false)]]
void rglvtk_device_set(int id) { manager().setCurrent(id); }

// [[Rcpp::export(rng = false)]]
Rcpp::IntegerVector rglvtk_device_ids() {
  EventLoop::processPending();
  const std::vector<int> ids = manager().ids();
  return Rcpp::IntegerVector(ids.begin(), ids.end());
}

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_device_info() {
  rglvtk::device::Device& d = manager().currentDevice();
  return Rcpp::List::create(Rcpp::Named("id") = d.id(), Rcpp::Named("offscreen") = d.offscreen());
}

// [[Rcpp::export(rng = false)]]
void rglvtk_quit() { manager().quit(); }

// [[Rcpp::export(rng = false)]]
void rglvtk_snapshot(std::string filename, int compression) {
  if (compression < 0 || compression > 9) {
    throw std::invalid_argument("'compression' must be an integer from 0 to 9");
  }
  manager().currentDevice().snapshot(filename, compression);
  EventLoop::processPending();
}

// [[Rcpp::export(rng = false)]]
void rglvtk_process_events() { EventLoop::processPending(); }

// --- for the test suite: drive real code paths that need an outside event --

// [[Rcpp::export(rng = false)]]
void rglvtk_test_vtk_message(std::string text, bool error) {
  rglvtk::vtk::emitThroughVtk(text, error);
}

// Sends the current device's window the close request a window manager sends.
// [[Rcpp::export(rng = false)]]
void rglvtk_test_send_close(int id) {
  DeviceManager& m = manager();
  rglvtk::device::Device* d = m.find(id);
  if (d == nullptr) throw std::invalid_argument("no device with id " + std::to_string(id));
  if (m.display() != nullptr) m.display()->sendCloseMessage(d->xWindow());
}
