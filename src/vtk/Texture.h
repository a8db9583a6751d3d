#pragma once
#include <memory>

#include <vtkSmartPointer.h>

#include "model/Shape.h"

class vtkTexture;

namespace rglvtk {
namespace vtk {

// A VTK texture over a decoded image (kept alive by the caller's shape),
// repeated, linearly interpolated; it modulates the (lit) colour.
vtkSmartPointer<vtkTexture> makeTexture(const std::shared_ptr<const model::Image>& image);

}  // namespace vtk
}  // namespace rglvtk
