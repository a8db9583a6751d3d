#pragma once
#include <string>
#include <vector>

namespace rglvtk {
namespace device {

// Writes tightly packed RGB rows (bottom row first, as OpenGL reads them) to
// a PNG file. The file appears whole or not at all: it is written under a
// temporary name in the same directory and renamed when complete.
// compression: zlib level 0-9.
void writePng(const std::string& path, const std::vector<unsigned char>& rgbBottomUp, int width,
              int height, int compression);

}  // namespace device
}  // namespace rglvtk
