#pragma once
#include <memory>

#include <vtkSmartPointer.h>

#include "model/Material.h"
#include "model/Shape.h"

class vtkTexture;

namespace rglvtk {
namespace vtk {

// A VTK texture over a texture image (model/TextureImage.h: already in the
// RGBA form that multiplies the shape's colour; kept alive by the caller's
// shape), repeated, with the material's filters: texmagfilter, texminfilter
// and, with texmipmap = TRUE and a mipmap filter, mipmap levels that OpenGL
// builds from the image.
vtkSmartPointer<vtkTexture> makeTexture(const std::shared_ptr<const model::Image>& image,
                                        const model::Material& material);

}  // namespace vtk
}  // namespace rglvtk
