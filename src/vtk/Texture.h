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

// Textures are shared only within one GL context: a vtkTexture holds its
// texels in the context it was first drawn in, and drawn in another
// device's window it shows black (two devices textured with one file did).
// While a scope lives, makeTexture() shares textures among the shapes of
// `context` (a device's scene renderer) only.
class TextureSharingScope {
 public:
  explicit TextureSharingScope(const void* context);
  ~TextureSharingScope();
  TextureSharingScope(const TextureSharingScope&) = delete;
  TextureSharingScope& operator=(const TextureSharingScope&) = delete;

 private:
  const void* previous_;
};

}  // namespace vtk
}  // namespace rglvtk
