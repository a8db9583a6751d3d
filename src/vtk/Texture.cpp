#include "vtk/Texture.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

namespace rglvtk {
namespace vtk {

vtkSmartPointer<vtkTexture> makeTexture(const std::shared_ptr<const model::Image>& image) {
  if (!image || image->width <= 0 || image->height <= 0) return nullptr;
  vtkNew<vtkImageData> pixels;
  pixels->SetDimensions(image->width, image->height, 1);
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetNumberOfComponents(4);
  rgba->SetArray(const_cast<std::uint8_t*>(image->rgba.data()),
                 static_cast<vtkIdType>(image->rgba.size()), 1);
  pixels->GetPointData()->SetScalars(rgba);
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(pixels);
  texture->InterpolateOn();
  texture->RepeatOn();
  texture->SetColorModeToDirectScalars();
  texture->SetBlendingMode(vtkTexture::VTK_TEXTURE_BLENDING_MODE_MODULATE);
  return texture;
}

}  // namespace vtk
}  // namespace rglvtk
