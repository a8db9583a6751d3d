// The only C++ file that knows R. Every function converts its arguments,
// calls the device layer and returns; Rcpp's generated wrappers catch every
// C++ exception (std::bad_alloc included) and turn it into an R error.
// Arguments arrive checked by R/checks.R; the checks here only guard the C++
// layer against misuse of the internal functions.
#include <algorithm>
#include <Rcpp.h>
#include <R_ext/eventloop.h>
// R_interrupts_pending: what R's SIGINT handler sets (declared here in R's API).
#include <R_ext/GraphicsEngine.h>

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "base/FileKind.h"
#include "base/Interrupt.h"
#include "base/Memory.h"
#include "base/Messages.h"
#include "device/DeviceManager.h"
#include "device/EventLoop.h"
#include "device/MouseEvents.h"
#include "device/Png.h"
#include "device/PngWriter.h"
#include "device/SnapshotTiles.h"
#include "device/Supersampling.h"
#include "device/TextureCache.h"
#include "device/WholeFile.h"
#include "device/XDisplay.h"
#include "export/Encoding.h"
#include "export/GltfWriter.h"
#include "export/MeshWriters.h"
#include "io/ObjReader.h"
#include "io/PlyReader.h"
#include "io/StlReader.h"
#include "model/AbcLines.h"
#include "model/CameraLimits.h"
#include "model/Describe.h"
#include "model/DrawnGeometry.h"
#include "model/Lighting.h"
#include "model/Mesh.h"
#include "model/Names.h"
#include "model/ShapeAttributes.h"
#include "model/ShapeColors.h"
#include "model/ShapeSprites.h"
#include "model/Planes.h"
#include "model/Primitive.h"
#include "model/MouseModes.h"
#include "model/Picking.h"
#include "model/Scene.h"
#include "model/ShapeVertices.h"
#include "model/Spheres.h"
#include "model/Sprites.h"
#include "model/Surface.h"
#include "model/Texts.h"
#include "vtk/GlyphLayout.h"
#include "vtk/PointCulling.h"
#include "vtk/VtkMessageSink.h"
#include "vtk/XmlExport.h"

using rglvtk::device::DeviceManager;
using rglvtk::device::EventLoop;
using rglvtk::device::PendingEvents;

namespace {

using rglvtk::model::Color;
using rglvtk::model::FaceStyle;
using rglvtk::model::ShapeKind;
using rglvtk::model::StackType;
using rglvtk::model::parse;

DeviceManager& manager() { return DeviceManager::instance(); }

// Changes the scene with `change`, then shows it; if showing fails, `undo`
// puts the scene back, so a failed call leaves it as it was.
template <typename Change, typename Undo>
int replaceAndShow(rglvtk::device::Device& device, Change change, Undo undo) {
  const int id = change(device.scene());
  try {
    device.changed();
  } catch (...) {
    undo(device.scene());
    throw;
  }
  return id;
}

// Pushes onto a stack; undone by popping it again.
template <typename Push>
int pushAndShow(rglvtk::device::Device& device, StackType type, Push push) {
  return replaceAndShow(device, push, [type](rglvtk::model::Scene& scene) { scene.pop(type); });
}

// Arguments R recycled to one length; a mismatch is a misuse of the
// internal function.
void requireSameLength(std::initializer_list<R_xlen_t> sizes, const char* names) {
  for (R_xlen_t n : sizes) {
    if (n != *sizes.begin()) {
      throw std::invalid_argument(std::string(names) + " must have the same length");
    }
  }
}

// The guard of long work. std::bad_alloc says only "std::bad_alloc": say
// what ran out (large requests are refused before they start,
// base/Memory.h; this is for what the estimate missed). Ctrl-C seen between
// the work's steps (base/Interrupt.h) is R's interrupt, raised once the
// work has put everything back: Rcpp turns InterruptedException into
// Rf_onintr().
template <typename F>
auto guarded(const char* what, F f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    throw std::runtime_error(std::string("not enough memory for ") + what +
                             ": an allocation failed (std::bad_alloc)");
  } catch (const rglvtk::Interrupted&) {
    throw Rcpp::internal::InterruptedException();
  }
}

// Whether Ctrl-C is waiting: the flag R's handler sets, read without
// running R's event processing (which could run R code inside our work).
// The flag stays set; Rf_onintr() clears it when the interrupt is raised.
bool rInterruptPending() { return R_interrupts_pending != 0 && !R_interrupts_suspended; }

// Pushes a shape onto the current device's current subscene and shows it.
int addShape(std::shared_ptr<const rglvtk::model::Shape> shape) {
  return pushAndShow(manager().currentDevice(), StackType::Shapes,
                     [&](rglvtk::model::Scene& scene) { return scene.pushShape(shape); });
}

Color toColor(const Rcpp::NumericVector& rgb) {
  if (rgb.size() < 3) throw std::invalid_argument("a colour needs 3 components");
  return Color{rgb[0], rgb[1], rgb[2], 1.0};
}

rglvtk::model::Material toMaterial(const Rcpp::List& m) {
  rglvtk::model::Material out;
  out.lit = Rcpp::as<bool>(m["lit"]);
  out.ambient = toColor(m["ambient"]);
  out.specular = toColor(m["specular"]);
  out.emission = toColor(m["emission"]);
  out.shininess = Rcpp::as<double>(m["shininess"]);
  out.smooth = Rcpp::as<bool>(m["smooth"]);
  out.texture = Rcpp::as<std::string>(m["texture"]);
  out.front = parse<FaceStyle>(Rcpp::as<std::string>(m["front"]), "front");
  out.back = parse<FaceStyle>(Rcpp::as<std::string>(m["back"]), "back");
  out.size = Rcpp::as<double>(m["size"]);
  out.fog = Rcpp::as<bool>(m["fog"]);
  out.textype = parse<rglvtk::model::TexType>(Rcpp::as<std::string>(m["textype"]), "textype");
  out.texmipmap = Rcpp::as<bool>(m["texmipmap"]);
  out.texminfilter =
      parse<rglvtk::model::TexFilter>(Rcpp::as<std::string>(m["texminfilter"]), "texminfilter");
  out.texmagfilter =
      parse<rglvtk::model::TexFilter>(Rcpp::as<std::string>(m["texmagfilter"]), "texmagfilter");
  // rgl 1.x's tag (absent from materials made before tags were stored).
  if (m.containsElementNamed("tag")) out.tag = Rcpp::as<std::string>(m["tag"]);
  // --- rgl's depth_test, depth_mask, blend, polygon_offset (helper "sprites"):
  // only the *3d functions give them; the classic rgl.* material keeps the defaults.
  if (m.containsElementNamed("depth_test")) {
    rglvtk::model::DrawState& d = out.drawState;
    d.depthTest =
        parse<rglvtk::model::DepthTest>(Rcpp::as<std::string>(m["depth_test"]), "depth_test");
    d.depthMask = Rcpp::as<bool>(m["depth_mask"]);
    const Rcpp::CharacterVector blend = m["blend"];
    d.blendSource = parse<rglvtk::model::BlendFactor>(Rcpp::as<std::string>(blend[0]), "blend");
    d.blendDestination =
        parse<rglvtk::model::BlendFactor>(Rcpp::as<std::string>(blend[1]), "blend");
    const Rcpp::NumericVector offset = m["polygon_offset"];
    d.offsetFactor = offset[0];
    d.offsetUnits = offset[1];
  }
  return out;
}

rglvtk::model::ColorSpec toColorSpec(const Rcpp::NumericMatrix& rgb,
                                     const Rcpp::NumericVector& alpha) {
  rglvtk::model::ColorSpec spec;
  spec.colors.reserve(static_cast<std::size_t>(rgb.ncol()));
  for (int j = 0; j < rgb.ncol(); ++j) {
    spec.colors.push_back(Color{rgb(0, j), rgb(1, j), rgb(2, j), 1.0});
  }
  spec.alphas.assign(alpha.begin(), alpha.end());
  return spec;
}

Rcpp::NumericMatrix matrixToR(const std::array<double, 16>& m) {
  Rcpp::NumericMatrix out(4, 4);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out(r, c) = m[static_cast<std::size_t>(4 * r + c)];
  }
  return out;
}

Rcpp::NumericVector colorToR(const Color& c) { return Rcpp::NumericVector::create(c.r, c.g, c.b); }

// Per axis the corners of its tick edge, counted from 1 as the thesis does; NA for none.
Rcpp::IntegerMatrix axisEdgesToR(const std::array<std::array<int, 2>, 3>& edges) {
  Rcpp::IntegerMatrix out(3, 2);
  for (int a = 0; a < 3; ++a) {
    for (int k = 0; k < 2; ++k) {
      const int v = edges[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)];
      out(a, k) = v < 0 ? NA_INTEGER : v + 1;
    }
  }
  return out;
}

Rcpp::List pipelineToR(const rglvtk::device::Device::PipelineInfo& p) {
  auto n = [](std::size_t v) { return static_cast<double>(v); };
  Rcpp::List passes = Rcpp::List::create(
      Rcpp::Named("translucent") = p.translucent, Rcpp::Named("depth.peeling") = p.depthPeeling,
      Rcpp::Named("peels") = p.peels, Rcpp::Named("occlusion") = p.occlusion,
      Rcpp::Named("fifo") = p.fifo, Rcpp::Named("ordered.surface") = p.orderedSurface,
      Rcpp::Named("fxaa") = p.fxaa, Rcpp::Named("ssaa") = p.ssaa,
      Rcpp::Named("ordered.sprites") = p.orderedSprites,
      Rcpp::Named("background.sphere") = p.backgroundSphere, Rcpp::Named("bbox") = p.bbox,
      Rcpp::Named("snapshot.tiles") = p.snapshotTiles);
  Rcpp::List shapes = Rcpp::List::create(
      Rcpp::Named("fogged.shapes") = n(p.foggedShapes),
      Rcpp::Named("ambient.shaders") = n(p.ambientShaders),
      Rcpp::Named("with.normals") = n(p.shapesWithNormals),
      Rcpp::Named("with.texture.coordinates") = n(p.shapesWithTextureCoordinates),
      Rcpp::Named("view.dependent") = n(p.viewDependentShapes),
      Rcpp::Named("sphere.imposters") = n(p.sphereImposters),
      Rcpp::Named("direct.shapes") = n(p.directShapes));
  // One flat list: passes first, then what the shapes carry.
  for (R_xlen_t i = 0; i < shapes.size(); ++i) {
    passes.push_back(shapes[i], Rcpp::as<std::string>(Rcpp::CharacterVector(shapes.names())[i]));
  }
  return passes;
}

// R's event loop watches the X connection: R calls us when it has data,
// while the prompt waits (device/EventLoop serves the events).
constexpr int kActivity = 0x52474C;  // "RGL": tags our handler in R's list
InputHandler* inputHandler = nullptr;

// R callbacks of the mouse's "user" mode: the events VTK's processing
// queued, handed to R's run_mouse_callbacks() once that processing has
// returned. Evaluated so that no error can jump out of R's input handler;
// run_mouse_callbacks() turns a callback's error into a warning itself. A
// callback that handles events (any rglvtk call does) queues more, which
// the running loop takes: it never re-enters.
bool runningCallbacks = false;

void runMouseCallbacks() {
  if (runningCallbacks || !rglvtk::device::MouseEvents::pending()) return;
  runningCallbacks = true;
  SEXP name = PROTECT(Rf_mkString("rglvtk"));
  SEXP ns = PROTECT(R_FindNamespace(name));
  SEXP call = PROTECT(Rf_lang1(Rf_install("run_mouse_callbacks")));
  int failed = 0;
  SEXP ran = R_tryEvalSilent(call, ns, &failed);
  // An interrupt the callbacks took (R/mouse.R) is pending again, for R to
  // raise outside this input handler: R_tryEval's own context would drop it.
  bool interrupted = false;
  if (!failed && ran != nullptr && ran != R_NilValue) {
    PROTECT(ran);
    SEXP flag = Rf_getAttrib(ran, Rf_install("interrupted"));
    interrupted = Rf_isLogical(flag) && Rf_length(flag) == 1 && LOGICAL(flag)[0] == TRUE;
    UNPROTECT(1);
  }
  UNPROTECT(3);
  runningCallbacks = false;
  if (interrupted) R_interrupts_pending = 1;
}

void onInput(void*) {
  EventLoop::processPending();
  runMouseCallbacks();
}

// Events queued while an API call drained the X connection (rgl.cur(), say)
// leave nothing readable on the socket for onInput(): each queued event
// also writes a byte into a pipe of our own, whose read end R's event loop
// watches like the socket (the prompt, Sys.sleep()), so the callbacks run
// from there. (R_PolledEvents would do it too, but it is not R's API.)
constexpr int kWakeActivity = 0x52474D;
int wakePipe[2] = {-1, -1};
InputHandler* wakeHandler = nullptr;

void wakeHost() {
  if (wakePipe[1] < 0) return;
  const char byte = 1;
  // Non-blocking: a full pipe already wakes the loop.
  ssize_t ignored = write(wakePipe[1], &byte, 1);
  (void)ignored;
}

void onWake(void*) {
  char buffer[64];
  while (read(wakePipe[0], buffer, sizeof buffer) > 0) {
  }
  runMouseCallbacks();
}

void startWaking() {
  if (wakeHandler != nullptr) return;
  if (pipe2(wakePipe, O_NONBLOCK | O_CLOEXEC) != 0) {
    wakePipe[0] = wakePipe[1] = -1;
    return;  // callbacks then wait for the next X event or API call
  }
  wakeHandler = addInputHandler(R_InputHandlers, wakePipe[0], onWake, kWakeActivity);
  rglvtk::device::MouseEvents::setWake(wakeHost);
}

void stopWaking() {
  rglvtk::device::MouseEvents::setWake(nullptr);
  if (wakeHandler != nullptr) {
    removeInputHandler(&R_InputHandlers, wakeHandler);
    wakeHandler = nullptr;
  }
  for (int& fd : wakePipe) {
    if (fd >= 0) close(fd);
    fd = -1;
  }
}

void unwatchFd() {
  if (inputHandler != nullptr) {
    removeInputHandler(&R_InputHandlers, inputHandler);
    inputHandler = nullptr;
  }
}

void watchFd(int fd) {
  unwatchFd();
  inputHandler = addInputHandler(R_InputHandlers, fd, onInput, kActivity);
}

}  // namespace

// [[Rcpp::export(rng = false)]]
void rglvtk_init() {
  rglvtk::setInterruptCheck(&rInterruptPending);
  rglvtk::vtk::installMessageSink();
  rglvtk::device::installXErrorHandlers();
  EventLoop::setHooks(watchFd, unwatchFd);
  startWaking();
}

