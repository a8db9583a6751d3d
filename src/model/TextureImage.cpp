#include "model/TextureImage.h"

#include <cstddef>
#include <cstdint>

namespace rglvtk {
namespace model {

std::shared_ptr<const Image> textureImage(const std::shared_ptr<const Image>& file,
                                          TexType type) {
  if (!file) return nullptr;
  const Image& in = *file;
  if (type == TexType::Rgba && in.channels == 4) return file;  // as it is
  auto out = std::make_shared<Image>();
  out->width = in.width;
  out->height = in.height;
  out->channels = 4;
  out->rgba.resize(in.rgba.size());
  const bool hasAlpha = in.channels == 4;
  const bool grey = in.channels == 1;
  const std::size_t n = in.rgba.size() / 4;
  const std::uint8_t* p = in.rgba.data();
  std::uint8_t* q = out->rgba.data();
  for (std::size_t i = 0; i < n; ++i, p += 4, q += 4) {
    // The pixel as OpenGL reads it from the file's format: a grey image
    // uploaded for "alpha" is read as alpha, otherwise as luminance
    // (R = G = B); without alpha the pixel is opaque.
    const std::uint8_t a = hasAlpha ? p[3] : (grey && type == TexType::Alpha ? p[0] : 255);
    switch (type) {
      case TexType::Rgb: q[0] = p[0]; q[1] = p[1]; q[2] = p[2]; q[3] = 255; break;
      case TexType::Rgba: q[0] = p[0]; q[1] = p[1]; q[2] = p[2]; q[3] = a; break;
      case TexType::Alpha: q[0] = q[1] = q[2] = 255; q[3] = a; break;
      case TexType::Luminance: q[0] = q[1] = q[2] = p[0]; q[3] = 255; break;
      case TexType::LuminanceAlpha: q[0] = q[1] = q[2] = p[0]; q[3] = a; break;
    }
  }
  return out;
}

bool translucentTexels(const Image& image) {
  const std::size_t n = image.rgba.size();
  for (std::size_t i = 3; i < n; i += 4) {
    if (image.rgba[i] != 255) return true;
  }
  return false;
}

TexFilter effectiveMinFilter(const Material& m) {
  if (m.texmipmap) return m.texminfilter;
  return m.texminfilter == TexFilter::Nearest ? TexFilter::Nearest : TexFilter::Linear;
}

bool usesMipmaps(const Material& m) {
  const TexFilter f = effectiveMinFilter(m);
  return f != TexFilter::Nearest && f != TexFilter::Linear;
}

}  // namespace model
}  // namespace rglvtk
