#include "vtk/ShapeActors.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUniforms.h>
#include <vtkUnsignedCharArray.h>

#include "model/geom.h"

namespace rglvtk {
namespace vtk {
namespace {

using model::FaceStyle;
using model::Shape;
using model::ShapeKind;

bool isFaces(ShapeKind kind) { return kind == ShapeKind::Triangles || kind == ShapeKind::Quads; }

// Cells 0..n-1 in runs of `per` vertices, without storing per-cell sizes
// twice: fixed-size cells over an implicit connectivity 0, 1, 2, ...
template <typename ArrayT>
vtkSmartPointer<vtkCellArray> fixedSizeCells(std::size_t vertices, std::size_t per) {
  using IndexT = typename ArrayT::ValueType;
  vtkNew<ArrayT> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(vertices));
  IndexT* c = connectivity->GetPointer(0);
  for (std::size_t i = 0; i < vertices; ++i) c[i] = static_cast<IndexT>(i);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(static_cast<vtkIdType>(per), connectivity);
  return cells;
}

vtkSmartPointer<vtkCellArray> makeCells(std::size_t vertices, std::size_t per) {
  // 32-bit indices halve the memory of the index arrays when they suffice.
  if (vertices < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    return fixedSizeCells<vtkTypeInt32Array>(vertices, per);
  }
  return fixedSizeCells<vtkTypeInt64Array>(vertices, per);
}

vtkSmartPointer<vtkPolyData> makePolyData(const Shape& shape) {
  const std::size_t n = shape.vertexCount();
  const std::size_t per = model::verticesPerPrimitive(shape.kind());
  auto data = vtkSmartPointer<vtkPolyData>::New();

  // Double precision straight from the shape's one copy (save = 1: VTK must
  // not free it). VTK's VBO shift/scale keeps far-from-origin data exact.
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetArray(const_cast<double*>(shape.xyz().data()), static_cast<vtkIdType>(3 * n), 1);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  data->SetPoints(points);

  vtkSmartPointer<vtkCellArray> cells = makeCells(n, per);
  switch (shape.kind()) {
    case ShapeKind::Points: data->SetVerts(cells); break;
    case ShapeKind::Lines: data->SetLines(cells); break;
    case ShapeKind::Triangles:
    case ShapeKind::Quads: data->SetPolys(cells); break;
  }

  const model::Material& m = shape.material();
  if (!shape.rgba().empty()) {
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetName("colors");
    colors->SetNumberOfComponents(4);
    if (m.smooth || per == 1) {
      colors->SetArray(const_cast<std::uint8_t*>(shape.rgba().data()),
                       static_cast<vtkIdType>(4 * n), 1);
      data->GetPointData()->SetScalars(colors);
    } else {
      // Flat: the face takes its FIRST vertex's colour (thesis 4.3.8);
      // OpenGL's provoking vertex would be the last one.
      const std::size_t cellCount = n / per;
      colors->SetNumberOfTuples(static_cast<vtkIdType>(cellCount));
      std::uint8_t* out = colors->GetPointer(0);
      const std::uint8_t* in = shape.rgba().data();
      for (std::size_t c = 0; c < cellCount; ++c) std::copy_n(in + 4 * per * c, 4, out + 4 * c);
      data->GetCellData()->SetScalars(colors);
    }
  }

  if (m.lit && isFaces(shape.kind())) {
    // Independent faces: the face normal is every vertex's normal, so one
    // normal per cell serves smooth and flat shading alike.
    const std::size_t cellCount = n / per;
    vtkNew<vtkFloatArray> normals;
    normals->SetName("normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(static_cast<vtkIdType>(cellCount));
    float* out = normals->GetPointer(0);
    const double* xyz = shape.xyz().data();
    for (std::size_t c = 0; c < cellCount; ++c) {
      const model::Vec3 nrm = model::polygonNormal(xyz + 3 * per * c, per);
      out[3 * c] = static_cast<float>(nrm[0]);
      out[3 * c + 1] = static_cast<float>(nrm[1]);
      out[3 * c + 2] = static_cast<float>(nrm[2]);
    }
    data->GetCellData()->SetNormals(normals);
  }
  return data;
}

}  // namespace

// One actor drawing one side (or both) of the faces.
struct SideActor {
  vtkSmartPointer<vtkActor> actor;
  // Outlines and points of one side only: VTK draws them as line and point
  // primitives, which OpenGL's face culling cannot reach, so the faces
  // turned the wrong way are left out here on the CPU before each render.
  bool cullOnCpu = false;
  bool wantFront = true;
  vtkSmartPointer<vtkPolyData> visible;  // the faces drawn, when cullOnCpu
  std::vector<vtkIdType> visibleIds;
  bool visibleValid = false;
};

struct ShapeActors::Impl {
  std::shared_ptr<const Shape> shape;
  vtkSmartPointer<vtkPolyData> data;
  std::vector<SideActor> sides;
  bool ambientShader = false;

