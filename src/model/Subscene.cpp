#include "model/Subscene.h"

#include <algorithm>

#include "model/Planes.h"

namespace rglvtk {
namespace model {

bool Subscene::contains(int id) const {
  auto byId = [id](const auto& e) { return e.id == id; };
  return std::any_of(shapes_.begin(), shapes_.end(), byId) ||
         std::any_of(lights_.begin(), lights_.end(), byId) || bboxId_ == id ||
         backgroundId_ == id;
}

bool Subscene::hasTranslucentShapes() const {
  return std::any_of(shapes_.begin(), shapes_.end(),
                     [](const Entry<Shape>& e) { return e.object->translucent(); });
}

void Subscene::recomputeBounds() {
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
