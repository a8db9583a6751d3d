#include "vtk/RenderWindow.h"

#include <algorithm>
#include <stdexcept>

#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtk_glew.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXOpenGLRenderWindow.h>

#include "vtk/SceneRenderer.h"

namespace rglvtk {
namespace vtk {

struct RenderWindow::Impl {
  vtkSmartPointer<vtkXOpenGLRenderWindow> window;
  bool offscreen = false;
  int maxFrameSize = -1;  // not yet queried
};

RenderWindow::RenderWindow(void* xDisplay, int width, int height, bool offscreen,
                           const std::string& title)
    : impl_(std::make_unique<Impl>()) {
  if (xDisplay == nullptr) throw std::runtime_error("no X display connection");
  vtkSmartPointer<vtkRenderWindow> generic = vtkSmartPointer<vtkRenderWindow>::New();
  impl_->window = vtkXOpenGLRenderWindow::SafeDownCast(generic);
  if (!impl_->window) {
    // The object factory was not initialised (see vtk/ModuleInit.cpp).
    throw std::runtime_error(std::string("VTK created a ") + generic->GetClassName() +
                             " instead of an OpenGL X render window");
  }
  vtkXOpenGLRenderWindow* w = impl_->window;
  w->SetDisplayId(xDisplay);
  // Under Mesa's llvmpipe, multisampling makes depth peeling drop translucent
  // geometry and FXAA render black; anti-aliasing is done by other means.
  w->SetMultiSamples(0);
  w->SetOffScreenRendering(offscreen ? 1 : 0);
  w->SetSize(width, height);
  w->SetWindowName(title.c_str());
  impl_->offscreen = offscreen;
  w->Initialize();
}

RenderWindow::~RenderWindow() {
  if (impl_ && impl_->window) {
    impl_->window->GetRenderers()->RemoveAllItems();
    // Releases the GL context and the X window; the display stays open because
    // VTK did not open it.
    impl_->window->Finalize();
  }
}

void RenderWindow::addRenderer(SceneRenderer& renderer) { renderer.attach(impl_->window); }

void RenderWindow::render() { impl_->window->Render(); }

void RenderWindow::finish() { impl_->window->WaitForCompletion(); }

std::vector<unsigned char> RenderWindow::readPixels(int& width, int& height) {
  const int* size = impl_->window->GetSize();
  width = size[0];
  height = size[1];
  if (width <= 0 || height <= 0) throw std::runtime_error("the window has no pixels");
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3u;
  std::vector<unsigned char> rgb(n);
  // VTK reads straight into our buffer (save = 1: VTK must not free it).
  vtkNew<vtkUnsignedCharArray> data;
  data->SetNumberOfComponents(3);
  data->SetArray(rgb.data(), static_cast<vtkIdType>(n), 1);
  // Read from the back buffer VTK just rendered into (front = 0): the front
  // buffer of a mapped window may be covered by other windows.
  if (impl_->window->GetPixelData(0, 0, width - 1, height - 1, 0, data, 0) == VTK_ERROR) {
    throw std::runtime_error("reading the rendered pixels back failed");
  }
  if (data->GetPointer(0) != rgb.data()) {
    // VTK reallocated after all; copy what it read.
    if (static_cast<std::size_t>(data->GetNumberOfValues()) < n) {
      throw std::runtime_error("the pixel read-back returned too few values");
    }
    std::copy(data->GetPointer(0), data->GetPointer(0) + n, rgb.begin());
  }
  return rgb;
}

int RenderWindow::maxFrameSize() {
  if (impl_->maxFrameSize >= 0) return impl_->maxFrameSize;
  vtkXOpenGLRenderWindow* w = impl_->window;
  w->MakeCurrent();
  vtkOpenGLState* state = w->GetState();
  if (state == nullptr) return 0;
  GLint renderbuffer = 0, texture = 0;
  GLint viewport[2] = {0, 0};
  state->vtkglGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  state->vtkglGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  state->vtkglGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  int limit = 0;
  for (GLint v : {renderbuffer, texture, viewport[0], viewport[1]}) {
    if (v > 0) limit = limit == 0 ? v : std::min(limit, static_cast<int>(v));
  }
  impl_->maxFrameSize = limit;
  return limit;
}

namespace {

void checkBlock(vtkRenderWindow* w, int x, int y, int width, int height) {
  const int* size = w->GetSize();
  if (x < 0 || y < 0 || width <= 0 || height <= 0 || x + width > size[0] ||
      y + height > size[1]) {
    throw std::invalid_argument("the pixel block lies outside the window");
  }
}

}  // namespace

void RenderWindow::readRgb(int x, int y, int width, int height, unsigned char* out) {
  checkBlock(impl_->window, x, y, width, height);
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3u;
  // VTK reads straight into `out` (save = 1: VTK must not free it), from the
  // back buffer it rendered into (front = 0), as readPixels().
  vtkNew<vtkUnsignedCharArray> data;
  data->SetNumberOfComponents(3);
  data->SetArray(out, static_cast<vtkIdType>(n), 1);
  if (impl_->window->GetPixelData(x, y, x + width - 1, y + height - 1, 0, data, 0) ==
      VTK_ERROR) {
    throw std::runtime_error("reading the rendered pixels back failed");
  }
  if (data->GetPointer(0) != out) {
    if (static_cast<std::size_t>(data->GetNumberOfValues()) < n) {
      throw std::runtime_error("the pixel read-back returned too few values");
    }
    std::copy(data->GetPointer(0), data->GetPointer(0) + n, out);
  }
}

std::vector<unsigned char> RenderWindow::readRgba(int x, int y, int width, int height) {
  checkBlock(impl_->window, x, y, width, height);
  vtkNew<vtkUnsignedCharArray> data;
  // The back buffer VTK rendered into, as readPixels().
  if (impl_->window->GetRGBACharPixelData(x, y, x + width - 1, y + height - 1, 0, data, 0) ==
      VTK_ERROR) {
    throw std::runtime_error("reading the rendered pixels back failed");
  }
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u;
  if (static_cast<std::size_t>(data->GetNumberOfValues()) < n) {
    throw std::runtime_error("the pixel read-back returned too few values");
  }
  return std::vector<unsigned char>(data->GetPointer(0), data->GetPointer(0) + n);
}

std::vector<float> RenderWindow::readDepth(int x, int y, int width, int height) {
  checkBlock(impl_->window, x, y, width, height);
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<float> depth(n);
  if (impl_->window->GetZbufferData(x, y, x + width - 1, y + height - 1, depth.data()) ==
      VTK_ERROR) {
    throw std::runtime_error("reading the depth buffer back failed");
  }
  return depth;
}

void RenderWindow::setSize(int width, int height) { impl_->window->SetSize(width, height); }

void RenderWindow::setFrameSize(int width, int height) {
  if (impl_->offscreen) {
    impl_->window->SetSizeNoXResize(width, height);
  } else {
    impl_->window->SetSize(width, height);
  }
}

void RenderWindow::size(int& width, int& height) const {
  const int* s = impl_->window->GetSize();
  width = s[0];
  height = s[1];
}

void RenderWindow::setPosition(int x, int y) {
  if (!impl_->offscreen) impl_->window->SetPosition(x, y);
}

void RenderWindow::noteResized(int width, int height) {
  if (width > 0 && height > 0) impl_->window->SetSizeNoXResize(width, height);
}

bool RenderWindow::offscreen() const { return impl_->offscreen; }

vtkRenderWindow* RenderWindow::vtkWindow() const { return impl_->window; }

unsigned long RenderWindow::xWindow() const {
  return static_cast<unsigned long>(impl_->window->GetWindowId());
}

}  // namespace vtk
}  // namespace rglvtk
