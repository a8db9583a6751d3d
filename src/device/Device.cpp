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
  frameCurrent_ = false;
  requireAlive();
  sync();
  if (!window_.offscreen()) window_.render();
}

void Device::redraw() {
  if (window_.offscreen() || !alive()) return;
  sync();
  window_.render();
}

void Device::renderFrame() {
  sync();
  window_.render();
  frameCurrent_ = window_.offscreen();
}

void Device::renderNow() {
  requireAlive();
  renderFrame();
  window_.finish();
}

void Device::dispatchInput(void* xEvent) {
  if (!interactor_ || !alive() || !scene_.viewpoint().interactive) return;
  interactor_->dispatch(xEvent);
}

void Device::resized(int width, int height) {
  frameCurrent_ = false;
  window_.noteResized(width, height);
  redraw();
}

void Device::setQuality(const model::Quality& quality) {
  quality_ = quality;
  renderer_.setQuality(quality);
  changed();
}

std::vector<unsigned char> Device::supersampled(int factor, int& width, int& height) {
  // Render k times larger (offscreen, so the window does not change on
  // screen), with pixel sizes scaled to match, and average k x k blocks.
  frameCurrent_ = false;  // the framebuffer is about to hold the large frame
  window_.size(width, height);
  struct Restore {
    Device& d;
    int w, h;
    ~Restore() {
      d.renderer_.setPixelScale(1.0);
      d.window_.setSize(w, h);
      d.sync();
    }
  } restore{*this, width, height};
  window_.setSize(width * factor, height * factor);
  renderer_.setPixelScale(factor);
  sync();
  window_.render();
  int bigW = 0, bigH = 0;
  const std::vector<unsigned char> big = window_.readPixels(bigW, bigH);
  if (bigW != width * factor || bigH != height * factor) {
    throw std::runtime_error("the supersampled frame has the wrong size");
  }
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
  const int n = factor * factor;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < factor; ++dy) {
          const unsigned char* row =
              big.data() + (static_cast<std::size_t>(y * factor + dy) * bigW + x * factor) * 3;
          for (int dx = 0; dx < factor; ++dx) sum += row[dx * 3 + c];
        }
        rgb[(static_cast<std::size_t>(y) * width + x) * 3 + c] =
            static_cast<unsigned char>((sum + n / 2) / n);
      }
    }
  }
  return rgb;
}

void Device::snapshot(const std::string& path, int compression) {
  requireAlive();
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  if (quality_.antialias == model::Quality::AntiAlias::Ssaa && window_.offscreen()) {
    rgb = supersampled(quality_.ssaaFactor, width, height);
  } else {
    // An offscreen frame stays in its framebuffer until the next render, so
    // when nothing changed since, it is read as it is. (A shown window's back
    // buffer is undefined after a swap: it is always drawn again.)
    if (!frameCurrent_) renderFrame();
    rgb = window_.readPixels(width, height);
  }
  writePng(path, rgb, width, height, compression < 0 ? quality_.pngLevel : compression);
}

}  // namespace device
}  // namespace rglvtk
