#include "model/TextureImage.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <utility>

namespace rglvtk {
namespace model {

namespace {

std::shared_ptr<Image> convert(const Image& in, TexType type);

// Conversions already made, by source image and textype, so that every
// shape textured from one file with one textype shares one image. Weak
// references: the cache keeps nothing alive; an entry counts only while its
// source is the image it was made from (an address may be reused).
struct Converted {
  std::weak_ptr<const Image> source;
  std::weak_ptr<const Image> image;
};
std::mutex convertedMutex;
std::map<std::pair<const Image*, TexType>, Converted> converted;

}  // namespace

std::shared_ptr<const Image> textureImage(const std::shared_ptr<const Image>& file,
                                          TexType type) {
  if (!file) return nullptr;
  if (type == TexType::Rgba && file->channels == 4) return file;  // as it is
  const auto key = std::make_pair(file.get(), type);
  {
    std::lock_guard<std::mutex> lock(convertedMutex);
    auto it = converted.find(key);
    if (it != converted.end() && it->second.source.lock() == file) {
      if (auto image = it->second.image.lock()) return image;
    }
  }
  // The conversion keeps its source alive (an aliasing pointer): while a
  // shape uses it, the file's decoded image stays cached too
  // (device/TextureCache.h), and the next shape finds both.
  struct Held {
    std::shared_ptr<const Image> source;
    std::shared_ptr<Image> image;
  };
  auto held = std::make_shared<Held>(Held{file, convert(*file, type)});
  std::shared_ptr<const Image> out(held, held->image.get());
  std::lock_guard<std::mutex> lock(convertedMutex);
  for (auto it = converted.begin(); it != converted.end();) {
    it = it->second.image.expired() || it->second.source.expired() ? converted.erase(it)
                                                                   : std::next(it);
  }
  converted[key] = Converted{file, out};
  return out;
}

namespace {

std::shared_ptr<Image> convert(const Image& in, TexType type) {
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

}  // namespace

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
