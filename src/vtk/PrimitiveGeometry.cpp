#include "vtk/PrimitiveGeometry.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include "model/geom.h"
#include "vtk/DataArrays.h"

namespace rglvtk {
namespace vtk {
namespace {

using model::PrimitiveShape;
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

}  // namespace

vtkSmartPointer<vtkCellArray> makeCells(std::size_t vertices, std::size_t per) {
  // 32-bit indices halve the memory of the index arrays when they suffice.
  // Not for points: VTK builds its index buffer cell by cell, and reads
  // vtkIdType (64-bit) cells in place but copies 32-bit ones into a list
  // first -- for one-vertex cells that made the first render of 1e6 points
  // 20 ms slower (inst/bench/RESULTS.md), worth more than 8 bytes a point.
  if (per > 1 && vertices < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    return fixedSizeCells<vtkTypeInt32Array>(vertices, per);
  }
  return fixedSizeCells<vtkTypeInt64Array>(vertices, per);
}


ShapeDrawing primitiveDrawing(const PrimitiveShape& shape) {
  const std::size_t n = shape.vertexCount();
  const std::size_t per = model::verticesPerPrimitive(shape.kind());
  auto data = vtkSmartPointer<vtkPolyData>::New();
  // Double precision straight from the shape's one copy; VTK's VBO
  // shift/scale keeps far-from-origin data exact.
  data->SetPoints(wrapPoints(shape.xyz()));

  vtkSmartPointer<vtkCellArray> cells = makeCells(n, per);
  switch (shape.kind()) {
    case ShapeKind::Points: data->SetVerts(cells); break;
    case ShapeKind::Lines: data->SetLines(cells); break;
    default: data->SetPolys(cells); break;  // triangles, quads
  }

  const model::Material& m = shape.material();
  ShapeDrawing d;
  d.faces = isFaces(shape.kind());
  d.scalars = !shape.rgba().empty();
  d.cellScalars = d.scalars && !m.smooth && per > 1;
  d.uniformColor = shape.uniformColor();
  if (d.scalars) {
    if (!d.cellScalars) {
      data->GetPointData()->SetScalars(wrapColors(shape.rgba()));
    } else {
      vtkNew<vtkUnsignedCharArray> colors;
      colors->SetName("colors");
      colors->SetNumberOfComponents(4);
      // Flat: the face takes its LAST vertex's colour, OpenGL's provoking
      // vertex, as RGL shipped it (the thesis, 4.3.8, prints the first).
      const std::size_t cellCount = n / per;
      colors->SetNumberOfTuples(static_cast<vtkIdType>(cellCount));
      std::uint8_t* out = colors->GetPointer(0);
      const std::uint8_t* in = shape.rgba().data();
      for (std::size_t c = 0; c < cellCount; ++c) {
        std::copy_n(in + 4 * (per * c + per - 1), 4, out + 4 * c);
      }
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
  d.data = data;
  return d;
}

}  // namespace vtk
}  // namespace rglvtk
