#pragma once
#include <cstdint>
#include <string>

#include "model/Shape.h"

namespace rglvtk {
namespace exports {

// A compressed PNG of `image` (top row first, as PNG stores it; the model
// keeps the bottom row first), libpng's default filters and level: a large
// texture goes into a glTF or widget near the size of its file. Throws
// std::runtime_error when libpng fails.
std::string encodePng(const model::Image& image);

// RFC 4648 base64, for data: URIs.
std::string base64(const std::string& bytes);

// A JSON string literal for UTF-8 text.
std::string jsonString(const std::string& text);

}  // namespace exports
}  // namespace rglvtk
