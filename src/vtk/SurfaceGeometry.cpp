#include "vtk/SurfaceGeometry.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include "vtk/DataArrays.h"
#include "vtk/Texture.h"

namespace rglvtk {
namespace vtk {

ShapeDrawing surfaceDrawing(const model::Surface& s) {
  const model::Material& m = s.material();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(wrapPoints(s.xyz()));

  const std::size_t nq = s.quads().size();
  // The model's node indices are 32-bit (Surface::fromGrid refuses larger
  // grids), so VTK's connectivity is too: half the memory of 64-bit ids.
  vtkNew<vtkTypeInt32Array> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(4 * nq));
  vtkTypeInt32* c = connectivity->GetPointer(0);
  for (std::size_t q = 0; q < nq; ++q) {
    for (int k = 0; k < 4; ++k) c[4 * q + k] = static_cast<vtkTypeInt32>(s.quads()[q][k]);
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(4, connectivity);
  data->SetPolys(polys);

  ShapeDrawing d;
  d.faces = true;
  d.uniformColor = s.uniformColor();
  d.scalars = !s.rgba().empty();
  d.cellScalars = d.scalars && !m.smooth;
  if (d.scalars && !d.cellScalars) {
    data->GetPointData()->SetScalars(wrapColors(s.rgba()));
  } else if (d.cellScalars) {
    vtkNew<vtkUnsignedCharArray> colors;
    colors->SetName("colors");
    colors->SetNumberOfComponents(4);
    colors->SetNumberOfTuples(static_cast<vtkIdType>(nq));
    for (std::size_t q = 0; q < nq; ++q) {
      colors->SetTypedTuple(static_cast<vtkIdType>(q), &s.rgba()[4 * s.quads()[q][0]]);
    }
    data->GetCellData()->SetScalars(colors);
  }
  if (!s.normals().empty()) {
    data->GetPointData()->SetNormals(wrapFloats(s.normals(), 3, "normals"));
  }
  if (!s.textureCoordinates().empty()) {
    data->GetPointData()->SetTCoords(wrapFloats(s.textureCoordinates(), 2, "tcoords"));
  }
  d.texture = makeTexture(s.texture(), s.material());
  d.data = data;
  return d;
}

}  // namespace vtk
}  // namespace rglvtk
