#include "device/Device.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>

#include "base/Interrupt.h"
#include "base/Memory.h"
#include "base/Messages.h"
#include "device/AtomicFile.h"
#include "device/MouseEvents.h"
#include "device/Png.h"
#include "device/PngWriter.h"
#include "device/SnapshotTiles.h"
#include "device/Supersampling.h"
#include "vtk/CameraMatrices.h"

namespace rglvtk {
namespace device {

Device::Device(int id, std::shared_ptr<XDisplay> display, int width, int height, bool offscreen,
               const std::string& interactor)
    : id_(id),
      display_(std::move(display)),
      window_(display_->handle(), width, height, offscreen, "RGL device " + std::to_string(id)) {
  window_.addRenderer(renderer_);
  if (!offscreen) {
    // Navigation may outlive the subscene it began in: an id that is gone
    // reads as a viewpoint that takes no input and changes nothing.
    vtk::Navigation nav;
    nav.subsceneAt = [this](int x, int y) {
      int w = 0, h = 0;
      window_.size(w, h);
      return scene_.subsceneAt(x, y, w, h);
    };
    nav.viewpoint = [this](int id) {
      if (scene_.findSubscene(id) == nullptr) {
        model::Viewpoint none;
        none.interactive = false;
        return none;
      }
      return scene_.viewpointOf(id);
    };
    nav.setViewpoint = [this](int id, const model::Viewpoint& vp) { navigated(id, vp); };
    nav.cameraMoved = [this](int id, const model::CameraPose& pose) {
      if (scene_.findSubscene(id) == nullptr) return;
      const model::Viewpoint vp = scene_.viewpointOf(id);
      if (!vp.interactive) {
        changed();  // the camera goes back to the model's
        return;
      }
      int w = 0, h = 0;
      window_.size(w, h);
      const model::PixelRect r = scene_.pixelViewport(id, w, h);
      navigated(id, model::viewpointForPose(vp, scene_.framingBoundsOf(id), r.width, r.height,
                                            pose));
    };
    nav.modeOf = [this](int id, int button) {
      return mouseModes(id)[static_cast<std::size_t>(button)];
    };
    nav.pixelViewport = [this](int id) {
      int w = 0, h = 0;
      window_.size(w, h);
      if (scene_.findSubscene(id) == nullptr) return model::PixelRect{0, 0, std::max(w, 1), std::max(h, 1)};
      return scene_.pixelViewport(id, w, h);
    };
    nav.userEvent = [this](int id, int button, int kind, int x, int y, int direction) {
      MouseEvent e;
      e.device = id_;
      e.subscene = id;
      e.button = button;
      e.kind = static_cast<MouseEvent::Kind>(kind);
      e.x = x;
      e.y = y;
      e.direction = direction;
      MouseEvents::push(e);
    };
    nav.selection = [this](int id, int kind, double x, double y) {
      if (kind == 3) {
        selection_.state = 4;  // Escape
        return;
      }
      if (selection_.state == 4) return;  // aborted until rgl.select() resets it
      if (kind == 0) {
        selection_.subscene = id;
        selection_.rect = {x, y, x, y};
        selection_.state = 2;
      } else if (kind == 1 && selection_.state == 2) {
        selection_.rect[2] = x;
        selection_.rect[3] = y;
      } else if (kind == 2 && selection_.state == 2) {
        selection_.state = 3;
      }
    };
    interactor_ = std::make_unique<vtk::WindowInteractor>(window_, interactor, renderer_,
                                                          std::move(nav));
    display_->requestCloseMessages(window_.xWindow());
  }
  changed();
}

Device::~Device() { MouseEvents::dropDevice(id_); }

int Device::mouseMaster(int id) const {
  const model::Subscene* s = scene_.findSubscene(id);
  while (s != nullptr && s->parent() != 0 &&
         s->embeddings().mouse == model::Embedding::Inherit) {
    s = scene_.findSubscene(s->parent());
  }
  return s == nullptr ? 0 : s->id();
}

model::MouseModes Device::mouseModes(int id) const {
  auto found = mouseModes_.find(mouseMaster(id));
  if (found == mouseModes_.end()) found = mouseModes_.find(scene_.rootId());
  if (found != mouseModes_.end()) return found->second;
  model::MouseModes navigate;
  navigate.fill(model::MouseMode::Navigate);
  return navigate;
}

void Device::setMouseMode(int id, int button, model::MouseMode mode) {
  if (scene_.findSubscene(id) == nullptr) {
    throw std::invalid_argument("subscene " + std::to_string(id) + " is not in device " +
                                std::to_string(id_));
  }
  if (button < 0 || button >= model::kMouseButtons) {
    throw std::invalid_argument("'button' must be 0 to 4");
  }
  const int master = mouseMaster(id);
  model::MouseModes modes = mouseModes(master);
  modes[static_cast<std::size_t>(button)] = mode;
  mouseModes_[master] = modes;
}

Device::ReleaseOnClose::~ReleaseOnClose() { releaseFreeMemory(); }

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
  if (!window_.offscreen() && !skipRedraw_) {
    window_.render();
    ++renderCount_;
  }
}

void Device::redraw() {
  if (window_.offscreen() || !alive() || skipRedraw_) return;
  sync();
  window_.render();
  ++renderCount_;
}

void Device::setSkipRedraw(bool skip) {
  skipRedraw_ = skip;
  if (!skip) redraw();
}

void Device::renderFrame() {
  sync();
  window_.render();
  ++renderCount_;
  frameCurrent_ = window_.offscreen();
}

void Device::move(int x, int y) {
  requireAlive();
  window_.setPosition(x, y);
}

void Device::resize(int width, int height, const std::string& argument) {
  requireAlive();
  const std::string size = std::to_string(width) + " x " + std::to_string(height);
  if (width < 1 || height < 1) {
    throw std::invalid_argument("'" + argument + "' must give a window of at least 1 x 1 pixels");
  }
  const int limit = window_.maxFrameSize();
  if (limit > 0 && (width > limit || height > limit)) {
    throw std::runtime_error("'" + argument + "' asks for a " + size +
                             " window, larger than the GL renders (at most " +
                             std::to_string(limit) + " pixels a side)");
  }
  int oldWidth = 0, oldHeight = 0;
  window_.size(oldWidth, oldHeight);
  if (width == oldWidth && height == oldHeight) return;
  // The GL's buffers of the new frame, as a supersampled frame of that size
  // costs (device/Supersampling.h).
  requireMemory(kBytesPerSupersampledPixel * width * static_cast<double>(height),
                "a " + size + " window ('" + argument + "')");
  frameCurrent_ = false;
  try {
    window_.setFrameSize(width, height);
    sync();
    // Rendering now makes the GL's buffers follow the size (and says so
    // here if they cannot).
    window_.render();
    ++renderCount_;
    frameCurrent_ = window_.offscreen();
  } catch (...) {
    frameCurrent_ = false;
    window_.setFrameSize(oldWidth, oldHeight);
    try {
      sync();
    } catch (...) {
      // The next change or render syncs again.
    }
    throw;
  }
  releaseFreeMemory();
}

void Device::currentFrame() {
  // An offscreen frame stays in its framebuffer until the next render, so
  // when nothing changed since, it is read as it is. (A shown window's back
  // buffer is undefined after a swap: it is always drawn again.)
  if (!frameCurrent_) renderFrame();
}

void Device::renderNow() {
  requireAlive();
  renderFrame();
  window_.finish();
}

void Device::dispatchInput(void* xEvent) {
  if (!interactor_ || !alive()) return;
  interactor_->dispatch(xEvent);
}

void Device::navigated(int id, const model::Viewpoint& vp) {
  const model::Subscene* s = scene_.findSubscene(id);
  if (s == nullptr) return;
  scene_.updateViewpoint(id, vp);
  // rgl's par3d("listeners"): the subscenes that move with this one.
  for (int other : s->listeners()) {
    if (other != id && scene_.findSubscene(other) != nullptr) scene_.updateViewpoint(other, vp);
  }
  changed();
}

void Device::resized(int width, int height) {
  frameCurrent_ = false;
  window_.noteResized(width, height);
  redraw();
}

void Device::setQuality(const model::Quality& quality) {
  const model::Quality old = quality_;
  quality_ = quality;
  renderer_.setQuality(quality);
  try {
    changed();
  } catch (...) {
    // Spheres turned into meshes that do not fit in memory, say: the device
    // keeps the quality it had.
    quality_ = old;
    renderer_.setQuality(old);
    try {
      sync();
    } catch (...) {
      // The next change or render syncs again.
    }
    throw;
  }
  // Said now (rgl.open(), rgl.quality()) rather than at the first snapshot.
  ssaaWarning_.clear();
  if (quality_.antialias == model::Quality::AntiAlias::Ssaa && window_.offscreen()) {
    supersamplingFactor(tileSide(0));
  }
}

int Device::tileSide(int requested) {
  const int side = requested > 0 ? requested : kSnapshotTileSide;
  const int limit = window_.maxFrameSize();
  return limit > 0 ? std::min(side, limit) : side;
}

int Device::supersamplingFactor(int tileSide) {
  int width = 0, height = 0;
  window_.size(width, height);
  std::string why;
  const int factor = device::supersamplingFactor(quality_.ssaaFactor, width, height, tileSide,
                                                 availableMemory(), why);
  if (!why.empty() && why != ssaaWarning_) pushMessage(why);
  ssaaWarning_ = why;
  return factor;
}

std::vector<unsigned char> Device::supersampled(int factor, int tileSide, int& width,
                                                int& height) {
  // Render k times larger (offscreen, so the window does not change on
  // screen), with pixel sizes scaled to match, tile by tile
  // (device/SnapshotTiles.h), each tile averaged down into the picture as
  // it is read: the GL holds one tile, and only the picture is held whole.
  frameCurrent_ = false;  // the framebuffer is about to hold the large frame
  window_.size(width, height);
  const SnapshotTiling tiling =
      tileSnapshot(width, height, factor, tileSide, tileMargin(scene_, factor, tileSide));
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
  struct Restore {
    Device& d;
    int w, h;
    ~Restore() {
      d.renderer_.endTiles();
      d.renderer_.setPixelScale(1.0);
      d.window_.setFrameSize(w, h);
      d.sync();
      // Rendering at the window's size shrinks the GL's buffers back to it
      // now (they follow the size only when next drawn); the frame is then
      // the current scene's.
      d.window_.render();
      d.frameCurrent_ = true;
      releaseFreeMemory();
    }
  } restore{*this, width, height};
  window_.setFrameSize(tiling.frameWidth, tiling.frameHeight);
  renderer_.setPixelScale(factor);
  // The subscenes' viewports and cameras are the whole large frame's; each
  // tile shows its part of them.
  renderer_.sync(scene_, width * factor, height * factor);
  std::vector<unsigned char> block;
  for (const SnapshotTile& t : tiling.tiles) {
    // Between tiles Ctrl-C stops the snapshot (a 5461^2 window at 3x takes
    // 289 tiles, about 40 s): Restore puts the device back as it was, and
    // no file is written.
    if (interruptRequested()) throw Interrupted();
    if (!tiling.single()) {
      renderer_.showTile(t.renderX, t.renderY, tiling.frameWidth, tiling.frameHeight);
    }
    window_.render();
    int frameW = 0, frameH = 0;
    window_.size(frameW, frameH);
    if (frameW != tiling.frameWidth || frameH != tiling.frameHeight) {
      throw std::runtime_error("the supersampled frame has the wrong size");
    }
    block.resize(static_cast<std::size_t>(t.keepWidth) * t.keepHeight * 3);
    window_.readRgb(t.keepX - t.renderX, t.keepY - t.renderY, t.keepWidth, t.keepHeight,
                    block.data());
    downsampleInto(block.data(), t.keepWidth, t.keepHeight, factor, rgb.data(), width,
                   t.keepX / factor, t.keepY / factor);
  }
  return rgb;
}

void Device::snapshot(const std::string& path, int compression, int tileSide) {
  requireAlive();
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const bool ssaa =
      quality_.antialias == model::Quality::AntiAlias::Ssaa && window_.offscreen();
  const int side = ssaa ? this->tileSide(tileSide) : 0;
  const int factor = ssaa ? supersamplingFactor(side) : 1;
  if (factor > 1) {
    rgb = supersampled(factor, side, width, height);
  } else {
    currentFrame();
    rgb = window_.readPixels(width, height);
  }
  // Encoded and written while R goes on (device/PngWriter.h): the frame's
  // buffer moves to the writer, no copy.
  PngWriter::write(path, std::move(rgb), width, height,
                   compression < 0 ? quality_.pngLevel : compression);
}

namespace {

// GL2PS's TeX output includes the picture's graphics by the name it wrote
// the file under: point it at the name the file gets (without extension, as
// LaTeX's \includegraphics wants it).
void retargetTexInclude(const std::string& file, const std::string& written,
                        const std::string& final) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  in.close();
  std::string s = text.str();
  const std::string stem =
      final.size() > 4 && final.compare(final.size() - 4, 4, ".tex") == 0
          ? final.substr(0, final.size() - 4)
          : final;
  const std::string from = "{" + written + "}";
  const std::size_t at = s.find(from);
  if (at == std::string::npos) return;
  s.replace(at, from.size(), "{" + stem + "}");
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << s;
  out.flush();
  if (!out) throw std::runtime_error("rewriting the TeX file failed (a full disk?)");
}

// GL2PS (through VTK's exporter) reports no write error: a full disk or a
// file-size limit leaves a truncated file that looks written. Each format
// ends with a marker GL2PS writes last; without it the file is incomplete.
bool endsAsWritten(const std::string& file, vtk::VectorFormat format) {
  // PostScript, EPS and PDF end with "%%EOF".
  const char* marker = "%%EOF";
  if (format == vtk::VectorFormat::Svg) marker = "</svg>";
  if (format == vtk::VectorFormat::Tex) marker = "\\end{picture}";
  std::ifstream in(file, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (!in || size <= 0) return false;
  const std::streamoff tail = std::min<std::streamoff>(size, 64);
  std::string last(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(&last[0], tail);
  return in && last.find(marker) != std::string::npos;
}

}  // namespace

Device::Pixels Device::pixels(int x, int y, int width, int height, bool color, bool depth) {
  requireAlive();
  currentFrame();
  Pixels out;
  if (color) out.rgba = window_.readRgba(x, y, width, height);
  if (depth) out.depth = window_.readDepth(x, y, width, height);
  return out;
}

model::Projection Device::projection() const {
  int width = 0, height = 0;
  window_.size(width, height);
  const model::PixelRect r = scene_.pixelViewport(scene_.currentId(), width, height);
  model::Projection p = model::projectionOf(
      model::frameCamera(scene_.viewpoint(), scene_.framingBounds(), r.width, r.height), r.width,
      r.height);
  p.viewport = {r.x, r.y, r.width, r.height};
  return p;
}

void Device::postscript(const std::string& path, vtk::VectorFormat format, bool text) {
  requireAlive();
  const std::string suffix = std::string(".") + vtk::vectorExtension(format);
  AtomicFile out(path, "the vector graphics", "filename", AtomicFile::Staging::Named, suffix);
  const std::string& temporary = out.temporaryPath();
  const std::string prefix = temporary.substr(0, temporary.size() - suffix.size());
  {
    // The export reads the shapes' triangles: sphere imposters have none
    // (they are squares ray-cast per pixel), so it draws spheres as meshes;
    // and FXAA would only blur the raster background. The device's own
    // settings come back whatever happens.
    sync();
    const vtk::SceneRenderer::Pipeline pipe = renderer_.pipeline();
    model::Quality exportQuality = quality_;
    bool swap = false;
    if (quality_.spheres == model::Quality::Spheres::Imposter &&
        pipe.sphereImposters > 0) {
      exportQuality.spheres = model::Quality::Spheres::Mesh;
      swap = true;
    }
    if (quality_.antialias == model::Quality::AntiAlias::Fxaa) {
      exportQuality.antialias = model::Quality::AntiAlias::Off;
      swap = true;
    }
    struct Restore {
      Device& d;
      bool active;
      ~Restore() {
        if (!active) return;
        try {
          d.renderer_.setQuality(d.quality_);
          d.sync();
        } catch (...) {
          // The next change or render syncs again.
        }
      }
    } restore{*this, swap};
    if (swap) renderer_.setQuality(exportQuality);
    // The exporter takes the shapes' geometry as last rendered, and renders
    // the frame its own way: afterwards it is not the device's frame.
    renderFrame();
    frameCurrent_ = false;
    vtk::exportVector(window_, renderer_, prefix, format, text);
  }
  // The exporter's last render drew the window without the shapes.
  if (!window_.offscreen()) window_.render();
  if (format == vtk::VectorFormat::Tex) {
    try {
      retargetTexInclude(temporary, prefix, path);
    } catch (const std::runtime_error& e) {
      out.fail(e.what());
    }
  }
  struct stat written {};
  if (stat(temporary.c_str(), &written) != 0 || written.st_size == 0) {
    out.fail("VTK's GL2PS exporter wrote nothing");
  }
  if (!endsAsWritten(temporary, format)) {
    out.fail("the file was cut short while it was written (a full disk or a file size limit?)");
  }
  out.commit();
}

void Device::bringToTop() {
  requireAlive();
  if (window_.offscreen()) return;
  display_->raise(window_.xWindow());
}

void Device::vtkCameraMatrices(std::array<double, 16>& model, std::array<double, 16>& proj) {
  sync();
  vtk::cameraMatrices(renderer_, model, proj);
}

}  // namespace device
}  // namespace rglvtk
