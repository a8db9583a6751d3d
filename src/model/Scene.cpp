#include "model/Scene.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "model/Planes.h"

namespace rglvtk {
namespace model {

Scene::Scene() {
  // RGL as shipped: a new device looks with a 90 degree field of view until
  // rgl.viewpoint() is called (whose own default is 60).
  Viewpoint first;
  first.fov = 90.0;
  setViewpoint(first);
  setBackground(Background{});
  pushLight(Light{});
}

int Scene::setBackground(const Background& bg) {
  background_ = bg;
  backgroundId_ = nextId_++;
  ++revision_;
  return backgroundId_;
}

int Scene::setBBox(const BBoxDecoration& bbox) {
  bbox_ = bbox;
  bboxId_ = nextId_++;
  ++revision_;
  return bboxId_;
}

Bounds Scene::framingBounds() const {
  return bbox_ ? decoratedBounds(*bbox_, dataBounds_) : dataBounds_;
}

int Scene::setViewpoint(const Viewpoint& vp) {
  viewpoint_ = vp;
  viewpointId_ = nextId_++;
  ++revision_;
  return viewpointId_;
}

void Scene::updateViewpoint(const Viewpoint& vp) {
  viewpoint_ = vp;
  ++revision_;
}

int Scene::pushShape(std::shared_ptr<const Shape> shape) {
  if (!shape) throw std::invalid_argument("no shape to push");
  const bool clips = shape->kind() == ShapeKind::ClipPlanes;
  if (clips) {
    const auto& more = static_cast<const ClipPlaneSet&>(*shape).planes();
    if (clipPlanes_.size() + more.size() > kMaxClipPlanes) {
      throw std::length_error("a scene holds at most " + std::to_string(kMaxClipPlanes) +
                              " clip planes; it has " + std::to_string(clipPlanes_.size()) +
                              " and " + std::to_string(more.size()) + " more were given");
    }
  }
  const int id = nextId_++;
  unclippedBounds_.add(shape->bounds());
  shapes_.push_back({id, std::move(shape)});
  if (clips) {
    recomputeBounds();
  } else {
    dataBounds_ = clipBounds(unclippedBounds_, clipPlanes_);
  }
  ++revision_;
  return id;
}

int Scene::pushLight(const Light& light) {
  if (lights_.size() >= kMaxLights) {
    throw std::length_error("a scene holds at most " + std::to_string(kMaxLights) +
                            " lights; remove one with rgl.pop(\"lights\") first");
  }
  const int id = nextId_++;
  lights_.push_back({id, std::make_shared<const Light>(light)});
  ++revision_;
  return id;
}

bool Scene::pop(StackType type) { return remove(type, false); }

bool Scene::clear(StackType type) { return remove(type, true); }

bool Scene::remove(StackType type, bool all) {
  switch (type) {
    case StackType::Shapes:
      if (shapes_.empty()) return false;
      shapes_.erase(all ? shapes_.begin() : shapes_.end() - 1, shapes_.end());
      recomputeBounds();
      break;
    case StackType::Lights:
      if (lights_.empty()) return false;
      lights_.erase(all ? lights_.begin() : lights_.end() - 1, lights_.end());
      break;
    case StackType::BBox:  // a slot: popping and clearing are the same
      if (!bbox_) return false;
      bbox_.reset();
      bboxId_ = 0;
      break;
  }
  ++revision_;
  return true;
}

bool Scene::removeId(int id) {
  auto byId = [id](const auto& e) { return e.id == id; };
  const auto shape = std::find_if(shapes_.begin(), shapes_.end(), byId);
  if (shape != shapes_.end()) {
    shapes_.erase(shape);
    recomputeBounds();
  } else {
    const auto light = std::find_if(lights_.begin(), lights_.end(), byId);
    if (light == lights_.end()) return false;
    lights_.erase(light);
  }
  ++revision_;
  return true;
}

bool Scene::hasTranslucentShapes() const {
  for (const auto& e : shapes_) {
    if (e.object->translucent()) return true;
  }
  return false;
}

void Scene::recomputeBounds() {
  unclippedBounds_ = Bounds{};
  clipPlanes_.clear();
  for (const auto& e : shapes_) {
    unclippedBounds_.add(e.object->bounds());
    if (e.object->kind() == ShapeKind::ClipPlanes) {
      const auto& planes = static_cast<const ClipPlaneSet&>(*e.object).planes();
      clipPlanes_.insert(clipPlanes_.end(), planes.begin(), planes.end());
    }
  }
  dataBounds_ = clipBounds(unclippedBounds_, clipPlanes_);
}

}  // namespace model
}  // namespace rglvtk
