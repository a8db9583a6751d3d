#pragma once
#include <memory>
#include <string>
#include <vector>

#include "model/Shape.h"

namespace rglvtk {
namespace device {

// Writes tightly packed RGB rows (bottom row first, as OpenGL reads them) to
// a PNG file. The file appears whole or not at all: it is written under a
// temporary name in the same directory and renamed when complete.
// compression: zlib level 0-9.
void writePng(const std::string& path, const std::vector<unsigned char>& rgbBottomUp, int width,
              int height, int compression);

class AtomicFile;
// The same into a target already checked and staged (device/PngWriter.h
// writes it from a worker thread): encodes, then commits. Never calls R.
void writePng(AtomicFile& out, const std::vector<unsigned char>& rgbBottomUp, int width,
              int height, int compression);

// Reads a PNG file (any colour type) as RGBA, bottom row first, for a
// texture. Throws std::invalid_argument naming the file when it is missing,
// unreadable, not a PNG or corrupt.
std::shared_ptr<const model::Image> readPng(const std::string& path);

}  // namespace device
}  // namespace rglvtk
