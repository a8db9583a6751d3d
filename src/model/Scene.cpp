#include "model/Scene.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace rglvtk {
namespace model {

Scene::Scene() {
  rootId_ = nextId_++;
  Subscene root;
  root.id_ = rootId_;
  subscenes_.emplace(rootId_, std::move(root));
  currentId_ = rootId_;
  // RGL as shipped: a new device looks with a 90 degree field of view until
  // rgl.viewpoint() is called (whose own default is 60).
  Viewpoint first;
  first.fov = 90.0;
  setViewpoint(first);
  setBackground(Background{});
  pushLight(Light{});
}

namespace {
constexpr double kMaxPixels = 1 << 29;  // x + width stays an int too
}  // namespace

// --- the tree ----------------------------------------------------------------

const Subscene* Scene::findSubscene(int id) const {
  const auto it = subscenes_.find(id);
  return it == subscenes_.end() ? nullptr : &it->second;
}

const Subscene& Scene::subscene(int id) const {
  const Subscene* s = findSubscene(id);
  if (s == nullptr) throw std::invalid_argument("there is no subscene " + std::to_string(id));
  return *s;
}

Subscene& Scene::mutableSubscene(int id) {
  return const_cast<Subscene&>(subscene(id));
}

void Scene::checkEmbeddings(const Embeddings& e, bool root) {
  if (e.mouse == Embedding::Modify) {
    throw std::invalid_argument("the mouse embedding cannot be 'modify'");
  }
  if (root && (e.viewport != Embedding::Replace || e.projection != Embedding::Replace ||
               e.model != Embedding::Replace)) {
    throw std::invalid_argument("the root subscene has no parent to inherit from");
  }
}

void Scene::changed(int subscene) {
  // One sequence for every scene (and every copy of one), so that a
  // scene restored from a copy never repeats a number the VTK layer saw.
  static std::atomic<std::uint64_t> next{1};
  lastChange_ = ++next;
  if (subscene == 0) {
    revision_ = lastChange_;
    localChanges_.clear();
  } else {
    mutableSubscene(subscene).localRevision_ = lastChange_;
    localChanges_.push_back({lastChange_, subscene});
  }
}

std::uint64_t Scene::revisionOf(int id) const {
  const Subscene* s = findSubscene(id);
  return std::max(revision_, s != nullptr ? s->localRevision_ : 0);
}

void Scene::setCurrent(int id) {
  subscene(id);
  currentId_ = id;
}

void Scene::collectSubtree(int id, std::vector<int>& out) const {
  out.push_back(id);
  for (int child : subscene(id).children()) collectSubtree(child, out);
}

std::vector<int> Scene::subsceneIds() const {
  std::vector<int> out;
  collectSubtree(rootId_, out);
  return out;
}

int Scene::addSubscene(int parent, const Embeddings& embeddings, bool ignoreExtent) {
  Subscene& p = mutableSubscene(parent);
  checkEmbeddings(embeddings, false);
  Subscene s;
  s.id_ = nextId_++;
  s.parent_ = parent;
  s.embeddings_ = embeddings;
  s.ignoreExtent_ = ignoreExtent;
  // Its own viewpoint starts as the view it is made in.
  s.viewpoint_ = viewpointOf(parent);
  s.boundsScale_ = s.viewpoint_.scale;
  s.viewpointId_ = nextId_++;
  const int id = s.id_;
  subscenes_.emplace(id, std::move(s));
  try {
    p.children_.push_back(id);
  } catch (...) {
    subscenes_.erase(id);
    throw;
  }
  // An empty subscene changes nothing the others draw.
  changed(id);
  return id;
}

void Scene::setViewport(int id, const Viewport& viewport) {
  if (!(viewport.width > 0) || !(viewport.height > 0)) {
    throw std::invalid_argument("a viewport needs a positive width and height");
  }
  mutableSubscene(id).viewport_ = viewport;
  changed();
}

void Scene::setEmbeddings(int id, const Embeddings& embeddings) {
  Subscene& s = mutableSubscene(id);
  checkEmbeddings(embeddings, id == rootId_);
  s.embeddings_ = embeddings;
  refreshBoundsScales();
  changed();
}

void Scene::refreshBoundsScales() {
  for (int id : subsceneIds()) {
    const Vec3 scale = viewpointOf(id).scale;
    Subscene& s = mutableSubscene(id);
    if (scale == s.boundsScale_) continue;
    s.boundsScale_ = scale;
    s.recomputeBounds();
  }
}

void Scene::setListeners(int id, const std::vector<int>& listeners) {
  for (int l : listeners) subscene(l);
  mutableSubscene(id).listeners_ = listeners;
}

int Scene::sourceOf(int id, Embedding Embeddings::*property) const {
  const Subscene* s = &subscene(id);
  while (s->parent() != 0 && s->embeddings().*property == Embedding::Inherit) {
    s = &subscene(s->parent());
  }
  return s->id();
}

int Scene::modelSource(int id) const { return sourceOf(id, &Embeddings::model); }

int Scene::projectionSource(int id) const { return sourceOf(id, &Embeddings::projection); }

Viewpoint Scene::viewpointOf(int id) const {
  const Subscene& s = subscene(id);
  const Subscene& m = subscene(modelSource(id));
  const Subscene& p = subscene(projectionSource(id));
  Viewpoint vp = m.ownViewpoint();
  if (m.embeddings().model == Embedding::Modify && m.parent() != 0) {
    // "modify": the parent's orbit, then this subscene's own user matrix.
    const Viewpoint outer = viewpointOf(m.parent());
    const Matrix4 inner = vp.userMatrix;
    vp = outer;
    vp.userMatrix = multiply(outer.userMatrix, inner);
  }
  vp.fov = p.ownViewpoint().fov;
  vp.zoom = p.ownViewpoint().zoom;
  vp.observerAuto = p.ownViewpoint().observerAuto;
  vp.observer = p.ownViewpoint().observer;
  vp.userProjection = p.ownViewpoint().userProjection;
  vp.interactive = s.ownViewpoint().interactive && m.ownViewpoint().interactive;
  return vp;
}

Bounds Scene::extentOf(int id) const {
  const Subscene& s = subscene(id);
  Bounds b = s.dataBounds();
  for (int child : s.children()) {
    if (!subscene(child).ignoreExtent()) b.add(extentOf(child));
  }
  return b;
}

Bounds Scene::framingBoundsOf(int id) const {
  const Subscene& p = subscene(projectionSource(id));
  const Bounds data = extentOf(p.id());
  return p.bbox() ? decoratedBounds(*p.bbox(), data) : data;
}

const Background& Scene::backgroundOf(int id) const {
  const Subscene* s = &subscene(id);
  while (s->background() == nullptr) s = &subscene(s->parent());
  return *s->background();
}

PixelRect Scene::pixelViewport(int id, int windowWidth, int windowHeight) const {
  const Subscene& s = subscene(id);
  PixelRect outer{0, 0, windowWidth, windowHeight};
  if (s.parent() != 0 && s.embeddings().viewport != Embedding::Replace) {
    outer = pixelViewport(s.parent(), windowWidth, windowHeight);
  }
  const Viewport& v = s.parent() != 0 && s.embeddings().viewport == Embedding::Inherit
                          ? Viewport{}
                          : s.viewport();
  // Viewports far outside the window stay representable: a double beyond
  // int's range has no int conversion (undefined behaviour).
  auto pixels = [](double p) {
    return static_cast<int>(std::clamp(p, -kMaxPixels, kMaxPixels));
  };
  PixelRect r;
  r.x = pixels(outer.x + v.x * outer.width);
  r.y = pixels(outer.y + v.y * outer.height);
  r.width = std::max(1, pixels(v.width * outer.width));
  r.height = std::max(1, pixels(v.height * outer.height));
  return r;
}

int Scene::subsceneAt(int x, int y, int windowWidth, int windowHeight) const {
  int found = 0;
  for (int id : subsceneIds()) {
    if (pixelViewport(id, windowWidth, windowHeight).contains(x, y)) found = id;
  }
  return found;
}

void Scene::updateViewpoint(int id, const Viewpoint& vp) {
  Subscene& m = mutableSubscene(modelSource(id));
  Subscene& p = mutableSubscene(projectionSource(id));
  // The orbit and user matrix go to the model source, fov and zoom to the
  // projection source; each keeps the rest of its own.
  const Viewpoint before = m.viewpoint_;
  m.viewpoint_ = vp;
  m.viewpoint_.interactive = before.interactive;
  if (&p != &m) {
    m.viewpoint_.fov = before.fov;
    m.viewpoint_.zoom = before.zoom;
    m.viewpoint_.observerAuto = before.observerAuto;
    m.viewpoint_.observer = before.observer;
    m.viewpoint_.userProjection = before.userProjection;
  }
  p.viewpoint_.fov = vp.fov;
  p.viewpoint_.zoom = vp.zoom;
  p.viewpoint_.observerAuto = vp.observerAuto;
  p.viewpoint_.observer = vp.observer;
  p.viewpoint_.userProjection = vp.userProjection;
  if (vp.scale != before.scale) refreshBoundsScales();
  changed();
}

// --- the registry --------------------------------------------------------------

std::optional<ObjectType> Scene::typeOf(int id) const {
  if (subscenes_.count(id) != 0) return ObjectType::Subscene;
  const auto it = objects_.find(id);
  if (it == objects_.end()) return std::nullopt;
  return it->second.type;
}

void Scene::place(Subscene& s, int id, const Object& object) {
  switch (object.type) {
    case ObjectType::Shape: {
      const std::size_t planes = object.shape->clipPlanes().size();
      if (planes > 0 && s.clipPlanes_.size() + planes > kMaxClipPlanes) {
        throw std::length_error("a scene holds at most " + std::to_string(kMaxClipPlanes) +
                                " clip planes; it has " + std::to_string(s.clipPlanes_.size()) +
                                " and " + std::to_string(planes) + " more were given");
      }
      s.shapes_.push_back({id, object.shape, !object.ignoreExtent});
      if (!object.ignoreExtent) s.unclippedBounds_.add(object.shape->boundsAt(s.boundsScale_));
      if (planes > 0) {
        s.recomputeBounds();
      } else {
        s.dataBounds_ = clipBounds(s.unclippedBounds_, s.clipPlanes_);
      }
      break;
    }
    case ObjectType::Light:
      if (s.lights_.size() >= kMaxLights) {
        throw std::length_error("a scene holds at most " + std::to_string(kMaxLights) +
                                " lights; remove one with rgl.pop(\"lights\") first");
      }
      s.lights_.push_back({id, object.light});
      break;
    case ObjectType::BBox:
      s.bbox_ = object.bbox;
      s.bboxId_ = id;
      break;
    case ObjectType::Background:
      s.background_ = object.background;
      s.backgroundId_ = id;
      break;
    case ObjectType::Subscene:
      throw std::invalid_argument("a subscene cannot be added to another");
  }
}

bool Scene::unplace(Subscene& s, int id) {
  auto byId = [id](const auto& e) { return e.id == id; };
  const auto shape = std::find_if(s.shapes_.begin(), s.shapes_.end(), byId);
  if (shape != s.shapes_.end()) {
    s.shapes_.erase(shape);
    s.recomputeBounds();
    return true;
  }
  const auto light = std::find_if(s.lights_.begin(), s.lights_.end(), byId);
  if (light != s.lights_.end()) {
    s.lights_.erase(light);
    return true;
  }
  if (s.bboxId_ == id && id != 0) {
    s.bbox_.reset();
    s.bboxId_ = 0;
    return true;
  }
  if (s.backgroundId_ == id && id != 0) {
    if (s.id_ == rootId_) return false;  // the root keeps its background
    s.background_.reset();
    s.backgroundId_ = 0;
    return true;
  }
  return false;
}

std::unordered_set<int> Scene::idsInUse() const {
  std::unordered_set<int> used;
  for (const auto& entry : subscenes_) {
    for (int id : entry.second.objectIds()) used.insert(id);
  }
  return used;
}

void Scene::forgetUnused(const std::vector<int>& ids) {
  // One pass over the subscenes, not one per id: clearing n shapes stays
  // linear in n.
  if (ids.empty()) return;
  const std::unordered_set<int> used = idsInUse();
  for (int id : ids) {
    if (used.count(id) == 0) objects_.erase(id);
  }
}

void Scene::addToSubscene(int to, int id) {
  Subscene& s = mutableSubscene(to);
  const auto it = objects_.find(id);
  if (it == objects_.end()) {
    throw std::invalid_argument(subscenes_.count(id) != 0
                                    ? "a subscene cannot be added to another"
                                    : "there is no object " + std::to_string(id));
  }
  if (s.contains(id)) {
    throw std::invalid_argument("subscene " + std::to_string(to) + " holds " +
                                std::to_string(id) + " already");
  }
  // Replacing a bbox or background drops the old one where no one else shows it.
  std::vector<int> replaced;
  if (it->second.type == ObjectType::BBox && s.bboxId_ != 0) replaced.push_back(s.bboxId_);
  if (it->second.type == ObjectType::Background && s.backgroundId_ != 0) {
    replaced.push_back(s.backgroundId_);
  }
  place(s, id, it->second);
  forgetUnused(replaced);
  // A subscene's lights light its own shapes only (newSubscene3d() copies
  // its parent's into each new one).
  changed(it->second.type == ObjectType::Light ? to : 0);
}

bool Scene::removeFromSubscene(int from, int id) {
  if (!unplace(mutableSubscene(from), id)) return false;
  changed();
  return true;
}

bool Scene::removeId(int id) {
  const auto sub = subscenes_.find(id);
  if (sub != subscenes_.end()) {
    if (id == rootId_) return false;
    std::vector<int> gone;
    collectSubtree(id, gone);
    const int parent = sub->second.parent();
    Subscene& p = mutableSubscene(parent);
    p.children_.erase(std::remove(p.children_.begin(), p.children_.end(), id), p.children_.end());
    std::vector<int> held;
    for (int g : gone) {
      const std::vector<int> ids = subscene(g).objectIds();
      held.insert(held.end(), ids.begin(), ids.end());
      if (g == currentId_) currentId_ = parent;
    }
    for (int g : gone) subscenes_.erase(g);
    for (auto& entry : subscenes_) {
      auto& l = entry.second.listeners_;
      for (int g : gone) l.erase(std::remove(l.begin(), l.end(), g), l.end());
    }
    forgetUnused(held);
    changed();
    return true;
  }
  if (objects_.count(id) == 0) return false;
  // The root's background can be replaced, not removed.
  if (subscene(rootId_).backgroundId() == id) return false;
  for (auto& entry : subscenes_) unplace(entry.second, id);
  objects_.erase(id);
  changed();
  return true;
}

std::size_t Scene::collectGarbage(const std::vector<int>& protect) {
  std::unordered_set<int> keep = idsInUse();
  keep.insert(protect.begin(), protect.end());
  std::size_t removed = 0;
  for (auto it = objects_.begin(); it != objects_.end();) {
    if (keep.count(it->first) == 0) {
      it = objects_.erase(it);
      ++removed;
    } else {
      ++it;
    }
  }
  if (removed > 0) changed();
  return removed;
}

// --- the current subscene ------------------------------------------------------

int Scene::setBackground(const Background& bg) {
  return addToCurrent({ObjectType::Background, nullptr, nullptr,
                       std::make_shared<const Background>(bg), nullptr, false});
}

int Scene::setBBox(const BBoxDecoration& bbox) {
  return addToCurrent({ObjectType::BBox, nullptr, nullptr, nullptr,
                       std::make_shared<const BBoxDecoration>(bbox), false});
}

int Scene::addToCurrent(Object object) {
  Subscene& s = mutableSubscene(currentId_);
  // A new bbox or background replaces the subscene's old one.
  const int replaced = object.type == ObjectType::BBox         ? s.bboxId_
                       : object.type == ObjectType::Background ? s.backgroundId_
                                                               : 0;
  const int id = nextId_;
  place(s, id, object);  // throws (the limits) before anything changed
  ++nextId_;
  objects_.emplace(id, std::move(object));
  if (replaced != 0) forgetUnused({replaced});
  changed();
  return id;
}

int Scene::setViewpoint(const Viewpoint& vp) {
  updateViewpoint(currentId_, vp);
  Subscene& m = mutableSubscene(modelSource(currentId_));
  m.viewpoint_.interactive = vp.interactive;
  m.viewpointId_ = nextId_++;
  return m.viewpointId_;
}

int Scene::pushShape(std::shared_ptr<const Shape> shape) {
  if (!shape) throw std::invalid_argument("no shape to push");
  return addToCurrent(
      {ObjectType::Shape, std::move(shape), nullptr, nullptr, nullptr, ignoreExtent_});
}

int Scene::pushLight(const Light& light) {
  return addToCurrent(
      {ObjectType::Light, nullptr, std::make_shared<const Light>(light), nullptr, nullptr, false});
}

bool Scene::pop(StackType type) { return remove(currentId_, type, false); }

bool Scene::clear(StackType type) { return remove(currentId_, type, true); }

bool Scene::clearIn(int id, StackType type) { return remove(id, type, true); }

bool Scene::remove(int id, StackType type, bool all) {
  Subscene& s = mutableSubscene(id);
  std::vector<int> gone;
  switch (type) {
    case StackType::Shapes:
      if (s.shapes_.empty()) return false;
      for (auto it = all ? s.shapes_.begin() : s.shapes_.end() - 1; it != s.shapes_.end(); ++it) {
        gone.push_back(it->id);
      }
      s.shapes_.erase(all ? s.shapes_.begin() : s.shapes_.end() - 1, s.shapes_.end());
      s.recomputeBounds();
      break;
    case StackType::Lights:
      if (s.lights_.empty()) return false;
      for (auto it = all ? s.lights_.begin() : s.lights_.end() - 1; it != s.lights_.end(); ++it) {
        gone.push_back(it->id);
      }
      s.lights_.erase(all ? s.lights_.begin() : s.lights_.end() - 1, s.lights_.end());
      break;
    case StackType::BBox:  // a slot: popping and clearing are the same
      if (!s.bbox_) return false;
      gone.push_back(s.bboxId_);
      s.bbox_.reset();
      s.bboxId_ = 0;
      break;
  }
  forgetUnused(gone);
  changed();
  return true;
}

}  // namespace model
}  // namespace rglvtk
