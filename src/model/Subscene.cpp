#include "model/Subscene.h"

#include <algorithm>

namespace rglvtk {
namespace model {

bool Subscene::contains(int id) const {
  auto byId = [id](const auto& e) { return e.id == id; };
  return std::any_of(shapes_.begin(), shapes_.end(), byId) ||
         std::any_of(lights_.begin(), lights_.end(), byId) || bboxId_ == id ||
         backgroundId_ == id;
}

std::vector<int> Subscene::objectIds() const {
  std::vector<int> ids;
  for (const auto& e : shapes_) ids.push_back(e.id);
  for (const auto& e : lights_) ids.push_back(e.id);
  if (bboxId_ != 0) ids.push_back(bboxId_);
  if (backgroundId_ != 0) ids.push_back(backgroundId_);
  return ids;
}

bool Subscene::hasTranslucentShapes() const {
  return std::any_of(shapes_.begin(), shapes_.end(),
                     [](const Entry<Shape>& e) { return e.object->translucent(); });
}

void Subscene::recomputeBounds() {
  unclippedBounds_ = Bounds{};
  clipPlanes_.clear();
  for (const auto& e : shapes_) {
    if (e.countsInExtent) unclippedBounds_.add(e.object->boundsAt(boundsScale_));
    const std::vector<Plane>& planes = e.object->clipPlanes();
    clipPlanes_.insert(clipPlanes_.end(), planes.begin(), planes.end());
  }
  dataBounds_ = clipBounds(unclippedBounds_, clipPlanes_);
}

}  // namespace model
}  // namespace rglvtk