// [[Rcpp::export(rng = false)]]
void rglvtk_shutdown() {
  rglvtk::device::PngWriter::shutdown();
  manager().quit();
  EventLoop::setHooks(nullptr, nullptr);
  stopWaking();
  rglvtk::vtk::removeMessageSink();
}

// No PendingEvents here: what draining pushed would wait for the next call.
// [[Rcpp::export(rng = false)]]
Rcpp::CharacterVector rglvtk_messages() {
  const std::vector<std::string> messages = rglvtk::takeMessages();
  return Rcpp::CharacterVector(messages.begin(), messages.end());
}

// [[Rcpp::export(rng = false)]]
std::string rglvtk_display_connect(std::string name, double timeout) {
  return manager().connect(name, timeout);
}

// [[Rcpp::export(rng = false)]]
void rglvtk_display_start_private(std::string program, std::string logFile, double timeout) {
  manager().connectPrivateServer(program, logFile, timeout);
}

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_display_info() {
  DeviceManager& m = manager();
  return Rcpp::List::create(Rcpp::Named("connected") = m.connected(),
                            Rcpp::Named("name") = m.displayName(),
                            Rcpp::Named("private") = m.privateServer(),
                            Rcpp::Named("pid") = m.privateServerPid(),
                            Rcpp::Named("authority") = m.privateServerAuthority());
}

// [[Rcpp::export(rng = false)]]
int rglvtk_device_open(int width, int height, bool offscreen, std::string interactor) {
  PendingEvents drain;
  return manager().open(width, height, offscreen, interactor);
}

// [[Rcpp::export(rng = false)]]
void rglvtk_device_close(int id) {
  PendingEvents drain;
  // rgl.close(): the last snapshot is in place when it returns.
  rglvtk::device::PngWriter::flushWarning();
  manager().close(id);
}

// [[Rcpp::export(rng = false)]]
int rglvtk_device_cur() {
  // Drains first, not on return: a window closed by the user counts now.
  EventLoop::processPending();
  return manager().current();
}

// [[Rcpp::export(rng = false)]]
void rglvtk_device_set(int id) {
  PendingEvents drain;
  manager().setCurrent(id);
}

// [[Rcpp::export(rng = false)]]
Rcpp::IntegerVector rglvtk_device_ids() {
  EventLoop::processPending();  // first, as in rglvtk_device_cur()
  const std::vector<int> ids = manager().ids();
  return Rcpp::IntegerVector(ids.begin(), ids.end());
}

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_device_info() {
  PendingEvents drain;
  rglvtk::device::Device& d = manager().currentDevice();
  return Rcpp::List::create(Rcpp::Named("id") = d.id(), Rcpp::Named("offscreen") = d.offscreen(),
                            Rcpp::Named("window") = static_cast<double>(d.xWindow()));
}

// par3d(windowRect = ) and snapshot3d(width, height): the current
// device's new size; `argument` is what an error names.
// [[Rcpp::export(rng = false)]]
void rglvtk_device_resize(int width, int height, std::string argument) {
  PendingEvents drain;
  guarded("the resized window",
                    [&] { manager().currentDevice().resize(width, height, argument); });
}

// par3d(windowRect = )'s left and top: where a shown window goes.
// [[Rcpp::export(rng = false)]]
void rglvtk_device_move(int x, int y) {
  PendingEvents drain;
  manager().currentDevice().move(x, y);
}

// The device-wide par3d() flags: skipRedraw and ignoreExtent (NA: keep),
// returned as they are afterwards, with how often the window was drawn.
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_device_flags(Rcpp::LogicalVector skipRedraw, Rcpp::LogicalVector ignoreExtent) {
  PendingEvents drain;
  rglvtk::device::Device& d = manager().currentDevice();
  if (ignoreExtent.size() == 1 && !Rcpp::LogicalVector::is_na(ignoreExtent[0])) {
    d.scene().setIgnoreExtent(ignoreExtent[0] != 0);
  }
  if (skipRedraw.size() == 1 && !Rcpp::LogicalVector::is_na(skipRedraw[0])) {
    d.setSkipRedraw(skipRedraw[0] != 0);
  }
  return Rcpp::List::create(Rcpp::Named("skipRedraw") = d.skipRedraw(),
                            Rcpp::Named("ignoreExtent") = d.scene().ignoreExtent(),
                            Rcpp::Named("renders") = static_cast<double>(d.renderCount()));
}

// [[Rcpp::export(rng = false)]]
void rglvtk_quit() {
  PendingEvents drain;
  rglvtk::device::PngWriter::flushWarning();
  manager().quit();
}

// snapshotWait() (error = TRUE) and the other flush points of R/snapshot.R
// (warnings): the snapshot written in the background is in place on return.
// No PendingEvents: this is called at the end of every top-level call.
// [[Rcpp::export(rng = false)]]
void rglvtk_snapshot_flush(bool error) {
  if (error) {
    rglvtk::device::PngWriter::flush();
  } else {
    rglvtk::device::PngWriter::flushWarning();
  }
}

// For the tests of the flush points: whether a snapshot is still being written.
// [[Rcpp::export(rng = false)]]
bool rglvtk_snapshot_pending() { return rglvtk::device::PngWriter::pending(); }

// Not exported from the namespace: the GL memory, in bytes, of the vertex
// and index buffers the current device's shapes fill from the model
// (vtk/DirectMapper), as last rendered (tests/testthat/test-direct-upload.R
// holds it to its budget).
// [[Rcpp::export(rng = false)]]
double rglvtk_buffer_bytes() {
  PendingEvents drain;
  return static_cast<double>(manager().currentDevice().pipeline().bufferBytes);
}

// Not exported from the namespace: inst/bench/bench.R times a render apart
// from the snapshot's read-back and PNG encoding.
// [[Rcpp::export(rng = false)]]
void rglvtk_render_now() {
  PendingEvents drain;
  manager().currentDevice().renderNow();
}

// Not exported: the tests check that large point sets are culled
// (vtk/PointCulling.h) where they compare the pictures.
// [[Rcpp::export(rng = false)]]
Rcpp::NumericVector rglvtk_point_culling() {
  const rglvtk::vtk::PointCullingCounts c = rglvtk::vtk::pointCullingCounts();
  return Rcpp::NumericVector::create(Rcpp::Named("draws") = c.draws,
                                     Rcpp::Named("points") = c.points,
                                     Rcpp::Named("kept") = c.kept);
}

// `tile`: the side of a supersampled snapshot's tiles, 0 for the default
// (options(rglvtk.snapshot.tile), internal: R/snapshot.R). Ctrl-C between
// tiles is R's interrupt, after the device is put back and with no file.
// [[Rcpp::export(rng = false)]]
void rglvtk_snapshot(std::string filename, int compression, bool background, int tile) {
  PendingEvents drain;
  if (compression < -1 || compression > 9) {
    throw std::invalid_argument("'compression' must be an integer from 0 to 9");
  }
  if (tile < 0) throw std::invalid_argument("'rglvtk.snapshot.tile' must be a count");
  rglvtk::device::PngWriter::setBackground(background);
  guarded("the snapshot",
          [&] { manager().currentDevice().snapshot(filename, compression, tile); });
}

// For tests/testthat/test-interrupts.R: the n-th interrupt check from now
// raises SIGINT (base/Interrupt.h).
// [[Rcpp::export(rng = false)]]
void rglvtk_test_raise_interrupt_at(double n) {
  rglvtk::raiseInterruptAtCheck(static_cast<long>(n));
}

// For tests/testthat/test-snapshot-tiles.R: the tiles of a supersampled
// snapshot (device/SnapshotTiles.h), one row each, and the factor a window
// gets with `available` bytes (device/Supersampling.h).
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_test_snapshot_tiles(int width, int height, int factor, int side, int margin) {
  if (width < 1 || height < 1 || factor < 1 || side < 1 || margin < 0) {
    throw std::invalid_argument("the sizes must be positive");
  }
  const rglvtk::device::SnapshotTiling t =
      rglvtk::device::tileSnapshot(width, height, factor, side, margin);
  const R_xlen_t n = static_cast<R_xlen_t>(t.tiles.size());
  Rcpp::IntegerVector rx(n), ry(n), kx(n), ky(n), kw(n), kh(n);
  for (R_xlen_t i = 0; i < n; ++i) {
    const rglvtk::device::SnapshotTile& tile = t.tiles[static_cast<std::size_t>(i)];
    rx[i] = tile.renderX;
    ry[i] = tile.renderY;
    kx[i] = tile.keepX;
    ky[i] = tile.keepY;
    kw[i] = tile.keepWidth;
    kh[i] = tile.keepHeight;
  }
  return Rcpp::List::create(
      Rcpp::Named("frame") = Rcpp::IntegerVector::create(t.frameWidth, t.frameHeight),
      Rcpp::Named("tiles") = Rcpp::DataFrame::create(
          Rcpp::Named("renderX") = rx, Rcpp::Named("renderY") = ry, Rcpp::Named("keepX") = kx,
          Rcpp::Named("keepY") = ky, Rcpp::Named("keepWidth") = kw,
          Rcpp::Named("keepHeight") = kh));
}

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_test_supersampling_factor(int requested, int width, int height, int side,
                                            double available) {
  std::string why;
  const int factor =
      rglvtk::device::supersamplingFactor(requested, width, height, side, available, why);
  return Rcpp::List::create(Rcpp::Named("factor") = factor, Rcpp::Named("why") = why);
}

// [[Rcpp::export(rng = false)]]
int rglvtk_shape_add(std::string kind, Rcpp::NumericVector x, Rcpp::NumericVector y,
                     Rcpp::NumericVector z, Rcpp::NumericMatrix rgb, Rcpp::NumericVector alpha,
                     Rcpp::List material) {
  PendingEvents drain;
  requireSameLength({x.size(), y.size(), z.size()}, "'x', 'y' and 'z'");
  const ShapeKind k = parse<ShapeKind>(
      kind, "kind", {ShapeKind::Points, ShapeKind::Lines, ShapeKind::Triangles, ShapeKind::Quads});
  return guarded("the shape", [&] {
    return addShape(std::make_shared<const rglvtk::model::PrimitiveShape>(
        rglvtk::model::PrimitiveShape::fromCoordinates(
            k, x.begin(), y.begin(), z.begin(), static_cast<std::size_t>(x.size()),
            toColorSpec(rgb, alpha), toMaterial(material))));
  });
}

static std::shared_ptr<const rglvtk::model::Image> textureOf(const rglvtk::model::Material& m) {
  if (m.texture.empty()) return nullptr;
  return rglvtk::device::loadTexture(m.texture);
}

// Spheres and sprites: centres with a radius, colour and alpha each.
template <typename Set>
int addCentredShape(const Rcpp::NumericVector& x, const Rcpp::NumericVector& y,
                    const Rcpp::NumericVector& z, const Rcpp::NumericVector& radius,
                    const Rcpp::NumericMatrix& rgb, const Rcpp::NumericVector& alpha,
                    const Rcpp::List& material) {
  requireSameLength({x.size(), y.size(), z.size()}, "'x', 'y' and 'z'");
  const rglvtk::model::Material m = toMaterial(material);
  return guarded("the shape", [&] {
    auto texture = textureOf(m);  // before the device: a bad file changes nothing
    return addShape(std::make_shared<const Set>(Set::fromCoordinates(
        x.begin(), y.begin(), z.begin(), static_cast<std::size_t>(x.size()),
        std::vector<double>(radius.begin(), radius.end()), toColorSpec(rgb, alpha), m, texture)));
  });
}

// [[Rcpp::export(rng = false)]]
int rglvtk_spheres_add(Rcpp::NumericVector x, Rcpp::NumericVector y, Rcpp::NumericVector z,
                       Rcpp::NumericVector radius, Rcpp::NumericMatrix rgb,
                       Rcpp::NumericVector alpha, Rcpp::List material) {
  PendingEvents drain;
  return addCentredShape<rglvtk::model::SphereSet>(x, y, z, radius, rgb, alpha, material);
}

// Squares facing the viewer; `adj` (3 numbers), `pos` (empty: adj), `offset`,
// `rotating` and `fixedSize` place them as rgl 1.x's sprites3d() does.
// [[Rcpp::export(rng = false)]]
int rglvtk_sprites_add(Rcpp::NumericVector x, Rcpp::NumericVector y, Rcpp::NumericVector z,
                       Rcpp::NumericVector radius, Rcpp::NumericMatrix rgb,
                       Rcpp::NumericVector alpha, Rcpp::List material, Rcpp::NumericVector adj,
                       Rcpp::IntegerVector pos, double offset, bool rotating,
                       bool fixedSize) {
  PendingEvents drain;
  requireSameLength({x.size(), y.size(), z.size()}, "'x', 'y' and 'z'");
  if (adj.size() != 3) throw std::invalid_argument("'adj' must be 3 numbers");
  rglvtk::model::SpriteSet::Placement placement;
  placement.adj = {adj[0], adj[1], adj[2]};
  placement.pos.assign(pos.begin(), pos.end());
  placement.offset = offset;
  placement.rotating = rotating;
  placement.fixedSize = fixedSize;
  const rglvtk::model::Material m = toMaterial(material);
  return guarded("the shape", [&] {
    auto texture = textureOf(m);  // before the device: a bad file changes nothing
    return addShape(std::make_shared<const rglvtk::model::SpriteSet>(
        rglvtk::model::SpriteSet::fromCoordinates(
            x.begin(), y.begin(), z.begin(), static_cast<std::size_t>(x.size()),
            std::vector<double>(radius.begin(), radius.end()), toColorSpec(rgb, alpha), m,
            texture, placement)));
  });
}

