#include "vtk/SphereGeometry.h"

#include <algorithm>
#include <cmath>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "vtk/DataArrays.h"
#include "vtk/Texture.h"

namespace rglvtk {
namespace vtk {
namespace {

constexpr double kPi = 3.14159265358979323846;

vtkSmartPointer<vtkOpenGLPolyDataMapper> makeImposterMapper(vtkPolyData*) {
  auto mapper = vtkSmartPointer<vtkOpenGLSphereMapper>::New();
  mapper->SetScaleArray("radius");
  return mapper;
}

ShapeDrawing imposters(const model::SphereSet& s) {
  const std::size_t n = s.radii().size();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(wrapPoints(s.centres()));
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(static_cast<vtkIdType>(n), static_cast<vtkIdType>(n));
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(n); ++i) verts->InsertNextCell(1, &i);
  data->SetVerts(verts);
  // The imposter mapper reads its scale array as floats, whatever its type.
  vtkNew<vtkFloatArray> radius;
  radius->SetName("radius");
  radius->SetNumberOfValues(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) {
    radius->SetValue(static_cast<vtkIdType>(i), static_cast<float>(s.radii()[i]));
  }
  data->GetPointData()->AddArray(radius);
  ShapeDrawing d;
  d.data = data;
  // Always colours per sphere: without scalars VTK's imposter mapper colours
  // its spheres with vtkProperty::GetColor(), the mean of the diffuse and
  // specular colours (a lit orange sphere came out half white).
  d.scalars = true;
  if (!s.rgba().empty()) {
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

ShapeDrawing meshes(const model::SphereSet& s, int segments) {
  const std::size_t n = s.radii().size();
  const int rings = std::max(2, segments / 2);
  const std::size_t perSphere = static_cast<std::size_t>((rings + 1) * (segments + 1));
  const model::Material& m = s.material();
  const bool textured = static_cast<bool>(s.texture());

  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(n * perSphere));
  vtkNew<vtkFloatArray> normals;
  normals->SetName("normals");
  normals->SetNumberOfComponents(3);
  if (m.lit) normals->SetNumberOfTuples(static_cast<vtkIdType>(n * perSphere));
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("tcoords");
  tcoords->SetNumberOfComponents(2);
  if (textured) tcoords->SetNumberOfTuples(static_cast<vtkIdType>(n * perSphere));
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("colors");
  colors->SetNumberOfComponents(4);
  const bool perSphereColors = !s.rgba().empty();
  if (perSphereColors) colors->SetNumberOfTuples(static_cast<vtkIdType>(n * perSphere));

  vtkNew<vtkCellArray> polys;
  vtkIdType p = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double* c = &s.centres()[3 * k];
    const double r = s.radii()[k];
    const vtkIdType first = p;
    for (int j = 0; j <= rings; ++j) {
      const double phi = -kPi / 2 + kPi * j / rings;
      for (int i = 0; i <= segments; ++i, ++p) {
        const double theta = 2 * kPi * i / segments;
        // Directions as in SPEC 4: theta about y from +z, phi up.
        const double u[3] = {std::cos(phi) * std::sin(theta), std::sin(phi),
                             std::cos(phi) * std::cos(theta)};
        coordinates->SetTuple3(p, c[0] + r * u[0], c[1] + r * u[1], c[2] + r * u[2]);
        if (m.lit) normals->SetTuple3(p, u[0], u[1], u[2]);
        // Spherical mapping: u around the equator, v from pole to pole.
        if (textured) {
          tcoords->SetTuple2(p, static_cast<double>(i) / segments,
                             static_cast<double>(j) / rings);
        }
        if (perSphereColors) colors->SetTypedTuple(p, &s.rgba()[4 * k]);
      }
    }
    auto at = [&](int i, int j) { return first + j * (segments + 1) + i; };
    for (int j = 0; j < rings; ++j) {
      for (int i = 0; i < segments; ++i) {
        // Counter-clockwise seen from outside; triangles at the poles.
        if (j == 0) {
          const vtkIdType t[3] = {at(i, 0), at(i + 1, 1), at(i, 1)};
          polys->InsertNextCell(3, t);
        } else if (j == rings - 1) {
          const vtkIdType t[3] = {at(i, j), at(i + 1, j), at(i, j + 1)};
          polys->InsertNextCell(3, t);
        } else {
          const vtkIdType q[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
          polys->InsertNextCell(4, q);
        }
      }
    }
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  data->SetPoints(points);
  data->SetPolys(polys);
  if (m.lit) data->GetPointData()->SetNormals(normals);
  if (textured) data->GetPointData()->SetTCoords(tcoords);
  ShapeDrawing d;
  d.data = data;
  d.faces = true;
  d.scalars = perSphereColors;
  if (perSphereColors) data->GetPointData()->SetScalars(colors);
  d.uniformColor = s.uniformColor();
  d.texture = makeTexture(s.texture(), s.material());
  return d;
}

}  // namespace

ShapeDrawing sphereDrawing(const model::SphereSet& spheres, const model::Quality& quality) {
  const bool imposterOk = quality.spheres == model::Quality::Spheres::Imposter &&
                          !spheres.texture() && spheres.material().front == model::FaceStyle::Fill;
  return imposterOk ? imposters(spheres) : meshes(spheres, std::max(4, quality.sphereSegments));
}

}  // namespace vtk
}  // namespace rglvtk
