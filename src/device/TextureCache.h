#pragma once
#include <memory>
#include <string>

#include "model/Shape.h"

namespace rglvtk {
namespace device {

// The decoded image of a texture file (device/Png.h's readPng()), shared by
// every shape that uses the same file: decoded again only when the file's
// identity, size or modification time changed. The cache holds no image
// itself (weak references): an image lives as long as a shape uses it.
std::shared_ptr<const model::Image> loadTexture(const std::string& path);

}  // namespace device
}  // namespace rglvtk
