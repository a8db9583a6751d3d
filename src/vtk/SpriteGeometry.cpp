#include "vtk/SpriteGeometry.h"

#include <cstdint>
#include <memory>

#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "vtk/GeometryDrawing.h"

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
  model::Vec3 towards{0, 0, 1};  // the view rotating sprites were last ordered for
  bool valid = false;
  // Back to front (translucent sprites drawn without depth peeling): the
  // sprite in each slot, for the current view.
  bool ordered = false;
  std::vector<std::uint32_t> order;
  bool colorsWritten = false;
  // Fixed-size squares: the camera they were last placed for.
  model::SpriteCamera camera;
  bool cameraValid = false;

  void setOrdered(bool on) {
    if (on == ordered) return;
    ordered = on;
    if (valid) place();
  }

  void update(const model::Vec3& towardsEye, const model::Vec3& viewUp) {
    if (sprites->rotating()) {
      // In the data's x-y plane: only their order follows the view.
      if (ordered && towardsEye != towards) {
        towards = towardsEye;
        place();
      }
      return;
    }
    model::Vec3 r, u;
    if (!model::screenAxes(towardsEye, viewUp, r, u)) return;
    if (valid && r == right && u == up) return;  // the camera moved, but did not turn
    right = r;
    up = u;
    valid = true;
    place();
  }

  // Fixed-size squares move with every change of the camera, the window
  // and the zoom, not only when the view turns.
  void updateCamera(const model::SpriteCamera& c) {
    if (cameraValid && sameCamera(c, camera)) return;
    camera = c;
    cameraValid = true;
    place();
  }

  static bool sameCamera(const model::SpriteCamera& a, const model::SpriteCamera& b) {
    for (int r = 0; r < 4; ++r) {
      for (int k = 0; k < 4; ++k) {
        if (a.dataToEye.at(r, k) != b.dataToEye.at(r, k) ||
            a.eyeToClip.at(r, k) != b.eyeToClip.at(r, k)) {
          return false;
        }
      }
    }
    return a.width == b.width && a.height == b.height && a.zoom == b.zoom;
  }

  void place() {
    // Colours move only with the order: written when sorted, or when the
    // data's order returns.
    const bool recolor = ordered || !order.empty() || !colorsWritten;
    if (ordered) {
      order = sprites->farToNear(sprites->rotating() ? towards : model::cross(right, up));
    } else {
      order.clear();
    }
    const std::uint32_t* slots = order.empty() ? nullptr : order.data();
    if (sprites->fixedSize() && cameraValid) {
      sprites->fixedCorners(camera, coordinates->GetPointer(0), slots);
    } else {
      sprites->corners(right, up, coordinates->GetPointer(0), slots);
    }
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

ShapeDrawing spriteDrawing(const model::SpriteSet& s, const model::DrawContext& context) {
  // VTK's own arrays, which the view updates rewrite.
  ShapeDrawing d = geometryDrawing(s.drawn(context), true);
  vtkPolyData* data = d.data;
  auto view = std::make_shared<SpriteView>();
  view->sprites = &s;  // the shape outlives its actors' drawing
  view->data = data;
  view->coordinates = vtkDoubleArray::SafeDownCast(data->GetPoints()->GetData());
  view->normals = vtkFloatArray::SafeDownCast(data->GetPointData()->GetNormals());
  view->colors = vtkUnsignedCharArray::SafeDownCast(data->GetPointData()->GetScalars());
  // As drawn: the context's view, colours in the data's order.
  view->right = s.rotating() ? model::Vec3{1, 0, 0} : context.right;
  view->up = s.rotating() ? model::Vec3{0, 1, 0} : context.up;
  view->valid = true;
  view->colorsWritten = true;
  d.viewUpdate = [view](const model::Vec3& towardsEye, const model::Vec3& up) {
    view->update(towardsEye, up);
  };
  d.order = [view](bool on) { view->setOrdered(on); };
  if (s.fixedSize()) {
    d.cameraUpdate = [view](const model::SpriteCamera& camera) { view->updateCamera(camera); };
  }
  return d;
}

}  // namespace vtk
}  // namespace rglvtk
