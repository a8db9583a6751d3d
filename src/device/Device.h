#pragma once
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "device/XDisplay.h"
#include "model/MouseModes.h"
#include "model/Projection.h"
#include "model/Quality.h"
#include "model/Scene.h"
#include "vtk/RenderWindow.h"
#include "vtk/SceneRenderer.h"
#include "vtk/VectorExport.h"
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
  // interactor (which ignores subscenes whose viewpoint is not interactive).
  void dispatchInput(void* xEvent);
  // The window manager gave the shown window a new size.
  void resized(int width, int height);
  // par3d(windowRect = ): gives the window (shown or offscreen) a new size,
  // over which the subscenes' viewports (fractions) are laid out again, and
  // draws it. Sizes the GL cannot render or the memory cannot hold throw
  // std::runtime_error naming `argument`, before anything changed; a size
  // that fails to render puts the old one back.
  void resize(int width, int height, const std::string& argument);
  // par3d(windowRect = )'s left and top: moves a shown window there (the
  // window manager may not); nothing for offscreen devices.
  void move(int x, int y);
  // rgl's par3d("skipRedraw"): while true a shown window is not drawn
  // again as the scene changes (snapshots and read-backs still render);
  // false draws it now.
  void setSkipRedraw(bool skip);
  bool skipRedraw() const { return skipRedraw_; }
  // How often the window was drawn (for the tests of skipRedraw).
  unsigned long renderCount() const { return renderCount_; }
  const model::Quality& quality() const { return quality_; }
  void setQuality(const model::Quality& quality);
  // Render now and write the frame to `path` as PNG.
  // compression < 0: the device's quality setting. A supersampled frame is
  // rendered in tiles of at most `tileSide` pixels a side (0:
  // kSnapshotTileSide; the tests force small ones).
  void snapshot(const std::string& path, int compression, int tileSide = 0);

  // --- classic RGL's read-backs and exports (rgl.pixels() and friends) ----
  // A block of the frame (bottom-left origin, inside the window), rendered
  // first unless the offscreen frame is current: RGBA bytes (`color`) and
  // depth values in [0, 1] (`depth`), rows bottom first. Never supersampled.
  struct Pixels {
    std::vector<unsigned char> rgba;
    std::vector<float> depth;
  };
  Pixels pixels(int x, int y, int width, int height, bool color, bool depth);
  // The model camera's modelview and projection matrices and the viewport.
  model::Projection projection() const;
  // Writes the scene as vector graphics to `path`, whole or not at all.
  // Sphere imposters do not survive GL2PS: the export draws spheres as
  // meshes, and puts the device's quality back afterwards.
  void postscript(const std::string& path, vtk::VectorFormat format, bool text);
  // Raises a shown window above the others; nothing for offscreen devices.
  void bringToTop();
  // --- rgl's mouse modes and selection (par3d("mouseMode"), rgl.select()) --
  // The subscene whose mouse handlers `id` uses: up its "inherit" mouse
  // embeddings, as rgl does.
  int mouseMaster(int id) const;
  // The modes subscene `id` uses: its master's, else the root's, else the
  // device's own navigation for every button.
  model::MouseModes mouseModes(int id) const;
  // Sets the master's mode of one button (0 to 4). Throws for an unknown id.
  void setMouseMode(int id, int button, model::MouseMode mode);
  // rgl's selection states: 1 none, 2 dragging, 3 done, 4 aborted.
  struct Selection {
    int state = 1;
    int subscene = 0;
    std::array<double, 4> rect{0, 0, 0, 0};  // x0, y0, x1, y1: viewport fractions
  };
  const Selection& selection() const { return selection_; }
  void setSelectionState(int state) { selection_.state = state; }

  // VTK's camera matrices, row-major (for tests against projection()).
  void vtkCameraMatrices(std::array<double, 16>& model, std::array<double, 16>& proj);

 private:
  // The mouse moved the viewpoint of subscene `id` (and its listeners).
  void navigated(int id, const model::Viewpoint& vp);
  void sync();
  // Sync and render; the offscreen frame is then current (frameCurrent_).
  void renderFrame();
  // Renders unless the offscreen frame already shows the current scene.
  void currentFrame();
  std::vector<unsigned char> supersampled(int factor, int tileSide, int& width, int& height);
  // The side of a supersampled snapshot's tiles: `requested` (0: the
  // default), at most what the GL renders.
  int tileSide(int requested);
  // The supersampling factor snapshots can use now (1: none); warns once
  // for each reduced factor and size.
  int supersamplingFactor(int tileSide);

  // Destroyed last, after the window and its GL buffers: gives the freed
  // heap back to the system when a device closes.
  struct ReleaseOnClose {
    ~ReleaseOnClose();
  } releaseOnClose_;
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
  // The last warning about a reduced supersampling factor, not repeated.
  std::string ssaaWarning_;
  bool skipRedraw_ = false;
  unsigned long renderCount_ = 0;
  // Mouse modes by master subscene id; a subscene without an entry uses the root's.
  std::map<int, model::MouseModes> mouseModes_;
  Selection selection_;
};

}  // namespace device
}  // namespace rglvtk