// rgl's 3D sprites: the shapes `ids` of the current subscene leave the
// scene and are drawn at every centre (model/ShapeSprites.h). `userMatrix`
// row-major 4 x 4; `pos` empty for `adj`.
// [[Rcpp::export(rng = false)]]
int rglvtk_shape_sprites_add(Rcpp::NumericVector x, Rcpp::NumericVector y, Rcpp::NumericVector z,
                             Rcpp::NumericVector radius, Rcpp::IntegerVector ids,
                             Rcpp::NumericMatrix userMatrix, bool fixedSize, bool rotating,
                             Rcpp::NumericVector adj, Rcpp::IntegerVector pos, double offset,
                             Rcpp::List material) {
  PendingEvents drain;
  requireSameLength({x.size(), y.size(), z.size()}, "'x', 'y' and 'z'");
  if (userMatrix.nrow() != 4 || userMatrix.ncol() != 4 || adj.size() != 3) {
    throw std::invalid_argument("'userMatrix' must be 4 x 4 and 'adj' 3 numbers");
  }
  rglvtk::model::ShapeSprites::Options options;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) options.userMatrix.at(r, c) = userMatrix(r, c);
  }
  options.fixedSize = fixedSize;
  options.rotating = rotating;
  options.adj = {adj[0], adj[1], adj[2]};
  options.pos.assign(pos.begin(), pos.end());
  options.offset = offset;
  const rglvtk::model::Material m = toMaterial(material);
  rglvtk::device::Device& device = manager().currentDevice();
  return guarded("the sprites", [&] {
    return pushAndShow(device, StackType::Shapes, [&](rglvtk::model::Scene& scene) {
      // Every id checked and the sprites made before the scene changes.
      std::vector<std::shared_ptr<const rglvtk::model::Shape>> shapes;
      std::vector<int> shapeIds;
      for (int id : ids) {
        std::shared_ptr<const rglvtk::model::Shape> found;
        for (const auto& e : scene.shapes()) {
          if (e.id == id) found = e.object;
        }
        if (!found) {
          throw std::invalid_argument("'shapes' must be ids of shapes in the current subscene; " +
                                      std::to_string(id) + " is not");
        }
        if (std::find(shapeIds.begin(), shapeIds.end(), id) != shapeIds.end()) continue;
        shapes.push_back(found);
        shapeIds.push_back(id);
      }
      auto sprites = std::make_shared<const rglvtk::model::ShapeSprites>(
          rglvtk::model::ShapeSprites::make(
              x.begin(), y.begin(), z.begin(), static_cast<std::size_t>(x.size()),
              std::vector<double>(radius.begin(), radius.end()), shapes, shapeIds, options, m));
      for (int id : shapeIds) scene.removeId(id);  // drawn by the sprites only, as rgl hides them
      return scene.pushShape(sprites);
    });
  });
}

// [[Rcpp::export(rng = false)]]
int rglvtk_abclines_add(Rcpp::NumericVector x, Rcpp::NumericVector y, Rcpp::NumericVector z,
                        Rcpp::NumericVector a, Rcpp::NumericVector b, Rcpp::NumericVector c,
                        Rcpp::NumericMatrix rgb, Rcpp::NumericVector alpha,
                        Rcpp::List material) {
  PendingEvents drain;
  if (x.size() != y.size() || x.size() != z.size() || a.size() != b.size() ||
      a.size() != c.size()) {
    throw std::invalid_argument("'x', 'y', 'z' and 'a', 'b', 'c' must have matching lengths");
  }
  return addShape(std::make_shared<const rglvtk::model::AbcLineSet>(
      rglvtk::model::AbcLineSet::fromCoordinates(
          x.begin(), y.begin(), z.begin(), static_cast<std::size_t>(x.size()), a.begin(),
          b.begin(), c.begin(), static_cast<std::size_t>(a.size()), toColorSpec(rgb, alpha),
          toMaterial(material))));
}

// [[Rcpp::export(rng = false)]]
int rglvtk_planes_add(Rcpp::NumericVector a, Rcpp::NumericVector b, Rcpp::NumericVector c,
                      Rcpp::NumericVector d, Rcpp::NumericMatrix rgb, Rcpp::NumericVector alpha,
                      Rcpp::List material) {
  PendingEvents drain;
  requireSameLength({a.size(), b.size(), c.size()}, "'a', 'b' and 'c'");
  return addShape(std::make_shared<const rglvtk::model::PlaneSet>(
      rglvtk::model::PlaneSet::fromCoefficients(
          a.begin(), b.begin(), c.begin(), static_cast<std::size_t>(a.size()), d.begin(),
          static_cast<std::size_t>(d.size()), toColorSpec(rgb, alpha), toMaterial(material))));
}

// [[Rcpp::export(rng = false)]]
int rglvtk_clipplanes_add(Rcpp::NumericVector a, Rcpp::NumericVector b, Rcpp::NumericVector c,
                          Rcpp::NumericVector d) {
  PendingEvents drain;
  requireSameLength({a.size(), b.size(), c.size()}, "'a', 'b' and 'c'");
  return addShape(std::make_shared<const rglvtk::model::ClipPlaneSet>(
      rglvtk::model::ClipPlaneSet::fromCoefficients(a.begin(), b.begin(), c.begin(),
                                                    static_cast<std::size_t>(a.size()),
                                                    d.begin(), static_cast<std::size_t>(d.size()))));
}

// The triangles or quads of a mesh3d over its shared vertices: `vb` a 3 or 4
// row matrix, `faces` a 3 or 4 row integer matrix of 1-based vertex numbers,
// `normals` (3 or 4 rows) and `texcoords` (2 rows) per vertex or NULL;
// colorMode "vertices", "faces" or "corners" (rgl's "legacy").
// [[Rcpp::export(rng = false)]]
int rglvtk_mesh_add(std::string kind, Rcpp::NumericMatrix vb, Rcpp::IntegerMatrix faces,
                    Rcpp::Nullable<Rcpp::NumericMatrix> normals,
                    Rcpp::Nullable<Rcpp::NumericMatrix> texcoords, std::string colorMode,
                    Rcpp::NumericMatrix rgb, Rcpp::NumericVector alpha, Rcpp::List material) {
  PendingEvents drain;
  using rglvtk::model::MeshShape;
  MeshShape::Input in;
  in.kind = parse<ShapeKind>(kind, "kind", {ShapeKind::Triangles, ShapeKind::Quads});
  in.vb = vb.begin();
  in.vbRows = static_cast<std::size_t>(vb.nrow());
  in.vertices = static_cast<std::size_t>(vb.ncol());
  const std::size_t per = in.kind == ShapeKind::Triangles ? 3 : 4;
  if (static_cast<std::size_t>(faces.nrow()) != per) {
    throw std::invalid_argument("the faces must have " + std::to_string(per) + " rows");
  }
  in.faces = faces.begin();
  in.faceCount = static_cast<std::size_t>(faces.ncol());
  Rcpp::NumericMatrix n, t;
  if (normals.isNotNull()) {
    n = Rcpp::NumericMatrix(normals.get());
    if ((n.nrow() != 3 && n.nrow() != 4) || static_cast<std::size_t>(n.ncol()) != in.vertices) {
      throw std::invalid_argument("'normals' must have 3 or 4 rows and a column per vertex");
    }
    in.normals = n.begin();
    in.normalRows = static_cast<std::size_t>(n.nrow());
  }
  if (texcoords.isNotNull()) {
    t = Rcpp::NumericMatrix(texcoords.get());
    if (t.nrow() != 2 || static_cast<std::size_t>(t.ncol()) != in.vertices) {
      throw std::invalid_argument("'texcoords' must have 2 rows and a column per vertex");
    }
    in.texcoords = t.begin();
  }
  if (colorMode == "vertices") {
    in.colorMode = MeshShape::ColorMode::Vertices;
  } else if (colorMode == "faces") {
    in.colorMode = MeshShape::ColorMode::Faces;
  } else if (colorMode == "corners") {
    in.colorMode = MeshShape::ColorMode::Corners;
  } else {
    throw std::invalid_argument("'colorMode' must be \"vertices\", \"faces\" or \"corners\"");
  }
  const rglvtk::model::Material m = toMaterial(material);
  return guarded("the mesh", [&] {
    auto texture = textureOf(m);
    return addShape(std::make_shared<const MeshShape>(
        MeshShape::fromIndexed(in, toColorSpec(rgb, alpha), m, texture)));
  });
}

static Rcpp::NumericMatrix rowsOf(const double* values, std::size_t rows, int columns) {
  Rcpp::NumericMatrix m(static_cast<int>(rows), columns);
  for (std::size_t r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) m(static_cast<int>(r), c) = values[columns * r + c];
  }
  return m;
}

// The drawn geometry of shape `id` of the current subscene, for
// as.mesh3d(ids): its vertices (n x 3), faces or segments as 0-based vertex
// indices (NULL when the vertices are in order), per-vertex normals (NULL
// unless there is one per vertex), RGBA bytes per vertex (NULL: every vertex
// has `color`), and the vertices of one primitive. NULL for an unknown id.
// [[Rcpp::export(rng = false)]]
SEXP rglvtk_shape_geometry(int id) {
  PendingEvents drain;
  rglvtk::device::Device& device = manager().currentDevice();
  for (const auto& entry : device.scene().shapes()) {
    if (entry.id != id) continue;
    rglvtk::model::DrawContext context;
    const std::shared_ptr<const rglvtk::model::DrawnGeometry> g = entry.object->drawn(context);
    const std::size_t n = g->vertexCount();
    SEXP indices = R_NilValue, normals = R_NilValue, rgba = R_NilValue;
    Rcpp::IntegerVector idx;
    Rcpp::NumericMatrix nrm;
    Rcpp::IntegerVector col;
    if (g->indexed) {
      idx = Rcpp::IntegerVector(g->indices.begin(), g->indices.end());
      indices = idx;
    }
    if (!g->normals.empty() && !g->normalsPerFace && g->normals.size() == 3 * n) {
      std::vector<double> values(g->normals.begin(), g->normals.end());
      nrm = rowsOf(values.data(), n, 3);
      normals = nrm;
    }
    if (!g->rgba.empty()) {
      col = Rcpp::IntegerVector(g->rgba.begin(), g->rgba.end());
      rgba = col;
    }
    const Color& c = g->uniformColor;
    return Rcpp::List::create(
        Rcpp::Named("per") = static_cast<int>(g->verticesPer()),
        Rcpp::Named("positions") = rowsOf(g->positions.data(), n, 3),
        Rcpp::Named("indices") = indices, Rcpp::Named("normals") = normals,
        Rcpp::Named("rgba") = rgba,
        Rcpp::Named("color") = Rcpp::NumericVector::create(c.r, c.g, c.b, c.a));
  }
  return R_NilValue;
}

// What drawn() needs to read a shape of `device` back as it is drawn: its
// sphere quality and the bounds abclines and planes are cut to.
static rglvtk::model::DrawContext readingContext(const rglvtk::device::Device& device) {
  rglvtk::model::DrawContext context;
  context.sphereSegments = device.quality().sphereSegments;
  context.sceneBounds = device.scene().dataBounds();
  return context;
}

// What object `id` of the current device is drawn with, for rgl's
// material3d(id = ): the model's material, the object's colours (RGBA, one
// column per vertex or item, or one for all), whether it is translucent,
// and its kind ("bboxdeco", "background" or a shape kind). NULL for an id
// that is no shape, bounding box or background of this device.
// [[Rcpp::export(rng = false)]]
SEXP rglvtk_object_material(int id) {
  PendingEvents drain;
  namespace m = rglvtk::model;
  const m::Scene& scene = manager().currentDevice().scene();
  const m::Material* material = nullptr;
  std::vector<Color> colors;
  std::string kind;
  bool translucent = false;
  if (const m::Shape* shape = m::findShape(scene, id)) {
    material = &shape->material();
    colors = m::shapeColors(*shape, readingContext(manager().currentDevice()));
    kind = m::name(shape->kind());
    translucent = shape->translucent();
  } else {
    for (int sub : scene.subsceneIds()) {
      const m::Subscene& s = scene.subscene(sub);
      if (s.bbox() && s.bboxId() == id) {
        material = &s.bbox()->material;
        colors = {s.bbox()->boxColor, s.bbox()->tickColor};
        kind = "bboxdeco";
      } else if (s.background() && s.backgroundId() == id) {
        material = &s.background()->material;
        colors = {s.background()->color};
        if (s.background()->sphere) colors.push_back(s.background()->sphereColor);
        kind = "background";
      }
      if (material) break;
    }
  }
  if (!material) return R_NilValue;
  Rcpp::NumericMatrix rgba(4, static_cast<int>(colors.size()));
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const int c = static_cast<int>(i);
    rgba(0, c) = colors[i].r;
    rgba(1, c) = colors[i].g;
    rgba(2, c) = colors[i].b;
    rgba(3, c) = colors[i].a;
    translucent = translucent || colors[i].a < 1;
  }
  const m::DrawState& d = material->drawState;
  // More fields than Rcpp::List::create() takes at once.
  Rcpp::List out;
  out["kind"] = kind;
  out["colors"] = rgba;
  out["translucent"] = translucent;
  out["lit"] = material->lit;
  out["ambient"] = colorToR(material->ambient);
  out["specular"] = colorToR(material->specular);
  out["emission"] = colorToR(material->emission);
  out["shininess"] = material->shininess;
  out["smooth"] = material->smooth;
  out["texture"] = material->texture;
  out["front"] = m::name(material->front);
  out["back"] = m::name(material->back);
  out["size"] = material->size;
  out["fog"] = material->fog;
  out["textype"] = m::name(material->textype);
  out["texmipmap"] = material->texmipmap;
  out["texminfilter"] = m::name(material->texminfilter);
  out["texmagfilter"] = m::name(material->texmagfilter);
  out["tag"] = material->tag;
  out["depth_test"] = m::name(d.depthTest);
  out["depth_mask"] = d.depthMask;
  out["blend"] = Rcpp::CharacterVector::create(m::name(d.blendSource), m::name(d.blendDestination));
  out["polygon_offset"] = Rcpp::NumericVector::create(d.offsetFactor, d.offsetUnits);
  return out;
}

// Attribute `attrib` of shape `id` on the current device, for rgl's
// rgl.attrib(): list(columns, numbers) or list(columns, strings), the values
// column by column (model/ShapeAttributes.h); NULL when `id` is no shape.
// [[Rcpp::export(rng = false)]]
SEXP rglvtk_shape_attrib(int id, std::string attrib) {
  PendingEvents drain;
  namespace m = rglvtk::model;
  const rglvtk::device::Device& device = manager().currentDevice();
  const m::Shape* shape = m::findShape(device.scene(), id);
  if (!shape) return R_NilValue;
  const m::ShapeAttribute a = m::shapeAttribute(*shape, attrib, readingContext(device));
  if (!a.strings.empty()) {
    return Rcpp::List::create(
        Rcpp::Named("columns") = static_cast<int>(a.columns),
        Rcpp::Named("strings") = Rcpp::CharacterVector(a.strings.begin(), a.strings.end()));
  }
  return Rcpp::List::create(Rcpp::Named("columns") = static_cast<int>(a.columns),
                            Rcpp::Named("numbers") = Rcpp::NumericVector(a.numbers.begin(),
                                                                         a.numbers.end()));
}

