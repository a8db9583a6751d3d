#include "vtk/PlaneGeometry.h"

#include <memory>

#include "vtk/PrimitiveGeometry.h"

namespace rglvtk {
namespace vtk {
namespace {

ShapeDrawing drawingOf(std::shared_ptr<const model::PrimitiveShape> clipped) {
  ShapeDrawing d = primitiveDrawing(*clipped);
  d.derived = std::move(clipped);  // its arrays are what d.data reads
  return d;
}

}  // namespace

ShapeDrawing abclineDrawing(const model::AbcLineSet& lines, const model::Bounds& box) {
  return drawingOf(std::make_shared<const model::PrimitiveShape>(lines.segments(box)));
}

ShapeDrawing planeDrawing(const model::PlaneSet& planes, const model::Bounds& box) {
  return drawingOf(std::make_shared<const model::PrimitiveShape>(planes.triangles(box)));
}

}  // namespace vtk
}  // namespace rglvtk
