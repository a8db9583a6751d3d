#include "model/ShapeVertices.h"

#include "model/CentredSet.h"
#include "model/Mesh.h"
#include "model/Primitive.h"
#include "model/Surface.h"
#include "model/Texts.h"

namespace rglvtk {
namespace model {

const Shape* findShape(const Scene& scene, int id) {
  for (int s : scene.subsceneIds()) {
    for (const Entry<Shape>& e : scene.subscene(s).shapes()) {
      if (e.id == id) return e.object.get();
    }
  }
  return nullptr;
}

std::vector<double> shapeVertices(const Shape& shape) {
  if (const auto* p = dynamic_cast<const PrimitiveShape*>(&shape)) return p->xyz();
  if (const auto* c = dynamic_cast<const CentredSet*>(&shape)) return c->centres();
  if (const auto* s = dynamic_cast<const Surface*>(&shape)) return s->xyz();
  if (const auto* m = dynamic_cast<const MeshShape*>(&shape)) return m->geometry().positions;
  if (const auto* t = dynamic_cast<const TextSet*>(&shape)) return t->anchors();
  return {};
}

}  // namespace model
}  // namespace rglvtk
