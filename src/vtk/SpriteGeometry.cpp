#include "vtk/SpriteGeometry.h"

#include <cstdint>
#include <memory>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "vtk/PrimitiveGeometry.h"
#include "vtk/Texture.h"

namespace rglvtk {
namespace vtk {
namespace {

// What the per-render update changes, and the camera axes it last used.
struct SpriteView {
  const model::SpriteSet* sprites = nullptr;
  vtkSmartPointer<vtkDoubleArray> coordinates;
  vtkSmartPointer<vtkFloatArray> normals;       // null when unlit
  vtkSmartPointer<vtkUnsignedCharArray> colors;  // null when uniform
  vtkSmartPointer<vtkPolyData> data;
  model::Vec3 right{0, 0, 0}, up{0, 0, 0};
  bool valid = false;
  // Back to front (translucent sprites drawn without depth peeling): the
  // sprite in each slot, for the current view.
  bool ordered = false;
  std::vector<std::uint32_t> order;
  bool colorsWritten = false;

  void setOrdered(bool on) {
    if (on == ordered) return;
    ordered = on;
    if (valid) place();
  }

  void update(const model::Vec3& towardsEye, const model::Vec3& viewUp) {
    model::Vec3 r, u;
    if (!model::screenAxes(towardsEye, viewUp, r, u)) return;
    if (valid && r == right && u == up) return;  // the camera moved, but did not turn
    right = r;
    up = u;
    valid = true;
    place();
  }

  void place() {
    // Colours move only with the order: written when sorted, or when the
    // data's order returns.
    const bool recolor = ordered || !order.empty() || !colorsWritten;
    if (ordered) {
      order = sprites->farToNear(model::cross(right, up));
    } else {
      order.clear();
    }
    const std::uint32_t* slots = order.empty() ? nullptr : order.data();
    sprites->corners(right, up, coordinates->GetPointer(0), slots);
    coordinates->Modified();
    if (colors && recolor) writeColors(slots);
    colorsWritten = true;
    if (normals) {
      // The normal points at the viewer: the screen's out-of-plane axis.
      const model::Vec3 n = model::cross(right, up);
      float* out = normals->GetPointer(0);
      const vtkIdType count = normals->GetNumberOfTuples();
      for (vtkIdType i = 0; i < count; ++i) {
        out[3 * i] = static_cast<float>(n[0]);
        out[3 * i + 1] = static_cast<float>(n[1]);
        out[3 * i + 2] = static_cast<float>(n[2]);
      }
      normals->Modified();
    }
    data->GetPoints()->Modified();
    data->Modified();
  }

  // One colour per sprite, on each of its corners, slot k holding sprite slots[k].
  void writeColors(const std::uint32_t* slots) {
    std::uint8_t* out = colors->GetPointer(0);
    const std::uint8_t* in = sprites->rgba().data();
    const std::size_t n = sprites->sizes().size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint8_t* c = in + 4 * (slots != nullptr ? slots[k] : k);
      for (int corner = 0; corner < 4; ++corner) {
        for (int j = 0; j < 4; ++j) *out++ = c[j];
      }
    }
    colors->Modified();
  }
};

}  // namespace

ShapeDrawing spriteDrawing(const model::SpriteSet& s) {
  const std::size_t n = s.sizes().size();
  const std::size_t vertices = 4 * n;
  const model::Material& m = s.material();
  auto data = vtkSmartPointer<vtkPolyData>::New();

  auto view = std::make_shared<SpriteView>();
  view->sprites = &s;  // the shape outlives its actors' drawing
  view->data = data;
  view->coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  view->coordinates->SetNumberOfComponents(3);
  view->coordinates->SetNumberOfTuples(static_cast<vtkIdType>(vertices));
  vtkNew<vtkPoints> points;
  points->SetData(view->coordinates);
  data->SetPoints(points);
  data->SetPolys(makeCells(vertices, 4));  // the quads 0-1-2-3, 4-5-6-7, ...

  if (m.lit) {
    view->normals = vtkSmartPointer<vtkFloatArray>::New();
    view->normals->SetName("normals");
    view->normals->SetNumberOfComponents(3);
    view->normals->SetNumberOfTuples(static_cast<vtkIdType>(vertices));
    data->GetPointData()->SetNormals(view->normals);
  }
  if (s.texture()) {
    vtkNew<vtkFloatArray> tcoords;
    tcoords->SetName("tcoords");
    tcoords->SetNumberOfComponents(2);
    tcoords->SetNumberOfTuples(static_cast<vtkIdType>(vertices));
    float* t = tcoords->GetPointer(0);
    static const float kCorner[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 8; ++k) t[8 * i + k] = kCorner[k];
    }
    data->GetPointData()->SetTCoords(tcoords);
  }

  ShapeDrawing d;
  d.faces = true;
  d.uniformColor = s.uniformColor();
  d.scalars = !s.rgba().empty();
  if (d.scalars) {
    view->colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
    view->colors->SetName("colors");
    view->colors->SetNumberOfComponents(4);
    view->colors->SetNumberOfTuples(static_cast<vtkIdType>(vertices));
    data->GetPointData()->SetScalars(view->colors);
  }
  d.texture = makeTexture(s.texture(), m);
  d.data = data;

  // Until the first render: the default view's axes.
  view->update({0, 0, 1}, {0, 1, 0});
  d.viewUpdate = [view](const model::Vec3& towardsEye, const model::Vec3& up) {
    view->update(towardsEye, up);
  };
  d.order = [view](bool on) { view->setOrdered(on); };
  return d;
}

}  // namespace vtk
}  // namespace rglvtk
