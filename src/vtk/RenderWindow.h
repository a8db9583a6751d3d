#pragma once
#include <memory>
#include <string>
#include <vector>

class vtkRenderWindow;

namespace rglvtk {
namespace vtk {

class SceneRenderer;

// One VTK OpenGL window on an X display the caller already opened and checked
// (see device/XDisplay): VTK's own display handling calls abort() when the
// display is missing or lacks GLX, so VTK never opens a connection itself.
class RenderWindow {
 public:
  RenderWindow(void* xDisplay, int width, int height, bool offscreen,
               const std::string& title);
  ~RenderWindow();
  RenderWindow(const RenderWindow&) = delete;
  RenderWindow& operator=(const RenderWindow&) = delete;

  void addRenderer(SceneRenderer& renderer);
  void render();
  // Block until the GL has executed everything queued (llvmpipe renders
  // asynchronously after Render() returns).
  void finish();

  // The rendered frame as tightly packed RGB rows, bottom row first.
  std::vector<unsigned char> readPixels(int& width, int& height);
  // A block of the rendered frame, `width` x `height` pixels from (x, y)
  // (bottom-left origin), inside the frame, into `out` (width * height * 3
  // bytes), tightly packed RGB rows, bottom first: one tile of a large
  // supersampled frame, read without a copy.
  void readRgb(int x, int y, int width, int height, unsigned char* out);
  // The largest frame side the GL can render offscreen: the least of
  // GL_MAX_RENDERBUFFER_SIZE, GL_MAX_VIEWPORT_DIMS and GL_MAX_TEXTURE_SIZE
  // (queried once; 0 if the GL would not say).
  int maxFrameSize();
  // A block of the rendered frame, `width` x `height` pixels from (x, y)
  // (bottom-left origin), inside the window: RGBA bytes, or depth values in
  // [0, 1] (1 where nothing was drawn); rows bottom first.
  std::vector<unsigned char> readRgba(int x, int y, int width, int height);
  std::vector<float> readDepth(int x, int y, int width, int height);

  void setSize(int width, int height);
  // The size of the frame VTK renders offscreen, leaving the (hidden) X
  // window as it is: a supersampled frame then costs no X drawable of its
  // size. Offscreen windows only; setSize() for the others.
  void setFrameSize(int width, int height);
  void size(int& width, int& height) const;
  // Moves a shown window's top-left corner to (x, y) on the screen; the
  // window manager may place it elsewhere. Nothing for offscreen windows.
  void setPosition(int x, int y);
  // The X server already resized the window; only tell VTK.
  void noteResized(int width, int height);
  bool offscreen() const;
  // X window id, 0 for none; used to route X events to their device.
  unsigned long xWindow() const;
  // For the other classes of this layer (the interactor).
  vtkRenderWindow* vtkWindow() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtk
}  // namespace rglvtk
