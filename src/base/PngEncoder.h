#pragma once
#include <cstdio>
#include <string>

namespace rglvtk {

// The one libpng encoder: snapshots (RGB into a file, device/Png) and
// textures for the web viewer and glTF (RGBA into memory, export/Encoding).
// Rows run top to bottom, 8 bits a channel. libpng reports errors by
// longjmp, so these functions keep C++ objects out of that frame and never
// throw: they return "" when the image is encoded, else libpng's message.
struct PngOptions {
  int channels = 3;           // 3: RGB, 4: RGBA
  bool setCompression = false;
  int compression = -1;       // zlib's level, when setCompression
  bool upFilter = false;      // libpng's "up" filter instead of its adaptive choice
};

std::string encodePngToFile(std::FILE* file, unsigned char* const* rows, int width, int height,
                            const PngOptions& options);
std::string encodePngToString(std::string& out, unsigned char* const* rows, int width, int height,
                              const PngOptions& options);

}  // namespace rglvtk
