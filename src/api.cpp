// The only C++ file that knows R. Every function converts its arguments,
// calls the device layer and returns; Rcpp's generated wrappers catch every
// C++ exception (std::bad_alloc included) and turn it into an R error.
// Arguments arrive checked by R/checks.R; the checks here only guard the C++
// layer against misuse of the internal functions.
#include <Rcpp.h>

#include <string>

#include "device/DeviceManager.h"
#include "device/Png.h"
#include "model/Primitive.h"
#include "model/Scene.h"
#include "model/Spheres.h"
#include "model/Surface.h"
#include "model/Texts.h"
#include "device/EventLoop.h"
#include "device/XDisplay.h"
#include "vtk/Messages.h"

using rglvtk::device::DeviceManager;
using rglvtk::device::EventLoop;

namespace {

using rglvtk::model::Color;
using rglvtk::model::FaceStyle;
using rglvtk::model::StackType;

DeviceManager& manager() { return DeviceManager::instance(); }

// Pushes with `push`, then shows the change; if showing fails the object is
// popped again, so a failed call leaves the scene as it was.
template <typename Push>
int pushAndShow(rglvtk::device::Device& device, StackType type, Push push) {
  const int id = push(device.scene());
  try {
    device.changed();
  } catch (...) {
    device.scene().pop(type);
    throw;
  }
  EventLoop::processPending();
  return id;
}

Color toColor(const Rcpp::NumericVector& rgb) {
  if (rgb.size() < 3) throw std::invalid_argument("a colour needs 3 components");
  return Color{rgb[0], rgb[1], rgb[2], 1.0};
}

FaceStyle toFaceStyle(const std::string& s) {
  if (s == "fill") return FaceStyle::Fill;
  if (s == "line") return FaceStyle::Line;
  if (s == "point") return FaceStyle::Point;
  if (s == "cull") return FaceStyle::Cull;
  throw std::invalid_argument("unknown face style '" + s + "'");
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
  out.front = toFaceStyle(Rcpp::as<std::string>(m["front"]));
  out.back = toFaceStyle(Rcpp::as<std::string>(m["back"]));
  out.size = Rcpp::as<double>(m["size"]);
  out.fog = Rcpp::as<bool>(m["fog"]);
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

StackType toStackType(const std::string& type) {
  if (type == "shapes") return StackType::Shapes;
  if (type == "lights") return StackType::Lights;
  if (type == "bbox") return StackType::BBox;
  throw std::invalid_argument("unknown type '" + type + "'");
}

rglvtk::model::ShapeKind toShapeKind(const std::string& kind) {
  using rglvtk::model::ShapeKind;
  if (kind == "points") return ShapeKind::Points;
  if (kind == "lines") return ShapeKind::Lines;
  if (kind == "triangles") return ShapeKind::Triangles;
  if (kind == "quads") return ShapeKind::Quads;
  throw std::invalid_argument("unknown shape kind '" + kind + "'");
}

Rcpp::NumericVector colorToR(const Color& c) { return Rcpp::NumericVector::create(c.r, c.g, c.b); }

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
int rglvtk_device_open(int width, int height, bool offscreen, std::string interactor) {
  const int id = manager().open(width, height, offscreen, interactor);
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
  return Rcpp::List::create(Rcpp::Named("id") = d.id(), Rcpp::Named("offscreen") = d.offscreen(),
                            Rcpp::Named("window") = static_cast<double>(d.xWindow()));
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
int rglvtk_shape_add(std::string kind, Rcpp::NumericVector x, Rcpp::NumericVector y,
                     Rcpp::NumericVector z, Rcpp::NumericMatrix rgb, Rcpp::NumericVector alpha,
                     Rcpp::List material) {
  if (x.size() != y.size() || x.size() != z.size()) {
    throw std::invalid_argument("'x', 'y' and 'z' must have the same length");
  }
  rglvtk::device::Device& device = manager().currentDevice();
  auto shape = std::make_shared<const rglvtk::model::PrimitiveShape>(
      rglvtk::model::PrimitiveShape::fromCoordinates(
      toShapeKind(kind), x.begin(), y.begin(), z.begin(), static_cast<std::size_t>(x.size()),
      toColorSpec(rgb, alpha), toMaterial(material)));
  return pushAndShow(device, StackType::Shapes,
                     [&](rglvtk::model::Scene& scene) { return scene.pushShape(shape); });
}

static std::shared_ptr<const rglvtk::model::Image> textureOf(const rglvtk::model::Material& m) {
  if (m.texture.empty()) return nullptr;
  return rglvtk::device::readPng(m.texture);
}

// [[Rcpp::export(rng = false)]]
int rglvtk_spheres_add(Rcpp::NumericVector x, Rcpp::NumericVector y, Rcpp::NumericVector z,
                       Rcpp::NumericVector radius, Rcpp::NumericMatrix rgb,
                       Rcpp::NumericVector alpha, Rcpp::List material) {
  if (x.size() != y.size() || x.size() != z.size()) {
    throw std::invalid_argument("'x', 'y' and 'z' must have the same length");
  }
  const rglvtk::model::Material m = toMaterial(material);
  auto texture = textureOf(m);  // before the device: a bad file changes nothing
  rglvtk::device::Device& device = manager().currentDevice();
  auto shape = std::make_shared<const rglvtk::model::SphereSet>(
      rglvtk::model::SphereSet::fromCoordinates(
          x.begin(), y.begin(), z.begin(), static_cast<std::size_t>(x.size()),
          std::vector<double>(radius.begin(), radius.end()), toColorSpec(rgb, alpha), m,
          texture));
  return pushAndShow(device, StackType::Shapes,
                     [&](rglvtk::model::Scene& scene) { return scene.pushShape(shape); });
}

// [[Rcpp::export(rng = false)]]
int rglvtk_surface_add(Rcpp::NumericVector x, Rcpp::NumericVector z, Rcpp::NumericVector y,
                       Rcpp::NumericMatrix rgb, Rcpp::NumericVector alpha, Rcpp::List material) {
  if (static_cast<double>(y.size()) != static_cast<double>(x.size()) * z.size()) {
    throw std::invalid_argument("'y' must have length(x) * length(z) values");
  }
  const rglvtk::model::Material m = toMaterial(material);
  auto texture = textureOf(m);
  rglvtk::device::Device& device = manager().currentDevice();
  auto shape = std::make_shared<const rglvtk::model::Surface>(rglvtk::model::Surface::fromGrid(
      x.begin(), static_cast<std::size_t>(x.size()), z.begin(), static_cast<std::size_t>(z.size()),
      y.begin(), toColorSpec(rgb, alpha), m, texture));
  return pushAndShow(device, StackType::Shapes,
                     [&](rglvtk::model::Scene& scene) { return scene.pushShape(shape); });
}

// [[Rcpp::export(rng = false)]]
int rglvtk_texts_add(Rcpp::NumericVector x, Rcpp::NumericVector y, Rcpp::NumericVector z,
                     Rcpp::CharacterVector text, std::string justify, Rcpp::NumericMatrix rgb,
                     Rcpp::NumericVector alpha, Rcpp::List material, std::string fontFile,
                     int fontSize) {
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
  const rglvtk::model::Justify j = justify == "left"    ? rglvtk::model::Justify::Left
                                   : justify == "right" ? rglvtk::model::Justify::Right
                                                        : rglvtk::model::Justify::Center;
  rglvtk::device::Device& device = manager().currentDevice();
  auto shape = std::make_shared<const rglvtk::model::TextSet>(
      rglvtk::model::TextSet::fromCoordinates(x.begin(), y.begin(), z.begin(),
                                              static_cast<std::size_t>(x.size()), texts, present,
                                              j, toColorSpec(rgb, alpha), toMaterial(material),
                                              fontFile, fontSize));
  return pushAndShow(device, StackType::Shapes,
                     [&](rglvtk::model::Scene& scene) { return scene.pushShape(shape); });
}

// [[Rcpp::export(rng = false)]]
int rglvtk_light_add(double theta, double phi, bool viewpointRelative, Rcpp::NumericVector ambient,
                     Rcpp::NumericVector diffuse, Rcpp::NumericVector specular) {
  rglvtk::device::Device& device = manager().currentDevice();
  rglvtk::model::Light light;
  light.theta = theta;
  light.phi = phi;
  light.viewpointRelative = viewpointRelative;
  light.ambient = toColor(ambient);
  light.diffuse = toColor(diffuse);
  light.specular = toColor(specular);
  return pushAndShow(device, StackType::Lights,
                     [&](rglvtk::model::Scene& scene) { return scene.pushLight(light); });
}

// [[Rcpp::export(rng = false)]]
int rglvtk_viewpoint_set(double theta, double phi, double fov, double zoom, bool interactive) {
  rglvtk::device::Device& device = manager().currentDevice();
  rglvtk::model::Viewpoint vp;
  vp.theta = theta;
  vp.phi = phi;
  vp.fov = fov;
  vp.zoom = zoom;
  vp.interactive = interactive;
  const rglvtk::model::Viewpoint previous = device.scene().viewpoint();
  const int id = device.scene().setViewpoint(vp);
  try {
    device.changed();
  } catch (...) {
    device.scene().setViewpoint(previous);
    throw;
  }
  EventLoop::processPending();
  return id;
}

// Returns whether there was something to remove.
// [[Rcpp::export(rng = false)]]
bool rglvtk_pop(std::string type) {
  rglvtk::device::Device& device = manager().currentDevice();
  const bool removed = device.scene().pop(toStackType(type));
  if (removed) device.changed();
  EventLoop::processPending();
  return removed;
}

// [[Rcpp::export(rng = false)]]
bool rglvtk_clear(std::string type) {
  rglvtk::device::Device& device = manager().currentDevice();
  const bool removed = device.scene().clear(toStackType(type));
  if (removed) device.changed();
  EventLoop::processPending();
  return removed;
}

// [[Rcpp::export(rng = false)]]
Rcpp::List rglvtk_scene() {
  rglvtk::device::Device& device = manager().currentDevice();
  const rglvtk::model::Scene& scene = device.scene();
  int width = 0, height = 0;
  device.size(width, height);

  const auto& shapes = scene.shapes();
  const R_xlen_t ns = static_cast<R_xlen_t>(shapes.size());
  Rcpp::IntegerVector shapeId(ns);
  Rcpp::CharacterVector shapeKind(ns);
  Rcpp::NumericVector vertices(ns), primitives(ns), dropped(ns);
  Rcpp::LogicalVector translucent(ns), lit(ns);
  for (R_xlen_t i = 0; i < ns; ++i) {
    const auto& e = shapes[static_cast<std::size_t>(i)];
    shapeId[i] = e.id;
    shapeKind[i] = rglvtk::model::shapeKindName(e.object->kind());
    vertices[i] = static_cast<double>(e.object->vertexCount());
    primitives[i] = static_cast<double>(e.object->primitiveCount());
    dropped[i] = static_cast<double>(e.object->droppedPrimitives());
    translucent[i] = e.object->translucent();
    lit[i] = e.object->material().lit;
  }

  const auto& lights = scene.lights();
  const R_xlen_t nl = static_cast<R_xlen_t>(lights.size());
  Rcpp::IntegerVector lightId(nl);
  Rcpp::NumericVector lightTheta(nl), lightPhi(nl);
  Rcpp::LogicalVector lightRelative(nl);
  for (R_xlen_t i = 0; i < nl; ++i) {
    const auto& e = lights[static_cast<std::size_t>(i)];
    lightId[i] = e.id;
    lightTheta[i] = e.object->theta;
    lightPhi[i] = e.object->phi;
    lightRelative[i] = e.object->viewpointRelative;
  }

  const rglvtk::model::Viewpoint& vp = scene.viewpoint();
  const rglvtk::model::CameraFrame cam =
      rglvtk::model::frameCamera(vp, scene.dataBounds(), width, height);
  auto vec = [](const rglvtk::model::Vec3& v) { return Rcpp::NumericVector::create(v[0], v[1], v[2]); };
  const rglvtk::model::Bounds& b = scene.dataBounds();
  SEXP bounds = R_NilValue;
  Rcpp::NumericVector boundsVector;
  if (!b.empty) {
    boundsVector = Rcpp::NumericVector::create(b.lo[0], b.hi[0], b.lo[1], b.hi[1], b.lo[2], b.hi[2]);
    bounds = boundsVector;
  }
  return Rcpp::List::create(
      Rcpp::Named("device") = Rcpp::List::create(
          Rcpp::Named("id") = device.id(), Rcpp::Named("width") = width,
          Rcpp::Named("height") = height, Rcpp::Named("offscreen") = device.offscreen(),
          Rcpp::Named("actors") = static_cast<double>(device.actorCount())),
      Rcpp::Named("viewpoint") = Rcpp::List::create(
          Rcpp::Named("id") = scene.viewpointId(), Rcpp::Named("theta") = vp.theta, Rcpp::Named("phi") = vp.phi,
          Rcpp::Named("fov") = vp.fov, Rcpp::Named("zoom") = vp.zoom,
          Rcpp::Named("interactive") = vp.interactive),
      Rcpp::Named("camera") = Rcpp::List::create(
          Rcpp::Named("position") = vec(cam.position),
          Rcpp::Named("focal") = vec(cam.focalPoint), Rcpp::Named("up") = vec(cam.viewUp),
          Rcpp::Named("near") = cam.nearPlane, Rcpp::Named("far") = cam.farPlane,
          Rcpp::Named("orthographic") = cam.orthographic,
          Rcpp::Named("angle") = cam.viewAngle, Rcpp::Named("scale") = cam.parallelScale),
      Rcpp::Named("background") =
          Rcpp::List::create(Rcpp::Named("color") = colorToR(scene.background().color)),
      Rcpp::Named("shapes") = Rcpp::List::create(
          Rcpp::Named("id") = shapeId, Rcpp::Named("kind") = shapeKind,
          Rcpp::Named("vertices") = vertices, Rcpp::Named("primitives") = primitives,
          Rcpp::Named("dropped") = dropped, Rcpp::Named("translucent") = translucent,
          Rcpp::Named("lit") = lit),
      Rcpp::Named("lights") = Rcpp::List::create(
          Rcpp::Named("id") = lightId, Rcpp::Named("theta") = lightTheta,
          Rcpp::Named("phi") = lightPhi, Rcpp::Named("viewpoint.rel") = lightRelative),
      Rcpp::Named("bounds") = bounds);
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
