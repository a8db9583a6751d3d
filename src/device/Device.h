#pragma once
#include <memory>
#include <string>

#include "device/XDisplay.h"
#include "model/Quality.h"
#include "model/Scene.h"
#include "vtk/RenderWindow.h"
#include "vtk/SceneRenderer.h"
#include "vtk/WindowInteractor.h"

namespace rglvtk {
namespace device {

// One RGL device (thesis 5.6.2): a scene, the renderer that mirrors it and
// the window it is drawn in.
class Device {
 public:
  // `interactor` names the mouse navigation of a shown window (see
  // vtk::WindowInteractor); offscreen devices have none.
  Device(int id, std::shared_ptr<XDisplay> display, int width, int height, bool offscreen,
         const std::string& interactor);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  int id() const { return id_; }
  model::Scene& scene() { return scene_; }
  const model::Scene& scene() const { return scene_; }
  bool offscreen() const { return window_.offscreen(); }
  unsigned long xWindow() const { return window_.xWindow(); }
  // Whether the X server this device's window lives on is still there.
  bool alive() const { return display_->alive(); }
  // Throws when the device's X server has gone away.
  void requireAlive() const;

  void size(int& width, int& height) const { window_.size(width, height); }
  std::size_t actorCount() const { return renderer_.actorCount(); }
  using PipelineInfo = vtk::SceneRenderer::Pipeline;
  PipelineInfo pipeline() const { return renderer_.pipeline(); }

  // Call after every change of the scene: a shown window redraws now, an
  // offscreen one when it is next read.
  void changed();
  // Redraw a shown window (expose, resize).
  void redraw();
  // Render the current scene now, shown or offscreen, and wait until the GL
  // has finished it: what a snapshot does before its read-back. For timing.
  void renderNow();
  // Mouse and keyboard input of the shown window (an XEvent*), for the
  // interactor; ignored while the viewpoint is not interactive.
  void dispatchInput(void* xEvent);
  // The window manager gave the shown window a new size.
  void resized(int width, int height);
  const model::Quality& quality() const { return quality_; }
  void setQuality(const model::Quality& quality);
  // Render now and write the frame to `path` as PNG.
  // compression < 0: the device's quality setting.
  void snapshot(const std::string& path, int compression);

 private:
  void sync();
  // Sync and render; the offscreen frame is then current (frameCurrent_).
  void renderFrame();
  std::vector<unsigned char> supersampled(int factor, int& width, int& height);

  int id_;
  std::shared_ptr<XDisplay> display_;  // first member: outlives the window
  model::Scene scene_;
  model::Quality quality_;
  vtk::SceneRenderer renderer_;  // declared before window_: outlives it
  vtk::RenderWindow window_;
  std::unique_ptr<vtk::WindowInteractor> interactor_;  // after window_: goes first
  // The offscreen framebuffer holds the current scene as last rendered:
  // a snapshot need not render it again.
  bool frameCurrent_ = false;
};

}  // namespace device
}  // namespace rglvtk
