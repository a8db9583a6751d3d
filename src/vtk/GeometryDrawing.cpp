#include "vtk/GeometryDrawing.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>

#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include "vtk/DataArrays.h"
#include "vtk/Texture.h"

namespace rglvtk {
namespace vtk {
namespace {

using model::DrawnGeometry;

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

vtkSmartPointer<vtkCellArray> indexedCells(const std::vector<std::uint32_t>& indices,
                                           std::size_t per) {
  // The model's indices fit 32 bits (a surface refuses larger grids).
  vtkNew<vtkTypeInt32Array> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(indices.size()));
  std::copy(indices.begin(), indices.end(), connectivity->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(static_cast<vtkIdType>(per), connectivity);
  return cells;
}

// Flat faces: each face in its provoking vertex's colour.
vtkSmartPointer<vtkUnsignedCharArray> faceColors(const DrawnGeometry& g) {
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("colors");
  colors->SetNumberOfComponents(4);
  const std::size_t n = g.primitiveCount();
  colors->SetNumberOfTuples(static_cast<vtkIdType>(n));
  std::uint8_t* out = colors->GetPointer(0);
  for (std::size_t c = 0; c < n; ++c) {
    std::copy_n(&g.rgba[4 * static_cast<std::size_t>(g.vertex(c, g.provokingVertex))], 4,
                out + 4 * c);
  }
  return colors;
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

void addCells(vtkPolyData* data, const DrawnGeometry& g) {
  const std::size_t per = g.verticesPer();
  vtkSmartPointer<vtkCellArray> cells;
  if (g.primitive == DrawnGeometry::Primitive::Quads) {
    // VTK cuts a polygon into the fan (0 1 2) (0 2 3); a quad that starts
    // at its second corner is cut into the model's triangles (0 1 3)
    // (1 2 3) (DrawnGeometry::faceTriangles()), the same winding and edges.
    const std::size_t n = g.primitiveCount();
    std::vector<std::uint32_t> turned(4 * n);
    for (std::size_t p = 0; p < n; ++p) {
      for (std::size_t k = 0; k < 4; ++k) turned[4 * p + k] = g.vertex(p, (k + 1) % 4);
    }
    cells = indexedCells(turned, 4);
  } else {
    cells = g.indexed ? indexedCells(g.indices, per) : makeCells(g.vertexCount(), per);
  }
  switch (g.primitive) {
    case DrawnGeometry::Primitive::Points: data->SetVerts(cells); break;
    case DrawnGeometry::Primitive::Segments: data->SetLines(cells); break;
    default: data->SetPolys(cells); break;
  }
}

ShapeDrawing geometryDrawing(std::shared_ptr<const DrawnGeometry> geometry, bool owned) {
  const DrawnGeometry& g = *geometry;
  const std::size_t per = g.verticesPer();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  // Double precision straight from the model; VTK's VBO shift/scale keeps
  // far-from-origin data exact.
  data->SetPoints(wrapPoints(g.positions));

  ShapeDrawing d;
  d.faces = g.faces();
  d.uniformColor = g.uniformColor;
  d.scalars = !g.rgba.empty();
  // Lit flat faces keep their colours per vertex: the vertex shader lights
  // each corner in its own colour and the face takes its provoking
  // vertex's, as OpenGL's flat shading does (vtk/ShadingCode.h).
  d.cellScalars = d.scalars && !g.material.smooth && per > 1 && !g.colorsPerPrimitive &&
                  !g.material.lit;
  if (d.cellScalars) {
    data->GetCellData()->SetScalars(faceColors(g));
  } else if (d.scalars) {
    data->GetPointData()->SetScalars(wrapColors(g.rgba));
  }
  if (!g.normals.empty()) {
    auto normals = wrapFloats(g.normals, 3, "normals");
    if (g.normalsPerFace) {
      data->GetCellData()->SetNormals(normals);
    } else {
      data->GetPointData()->SetNormals(normals);
    }
  }
  if (!g.tcoords.empty()) data->GetPointData()->SetTCoords(wrapFloats(g.tcoords, 2, "tcoords"));
  if (owned) {
    addCells(data, g);
    // VTK's own copies of the arrays that wrapped the model's memory.
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(data);
    data = copy;
  }
  d.cellsDeferred = !owned;
  d.texture = makeTexture(g.texture, g.material);
  d.data = data;
  if (!owned) d.geometry = std::move(geometry);
  return d;
}

}  // namespace vtk
}  // namespace rglvtk