// zUp: rgl 1.x's surface3d(x, y, z), heights along z (`z` here is then the
// grid's y axis and `y` the heights).
// surface3d()'s given normals and texture coordinates: a list with
// normal_x, normal_y, normal_z, texture_s, texture_t, each NULL or `n`
// numbers (R checked them). The vectors stay alive in `given`.
static rglvtk::model::SurfaceGiven surfaceGiven(const Rcpp::List& given, std::size_t n) {
  rglvtk::model::SurfaceGiven out;
  auto field = [&](const char* name) -> const double* {
    if (!given.containsElementNamed(name) || Rf_isNull(given[name])) return nullptr;
    SEXP v = given[name];
    if (TYPEOF(v) != REALSXP || static_cast<std::size_t>(Rf_xlength(v)) != n) {
      throw std::invalid_argument(std::string("'") + name + "' must have one number per node");
    }
    return REAL(v);
  };
  out.normalX = field("normal_x");
  out.normalY = field("normal_y");
  out.normalZ = field("normal_z");
  out.textureS = field("texture_s");
  out.textureT = field("texture_t");
  return out;
}

// [[Rcpp::export(rng = false)]]
int rglvtk_surface_add(Rcpp::NumericVector x, Rcpp::NumericVector z, Rcpp::NumericVector y,
                       Rcpp::NumericMatrix rgb, Rcpp::NumericVector alpha, Rcpp::List material,
                       bool zUp, Rcpp::List given) {
  PendingEvents drain;
  if (static_cast<double>(y.size()) != static_cast<double>(x.size()) * z.size()) {
    throw std::invalid_argument("'y' must have length(x) * length(z) values");
  }
  const rglvtk::model::Material m = toMaterial(material);
  const rglvtk::model::SurfaceGiven g = surfaceGiven(given, static_cast<std::size_t>(y.size()));
  return guarded("the surface", [&] {
    auto texture = textureOf(m);
    return addShape(std::make_shared<const rglvtk::model::Surface>(rglvtk::model::Surface::fromGrid(
        x.begin(), static_cast<std::size_t>(x.size()), z.begin(),
        static_cast<std::size_t>(z.size()), y.begin(), toColorSpec(rgb, alpha), m, texture, zUp,
        g)));
  });
}

// A surface through nodes given by matrices (rgl's parametric surface3d()).
// [[Rcpp::export(rng = false)]]
int rglvtk_surface_nodes_add(Rcpp::NumericVector x, Rcpp::NumericVector y, Rcpp::NumericVector z,
                             int nx, int ny, Rcpp::NumericMatrix rgb, Rcpp::NumericVector alpha,
                             Rcpp::List material, Rcpp::List given) {
  PendingEvents drain;
  if (nx < 2 || ny < 2 || static_cast<double>(x.size()) != static_cast<double>(nx) * ny ||
      x.size() != y.size() || x.size() != z.size()) {
    throw std::invalid_argument("'x', 'y' and 'z' must each hold nx * ny >= 4 nodes");
  }
  const rglvtk::model::Material m = toMaterial(material);
  const rglvtk::model::SurfaceGiven g = surfaceGiven(given, static_cast<std::size_t>(x.size()));
  return guarded("the surface", [&] {
    auto texture = textureOf(m);
    return addShape(std::make_shared<const rglvtk::model::Surface>(
        rglvtk::model::Surface::fromNodes(x.begin(), y.begin(), z.begin(),
                                          static_cast<std::size_t>(nx),
                                          static_cast<std::size_t>(ny), toColorSpec(rgb, alpha),
                                          m, texture, g)));
  });
}

// [[Rcpp::export(rng = false)]]
int rglvtk_texts_add(Rcpp::NumericVector x, Rcpp::NumericVector y, Rcpp::NumericVector z,
                     Rcpp::CharacterVector text, Rcpp::NumericVector adj, Rcpp::NumericMatrix rgb,
                     Rcpp::NumericVector alpha, Rcpp::List material, std::string fontFile,
                     int fontSize) {
  PendingEvents drain;
  if (x.size() != y.size() || x.size() != z.size() || x.size() != text.size()) {
    throw std::invalid_argument("'x', 'y', 'z' and 'text' must have the same length");
  }
  std::vector<std::string> texts(static_cast<std::size_t>(text.size()));
  std::vector<bool> present(texts.size());
  for (R_xlen_t i = 0; i < text.size(); ++i) {
    present[static_cast<std::size_t>(i)] = text[i] != NA_STRING;
    if (present[static_cast<std::size_t>(i)]) {
      texts[static_cast<std::size_t>(i)] = Rcpp::as<std::string>(text[i]);
    }
  }
  if (adj.size() != 2 && adj.size() != 3) throw std::invalid_argument("'adj' must have 2 or 3 values");
  const rglvtk::model::Adjust j{adj[0], adj[1], adj.size() == 3 ? adj[2] : 0.0};
  return addShape(std::make_shared<const rglvtk::model::TextSet>(
      rglvtk::model::TextSet::fromCoordinates(x.begin(), y.begin(), z.begin(),
                                              static_cast<std::size_t>(x.size()), texts, present,
                                              j, toColorSpec(rgb, alpha), toMaterial(material),
                                              fontFile, fontSize)));
}

// Where margin text goes in the current subscene's view: its rgl-style bbox
// decoration's edges as the renderer chooses them for the current camera.
static rglvtk::model::MarginFrame currentMarginFrame() {
  rglvtk::device::Device& device = manager().currentDevice();
  int width = 0, height = 0;
  device.size(width, height);
  const rglvtk::model::Scene& scene = device.scene();
  if (!scene.bbox() || !scene.bbox()->rglStyle) {
    throw std::invalid_argument("margin text needs a bbox3d() decoration");
  }
  rglvtk::model::MarginFrame frame;
  // The box the renderer decorates (vtk/SubsceneRenderer: the subscene's extent).
  frame.box = scene.extentOf(scene.currentId());
  if (frame.box.empty) throw std::invalid_argument("margin text needs some data to stand by");
  frame.marks = rglvtk::model::markLengths(*scene.bbox(), frame.box);
  const rglvtk::model::SceneDescription d = rglvtk::model::describe(scene, width, height);
  // Without edges here (no data in the subscene or its children), the text
  // starts on the fixed edges and the first render moves it.
  for (int a = 0; a < 3 && d.bbox && d.bbox->drawn && d.bbox->rglStyle; ++a) {
    const auto& want = d.bbox->edges[static_cast<std::size_t>(a)];
    const auto& edges = rglvtk::model::rglAxisEdges(a);
    for (std::size_t j = 0; j < edges.size(); ++j) {
      if (edges[j].from == want[0] && edges[j].to == want[1]) {
        frame.edge[static_cast<std::size_t>(a)] = static_cast<int>(j);
      }
    }
  }
  return frame;
}

// rgl 1.x's margin text (text3d(margin = ), mtext3d()): labels at margin
// coordinates (at, line, level) against an edge (`coord` 1 to 3, `signs`
// -1/+1 of the other axes, 0 at coord), placed for each view.
// [[Rcpp::export(rng = false)]]
int rglvtk_margin_texts_add(int coord, Rcpp::IntegerVector signs, bool floating,
                            Rcpp::NumericVector at, Rcpp::NumericVector line,
                            Rcpp::NumericVector level, Rcpp::CharacterVector text,
                            Rcpp::NumericVector adj, Rcpp::NumericMatrix rgb,
                            Rcpp::NumericVector alpha, Rcpp::List material, std::string fontFile,
                            int fontSize) {
  PendingEvents drain;
  const R_xlen_t n = text.size();
  if (at.size() != n || line.size() != n || level.size() != n) {
    throw std::invalid_argument("'at', 'line', 'level' and 'text' must have the same length");
  }
  if (coord < 1 || coord > 3 || signs.size() != 3) {
    throw std::invalid_argument("'coord' must be 1 to 3 and 'signs' 3 values");
  }
  rglvtk::model::MarginEdge edge;
  edge.coord = coord - 1;
  for (int k = 0; k < 3; ++k) edge.signs[static_cast<std::size_t>(k)] = signs[k];
  edge.floating = floating;
  std::vector<rglvtk::model::MarginCoord> coords(static_cast<std::size_t>(n));
  std::vector<std::string> texts(static_cast<std::size_t>(n));
  std::vector<bool> present(texts.size());
  for (R_xlen_t i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    coords[k] = {at[i], line[i], level[i]};
    if (!std::isfinite(line[i]) || !std::isfinite(level[i])) {
      throw std::invalid_argument("'line' and 'level' must be finite");
    }
    present[k] = text[i] != NA_STRING;
    if (present[k]) texts[k] = Rcpp::as<std::string>(text[i]);
  }
  if (adj.size() != 2 && adj.size() != 3) throw std::invalid_argument("'adj' must have 2 or 3 values");
  const rglvtk::model::Adjust j{adj[0], adj[1], adj.size() == 3 ? adj[2] : 0.0};
  const rglvtk::model::MarginFrame frame = currentMarginFrame();
  return addShape(std::make_shared<const rglvtk::model::TextSet>(
      rglvtk::model::TextSet::fromMargin(edge, coords, frame, texts, present, j,
                                         toColorSpec(rgb, alpha), toMaterial(material),
                                         fontFile, fontSize)));
}

// [[Rcpp::export(rng = false)]]
int rglvtk_light_add(double theta, double phi, bool viewpointRelative, Rcpp::NumericVector ambient,
                     Rcpp::NumericVector diffuse, Rcpp::NumericVector specular,
                     Rcpp::NumericVector position) {
  PendingEvents drain;
  rglvtk::device::Device& device = manager().currentDevice();
  rglvtk::model::Light light;
  light.theta = theta;
  light.phi = phi;
  light.viewpointRelative = viewpointRelative;
  // A point light's x, y, z (empty: a directional light).
  if (position.size() == 3) {
    light.positional = true;
    light.position = {position[0], position[1], position[2]};
  }
  light.ambient = toColor(ambient);
  light.diffuse = toColor(diffuse);
  light.specular = toColor(specular);
  return pushAndShow(device, StackType::Lights,
                     [&](rglvtk::model::Scene& scene) { return scene.pushLight(light); });
}

// Refuses, before it is set, a viewpoint `vp` the GL cannot draw the current
// subscene with (model/CameraLimits.h): such a camera makes every shape
// vanish. `argument` names what the R call changed.
static void requireDrawableCamera(rglvtk::device::Device& device,
                                  const rglvtk::model::Viewpoint& vp,
                                  const std::string& argument) {
  int width = 0, height = 0;
  device.size(width, height);
  const rglvtk::model::Scene& scene = device.scene();
  const rglvtk::model::PixelRect r = scene.pixelViewport(scene.currentId(), width, height);
  if (r.width <= 0 || r.height <= 0) return;
  // Spheres stay round on screen, so their extent in the data depends on the
  // scale: the bounds must be those at the new scale (a copy shares the
  // shapes). At the old one, the spheres of par3d(scale = c(1e-38, 1, 1))
  // reach 1e38 and refused every scale after it, even c(1, 1, 1).
  rglvtk::model::Bounds bounds;
  if (vp.scale != scene.viewpoint().scale) {
    rglvtk::model::Scene trial = scene;
    trial.setViewpoint(vp);
    bounds = trial.framingBounds();
  } else {
    bounds = scene.framingBounds();
  }
  std::string trouble;
  try {
    const rglvtk::model::CameraFrame frame = rglvtk::model::frameCamera(vp, bounds, r.width, r.height);
    trouble = rglvtk::model::cameraTrouble(
        frame, rglvtk::model::projectionOf(frame, r.width, r.height), bounds);
  } catch (const std::invalid_argument&) {
    trouble = "the camera would have no direction (it is too far from the data "
              "for double precision)";
  }
  if (!trouble.empty()) {
    throw std::invalid_argument(argument + ": " + trouble + "; the view is unchanged");
  }
}

// [[Rcpp::export(rng = false)]]
int rglvtk_viewpoint_set(double theta, double phi, double fov, double zoom, bool interactive) {
  PendingEvents drain;
  rglvtk::device::Device& device = manager().currentDevice();
  rglvtk::model::Viewpoint vp;
  vp.theta = theta;
  vp.phi = phi;
  vp.fov = fov;
  vp.zoom = zoom;
  vp.interactive = interactive;
  requireDrawableCamera(device, vp, "'fov'");
  const rglvtk::model::Viewpoint previous = device.scene().viewpoint();
  return replaceAndShow(
      device, [&](rglvtk::model::Scene& scene) { return scene.setViewpoint(vp); },
      [&](rglvtk::model::Scene& scene) { scene.setViewpoint(previous); });
}

// Where the current subscene's camera is, in the rotated scene's
// coordinates (rgl's par3d("observer")).
static rglvtk::model::Vec3 observerOf(rglvtk::device::Device& device) {
  int width = 0, height = 0;
  device.size(width, height);
  const rglvtk::model::Scene& scene = device.scene();
  const rglvtk::model::PixelRect r = scene.pixelViewport(scene.currentId(), width, height);
  return rglvtk::model::frameCamera(scene.viewpoint(), scene.framingBounds(), r.width, r.height)
      .observer;
}

// rgl 1.x's view3d() and par3d(): changes the named parts of the current
// subscene's viewpoint (theta, phi, fov, zoom, interactive,
// userMatrix: 4 x 4, scale: 3 values), keeping the rest. `replace`: a new
// viewpoint object (a new id, as rgl.viewpoint()); otherwise the same one.
// [[Rcpp::export(rng = false)]]
int rglvtk_viewpoint_modify(Rcpp::List changes, bool replace) {
  PendingEvents drain;
  rglvtk::device::Device& device = manager().currentDevice();
  const rglvtk::model::Viewpoint previous = device.scene().viewpoint();
  rglvtk::model::Viewpoint vp = previous;
  auto number = [&](const char* name, double& field) {
    if (changes.containsElementNamed(name)) field = Rcpp::as<double>(changes[name]);
  };
  number("theta", vp.theta);
  number("phi", vp.phi);
  number("fov", vp.fov);
  number("zoom", vp.zoom);
  if (changes.containsElementNamed("interactive")) {
    vp.interactive = Rcpp::as<bool>(changes["interactive"]);
  }
  if (changes.containsElementNamed("userMatrix")) {
    Rcpp::NumericMatrix m = changes["userMatrix"];
    if (m.nrow() != 4 || m.ncol() != 4) throw std::invalid_argument("'userMatrix' must be 4 x 4");
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) vp.userMatrix.at(r, c) = m(r, c);
    }
  }
  if (changes.containsElementNamed("userProjection")) {
    Rcpp::NumericMatrix m = changes["userProjection"];
    if (m.nrow() != 4 || m.ncol() != 4) {
      throw std::invalid_argument("'userProjection' must be 4 x 4");
    }
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) vp.userProjection.at(r, c) = m(r, c);
    }
  }
  if (changes.containsElementNamed("scale")) {
    Rcpp::NumericVector v = changes["scale"];
    if (v.size() != 3) throw std::invalid_argument("'scale' must have 3 values");
    vp.scale = {v[0], v[1], v[2]};
  }
  if (changes.containsElementNamed("observer")) {
    // NULL: automatic again (observer3d(auto = TRUE)); else 3 coordinates,
    // NA ones keeping the current value.
    SEXP o = changes["observer"];
    if (Rf_isNull(o)) {
      vp.observerAuto = true;
    } else {
      Rcpp::NumericVector v(o);
      if (v.size() != 3) throw std::invalid_argument("'observer' must have 3 values");
      const rglvtk::model::Vec3 current = vp.observerAuto ? observerOf(device) : vp.observer;
      for (std::size_t k = 0; k < 3; ++k) {
        const double value = v[static_cast<R_xlen_t>(k)];
        vp.observer[k] = std::isnan(value) ? current[k] : value;
      }
      vp.observerAuto = false;
    }
  }
  if (!(vp.zoom > 0) || !std::isfinite(vp.zoom)) {
    throw std::invalid_argument("'zoom' must be a finite number > 0");
  }
  requireDrawableCamera(device, vp,
                        changes.containsElementNamed("argument")
                            ? Rcpp::as<std::string>(changes["argument"])
                            : std::string("the viewpoint"));
  if (replace) {
    return replaceAndShow(
        device, [&](rglvtk::model::Scene& scene) { return scene.setViewpoint(vp); },
        [&](rglvtk::model::Scene& scene) { scene.setViewpoint(previous); });
  }
  return replaceAndShow(
      device,
      [&](rglvtk::model::Scene& scene) {
        scene.updateViewpoint(vp);
        return 0;
      },
      [&](rglvtk::model::Scene& scene) { scene.updateViewpoint(previous); });
}