  void updateVisibleFaces(SideActor& side, const std::vector<vtkIdType>& ids);
};

ShapeActors::ShapeActors(std::shared_ptr<const Shape> shape) : impl_(std::make_unique<Impl>()) {
  impl_->shape = std::move(shape);
  const Shape& s = *impl_->shape;
  const model::Material& m = s.material();
  impl_->data = makePolyData(s);

  // Which sides get an actor, drawn how, culling what.
  struct Side {
    FaceStyle style;
    bool cullFront;
    bool cullBack;
  };
  std::vector<Side> sides;
  if (!isFaces(s.kind())) {
    sides.push_back({FaceStyle::Fill, false, false});
  } else if (m.front == m.back) {
    if (m.front != FaceStyle::Cull) sides.push_back({m.front, false, false});
  } else {
    if (m.front != FaceStyle::Cull) sides.push_back({m.front, false, true});
    if (m.back != FaceStyle::Cull) sides.push_back({m.back, true, false});
  }

  for (const Side& side : sides) {
    SideActor sa;
    const bool culled = side.cullFront || side.cullBack;
    sa.cullOnCpu = culled && side.style != FaceStyle::Fill;
    sa.wantFront = side.cullBack;
    vtkPolyData* input = impl_->data;
    if (sa.cullOnCpu) {
      sa.visible = vtkSmartPointer<vtkPolyData>::New();
      sa.visible->SetPoints(impl_->data->GetPoints());
      sa.visible->GetPointData()->ShallowCopy(impl_->data->GetPointData());
      sa.visible->SetPolys(vtkSmartPointer<vtkCellArray>::New());
      input = sa.visible;
    }
    auto mapper = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
    mapper->SetInputData(input);
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarVisibility(!s.rgba().empty());
    if (!s.rgba().empty()) {
      if (m.smooth || model::verticesPerPrimitive(s.kind()) == 1) {
        mapper->SetScalarModeToUsePointData();
      } else {
        mapper->SetScalarModeToUseCellData();
      }
    }
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    const model::Color& c = s.uniformColor();
    p->SetColor(c.r, c.g, c.b);
    p->SetOpacity(s.rgba().empty() ? c.a : 1.0);
    p->SetDiffuse(1.0);
    // VTK's ambient term would take the vertex colours; ours is added by
    // setLightAmbient() instead.
    p->SetAmbient(0.0);
    if (m.lit) {
      p->LightingOn();
      p->SetSpecular(1.0);
      p->SetSpecularColor(m.specular.r, m.specular.g, m.specular.b);
      p->SetSpecularPower(m.shininess);
    } else {
      p->LightingOff();
      p->SetSpecular(0.0);
    }
    p->SetInterpolation(m.smooth ? VTK_GOURAUD : VTK_FLAT);
    p->SetPointSize(static_cast<float>(m.size));
    p->SetLineWidth(static_cast<float>(m.size));
    switch (side.style) {
      case FaceStyle::Line: p->SetRepresentationToWireframe(); break;
      case FaceStyle::Point: p->SetRepresentationToPoints(); break;
      default: p->SetRepresentationToSurface(); break;
    }
    if (!sa.cullOnCpu) {
      p->SetFrontfaceCulling(side.cullFront);
      p->SetBackfaceCulling(side.cullBack);
    }
    sa.actor = actor;
    impl_->sides.push_back(std::move(sa));
  }
}

ShapeActors::~ShapeActors() = default;

void ShapeActors::addTo(vtkRenderer* renderer) {
  for (auto& side : impl_->sides) renderer->AddActor(side.actor);
}

void ShapeActors::removeFrom(vtkRenderer* renderer) {
  for (auto& side : impl_->sides) renderer->RemoveActor(side.actor);
}

bool ShapeActors::needsViewUpdates() const {
  for (const auto& side : impl_->sides) {
    if (side.cullOnCpu) return true;
  }
  return false;
}

void ShapeActors::updateForView(const model::Vec3& eye, const model::Vec3& towardsEye,
                                bool orthographic) {
  if (!needsViewUpdates()) return;
  const Shape& s = *impl_->shape;
  const std::size_t per = model::verticesPerPrimitive(s.kind());
  const std::size_t faces = s.primitiveCount();
  const double* xyz = s.xyz().data();
  std::vector<vtkIdType> front, back;
  front.reserve(faces);
  for (std::size_t f = 0; f < faces; ++f) {
    const double* v = xyz + 3 * per * f;
    const model::Vec3 n = model::polygonNormal(v, per);
    // The same test OpenGL makes on the projected winding, done in world
    // coordinates and double precision.
    const model::Vec3 view =
        orthographic ? towardsEye : model::Vec3{eye[0] - v[0], eye[1] - v[1], eye[2] - v[2]};
    (model::dot(n, view) > 0 ? front : back).push_back(static_cast<vtkIdType>(f));
  }
  for (auto& side : impl_->sides) {
    if (side.cullOnCpu) impl_->updateVisibleFaces(side, side.wantFront ? front : back);
  }
}

void ShapeActors::Impl::updateVisibleFaces(SideActor& side, const std::vector<vtkIdType>& ids) {
  if (side.visibleValid && ids == side.visibleIds) return;  // the view turned, the faces did not
  side.visibleIds = ids;
  side.visibleValid = true;
  const std::size_t per = model::verticesPerPrimitive(shape->kind());
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(ids.size()),
                       static_cast<vtkIdType>(ids.size() * per));
  std::vector<vtkIdType> pts(per);
  for (vtkIdType f : ids) {
    for (std::size_t k = 0; k < per; ++k) pts[k] = f * static_cast<vtkIdType>(per) + k;
    cells->InsertNextCell(static_cast<vtkIdType>(per), pts.data());
  }
  side.visible->SetPolys(cells);
  // Cell data (flat colours, normals) for the faces kept, in their order.
  vtkCellData* all = data->GetCellData();
  vtkCellData* kept = side.visible->GetCellData();
  kept->Initialize();
  vtkNew<vtkIdList> idList;
  idList->SetNumberOfIds(static_cast<vtkIdType>(ids.size()));
  for (std::size_t i = 0; i < ids.size(); ++i) idList->SetId(static_cast<vtkIdType>(i), ids[i]);
  for (int a = 0; a < all->GetNumberOfArrays(); ++a) {
    vtkDataArray* source = all->GetArray(a);
    vtkSmartPointer<vtkDataArray> subset;
    subset.TakeReference(source->NewInstance());
    subset->SetNumberOfComponents(source->GetNumberOfComponents());
    subset->SetNumberOfTuples(static_cast<vtkIdType>(ids.size()));  // GetTuples needs the room
    subset->SetName(source->GetName());
    source->GetTuples(idList, subset);
    kept->AddArray(subset);
  }
  if (all->GetScalars() != nullptr) kept->SetActiveScalars(all->GetScalars()->GetName());
  if (all->GetNormals() != nullptr) kept->SetActiveNormals(all->GetNormals()->GetName());
  side.visible->Modified();
}

void ShapeActors::setLightAmbient(const model::Color& sum) {
  const model::Material& m = impl_->shape->material();
  if (!m.lit) return;
  const float term[3] = {
      static_cast<float>(std::min(1.0, m.ambient.r * sum.r + m.emission.r)),
      static_cast<float>(std::min(1.0, m.ambient.g * sum.g + m.emission.g)),
      static_cast<float>(std::min(1.0, m.ambient.b * sum.b + m.emission.b))};
  const bool needed = term[0] > 0 || term[1] > 0 || term[2] > 0;
  if (!needed && !impl_->ambientShader) return;  // the default: nothing to add, no shader change
  for (auto& side : impl_->sides) {
    vtkShaderProperty* sp = side.actor->GetShaderProperty();
    if (!impl_->ambientShader) {
      // VTK declares custom uniforms itself (//VTK::CustomUniforms::Dec).
      sp->AddFragmentShaderReplacement("//VTK::Light::Impl", true,
                                       "//VTK::Light::Impl\n"
                                       "  gl_FragData[0].rgb += rglAmbient;\n",
                                       false);
    }
    sp->GetFragmentCustomUniforms()->SetUniform3f("rglAmbient", term);
  }
  impl_->ambientShader = true;
}

std::size_t ShapeActors::actorCount() const { return impl_->sides.size(); }

}  // namespace vtk
}  // namespace rglvtk
