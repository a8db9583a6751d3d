#include "device/Png.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <sys/stat.h>

#include "base/Memory.h"
#include "base/PngEncoder.h"
#include "device/AtomicFile.h"

namespace rglvtk {
namespace device {

void writePng(const std::string& path, const std::vector<unsigned char>& rgbBottomUp, int width,
              int height, int compression) {
  AtomicFile out(path, "the snapshot", "filename");
  writePng(out, rgbBottomUp, width, height, compression);
}

void writePng(AtomicFile& out, const std::vector<unsigned char>& rgbBottomUp, int width,
              int height, int compression) {
  const std::string& path = out.path();
  if (width <= 0 || height <= 0) throw std::invalid_argument("the image has no pixels");
  const std::size_t stride = static_cast<std::size_t>(width) * 3u;
  if (rgbBottomUp.size() < stride * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("the pixel buffer is smaller than the image");
  }
  std::FILE* file = out.stream();

  // PNG rows run top to bottom: point at the GL rows in reverse, no copy.
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(
        rgbBottomUp.data() + stride * static_cast<std::size_t>(height - 1 - y));
  }
  // Measured on an 800x800 render (30 lit spheres): level 1 with the "up"
  // filter took 11 ms for 120 KB; libpng's defaults (level 6, adaptive
  // filters) 50 ms for 85 KB; "up" beat "none" and "sub" in size at equal time.
  PngOptions options;
  options.channels = 3;
  options.setCompression = true;
  options.compression = compression;
  options.upFilter = true;
  const std::string failure = encodePngToFile(file, rows.data(), width, height, options);
  // A full disk shows up here or when commit() closes the stream; no fsync,
  // which would cost every frame of an animation a disk round trip.
  const bool flushed = std::fflush(file) == 0;
  if (!failure.empty() || !flushed) {
    const std::string reason = !failure.empty() ? failure : strerror(errno);
    throw std::runtime_error("writing the snapshot to '" + path +
                             "' (argument 'filename') failed: " + reason);
  }
  out.commit();
}

}  // namespace device
}  // namespace rglvtk

namespace rglvtk {
namespace device {

std::shared_ptr<const model::Image> readPng(const std::string& path) {
  // Opening a FIFO (or a device) for reading blocks until a writer comes:
  // only regular files are read.
  struct stat info;
  if (stat(path.c_str(), &info) != 0) {
    throw std::invalid_argument("cannot read the texture '" + path + "': " + strerror(errno));
  }
  if (!S_ISREG(info.st_mode)) {
    throw std::invalid_argument("'texture' must name a regular file; '" + path +
                                "' is a directory, FIFO, socket or device");
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw std::invalid_argument("cannot read the texture '" + path + "': " + strerror(errno));
  }
  unsigned char signature[8] = {0};
  const std::size_t got = std::fread(signature, 1, sizeof(signature), file);
  std::fclose(file);
  if (got != sizeof(signature) || png_sig_cmp(signature, 0, sizeof(signature)) != 0) {
    throw std::invalid_argument("the texture '" + path + "' is not a PNG file");
  }
  // libpng's simplified API reports errors through return codes, with no
  // longjmp through our frames.
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    const std::string why = image.message;
    png_image_free(&image);
    throw std::invalid_argument("the texture '" + path + "' is a broken PNG: " + why);
  }
  // What the file holds, for the texture's textype (model/TextureImage.h).
  const int channels = (image.format & PNG_FORMAT_FLAG_ALPHA) != 0   ? 4
                       : (image.format & PNG_FORMAT_FLAG_COLOR) != 0 ? 3
                                                                     : 1;
  image.format = PNG_FORMAT_RGBA;
  if (image.width == 0 || image.height == 0 || image.width > 16384 || image.height > 16384) {
    png_image_free(&image);
    throw std::invalid_argument("the texture '" + path + "' must be between 1 and 16384 pixels wide and high");
  }
  // The size the file declares, checked before decoding: a small file may
  // declare a huge image. Per pixel: the decoded RGBA, its conversion for
  // the textype and the GL driver's copy with its mipmap levels.
  try {
    requireMemory(14.0 * image.width * image.height,
                  "the texture '" + path + "' (" + std::to_string(image.width) + " x " +
                      std::to_string(image.height) + " pixels) and its copies");
  } catch (...) {
    png_image_free(&image);
    throw;
  }
  auto out = std::make_shared<model::Image>();
  out->width = static_cast<int>(image.width);
  out->height = static_cast<int>(image.height);
  out->channels = channels;
  out->rgba.resize(PNG_IMAGE_SIZE(image));
  // A negative row stride stores the rows bottom first, as OpenGL wants them.
  const png_int_32 stride = -static_cast<png_int_32>(PNG_IMAGE_ROW_STRIDE(image));
  if (!png_image_finish_read(&image, nullptr, out->rgba.data(), stride, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    throw std::invalid_argument("the texture '" + path + "' is a broken PNG: " + why);
  }
  return out;
}

}  // namespace device
}  // namespace rglvtk