// [[Rcpp::export(rng = false)]]
int rglvtk_bg_set(bool sphere, std::string fogtype, Rcpp::NumericMatrix rgb,
                  Rcpp::NumericVector alpha, Rcpp::List material) {
  PendingEvents drain;
  rglvtk::model::Background bg;
  bg.sphere = sphere;
  bg.fog = parse<rglvtk::model::FogType>(fogtype, "fogtype");
  const rglvtk::model::ColorSpec colors = toColorSpec(rgb, alpha);
  colors.check();
  bg.color = colors.at(0);
  bg.color.a = 1.0;
  bg.sphereColor = colors.at(1);
  bg.material = toMaterial(material);
  bg.texture = textureOf(bg.material);
  rglvtk::device::Device& device = manager().currentDevice();
  const rglvtk::model::Background previous = device.scene().background();
  return replaceAndShow(
      device, [&](rglvtk::model::Scene& scene) { return scene.setBackground(bg); },
      [&](rglvtk::model::Scene& scene) { scene.setBackground(previous); });
}

rglvtk::model::AxisTicks toAxis(const Rcpp::List& axis) {
  rglvtk::model::AxisTicks a;
  Rcpp::NumericVector at = axis["at"];
  a.at.assign(at.begin(), at.end());
  Rcpp::CharacterVector lab = axis["lab"];
  for (R_xlen_t i = 0; i < lab.size(); ++i) a.labels.push_back(Rcpp::as<std::string>(lab[i]));
  a.unit = Rcpp::as<double>(axis["unit"]);
  a.len = Rcpp::as<int>(axis["len"]);
  if (axis.containsElementNamed("pretty")) a.pretty = Rcpp::as<bool>(axis["pretty"]);
  return a;
}

// [[Rcpp::export(rng = false)]]
int rglvtk_bbox_set(Rcpp::List x, Rcpp::List y, Rcpp::List z, double marklen, bool relative,
                    Rcpp::NumericMatrix rgb, Rcpp::NumericVector alpha, Rcpp::List material,
                    std::string fontFile, int fontSize, bool rglStyle = false,
                    double expand = 1.0, bool drawFront = false) {
  PendingEvents drain;
  if (!std::isfinite(expand) || expand <= 0) {
    throw std::invalid_argument("'expand' must be a finite number greater than 0");
  }
  rglvtk::model::BBoxDecoration deco;
  deco.rglStyle = rglStyle;
  deco.expand = expand;
  deco.drawFront = drawFront;
  deco.axes = {toAxis(x), toAxis(y), toAxis(z)};
  deco.marklen = marklen;
  deco.marklenRelative = relative;
  const rglvtk::model::ColorSpec colors = toColorSpec(rgb, alpha);
  colors.check();
  deco.boxColor = colors.at(0);
  deco.tickColor = colors.at(1);
  deco.material = toMaterial(material);
  deco.fontFile = fontFile;
  deco.fontSize = fontSize;
  rglvtk::device::Device& device = manager().currentDevice();
  std::optional<rglvtk::model::BBoxDecoration> previous;
  if (device.scene().bbox()) previous = *device.scene().bbox();
  return replaceAndShow(
      device, [&](rglvtk::model::Scene& scene) { return scene.setBBox(deco); },
      [&](rglvtk::model::Scene& scene) {
        if (previous) {
          scene.setBBox(*previous);
        } else {
          scene.pop(StackType::BBox);
        }
      });
}

// The contour-edge choice of thesis 5.5.2 on its own, for exact tests.
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_bbox_edges(Rcpp::NumericVector lo, Rcpp::NumericVector hi,
                             Rcpp::NumericVector eye) {
  rglvtk::model::Bounds box;
  box.add(lo.begin());
  box.add(hi.begin());
  const rglvtk::model::Vec3 e = {eye[0], eye[1], eye[2]};
  const rglvtk::model::Vec3 c = box.center();
  const rglvtk::model::EdgeChoice choice =
      rglvtk::model::chooseEdges(box, e, false, rglvtk::model::sub(e, c));
  Rcpp::LogicalVector faces(6);
  for (int i = 0; i < 6; ++i) faces[i] = choice.visibleFaces[static_cast<std::size_t>(i)];
  Rcpp::IntegerMatrix contour(static_cast<int>(choice.contour.size()), 2);
  for (std::size_t i = 0; i < choice.contour.size(); ++i) {
    contour(static_cast<int>(i), 0) = choice.contour[i][0] + 1;  // the thesis counts from 1
    contour(static_cast<int>(i), 1) = choice.contour[i][1] + 1;
  }
  return Rcpp::List::create(Rcpp::Named("faces") = faces, Rcpp::Named("contour") = contour,
                            Rcpp::Named("axes") = axisEdgesToR(choice.axisEdge));
}

// Tick values and labels of one axis, for exact tests of the tick rules.
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_bbox_ticks(Rcpp::List axis, double lo, double hi) {
  bool capped = false;
  const std::vector<rglvtk::model::Tick> ticks =
      rglvtk::model::ticksFor(toAxis(axis), lo, hi, &capped);
  Rcpp::NumericVector values(static_cast<R_xlen_t>(ticks.size()));
  Rcpp::CharacterVector labels(static_cast<R_xlen_t>(ticks.size()));
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    values[static_cast<R_xlen_t>(i)] = ticks[i].value;
    labels[static_cast<R_xlen_t>(i)] = ticks[i].label;
  }
  return Rcpp::List::create(Rcpp::Named("at") = values, Rcpp::Named("labels") = labels,
                            Rcpp::Named("capped") = capped);
}

// Returns whether there was something to remove.
// [[Rcpp::export(rng = false)]]
bool rglvtk_pop(std::string type) {
  PendingEvents drain;
  rglvtk::device::Device& device = manager().currentDevice();
  const bool removed = device.scene().pop(parse<StackType>(type, "type"));
  if (removed) device.changed();
  return removed;
}

// Returns whether a shape or light had that id.
// [[Rcpp::export(rng = false)]]
bool rglvtk_pop_id(int id) {
  PendingEvents drain;
  rglvtk::device::Device& device = manager().currentDevice();
  const bool removed = device.scene().removeId(id);
  if (removed) device.changed();
  return removed;
}

// [[Rcpp::export(rng = false)]]
bool rglvtk_clear(std::string type) {
  PendingEvents drain;
  rglvtk::device::Device& device = manager().currentDevice();
  const bool removed = device.scene().clear(parse<StackType>(type, "type"));
  if (removed) device.changed();
  return removed;
}

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_scene() {
  PendingEvents drain;
  rglvtk::device::Device& device = manager().currentDevice();
  int width = 0, height = 0;
  device.size(width, height);
  const rglvtk::model::SceneDescription d = rglvtk::model::describe(device.scene(), width, height);
  auto n = [](std::size_t v) { return static_cast<double>(v); };

  const R_xlen_t ns = static_cast<R_xlen_t>(d.shapes.size());
  Rcpp::IntegerVector shapeId(ns);
  Rcpp::CharacterVector shapeKind(ns);
  Rcpp::NumericVector vertices(ns), primitives(ns), dropped(ns);
  Rcpp::LogicalVector translucent(ns), lit(ns);
  for (R_xlen_t i = 0; i < ns; ++i) {
    const auto& row = d.shapes[static_cast<std::size_t>(i)];
    shapeId[i] = row.id;
    shapeKind[i] = rglvtk::model::name(row.kind);
    vertices[i] = n(row.vertices);
    primitives[i] = n(row.primitives);
    dropped[i] = n(row.dropped);
    translucent[i] = row.translucent;
    lit[i] = row.lit;
  }

  const R_xlen_t nl = static_cast<R_xlen_t>(d.lights.size());
  Rcpp::IntegerVector lightId(nl);
  Rcpp::NumericVector lightTheta(nl), lightPhi(nl);
  Rcpp::LogicalVector lightRelative(nl), lightFinite(nl);
  Rcpp::NumericVector lightX(nl), lightY(nl), lightZ(nl);
  for (R_xlen_t i = 0; i < nl; ++i) {
    const auto& row = d.lights[static_cast<std::size_t>(i)];
    lightId[i] = row.id;
    lightTheta[i] = row.theta;
    lightPhi[i] = row.phi;
    lightRelative[i] = row.viewpointRelative;
    lightFinite[i] = row.positional;
    lightX[i] = row.positional ? row.position[0] : NA_REAL;
    lightY[i] = row.positional ? row.position[1] : NA_REAL;
    lightZ[i] = row.positional ? row.position[2] : NA_REAL;
  }

  auto vec = [](const rglvtk::model::Vec3& v) { return Rcpp::NumericVector::create(v[0], v[1], v[2]); };
  SEXP bounds = R_NilValue;
  Rcpp::NumericVector boundsVector;
  if (!d.bounds.empty) {
    const rglvtk::model::Bounds& b = d.bounds;
    boundsVector = Rcpp::NumericVector::create(b.lo[0], b.hi[0], b.lo[1], b.hi[1], b.lo[2], b.hi[2]);
    bounds = boundsVector;
  }
  SEXP bboxInfo = R_NilValue;
  Rcpp::List bboxList;
  if (d.bbox && d.bbox->drawn) {
    Rcpp::IntegerVector ticks(3);
    for (int a = 0; a < 3; ++a) ticks[a] = static_cast<int>(d.bbox->ticks[static_cast<std::size_t>(a)]);
    bboxList = Rcpp::List::create(Rcpp::Named("id") = d.bbox->id,
                                  Rcpp::Named("edges") = axisEdgesToR(d.bbox->edges),
                                  Rcpp::Named("ticks") = ticks);
    if (d.bbox->rglStyle) {
      const auto& t = d.bbox->tickDirection;
      const auto& m = d.bbox->markLength;
      bboxList["tickdir"] = Rcpp::IntegerVector::create(t[0], t[1], t[2]);
      bboxList["marklen"] = Rcpp::NumericVector::create(m[0], m[1], m[2]);
      bboxList["expand"] = d.bbox->expand;
      bboxList["draw_front"] = d.bbox->drawFront;
    }
    bboxInfo = bboxList;
  } else if (d.bbox) {
    bboxList = Rcpp::List::create(Rcpp::Named("id") = d.bbox->id);
    bboxInfo = bboxList;
  }
  const rglvtk::model::Viewpoint& vp = d.viewpoint;
  const rglvtk::model::CameraFrame& cam = d.camera;
  return Rcpp::List::create(
      Rcpp::Named("device") = Rcpp::List::create(
          Rcpp::Named("id") = device.id(), Rcpp::Named("width") = width,
          Rcpp::Named("height") = height, Rcpp::Named("offscreen") = device.offscreen(),
          Rcpp::Named("actors") = static_cast<double>(device.actorCount())),
      Rcpp::Named("viewpoint") = Rcpp::List::create(
          Rcpp::Named("id") = d.viewpointId, Rcpp::Named("theta") = vp.theta, Rcpp::Named("phi") = vp.phi,
          Rcpp::Named("fov") = vp.fov, Rcpp::Named("zoom") = vp.zoom,
          Rcpp::Named("interactive") = vp.interactive,
          Rcpp::Named("userMatrix") = matrixToR(vp.userMatrix.m),
          Rcpp::Named("userProjection") = matrixToR(vp.userProjection.m),
          Rcpp::Named("scale") = vec(vp.scale)),
      Rcpp::Named("subscene") = d.subscene,
      Rcpp::Named("camera") = Rcpp::List::create(
          Rcpp::Named("position") = vec(cam.position),
          Rcpp::Named("focal") = vec(cam.focalPoint), Rcpp::Named("up") = vec(cam.viewUp),
          Rcpp::Named("near") = cam.nearPlane, Rcpp::Named("far") = cam.farPlane,
          Rcpp::Named("orthographic") = cam.orthographic,
          Rcpp::Named("angle") = cam.viewAngle, Rcpp::Named("scale") = cam.parallelScale,
          Rcpp::Named("observer") = vec(cam.observer),
          Rcpp::Named("observerAuto") = vp.observerAuto),
      Rcpp::Named("background") = Rcpp::List::create(
          Rcpp::Named("id") = d.background.id,
          Rcpp::Named("color") = colorToR(d.background.color),
          Rcpp::Named("sphere") = d.background.sphere,
          Rcpp::Named("fog") = rglvtk::model::name(d.background.fog)),
      Rcpp::Named("bbox") = bboxInfo,
      Rcpp::Named("pipeline") = pipelineToR(device.pipeline()),
      Rcpp::Named("shapes") = Rcpp::List::create(
          Rcpp::Named("id") = shapeId, Rcpp::Named("kind") = shapeKind,
          Rcpp::Named("vertices") = vertices, Rcpp::Named("primitives") = primitives,
          Rcpp::Named("dropped") = dropped, Rcpp::Named("translucent") = translucent,
          Rcpp::Named("lit") = lit),
      Rcpp::Named("lights") = Rcpp::List::create(
          Rcpp::Named("id") = lightId, Rcpp::Named("theta") = lightTheta,
          Rcpp::Named("phi") = lightPhi, Rcpp::Named("viewpoint.rel") = lightRelative,
          Rcpp::Named("finite") = lightFinite, Rcpp::Named("x") = lightX,
          Rcpp::Named("y") = lightY, Rcpp::Named("z") = lightZ),
      Rcpp::Named("bounds") = bounds);
}

