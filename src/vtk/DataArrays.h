#pragma once
// VTK arrays over memory the model owns: VTK reads it in place (save = 1:
// VTK never frees it), so the model object must outlive the VTK data. This
// is how the user's data is held once, not copied again for VTK.
#include <cstdint>
#include <vector>

#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

namespace rglvtk {
namespace vtk {

inline vtkSmartPointer<vtkPoints> wrapPoints(const std::vector<double>& xyz) {
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetArray(const_cast<double*>(xyz.data()), static_cast<vtkIdType>(xyz.size()), 1);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  return points;
}

inline vtkSmartPointer<vtkUnsignedCharArray> wrapColors(const std::vector<std::uint8_t>& rgba) {
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("colors");
  colors->SetNumberOfComponents(4);
  colors->SetArray(const_cast<std::uint8_t*>(rgba.data()), static_cast<vtkIdType>(rgba.size()),
                   1);
  return colors;
}

inline vtkSmartPointer<vtkFloatArray> wrapFloats(const std::vector<float>& values, int components,
                                                 const char* name) {
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetArray(const_cast<float*>(values.data()), static_cast<vtkIdType>(values.size()), 1);
  return array;
}

}  // namespace vtk
}  // namespace rglvtk
