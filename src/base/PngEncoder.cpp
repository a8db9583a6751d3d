#include "base/PngEncoder.h"

#include <png.h>

#include <csetjmp>

namespace rglvtk {
namespace {

struct Target {
  std::FILE* file = nullptr;       // set for a file,
  std::string* memory = nullptr;   // or for memory
  char message[256] = {0};
};

void onError(png_structp png, png_const_charp message) {
  auto* target = static_cast<Target*>(png_get_error_ptr(png));
  std::snprintf(target->message, sizeof(target->message), "%s", message);
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

// No C++ exception may cross libpng's C frames: a failed append becomes a
// png_error, which longjmps back to encode().
void onWrite(png_structp png, png_bytep data, png_size_t length) {
  auto* target = static_cast<Target*>(png_get_io_ptr(png));
  try {
    target->memory->append(reinterpret_cast<const char*>(data), length);
  } catch (...) {
    png_error(png, "out of memory");
  }
}

void onFlush(png_structp) {}

// Plain C data only between setjmp and longjmp: nothing with a destructor
// may be created in this frame after setjmp. False with target->message set.
bool encode(Target* target, unsigned char* const* rows, int width, int height,
            const PngOptions& options) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, target, onError, onWarning);
  if (png == nullptr) {
    std::snprintf(target->message, sizeof(target->message), "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(target->message, sizeof(target->message), "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  if (target->file != nullptr) {
    png_init_io(png, target->file);
  } else {
    png_set_write_fn(png, target, onWrite, onFlush);
  }
  if (options.setCompression) png_set_compression_level(png, options.compression);
  if (options.upFilter) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               options.channels == 4 ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, const_cast<png_bytepp>(rows));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string encodePngToFile(std::FILE* file, unsigned char* const* rows, int width, int height,
                            const PngOptions& options) {
  Target target;
  target.file = file;
  return encode(&target, rows, width, height, options) ? std::string() : std::string(target.message);
}

std::string encodePngToString(std::string& out, unsigned char* const* rows, int width, int height,
                              const PngOptions& options) {
  Target target;
  target.memory = &out;
  return encode(&target, rows, width, height, options) ? std::string() : std::string(target.message);
}

}  // namespace rglvtk
