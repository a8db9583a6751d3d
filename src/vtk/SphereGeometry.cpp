#include "vtk/SphereGeometry.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkPoints.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "model/SphereDuplicates.h"
#include "vtk/DataArrays.h"
#include "vtk/GeometryDrawing.h"

namespace rglvtk {
namespace vtk {
namespace {

vtkSmartPointer<vtkOpenGLPolyDataMapper> makeImposterMapper(vtkPolyData*) {
  auto mapper = vtkSmartPointer<vtkOpenGLSphereMapper>::New();
  mapper->SetScaleArray("radius");
  return mapper;
}

// Whether all but the last exact copy of a sphere can be left out
// (model/SphereDuplicates.h): every sphere opaque, the default depth test,
// mask and blending.
bool copiesHidden(const model::SphereSet& s) {
  if (!s.material().drawState.isDefault()) return false;
  if (s.rgba().empty()) return s.uniformColor().a >= 1.0;
  for (std::size_t i = 3; i < s.rgba().size(); i += 4) {
    if (s.rgba()[i] != 255) return false;
  }
  return true;
}

ShapeDrawing imposters(const model::SphereSet& s) {
  // Copies dropped where they draw nothing: a copy costs its imposter's
  // whole area in shading, so 1e6 spheres at one spot cost minutes.
  std::vector<std::size_t> keep;
  if (s.radii().size() > 1 && copiesHidden(s)) {
    keep = model::lastOfEachCopy(s.centres(), s.radii(), s.rgba());
    if (keep.size() == s.radii().size()) keep.clear();
  }
  const bool subset = !keep.empty();
  const std::size_t n = subset ? keep.size() : s.radii().size();
  auto at = [&](std::size_t i) { return subset ? keep[i] : i; };
  auto data = vtkSmartPointer<vtkPolyData>::New();
  if (subset) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i) {
      points->SetPoint(static_cast<vtkIdType>(i), &s.centres()[3 * at(i)]);
    }
    data->SetPoints(points);
  } else {
    data->SetPoints(wrapPoints(s.centres()));
  }
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(static_cast<vtkIdType>(n), static_cast<vtkIdType>(n));
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(n); ++i) verts->InsertNextCell(1, &i);
  data->SetVerts(verts);
  // The imposter mapper reads its scale array as floats, whatever its type.
  vtkNew<vtkFloatArray> radius;
  radius->SetName("radius");
  radius->SetNumberOfValues(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) {
    radius->SetValue(static_cast<vtkIdType>(i), static_cast<float>(s.radii()[at(i)]));
  }
  data->GetPointData()->AddArray(radius);
  ShapeDrawing d;
  d.data = data;
  // Always colours per sphere: without scalars VTK's imposter mapper colours
  // its spheres with vtkProperty::GetColor(), the mean of the diffuse and
  // specular colours (a lit orange sphere came out half white).
  d.scalars = true;
  if (!s.rgba().empty() && subset) {
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetName("colors");
    colours->SetNumberOfComponents(4);
    colours->SetNumberOfTuples(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i) {
      colours->SetTypedTuple(static_cast<vtkIdType>(i), &s.rgba()[4 * at(i)]);
    }
    data->GetPointData()->SetScalars(colours);
  } else if (!s.rgba().empty()) {
    data->GetPointData()->SetScalars(wrapColors(s.rgba()));
  } else {
    vtkNew<vtkUnsignedCharArray> same;
    same->SetName("colors");
    same->SetNumberOfComponents(4);
    same->SetNumberOfTuples(static_cast<vtkIdType>(n));
    const model::Color& c = s.uniformColor();
    auto byte = [](double v) { return static_cast<unsigned char>(std::lround(255 * v)); };
    const unsigned char rgba[4] = {byte(c.r), byte(c.g), byte(c.b), byte(c.a)};
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(n); ++i) same->SetTypedTuple(i, rgba);
    data->GetPointData()->SetScalars(same);
  }
  d.uniformColor = s.uniformColor();
  d.makeMapper = makeImposterMapper;
  // VTK's imposter is a triangle around the disc of the sphere's radius in
  // the plane through its centre facing the eye. In perspective the
  // silhouette is larger: the cone from the eye touching the sphere (half
  // angle a, sin a = r / d) cuts that plane in a circle of radius r / cos a,
  // so the triangle grows by 1 / cos a or the outline is clipped.
  d.geometryShaderEdits = {
      {"//VTK::Picking::Impl",
       "//VTK::Picking::Impl\n"
       "  float rglGrow = 1.0;\n"
       "  if (cameraParallel == 0) {\n"
       "    float rglD2 = dot(centerVCGSOutput, centerVCGSOutput);\n"
       "    float rglR2 = radiusVCGSOutput * radiusVCGSOutput;\n"
       "    rglGrow = inversesqrt(max(1.0 - rglR2 / max(rglD2, 1e-30), 1e-4));\n"
       "  }\n"},
      {"offset = vec4(", "offset = rglGrow * vec4("}};
  return d;
}

}  // namespace

ShapeDrawing sphereDrawing(const model::SphereSet& spheres, const model::Quality& quality,
                           const model::DrawContext& context) {
  // The imposters' shaders square radii and distances in single precision
  // (at most 3.4e38): spheres farther out than 1e18 are drawn as meshes,
  // which the GL draws up to the model's limit (model::kMaxCoordinate).
  const model::Bounds& b = spheres.bounds();
  const bool nearEnough = b.empty || (std::max({std::fabs(b.lo[0]), std::fabs(b.lo[1]),
                                                std::fabs(b.lo[2]), std::fabs(b.hi[0]),
                                                std::fabs(b.hi[1]), std::fabs(b.hi[2])}) <= 1e18);
  const bool imposterOk = quality.spheres == model::Quality::Spheres::Imposter &&
                          !spheres.texture() && spheres.material().front == model::FaceStyle::Fill &&
                          nearEnough;
  return imposterOk ? imposters(spheres) : geometryDrawing(spheres.drawn(context));
}

}  // namespace vtk
}  // namespace rglvtk
