#include "model/Scene.h"

namespace rglvtk {
namespace model {

void Scene::setBackground(const Background& bg) {
  background_ = bg;
  ++revision_;
}

}  // namespace model
}  // namespace rglvtk