// [[Rcpp::export(rng = false)]]
void rglvtk_quality_set(Rcpp::List q) {
  PendingEvents drain;
  using Q = rglvtk::model::Quality;
  Q quality;
  quality.transparency =
      parse<Q::Transparency>(Rcpp::as<std::string>(q["transparency"]), "transparency");
  quality.peels = Rcpp::as<int>(q["peels"]);
  quality.occlusion = Rcpp::as<double>(q["occlusion"]);
  quality.antialias = parse<Q::AntiAlias>(Rcpp::as<std::string>(q["antialias"]), "antialias");
  quality.spheres = parse<Q::Spheres>(Rcpp::as<std::string>(q["spheres"]), "spheres");
  quality.sphereSegments = Rcpp::as<int>(q["segments"]);
  quality.pngLevel = Rcpp::as<int>(q["png"]);
  quality.ssaaFactor = Rcpp::as<int>(q["ssaa"]);
  quality.lighting = parse<Q::Lighting>(Rcpp::as<std::string>(q["lighting"]), "lighting");
  manager().currentDevice().setQuality(quality);
}

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_quality_get() {
  PendingEvents drain;
  using rglvtk::model::name;
  const rglvtk::model::Quality& q = manager().currentDevice().quality();
  return Rcpp::List::create(
      Rcpp::Named("transparency") = name(q.transparency), Rcpp::Named("peels") = q.peels,
      Rcpp::Named("occlusion") = q.occlusion, Rcpp::Named("antialias") = name(q.antialias),
      Rcpp::Named("spheres") = name(q.spheres), Rcpp::Named("ssaa") = q.ssaaFactor,
      Rcpp::Named("segments") = q.sphereSegments, Rcpp::Named("png") = q.pngLevel,
      Rcpp::Named("lighting") = name(q.lighting));
}

// [[Rcpp::export(rng = false)]]
void rglvtk_process_events() { PendingEvents drain; }

// --- for the test suite: drive real code paths that need an outside event --

// [[Rcpp::export(rng = false)]]
void rglvtk_test_vtk_message(std::string text, bool error) {
  rglvtk::vtk::emitThroughVtk(text, error);
}

namespace {

// Calls f with a value of the enum whose name table is called `table`.
template <typename F>
auto withNameTable(const std::string& table, F f) {
  namespace m = rglvtk::model;
  if (table == "FaceStyle") return f(m::FaceStyle{});
  if (table == "TexType") return f(m::TexType{});
  if (table == "TexFilter") return f(m::TexFilter{});
  if (table == "StackType") return f(m::StackType{});
  if (table == "ShapeKind") return f(m::ShapeKind{});
  if (table == "FogType") return f(m::FogType{});
  if (table == "Transparency") return f(m::Quality::Transparency{});
  if (table == "AntiAlias") return f(m::Quality::AntiAlias{});
  if (table == "Spheres") return f(m::Quality::Spheres{});
  if (table == "VectorFormat") return f(m::VectorFormat{});
  if (table == "Embedding") return f(m::Embedding{});
  if (table == "ObjectType") return f(m::ObjectType{});
  throw std::invalid_argument("unknown table '" + table + "'");
}

}  // namespace

// Every name of a table, parsed and named again: equal to the table's names
// when the two directions agree (tests/testthat/test-names.R).
// [[Rcpp::export(rng = false)]]
Rcpp::CharacterVector rglvtk_test_name_table(std::string table) {
  return withNameTable(table, [](auto tag) {
    using E = decltype(tag);
    Rcpp::CharacterVector out;
    for (const auto& [value, text] : rglvtk::model::NameTable<E>::entries) {
      const E parsed = parse<E>(text, "name");
      out.push_back(parsed == value ? rglvtk::model::name(parsed) : "(parsed to another value)");
    }
    return out;
  });
}

// One name through one table, with the error an unknown one gets.
// [[Rcpp::export(rng = false)]]
std::string rglvtk_test_parse_name(std::string table, std::string name, std::string argument) {
  return withNameTable(table, [&](auto tag) -> std::string {
    return rglvtk::model::name(parse<decltype(tag)>(name, argument.c_str()));
  });
}

// Sends the current device's window the close request a window manager sends.
// No PendingEvents: the request must wait for the event loop, as a real one does.
// [[Rcpp::export(rng = false)]]
void rglvtk_test_send_close(int id) {
  DeviceManager& m = manager();
  rglvtk::device::Device* d = m.find(id);
  if (d == nullptr) throw std::invalid_argument("no device with id " + std::to_string(id));
  if (m.display() != nullptr) m.display()->sendCloseMessage(d->xWindow());
}

// --- classic RGL's device-level functions (R/classic-device.R) -------------

// RGBA bytes (4 per pixel) and depth values of a block of the current frame,
// rows bottom first; either is empty when not asked for.
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_pixels(int x, int y, int width, int height, bool color, bool depth) {
  PendingEvents drain;
  const rglvtk::device::Device::Pixels p =
      manager().currentDevice().pixels(x, y, width, height, color, depth);
  Rcpp::RawVector rgba(p.rgba.begin(), p.rgba.end());
  Rcpp::NumericVector z(p.depth.begin(), p.depth.end());
  return Rcpp::List::create(Rcpp::Named("rgba") = rgba, Rcpp::Named("depth") = z);
}

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_projection() {
  PendingEvents drain;
  const rglvtk::model::Projection p = manager().currentDevice().projection();
  Rcpp::IntegerVector view = Rcpp::IntegerVector::create(
      Rcpp::Named("x") = p.viewport[0], Rcpp::Named("y") = p.viewport[1],
      Rcpp::Named("width") = p.viewport[2], Rcpp::Named("height") = p.viewport[3]);
  return Rcpp::List::create(Rcpp::Named("model") = matrixToR(p.model.m),
                            Rcpp::Named("proj") = matrixToR(p.proj.m),
                            Rcpp::Named("view") = view);
}

// [[Rcpp::export(rng = false)]]
void rglvtk_postscript(std::string filename, std::string format, bool text) {
  PendingEvents drain;
  const rglvtk::model::VectorFormat f = parse<rglvtk::model::VectorFormat>(format, "fmt");
  guarded("the vector graphics", [&] { manager().currentDevice().postscript(filename, f, text); });
}

// [[Rcpp::export(rng = false)]]
void rglvtk_bringtotop() {
  PendingEvents drain;
  manager().currentDevice().bringToTop();
}

// Labels composed from FreeType's glyphs (TRUE, the default) or rendered
// string by string by VTK; for the tests, which compare the two.
// [[Rcpp::export(rng = false)]]
void rglvtk_test_label_glyphs(bool viaFreeType) {
  rglvtk::vtk::setLabelGlyphsViaFreeType(viaFreeType);
}

// VTK's own camera matrices of the current device, for the tests of
// rgl.projection().
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_test_vtk_camera() {
  PendingEvents drain;
  std::array<double, 16> model{}, proj{};
  manager().currentDevice().vtkCameraMatrices(model, proj);
  return Rcpp::List::create(Rcpp::Named("model") = matrixToR(model),
                            Rcpp::Named("proj") = matrixToR(proj));
}

// --- subscenes (rgl 1.x's subscene3d() family, R/subscenes.R) --------------

namespace {

using rglvtk::model::Embedding;
using rglvtk::model::ObjectType;

// Viewport, projection, model and mouse, as R names them.
rglvtk::model::Embeddings toEmbeddings(const Rcpp::CharacterVector& names) {
  if (names.size() != 4) throw std::invalid_argument("four embeddings are needed");
  auto one = [&](int i) { return parse<Embedding>(Rcpp::as<std::string>(names[i]), "embeddings"); };
  rglvtk::model::Embeddings e;
  e.viewport = one(0);
  e.projection = one(1);
  e.model = one(2);
  e.mouse = one(3);
  return e;
}

// Changes the current device's scene and shows it. A change that fails
// part way (the third of five ids) or cannot be shown puts the whole scene
// back, so a failed call leaves it as it was.
template <typename Change>
void changeScene(Change change) {
  rglvtk::device::Device& device = manager().currentDevice();
  const rglvtk::model::Scene before = device.scene();
  try {
    change(device.scene());
    device.changed();
  } catch (...) {
    device.scene() = before;
    throw;
  }
}

}  // namespace

// [[Rcpp::export(rng = false)]]
int rglvtk_subscene_new(int parent, Rcpp::CharacterVector embeddings, bool ignoreExtent) {
  PendingEvents drain;
  const rglvtk::model::Embeddings e = toEmbeddings(embeddings);
  // Not through changeScene(): its copy of the scene for the rollback made
  // each new subscene cost O(n). addSubscene() changes nothing when it
  // throws; a failed redraw removes the new subscene.
  rglvtk::device::Device& device = manager().currentDevice();
  const int id = device.scene().addSubscene(parent, e, ignoreExtent);
  try {
    device.changed();
  } catch (...) {
    device.scene().removeId(id);
    throw;
  }
  return id;
}

// [[Rcpp::export(rng = false)]]
int rglvtk_subscene_current(bool root) {
  PendingEvents drain;
  const rglvtk::model::Scene& scene = manager().currentDevice().scene();
  return root ? scene.rootId() : scene.currentId();
}

// Whether `id` is a subscene of the current device: O(log n), where the
// list of all subscenes made each newSubscene3d(parent = ) O(n).
// [[Rcpp::export(rng = false)]]
bool rglvtk_subscene_exists(int id) {
  PendingEvents drain;
  return manager().currentDevice().scene().findSubscene(id) != nullptr;
}

// [[Rcpp::export(rng = false)]]
void rglvtk_subscene_use(int id) {
  PendingEvents drain;
  manager().currentDevice().scene().setCurrent(id);
}

// rgl's par3d("bbox"): c(xmin, xmax, ymin, ymax, zmin, zmax), Infs when empty.
static Rcpp::NumericVector extentToR(const rglvtk::model::Bounds& b) {
  if (b.empty) return Rcpp::NumericVector::create(R_PosInf, R_NegInf, R_PosInf, R_NegInf,
                                                  R_PosInf, R_NegInf);
  return Rcpp::NumericVector::create(b.lo[0], b.hi[0], b.lo[1], b.hi[1], b.lo[2], b.hi[2]);
}

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_subscene_info(int id) {
  PendingEvents drain;
  rglvtk::device::Device& device = manager().currentDevice();
  const rglvtk::model::Scene& scene = device.scene();
  const rglvtk::model::Subscene& s = scene.subscene(id);
  int width = 0, height = 0;
  device.size(width, height);
  const rglvtk::model::PixelRect r = scene.pixelViewport(id, width, height);
  const rglvtk::model::Embeddings& e = s.embeddings();
  const rglvtk::model::Viewport& v = s.viewport();
  return Rcpp::List::create(
      Rcpp::Named("id") = s.id(), Rcpp::Named("parent") = s.parent(),
      Rcpp::Named("children") = Rcpp::IntegerVector(s.children().begin(), s.children().end()),
      Rcpp::Named("embeddings") = Rcpp::CharacterVector::create(
          rglvtk::model::name(e.viewport), rglvtk::model::name(e.projection),
          rglvtk::model::name(e.model), rglvtk::model::name(e.mouse)),
      Rcpp::Named("viewport") = Rcpp::NumericVector::create(v.x, v.y, v.width, v.height),
      Rcpp::Named("pixels") = Rcpp::IntegerVector::create(r.x, r.y, r.width, r.height),
      Rcpp::Named("listeners") =
          Rcpp::IntegerVector(s.listeners().begin(), s.listeners().end()),
      Rcpp::Named("has.objects") = !s.shapes().empty() || s.bbox() != nullptr,
      Rcpp::Named("extent") = extentToR(scene.extentOf(id)));
}

// [[Rcpp::export(rng = false)]]
void rglvtk_subscene_set_embeddings(int id, Rcpp::CharacterVector embeddings) {
  PendingEvents drain;
  const rglvtk::model::Embeddings e = toEmbeddings(embeddings);
  changeScene([&](rglvtk::model::Scene& scene) { scene.setEmbeddings(id, e); });
}

// A viewport in pixels of the window (x, y from the bottom left); stored as
// fractions of what the subscene's viewport embedding measures it against.
// [[Rcpp::export(rng = false)]]
void rglvtk_subscene_set_viewport(int id, Rcpp::NumericVector pixels) {
  PendingEvents drain;
  if (pixels.size() != 4) throw std::invalid_argument("'viewport' must have 4 values");
  rglvtk::device::Device& device = manager().currentDevice();
  int width = 0, height = 0;
  device.size(width, height);
  const rglvtk::model::Scene& scene = device.scene();
  const rglvtk::model::Subscene& s = scene.subscene(id);
  rglvtk::model::PixelRect outer{0, 0, width, height};
  if (s.parent() != 0 && s.embeddings().viewport != Embedding::Replace) {
    outer = scene.pixelViewport(s.parent(), width, height);
  }
  rglvtk::model::Viewport v;
  v.x = (pixels[0] - outer.x) / outer.width;
  v.y = (pixels[1] - outer.y) / outer.height;
  v.width = pixels[2] / outer.width;
  v.height = pixels[3] / outer.height;
  changeScene([&](rglvtk::model::Scene& sc) { sc.setViewport(id, v); });
}

// [[Rcpp::export(rng = false)]]
void rglvtk_subscene_set_listeners(int id, Rcpp::IntegerVector listeners) {
  PendingEvents drain;
  rglvtk::model::Scene& scene = manager().currentDevice().scene();
  scene.setListeners(id, std::vector<int>(listeners.begin(), listeners.end()));
}

// [[Rcpp::export(rng = false)]]
void rglvtk_subscene_add(int id, Rcpp::IntegerVector ids) {
  PendingEvents drain;
  rglvtk::device::Device& device = manager().currentDevice();
  rglvtk::model::Scene& scene = device.scene();
  const bool lightsOnly = std::all_of(ids.begin(), ids.end(), [&](int object) {
    const auto type = scene.typeOf(object);
    return type && *type == ObjectType::Light;
  });
  if (lightsOnly) {
    // newSubscene3d()'s copyLights: undone light by light, without
    // changeScene()'s copy of the whole scene (O(n) in the subscenes).
    std::vector<int> added;
    try {
      for (int object : ids) {
        scene.addToSubscene(id, object);
        added.push_back(object);
      }
      device.changed();
    } catch (...) {
      for (int object : added) scene.removeFromSubscene(id, object);
      throw;
    }
    return;
  }
  changeScene([&](rglvtk::model::Scene& scene) {
    for (int object : ids) scene.addToSubscene(id, object);
  });
}

