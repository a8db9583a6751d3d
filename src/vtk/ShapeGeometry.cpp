// The one place that knows every kind of shape: picks the geometry builder.
#include <stdexcept>

#include "model/AbcLines.h"
#include "model/Planes.h"
#include "model/Primitive.h"
#include "model/Spheres.h"
#include "model/Sprites.h"
#include "model/Surface.h"
#include "model/Texts.h"
#include "vtk/PlaneGeometry.h"
#include "vtk/PrimitiveGeometry.h"
#include "vtk/ShapeActors.h"
#include "vtk/SphereGeometry.h"
#include "vtk/SpriteGeometry.h"
#include "vtk/SurfaceGeometry.h"
#include "vtk/TextLabels.h"

namespace rglvtk {
namespace vtk {

std::unique_ptr<ShapeActors> makeShapeActors(std::shared_ptr<const model::Shape> shape,
                                             const model::Quality& quality,
                                             const model::Bounds& sceneBounds) {
  using model::ShapeKind;
  ShapeDrawing drawing;
  switch (shape->kind()) {
    case ShapeKind::Spheres:
      drawing = sphereDrawing(static_cast<const model::SphereSet&>(*shape), quality);
      break;
    case ShapeKind::AbcLines:
      drawing = abclineDrawing(static_cast<const model::AbcLineSet&>(*shape), sceneBounds);
      break;
    case ShapeKind::Planes:
      drawing = planeDrawing(static_cast<const model::PlaneSet&>(*shape), sceneBounds);
      break;
    case ShapeKind::ClipPlanes:
      break;  // nothing drawn: the scene renderer clips the other shapes
    case ShapeKind::Sprites:
      drawing = spriteDrawing(static_cast<const model::SpriteSet&>(*shape));
      break;
    case ShapeKind::Surface:
      drawing = surfaceDrawing(static_cast<const model::Surface&>(*shape));
      break;
    case ShapeKind::Texts: {
      const auto& texts = static_cast<const model::TextSet&>(*shape);
      drawing = textDrawing(texts, texts.fontFile(), texts.fontSize());
      break;
    }
    default:
      drawing = primitiveDrawing(static_cast<const model::PrimitiveShape&>(*shape));
      break;
  }
  return std::make_unique<ShapeActors>(std::move(shape), std::move(drawing));
}

}  // namespace vtk
}  // namespace rglvtk
