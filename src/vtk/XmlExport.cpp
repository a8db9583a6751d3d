// The exported parts as vtkPolyData for VTK's XML writers, and VTK's
// readers for the tests of every export.
#include "vtk/XmlExport.h"

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkGLTFReader.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLMultiBlockDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace rglvtk {
namespace vtk {
namespace {

using exports::ExportedShape;
using exports::Part;

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

vtkSmartPointer<vtkPolyData> polyDataOf(const ExportedShape& shape) {
  const Part& p = shape.part;
  const vtkIdType n = static_cast<vtkIdType>(p.vertexCount());
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType v = 0; v < n; ++v) points->SetPoint(v, &p.positions[3 * v]);
  data->SetPoints(points);

  vtkNew<vtkCellArray> cells;
  const std::size_t per = p.per();
  for (std::size_t k = 0; k < p.primitiveCount(); ++k) {
    vtkIdType ids[3];
    for (std::size_t j = 0; j < per; ++j) ids[j] = p.indices[per * k + j];
    cells->InsertNextCell(static_cast<vtkIdType>(per), ids);
  }
  if (p.kind == Part::Kind::Triangles) {
    data->SetPolys(cells);
  } else if (p.kind == Part::Kind::Segments) {
    data->SetLines(cells);
  } else {
    data->SetVerts(cells);
  }

  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(n);
  std::copy(p.rgba.begin(), p.rgba.end(), rgba->GetPointer(0));
  data->GetPointData()->SetScalars(rgba);
  if (p.normals.size() == 3 * p.vertexCount() && n > 0) {
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(n);
    std::copy(p.normals.begin(), p.normals.end(), normals->GetPointer(0));
    data->GetPointData()->SetNormals(normals);
  }
  if (p.uv.size() == 2 * p.vertexCount() && n > 0) {
    vtkNew<vtkFloatArray> uv;
    uv->SetName("TCoords");
    uv->SetNumberOfComponents(2);
    uv->SetNumberOfTuples(n);
    std::copy(p.uv.begin(), p.uv.end(), uv->GetPointer(0));
    data->GetPointData()->SetTCoords(uv);
  }
  vtkNew<vtkIntArray> id;
  id->SetName("shape_id");
  id->SetNumberOfTuples(static_cast<vtkIdType>(p.primitiveCount()));
  id->FillValue(shape.id);
  data->GetCellData()->AddArray(id);
  return data;
}

}  // namespace

namespace {

// The polydata as the bytes of a binary .vtp file, written in memory: the
// caller puts them in place whole (device/WholeFile.h), so a FIFO, a
// symbolic link or a killed R never meet VTK's own file writing.
std::string vtpBytes(vtkPolyData* data) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->WriteToOutputStringOn();
  writer->SetInputData(data);
  writer->SetDataModeToBinary();
  if (!writer->Write()) throw std::runtime_error("VTK could not write the polydata");
  return writer->GetOutputString();
}

std::string xmlAttribute(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::vector<XmlFile> vtkXmlFiles(const std::vector<ExportedShape>& shapes,
                                 const std::string& name) {
  std::vector<XmlFile> files;
  if (endsWith(name, ".vtm")) {
    // The layout of vtkXMLMultiBlockDataWriter: block i of "base.vtm" in
    // "base/base_i.vtp", named in the .vtm by its relative path.
    const std::string base = name.substr(0, name.size() - 4);
    std::string vtm =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt32\">\n"
        "  <vtkMultiBlockDataSet>\n";
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      const std::string block = base + "/" + base + "_" + std::to_string(i) + ".vtp";
      vtkSmartPointer<vtkPolyData> data = polyDataOf(shapes[i]);
      // rgl 1.x's tag, as the block's field data (its name stays type and id).
      const std::string& tag = shapes[i].part.material.tag;
      if (!tag.empty()) {
        vtkNew<vtkStringArray> tagArray;
        tagArray->SetName("tag");
        tagArray->InsertNextValue(tag);
        data->GetFieldData()->AddArray(tagArray);
      }
      files.push_back({block, vtpBytes(data)});
      vtm += "    <DataSet index=\"" + std::to_string(i) + "\" name=\"" +
             xmlAttribute(shapes[i].type + std::to_string(shapes[i].id)) + "\" file=\"" +
             xmlAttribute(block) + "\"/>\n";
    }
    vtm += "  </vtkMultiBlockDataSet>\n</VTKFile>\n";
    files.push_back({name, vtm});
  } else {
    vtkNew<vtkAppendPolyData> append;
    vtkNew<vtkPolyData> none;
    if (shapes.empty()) append->AddInputData(none);
    for (const ExportedShape& s : shapes) append->AddInputData(polyDataOf(s));
    append->Update();
    files.push_back({name, vtpBytes(append->GetOutput())});
  }
  return files;
}

namespace {

void addDataSet(vtkDataSet* d, MeshSummary& s) {
  if (d == nullptr) return;
  ++s.blocks;
  for (vtkIdType i = 0; i < d->GetNumberOfPoints(); ++i) {
    double x[3];
    d->GetPoint(i, x);
    for (int k = 0; k < 3; ++k) {
      if (s.points == 0 && i == 0) s.bounds[2 * k] = s.bounds[2 * k + 1] = x[k];
      s.bounds[2 * k] = std::min(s.bounds[2 * k], x[k]);
      s.bounds[2 * k + 1] = std::max(s.bounds[2 * k + 1], x[k]);
    }
  }
  s.points += d->GetNumberOfPoints();
  s.cells += d->GetNumberOfCells();
  vtkPointData* pd = d->GetPointData();
  if (s.pointArrays.empty() && pd != nullptr) {
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
      const char* name = pd->GetArrayName(a);
      s.pointArrays.push_back(name ? name : "");
    }
  }
}

void addComposite(vtkCompositeDataSet* c, MeshSummary& s) {
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(c->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
    addDataSet(vtkDataSet::SafeDownCast(it->GetCurrentDataObject()), s);
  }
}

}  // namespace

MeshSummary readWithVtk(const std::string& path) {
  MeshSummary s;
  auto simple = [&](auto reader) {
    reader->SetFileName(path.c_str());
    reader->Update();
    addDataSet(reader->GetOutput(), s);
  };
  if (endsWith(path, ".obj")) {
    simple(vtkSmartPointer<vtkOBJReader>::New());
  } else if (endsWith(path, ".ply")) {
    simple(vtkSmartPointer<vtkPLYReader>::New());
  } else if (endsWith(path, ".stl")) {
    simple(vtkSmartPointer<vtkSTLReader>::New());
  } else if (endsWith(path, ".vtp")) {
    simple(vtkSmartPointer<vtkXMLPolyDataReader>::New());
  } else if (endsWith(path, ".vtm")) {
    vtkNew<vtkXMLMultiBlockDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    if (auto* c = vtkCompositeDataSet::SafeDownCast(r->GetOutputDataObject(0))) addComposite(c, s);
  } else if (endsWith(path, ".gltf") || endsWith(path, ".glb")) {
    vtkNew<vtkGLTFReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    if (auto* c = vtkCompositeDataSet::SafeDownCast(r->GetOutputDataObject(0))) addComposite(c, s);
  } else {
    throw std::invalid_argument("no VTK reader for '" + path + "'");
  }
  return s;
}

}  // namespace vtk
}  // namespace rglvtk