// Returns the ids the subscene did not hold.
// [[Rcpp::export(rng = false)]]
Rcpp::IntegerVector rglvtk_subscene_delete(int id, Rcpp::IntegerVector ids) {
  PendingEvents drain;
  std::vector<int> missing;
  changeScene([&](rglvtk::model::Scene& scene) {
    scene.subscene(id);
    for (int object : ids) {
      if (!scene.removeFromSubscene(id, object)) missing.push_back(object);
    }
  });
  return Rcpp::IntegerVector(missing.begin(), missing.end());
}

// Removes from the registry what no subscene shows, except `protect`;
// returns how many objects went.
// [[Rcpp::export(rng = false)]]
int rglvtk_gc(Rcpp::IntegerVector protect) {
  PendingEvents drain;
  int removed = 0;
  changeScene([&](rglvtk::model::Scene& scene) {
    removed = static_cast<int>(
        scene.collectGarbage(std::vector<int>(protect.begin(), protect.end())));
  });
  return removed;
}

// Every object in subscene `id` (0: the whole scene, subscenes included),
// with its type; shapes carry their kind.
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_subscene_ids(int id, bool withChildren = true) {
  PendingEvents drain;
  const rglvtk::model::Scene& scene = manager().currentDevice().scene();
  std::vector<int> ids;
  std::vector<std::string> types;
  std::vector<std::string> tags;  // rgl 1.x's material tag; lights and subscenes have none
  auto addObjects = [&](const rglvtk::model::Subscene& s) {
    const std::vector<int> held = s.objectIds();  // its shapes first, in order
    for (std::size_t i = 0; i < held.size(); ++i) {
      ids.push_back(held[i]);
      types.push_back(i < s.shapes().size() ? rglvtk::model::name(s.shapes()[i].object->kind())
                                            : rglvtk::model::name(*scene.typeOf(held[i])));
      if (i < s.shapes().size()) {
        tags.push_back(s.shapes()[i].object->material().tag);
      } else if (held[i] == s.bboxId() && s.bbox()) {
        tags.push_back(s.bbox()->material.tag);
      } else if (held[i] == s.backgroundId() && s.background()) {
        tags.push_back(s.background()->material.tag);
      } else {
        tags.push_back("");
      }
    }
  };
  auto addSubscene = [&](int sub) {
    ids.push_back(sub);
    types.push_back(rglvtk::model::name(ObjectType::Subscene));
    tags.push_back("");
  };
  if (id == 0) {
    for (int sub : scene.subsceneIds()) {
      addObjects(scene.subscene(sub));
      if (sub != scene.rootId()) addSubscene(sub);
    }
  } else {
    const rglvtk::model::Subscene& s = scene.subscene(id);
    addObjects(s);
    if (withChildren) {
      for (int child : s.children()) addSubscene(child);
    }
  }
  return Rcpp::List::create(Rcpp::Named("id") = Rcpp::IntegerVector(ids.begin(), ids.end()),
                            Rcpp::Named("type") = Rcpp::CharacterVector(types.begin(), types.end()),
                            Rcpp::Named("tag") = Rcpp::CharacterVector(tags.begin(), tags.end()));
}

// Clears `type` ("shapes", "lights", "bbox") in subscene `id`, leaving the
// current subscene as it was; returns whether anything went.
// [[Rcpp::export(rng = false)]]
bool rglvtk_subscene_clear(int id, std::string type) {
  PendingEvents drain;
  bool removed = false;
  const StackType stack = parse<StackType>(type, "type");
  changeScene([&](rglvtk::model::Scene& scene) { removed = scene.clearIn(id, stack); });
  return removed;
}

// ---------------------------------------------------------------------------
// The model's geometry and shading, for tests (issue 16, item 2): what a
// shape draws, and the C++ fog and lighting that the GPU's pictures are
// compared with. Nothing here needs a device or VTK.

namespace {


}  // namespace

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_test_drawn_geometry(std::string kind, Rcpp::NumericVector x,
                                      Rcpp::NumericVector y, Rcpp::NumericVector z,
                                      double radius, int segments, bool lit) {
  namespace m = rglvtk::model;
  m::ColorSpec colors;
  colors.colors = {Color{1, 1, 1, 1}};
  colors.alphas = {1.0};
  m::Material material;
  material.lit = lit;
  std::shared_ptr<const m::Shape> shape;
  const std::size_t n = static_cast<std::size_t>(x.size());
  if (kind == "spheres") {
    shape = std::make_shared<m::SphereSet>(m::SphereSet::fromCoordinates(
        x.begin(), y.begin(), z.begin(), n, {radius}, colors, material, nullptr));
  } else if (kind == "surface") {
    // x and z are the grid, y the heights (x.size() by z.size()).
    shape = std::make_shared<m::Surface>(m::Surface::fromGrid(
        x.begin(), n, z.begin(), static_cast<std::size_t>(z.size()), y.begin(), colors, material,
        nullptr));
  } else {
    const m::ShapeKind k = kind == "points"      ? m::ShapeKind::Points
                           : kind == "lines"     ? m::ShapeKind::Lines
                           : kind == "triangles" ? m::ShapeKind::Triangles
                                                 : m::ShapeKind::Quads;
    shape = std::make_shared<m::PrimitiveShape>(m::PrimitiveShape::fromCoordinates(
        k, x.begin(), y.begin(), z.begin(), n, colors, material));
  }
  m::DrawContext context;
  context.sphereSegments = segments;
  const std::shared_ptr<const m::DrawnGeometry> g = shape->drawn(context);
  std::vector<double> normals(g->normals.begin(), g->normals.end());
  const std::vector<std::uint32_t> triangles = g->triangles();
  return Rcpp::List::create(
      Rcpp::Named("vertices.per") = static_cast<int>(g->verticesPer()),
      Rcpp::Named("positions") = rowsOf(g->positions.data(), g->vertexCount(), 3),
      Rcpp::Named("normals") = rowsOf(normals.data(), normals.size() / 3, 3),
      Rcpp::Named("normals.per.face") = g->normalsPerFace,
      Rcpp::Named("indices") = Rcpp::IntegerVector(g->indices.begin(), g->indices.end()),
      Rcpp::Named("primitives") = static_cast<double>(g->primitiveCount()),
      Rcpp::Named("triangles") = Rcpp::IntegerVector(triangles.begin(), triangles.end()));
}

// `type`: 0 none, 1 linear, 2 exp, 3 exp2 (model::FogType's order).
// [[Rcpp::export(rng = false)]]
double rglvtk_test_fog_factor(int type, double z, double nearPlane, double farPlane) {
  return rglvtk::model::fogFactor(static_cast<rglvtk::model::FogType>(type), z, nearPlane,
                                  farPlane);
}

// One row per light: towards xyz, diffuse rgb, specular rgb (eye
// coordinates), and optionally a 10th column, 1 for a point light whose
// position is the first three; `at` the lit point's eye position.
// [[Rcpp::export(rng = false)]]
Rcpp::NumericVector rglvtk_test_light_vertex(Rcpp::NumericVector normal,
                                             Rcpp::NumericVector towardsViewer,
                                             Rcpp::NumericVector base, Rcpp::NumericVector ambient,
                                             Rcpp::NumericVector specular, double shininess,
                                             Rcpp::NumericMatrix lights,
                                             Rcpp::NumericVector at) {
  namespace m = rglvtk::model;
  m::LitMaterial material;
  material.ambient = {ambient[0], ambient[1], ambient[2], 1};
  material.specular = {specular[0], specular[1], specular[2], 1};
  material.shininess = shininess;
  std::vector<m::EyeLight> eyeLights;
  for (int r = 0; r < lights.nrow(); ++r) {
    m::EyeLight l{{lights(r, 0), lights(r, 1), lights(r, 2)},
                  {lights(r, 3), lights(r, 4), lights(r, 5), 1},
                  {lights(r, 6), lights(r, 7), lights(r, 8), 1}};
    if (lights.ncol() > 9 && lights(r, 9) == 1) {
      l.positional = true;
      l.position = l.towards;
    }
    eyeLights.push_back(l);
  }
  const m::Color c = m::lightPoint({at[0], at[1], at[2]}, {normal[0], normal[1], normal[2]},
                                    {towardsViewer[0], towardsViewer[1], towardsViewer[2]},
                                    {base[0], base[1], base[2], base[3]}, material, eyeLights);
  return Rcpp::NumericVector::create(c.r, c.g, c.b, c.a);
}

// ---- reading meshes ------------------------------------------------------------

std::string_view rawBytes(const Rcpp::RawVector& bytes) {
  return std::string_view(reinterpret_cast<const char*>(bytes.begin()), bytes.size());
}

// A PLY file's bytes (R read them from a file or connection) as a list of
// 3 x n vertices, 0-based triangle and quad indices, and per-vertex
// normals, texture coordinates and colours when the file has them.
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_read_ply(Rcpp::RawVector bytes) {
  const rglvtk::io::PlyMesh m =
      guarded("the PLY file", [&] { return rglvtk::io::readPly(rawBytes(bytes)); });
  auto matrix = [](const auto& v, int rows) {
    Rcpp::NumericMatrix out(rows, static_cast<int>(v.size() / rows));
    std::copy(v.begin(), v.end(), out.begin());
    return out;
  };
  auto indices = [](const std::vector<int>& v, int rows) {
    Rcpp::IntegerMatrix out(rows, static_cast<int>(v.size() / rows));
    std::copy(v.begin(), v.end(), out.begin());
    return out;
  };
  Rcpp::List out = Rcpp::List::create(
      Rcpp::Named("vertices") = matrix(m.points, 3),
      Rcpp::Named("triangles") = indices(m.triangles, 3),
      Rcpp::Named("quads") = indices(m.quads, 4));
  if (!m.normals.empty()) out["normals"] = matrix(m.normals, 3);
  if (!m.texcoords.empty()) out["texcoords"] = matrix(m.texcoords, 2);
  if (!m.colors.empty()) {
    Rcpp::IntegerMatrix colors(m.colorComponents, static_cast<int>(m.colors.size() / m.colorComponents));
    std::copy(m.colors.begin(), m.colors.end(), colors.begin());
    out["colors"] = colors;
  }
  return out;
}
// For tools/fuzz-readers.R: a PNG read as a texture is (device/Png.h),
// without a device; its width, height and channels.
// [[Rcpp::export(rng = false)]]
Rcpp::IntegerVector rglvtk_test_read_png(std::string path) {
  const std::shared_ptr<const rglvtk::model::Image> image = rglvtk::device::readPng(path);
  return Rcpp::IntegerVector::create(image->width, image->height, image->channels);
}

// An ASCII STL file's bytes as x, y, z of each triangle's corners in turn.
// [[Rcpp::export(rng = false)]]
Rcpp::NumericVector rglvtk_read_ascii_stl(Rcpp::RawVector bytes) {
  const std::vector<double> v =
      guarded("the STL file", [&] { return rglvtk::io::readAsciiStl(rawBytes(bytes)); });
  return Rcpp::NumericVector(v.begin(), v.end());
}

// An OBJ file's lines (readLines()) as what io/ObjReader.h reads from them.
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_read_obj(Rcpp::CharacterVector lines) {
  std::vector<std::string_view> text(static_cast<std::size_t>(lines.size()));
  for (R_xlen_t i = 0; i < lines.size(); ++i) {
    SEXP line = STRING_ELT(lines, i);
    if (line != NA_STRING) text[static_cast<std::size_t>(i)] = std::string_view(CHAR(line), LENGTH(line));
  }
  const rglvtk::io::ObjData d = guarded("the OBJ file", [&] { return rglvtk::io::readObj(text); });
  // An absent texture coordinate or normal (0) is NA in R.
  auto optional = [](const std::vector<int>& v) {
    Rcpp::IntegerVector out(v.begin(), v.end());
    for (int& i : out) if (i == 0) i = NA_INTEGER;
    return out;
  };
  return Rcpp::List::create(
      Rcpp::Named("v") = d.v, Rcpp::Named("w") = d.w, Rcpp::Named("vt") = d.vt, Rcpp::Named("vn") = d.vn,
      Rcpp::Named("corners") = d.corners, Rcpp::Named("vi") = d.vi, Rcpp::Named("ti") = optional(d.ti),
      Rcpp::Named("ni") = optional(d.ni), Rcpp::Named("short_faces") = static_cast<double>(d.shortFaces),
      Rcpp::Named("first_short_line") = static_cast<double>(d.firstShortLine),
      Rcpp::Named("ignored") = d.ignored, Rcpp::Named("ignored_count") = static_cast<double>(d.ignoredCount));
}

// --- mouse modes, callbacks and selection (R/mouse.R, R/picking.R) ---------

// [[Rcpp::export(rng = false)]]
Rcpp::CharacterVector rglvtk_mouse_modes(int subscene, bool raw) {
  PendingEvents drain;
  rglvtk::device::Device& d = manager().currentDevice();
  if (d.scene().findSubscene(subscene) == nullptr) {
    throw std::invalid_argument("'subscene' " + std::to_string(subscene) + " is not a subscene");
  }
  const rglvtk::model::MouseModes modes = d.mouseModes(subscene);
  Rcpp::CharacterVector out(rglvtk::model::kMouseButtons);
  for (int b = 0; b < rglvtk::model::kMouseButtons; ++b) {
    const rglvtk::model::MouseMode m = modes[static_cast<std::size_t>(b)];
    out[b] = raw && m == rglvtk::model::MouseMode::Navigate
                 ? std::string("navigate")
                 : rglvtk::model::mouseModeName(m, b);
  }
  return out;
}

// `mode` "navigate" gives the button back to the device's own navigation.
// [[Rcpp::export(rng = false)]]
void rglvtk_mouse_set_mode(int subscene, int button, std::string mode) {
  PendingEvents drain;
  const rglvtk::model::MouseMode m = mode == "navigate" ? rglvtk::model::MouseMode::Navigate
                                                        : rglvtk::model::parseMouseMode(mode);
  manager().currentDevice().setMouseMode(subscene, button, m);
}

// [[Rcpp::export(rng = false)]]
int rglvtk_mouse_master(int subscene) {
  PendingEvents drain;
  return manager().currentDevice().mouseMaster(subscene);
}

