#include "export/Encoding.h"

#include "base/PngEncoder.h"

#include <cstdio>
#include <stdexcept>
#include <vector>

namespace rglvtk {
namespace exports {

std::string encodePng(const model::Image& image) {
  const int w = image.width, h = image.height;
  // Row pointers into the image itself, flipped: no copy of the pixels, so
  // the encoder's memory is the compressed file (a 4096^2 texture from a
  // 58 KB PNG stored its 67 MB of pixels uncompressed before).
  std::vector<unsigned char*> rows(static_cast<std::size_t>(h));
  for (int row = 0; row < h; ++row) {
    rows[static_cast<std::size_t>(h - 1 - row)] = const_cast<unsigned char*>(
        &image.rgba[4 * static_cast<std::size_t>(w) * static_cast<std::size_t>(row)]);
  }
  std::string png;
  PngOptions options;
  options.channels = 4;
  const std::string failure = encodePngToString(png, rows.data(), w, h, options);
  if (!failure.empty()) {
    throw std::runtime_error("could not encode a texture as PNG: " + failure);
  }
  return png;
}

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (static_cast<unsigned char>(bytes[i]) << 16) |
                            (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                            static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += digits[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else if (c == '<') {
          out += "\\u003c";  // safe inside an HTML <script>
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

}  // namespace exports
}  // namespace rglvtk
