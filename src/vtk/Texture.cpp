#include "vtk/Texture.h"

#include <map>
#include <tuple>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLTexture.h>
#include <vtkPointData.h>
#include <vtkTextureObject.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWeakPointer.h>

#include "model/TextureImage.h"

namespace rglvtk {
namespace vtk {
namespace {

int toVtkFilter(model::TexFilter f) {
  switch (f) {
    case model::TexFilter::Nearest: return vtkTextureObject::Nearest;
    case model::TexFilter::Linear: return vtkTextureObject::Linear;
    case model::TexFilter::NearestMipmapNearest: return vtkTextureObject::NearestMipmapNearest;
    case model::TexFilter::NearestMipmapLinear: return vtkTextureObject::NearestMipmapLinear;
    case model::TexFilter::LinearMipmapNearest: return vtkTextureObject::LinearMipmapNearest;
    case model::TexFilter::LinearMipmapLinear: return vtkTextureObject::LinearMipmapLinear;
  }
  return vtkTextureObject::Linear;
}

// vtkTexture knows one filter for both directions (Interpolate) and one
// mipmap filter (Mipmap: linear-mipmap-linear). OpenGL's filters are set on
// the texture object once VTK has loaded it: every render, the texture is
// bound then and the values only change when they differ.
class FilteredTexture : public vtkOpenGLTexture {
 public:
  static FilteredTexture* New();
  vtkTypeMacro(FilteredTexture, vtkOpenGLTexture);

  void setFilters(int minification, int magnification) {
    minification_ = minification;
    magnification_ = magnification;
  }

  void Load(vtkRenderer* renderer) override {
    vtkOpenGLTexture::Load(renderer);
    vtkTextureObject* t = GetTextureObject();
    if (t == nullptr || !t->IsBound()) return;
    if (t->GetMinificationFilter() != minification_ ||
        t->GetMagnificationFilter() != magnification_) {
      t->SetMinificationFilter(minification_);
      t->SetMagnificationFilter(magnification_);
      t->SendParameters();
    }
  }

 protected:
  FilteredTexture() = default;
  ~FilteredTexture() override = default;

 private:
  int minification_ = vtkTextureObject::Linear;
  int magnification_ = vtkTextureObject::Linear;
};

vtkStandardNewMacro(FilteredTexture);

// Textures already made, by image and filters: shapes textured with one
// image share one VTK texture, and with it one copy in the GL. Weak
// references: the actors keep a texture alive, the shapes its image; an
// entry counts only while its image is the one it was made from.
using TextureKey = std::tuple<const void*, const model::Image*, int, int, bool>;
// The GL context textures are made for now (TextureSharingScope).
const void* textureContext = nullptr;
struct SharedTexture {
  std::weak_ptr<const model::Image> image;
  vtkWeakPointer<vtkTexture> texture;
};
std::map<TextureKey, SharedTexture> sharedTextures;

vtkSmartPointer<vtkTexture> newTexture(const std::shared_ptr<const model::Image>& image,
                                       const model::Material& material);

}  // namespace

TextureSharingScope::TextureSharingScope(const void* context) : previous_(textureContext) {
  textureContext = context;
}

TextureSharingScope::~TextureSharingScope() { textureContext = previous_; }

vtkSmartPointer<vtkTexture> makeTexture(const std::shared_ptr<const model::Image>& image,
                                        const model::Material& material) {
  if (!image || image->width <= 0 || image->height <= 0) return nullptr;
  // Rendering is single-threaded (R's thread): no lock.
  const TextureKey key{textureContext, image.get(), toVtkFilter(model::effectiveMinFilter(material)),
                       toVtkFilter(material.texmagfilter), model::usesMipmaps(material)};
  auto it = sharedTextures.find(key);
  if (it != sharedTextures.end() && it->second.image.lock() == image && it->second.texture) {
    return vtkSmartPointer<vtkTexture>(it->second.texture.GetPointer());
  }
  vtkSmartPointer<vtkTexture> texture = newTexture(image, material);
  for (auto e = sharedTextures.begin(); e != sharedTextures.end();) {
    e = e->second.image.expired() || !e->second.texture ? sharedTextures.erase(e) : std::next(e);
  }
  sharedTextures[key] = SharedTexture{image, vtkWeakPointer<vtkTexture>(texture.GetPointer())};
  return texture;
}

namespace {

vtkSmartPointer<vtkTexture> newTexture(const std::shared_ptr<const model::Image>& image,
                                       const model::Material& material) {
  vtkNew<vtkImageData> pixels;
  pixels->SetDimensions(image->width, image->height, 1);
  vtkNew<vtkUnsignedCharArray> rgba;
  rgba->SetNumberOfComponents(4);
  rgba->SetArray(const_cast<std::uint8_t*>(image->rgba.data()),
                 static_cast<vtkIdType>(image->rgba.size()), 1);
  pixels->GetPointData()->SetScalars(rgba);
  auto texture = vtkSmartPointer<FilteredTexture>::New();
  texture->SetInputData(pixels);
  texture->RepeatOn();
  texture->SetColorModeToDirectScalars();
  texture->SetBlendingMode(vtkTexture::VTK_TEXTURE_BLENDING_MODE_MODULATE);
  const model::TexFilter minFilter = model::effectiveMinFilter(material);
  // VTK builds the mipmap levels when Mipmap is on; RGL's mipmaps had no
  // anisotropic filtering.
  texture->SetMipmap(model::usesMipmaps(material));
  texture->SetMaximumAnisotropicFiltering(1.0f);
  texture->SetInterpolate(material.texmagfilter != model::TexFilter::Nearest);
  texture->setFilters(toVtkFilter(minFilter), toVtkFilter(material.texmagfilter));
  return texture;
}

}  // namespace

}  // namespace vtk
}  // namespace rglvtk
