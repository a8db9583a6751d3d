#include "device/Device.h"

#include <stdexcept>

#include "device/Png.h"

namespace rglvtk {
namespace device {

Device::Device(int id, std::shared_ptr<XDisplay> display, int width, int height, bool offscreen,
               const std::string& interactor)
    : id_(id),
      display_(std::move(display)),
      window_(display_->handle(), width, height, offscreen, "RGL device " + std::to_string(id)) {
  window_.addRenderer(renderer_);
  if (!offscreen) {
    interactor_ = std::make_unique<vtk::WindowInteractor>(
        window_, interactor, [this] { return scene_.viewpoint(); },
        [this](const model::Viewpoint& vp) {
          scene_.updateViewpoint(vp);
          changed();
        });
    display_->requestCloseMessages(window_.xWindow());
  }
  changed();
}

Device::~Device() = default;

void Device::requireAlive() const {
  if (!display_->alive()) {
    throw std::runtime_error("device " + std::to_string(id_) +
                             " lost its X display '" + display_->name() +
                             "'; close it with rgl.close() and open a new one");
  }
}

void Device::sync() {
  int width = 0, height = 0;
  window_.size(width, height);
  renderer_.sync(scene_, width, height);
}

void Device::changed() {
  requireAlive();
  sync();
  if (!window_.offscreen()) window_.render();
}

void Device::redraw() {
  if (window_.offscreen() || !alive()) return;
  sync();
  window_.render();
}

void Device::dispatchInput(void* xEvent) {
  if (!interactor_ || !alive() || !scene_.viewpoint().interactive) return;
  interactor_->dispatch(xEvent);
}

void Device::resized(int width, int height) {
  window_.noteResized(width, height);
  redraw();
}

void Device::snapshot(const std::string& path, int compression) {
  requireAlive();
  sync();
  window_.render();
  int width = 0, height = 0;
  const std::vector<unsigned char> rgb = window_.readPixels(width, height);
  writePng(path, rgb, width, height, compression);
}

}  // namespace device
}  // namespace rglvtk
