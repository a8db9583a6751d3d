#include "vtk/ShapeSpritesDrawing.h"

#include <memory>

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "vtk/GeometryDrawing.h"

namespace rglvtk {
namespace vtk {
namespace {

// What a camera update rewrites for one shape's copies, and the camera it
// last placed them for.
struct Placer {
  const model::ShapeSprites* sprites = nullptr;
  std::shared_ptr<const model::DrawnGeometry> shape;  // one copy's geometry
  vtkSmartPointer<vtkPolyData> data;
  vtkSmartPointer<vtkDoubleArray> coordinates;
  vtkSmartPointer<vtkFloatArray> normals;  // null without
  bool placed = false;
  model::SpriteCamera last;

  static bool same(const model::SpriteCamera& a, const model::SpriteCamera& b) {
    return a.dataToEye.m == b.dataToEye.m && a.eyeToClip.m == b.eyeToClip.m &&
           a.width == b.width && a.height == b.height && a.zoom == b.zoom;
  }

  void update(const model::SpriteCamera& camera) {
    if (placed && same(camera, last)) return;
    placed = true;
    last = camera;
    sprites->place(*shape, camera, coordinates->GetPointer(0),
                   normals ? normals->GetPointer(0) : nullptr);
    coordinates->Modified();
    data->GetPoints()->Modified();
    if (normals) normals->Modified();
    data->Modified();
  }
};

}  // namespace

ShapeDrawing shapeSpritesDrawing(const model::ShapeSprites& sprites,
                                 const model::DrawContext& context) {
  ShapeDrawing d;  // no data of its own: its children draw
  const model::SpriteCamera initial;
  for (const auto& shape : sprites.shapes()) {
    std::shared_ptr<const model::DrawnGeometry> one = shape->drawn(context);
    ShapeDrawing copies = geometryDrawing(sprites.copies(*one, initial), true);
    if (sprites.followsCamera()) {
      auto placer = std::make_shared<Placer>();
      placer->sprites = &sprites;  // the shape outlives its actors' drawing
      placer->shape = one;
      placer->data = copies.data;
      placer->coordinates =
          vtkDoubleArray::SafeDownCast(copies.data->GetPoints()->GetData());
      vtkDataArray* n = copies.data->GetPointData()->GetNormals();
      if (n == nullptr) n = copies.data->GetCellData()->GetNormals();
      placer->normals = vtkFloatArray::SafeDownCast(n);
      if (placer->coordinates) {
        copies.cameraUpdate = [placer](const model::SpriteCamera& camera) {
          placer->update(camera);
        };
      }
    }
    d.children.push_back(std::make_shared<ShapeActors>(shape, std::move(copies)));
  }
  return d;
}

}  // namespace vtk
}  // namespace rglvtk