// Handles the queued X events and returns the "user" mode events they
// produced (the R loops of rgl.select() and identify3d() run them).
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_mouse_take() {
  EventLoop::processPending();
  const std::vector<rglvtk::device::MouseEvent> events = rglvtk::device::MouseEvents::take();
  const R_xlen_t n = static_cast<R_xlen_t>(events.size());
  Rcpp::IntegerVector dev(n), sub(n), button(n), x(n), y(n), dir(n);
  Rcpp::CharacterVector kind(n);
  static const char* kinds[] = {"begin", "update", "end", "wheel"};
  for (R_xlen_t i = 0; i < n; ++i) {
    const rglvtk::device::MouseEvent& e = events[static_cast<std::size_t>(i)];
    dev[i] = e.device;
    sub[i] = e.subscene;
    button[i] = e.button;
    kind[i] = kinds[static_cast<int>(e.kind)];
    x[i] = e.x;
    y[i] = e.y;
    dir[i] = e.direction;
  }
  return Rcpp::List::create(Rcpp::Named("dev") = dev, Rcpp::Named("subscene") = sub,
                            Rcpp::Named("button") = button, Rcpp::Named("kind") = kind,
                            Rcpp::Named("x") = x, Rcpp::Named("y") = y,
                            Rcpp::Named("direction") = dir);
}

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_select_state() {
  EventLoop::processPending();
  const rglvtk::device::Device::Selection& s = manager().currentDevice().selection();
  return Rcpp::List::create(
      Rcpp::Named("state") = s.state, Rcpp::Named("subscene") = s.subscene,
      Rcpp::Named("rect") = Rcpp::NumericVector(s.rect.begin(), s.rect.end()));
}

// [[Rcpp::export(rng = false)]]
void rglvtk_select_set_state(int state) {
  PendingEvents drain;
  if (state < 1 || state > 4) throw std::invalid_argument("a selection state is 1 to 4");
  manager().currentDevice().setSelectionState(state);
}

// The points picking tests for shape `id` (model/ShapeVertices.h), n x 3.
// [[Rcpp::export(rng = false)]]
Rcpp::NumericMatrix rglvtk_shape_vertices(int id) {
  PendingEvents drain;
  const rglvtk::model::Shape* shape = rglvtk::model::findShape(manager().currentDevice().scene(), id);
  if (shape == nullptr) throw std::invalid_argument("'id' " + std::to_string(id) + " is not a shape");
  const std::vector<double> xyz = rglvtk::model::shapeVertices(*shape);
  const int n = static_cast<int>(xyz.size() / 3);
  Rcpp::NumericMatrix out(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) out(i, k) = xyz[static_cast<std::size_t>(3 * i + k)];
  }
  return out;
}

namespace {

rglvtk::model::Matrix4 toMatrix4(const Rcpp::NumericMatrix& m) {
  if (m.nrow() != 4 || m.ncol() != 4) throw std::invalid_argument("a projection is 4 x 4");
  rglvtk::model::Matrix4 out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out.at(r, c) = m(r, c);
  }
  return out;
}

void requireWindowArgs(const Rcpp::NumericVector& x, const Rcpp::NumericVector& y,
                       const Rcpp::NumericVector& z, const Rcpp::NumericVector& lo,
                       const Rcpp::NumericVector& hi) {
  requireSameLength({x.size(), y.size(), z.size()}, "x, y and z");
  if (lo.size() != 2 || hi.size() != 2) throw std::invalid_argument("lo and hi are 2 numbers");
}

}  // namespace

// [[Rcpp::export(rng = false)]]
Rcpp::LogicalVector rglvtk_points_in_window(Rcpp::NumericMatrix m, Rcpp::NumericVector x,
                                            Rcpp::NumericVector y, Rcpp::NumericVector z,
                                            Rcpp::NumericVector lo, Rcpp::NumericVector hi) {
  requireWindowArgs(x, y, z, lo, hi);
  Rcpp::LogicalVector out(x.size());
  rglvtk::model::pointsInWindow(toMatrix4(m), x.begin(), y.begin(), z.begin(),
                                static_cast<std::size_t>(x.size()), lo.begin(), hi.begin(),
                                out.begin());
  return out;
}

// [[Rcpp::export(rng = false)]]
Rcpp::NumericVector rglvtk_window_distances(Rcpp::NumericMatrix m, Rcpp::NumericVector x,
                                            Rcpp::NumericVector y, Rcpp::NumericVector z,
                                            Rcpp::NumericVector lo, Rcpp::NumericVector hi) {
  requireWindowArgs(x, y, z, lo, hi);
  Rcpp::NumericVector out(x.size());
  rglvtk::model::windowDistances(toMatrix4(m), x.begin(), y.begin(), z.begin(),
                                 static_cast<std::size_t>(x.size()), lo.begin(), hi.begin(),
                                 out.begin());
  return out;
}

// --- exports (src/export) ---------------------------------------------------

namespace {

Rcpp::RawVector rawOf(const std::string& bytes) {
  Rcpp::RawVector out(bytes.size());
  std::copy(bytes.begin(), bytes.end(), out.begin());
  return out;
}

std::vector<int> idsOf(const Rcpp::IntegerVector& ids) { return std::vector<int>(ids.begin(), ids.end()); }

}  // namespace

// The bytes of an OBJ, PLY or STL file of the current subscene's shapes;
// `options` as R/export.R builds them.
// [[Rcpp::export(rng = false)]]
Rcpp::RawVector rglvtk_export_mesh(std::string format, Rcpp::IntegerVector ids, Rcpp::List options) {
  PendingEvents drain;
  namespace e = rglvtk::exports;
  const rglvtk::device::Device& device = manager().currentDevice();
  e::MeshRequest r;
  r.format = format;
  r.ids = idsOf(ids);
  r.solid.pointsAsPoints = Rcpp::as<bool>(options["pointsAsPoints"]);
  r.solid.linesAsLines = Rcpp::as<bool>(options["linesAsLines"]);
  r.solid.pointRadius = Rcpp::as<double>(options["pointRadius"]);
  r.solid.lineRadius = Rcpp::as<double>(options["lineRadius"]);
  r.solid.lineSides = Rcpp::as<int>(options["lineSides"]);
  const Rcpp::NumericVector shapeXyz = options["pointShapeXyz"];
  const Rcpp::IntegerVector shapeTri = options["pointShapeTriangles"];
  r.solid.pointShape.positions.assign(shapeXyz.begin(), shapeXyz.end());
  r.solid.pointShape.triangles.assign(shapeTri.begin(), shapeTri.end());
  r.obj.withNormals = r.ply.withNormals = Rcpp::as<bool>(options["withNormals"]);
  r.obj.withTextures = Rcpp::as<bool>(options["withTextures"]);
  r.obj.separateObjects = Rcpp::as<bool>(options["separateObjects"]);
  r.ply.withColors = Rcpp::as<bool>(options["withColors"]);
  const std::string ply = Rcpp::as<std::string>(options["plyFormat"]);
  r.ply.format = ply == "ascii"        ? e::PlyFormat::Ascii
                 : ply == "big_endian" ? e::PlyFormat::BigEndian
                                       : e::PlyFormat::LittleEndian;
  r.ascii = Rcpp::as<bool>(options["ascii"]);
  return guarded("the mesh file", [&] {
    int width = 0, height = 0;
    device.size(width, height);
    return rawOf(e::exportMesh(device.scene(), device.quality().sphereSegments, width, height, r));
  });
}

// The bytes of a .glb (binary) or .gltf file of subscene `subscene` (0: the
// current one) as the window shows it.
// [[Rcpp::export(rng = false)]]
Rcpp::RawVector rglvtk_export_gltf(Rcpp::IntegerVector ids, int subscene, bool binary) {
  PendingEvents drain;
  namespace e = rglvtk::exports;
  const rglvtk::device::Device& device = manager().currentDevice();
  int width = 0, height = 0;
  device.size(width, height);
  const int sub = subscene == 0 ? device.scene().currentId() : subscene;
  device.scene().subscene(sub);  // throws for an unknown subscene
  return guarded("the glTF file", [&] {
    e::requireExportMemory(e::exportedVertices(device.scene(), sub, idsOf(ids),
                                               device.quality().sphereSegments, true),
                           e::kGltfBytesPerVertex, binary ? "the .glb file" : "the .gltf file");
    const e::Gltf g = e::buildGltf(e::gltfSceneOf(device.scene(), sub, idsOf(ids),
                                                  device.quality().sphereSegments, width, height));
    return rawOf(binary ? e::glbOf(g) : e::gltfTextOf(g));
  });
}

// The web viewer's scene: every subscene of the window (as the device and
// rgl's scene3d() show them), each
// as a .glb of its own shapes framed for its own viewport, with where that
// viewport is (window pixels from the bottom left) and whose viewpoint the
// mouse moves there (the model and projection sources, as the device's
// navigation changes them).
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_widget_subscenes(Rcpp::IntegerVector ids) {
  PendingEvents drain;
  namespace e = rglvtk::exports;
  const rglvtk::device::Device& device = manager().currentDevice();
  const rglvtk::model::Scene& scene = device.scene();
  int width = 0, height = 0;
  device.size(width, height);
  const std::vector<int> wanted = idsOf(ids);
  return guarded("the web viewer's scene", [&] {
    e::requireExportMemory(e::exportedVertices(scene, scene.rootId(), wanted,
                                               device.quality().sphereSegments, true),
                           e::kGltfBytesPerVertex, "the web viewer's scene");
    Rcpp::List out;
    for (int id : scene.subsceneIds()) {
      const rglvtk::model::PixelRect r = scene.pixelViewport(id, width, height);
      const e::Gltf g = e::buildGltf(e::gltfSceneOf(scene, id, wanted,
                                                    device.quality().sphereSegments,
                                                    std::max(r.width, 1), std::max(r.height, 1),
                                                    false));
      out.push_back(Rcpp::List::create(
          Rcpp::Named("id") = id, Rcpp::Named("parent") = scene.subscene(id).parent(),
          Rcpp::Named("viewport") = Rcpp::IntegerVector::create(r.x, r.y, r.width, r.height),
          Rcpp::Named("model") = scene.modelSource(id),
          Rcpp::Named("projection") = scene.projectionSource(id),
          // base64 here, not in R: R's vectorised encoder held about
          // 40 bytes per byte of the .glb at once.
          Rcpp::Named("glb") = Rcpp::String(e::base64(e::glbOf(g)))));
    }
    return Rcpp::List::create(Rcpp::Named("width") = width, Rcpp::Named("height") = height,
                              Rcpp::Named("subscenes") = out);
  });
}

// Writes the current subscene's shapes as VTK XML (.vtp or .vtm).
// [[Rcpp::export(rng = false)]]
void rglvtk_export_vtk(std::string path, Rcpp::IntegerVector ids) {
  PendingEvents drain;
  const rglvtk::device::Device& device = manager().currentDevice();
  int width = 0, height = 0;
  device.size(width, height);
  // Measured 163 bytes a vertex at the peak (1e6 triangles, points, lines).
  guarded("the VTK file", [&] {
    rglvtk::exports::requireExportMemory(
        rglvtk::exports::exportedVertices(device.scene(), device.scene().currentId(), idsOf(ids),
                                          device.quality().sphereSegments, true),
        180, "the VTK file");
  });
  const auto shapes = guarded("the VTK file", [&] {
    return rglvtk::exports::collectShapes(device.scene(), device.scene().currentId(), idsOf(ids),
                                          device.quality().sphereSegments, width, height);
  });
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto files = guarded("the VTK file", [&] {
    return rglvtk::vtk::vtkXmlFiles(shapes, name);
  });
  // The last file is the one given; the others are blocks "base/base_i.vtp"
  // in one directory beside it (vtk/XmlExport.h).
  std::string blockDirectory;
  std::vector<std::pair<std::string, std::string>> blocks;
  for (std::size_t i = 0; i + 1 < files.size(); ++i) {
    const std::size_t cut = files[i].path.rfind('/');
    blockDirectory = dir + files[i].path.substr(0, cut);
    blocks.emplace_back(files[i].path.substr(cut + 1), files[i].bytes);
  }
  const bool vtm = name.size() > 4 && name.compare(name.size() - 4, 4, ".vtm") == 0;
  if (blockDirectory.empty() && vtm) {
    blockDirectory = dir + name.substr(0, name.size() - 4);  // an old set's blocks go too
  }
  guarded("the VTK file", [&] {
    if (!vtm) {
      rglvtk::device::writeWholeFile(dir + files.back().path, files.back().bytes, "the VTK file",
                                     "filename");
    } else {
      rglvtk::device::writeFileSet(dir + files.back().path, files.back().bytes, blockDirectory,
                                   blocks, "the VTK file", "filename");
    }
  });
}

// Writes `bytes` to `path` whole, never damaging it (device/WholeFile.h).
// [[Rcpp::export(rng = false)]]
void rglvtk_write_file(std::string path, Rcpp::RawVector bytes, std::string what,
                       std::string argument) {
  guarded("the file", [&] {
    rglvtk::device::writeWholeFile(
        path, std::string(reinterpret_cast<const char*>(bytes.begin()), bytes.size()), what,
        argument);
  });
}

// For tests: the memory n spheres drawn as meshes are estimated to need.
// [[Rcpp::export(rng = false)]]
double rglvtk_test_sphere_mesh_bytes(double n, int segments, bool lit, bool textured,
                                     bool coloured) {
  return rglvtk::model::SphereSet::meshBytes(static_cast<std::size_t>(n), segments, lit, textured,
                                             coloured);
}

// R's mesh builders (cylinder3d(), turn3d()) ask before they allocate:
// throws "<count> <what> need about <bytes> of memory, ...".
// [[Rcpp::export(rng = false)]]
void rglvtk_require_memory(double bytes, double count, std::string what) {
  rglvtk::requireMemory(bytes, rglvtk::formatCount(count) + " " + what);
}

// What a path names (base/FileKind.h), for the readers' checks.
// [[Rcpp::export(rng = false)]]
std::string rglvtk_file_kind(std::string path) { return rglvtk::fileKind(path); }

// Puts a copy of the file `source` at `path` in the same way.
// [[Rcpp::export(rng = false)]]
void rglvtk_copy_file(std::string source, std::string path, std::string what,
                      std::string argument) {
  rglvtk::device::copyWholeFile(source, path, what, argument);
}

// For tests: a file as VTK's own readers see it.
// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_test_read_with_vtk(std::string path) {
  PendingEvents drain;
  const rglvtk::vtk::MeshSummary s = rglvtk::vtk::readWithVtk(path);
  return Rcpp::List::create(
      Rcpp::Named("points") = static_cast<double>(s.points),
      Rcpp::Named("cells") = static_cast<double>(s.cells),
      Rcpp::Named("blocks") = static_cast<double>(s.blocks),
      Rcpp::Named("bounds") = Rcpp::NumericVector(s.bounds, s.bounds + 6),
      Rcpp::Named("arrays") = Rcpp::CharacterVector(s.pointArrays.begin(), s.pointArrays.end()));
}
