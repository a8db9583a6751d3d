#pragma once
#include <cstdint>
#include <string>

#include "model/Shape.h"

namespace rglvtk {
namespace exports {

// A PNG of `image` (top row first, as PNG stores it; the model keeps the
// bottom row first) with stored, uncompressed deflate blocks: exact and
// small code, for the few texture images a scene embeds.
std::string encodePng(const model::Image& image);

// RFC 4648 base64, for data: URIs.
std::string base64(const std::string& bytes);

// A JSON string literal for UTF-8 text.
std::string jsonString(const std::string& text);

}  // namespace exports
}  // namespace rglvtk
