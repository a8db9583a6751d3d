#include "device/Supersampling.h"

#include <algorithm>

#include "base/Memory.h"

namespace rglvtk {
namespace device {

int supersamplingFactor(int requested, int width, int height, int tileSide, double available,
                        std::string& why) {
  why.clear();
  // One tile's GL buffers and its pixels as read back (3 bytes a pixel).
  auto tileBytes = [&](int k) {
    const double w = std::min(static_cast<double>(width) * k, static_cast<double>(tileSide));
    const double h = std::min(static_cast<double>(height) * k, static_cast<double>(tileSide));
    return (kBytesPerSupersampledPixel + 3.0) * w * h;
  };
  int factor = requested;
  while (factor > 1 && tileBytes(factor) > available) --factor;
  if (factor != requested) {
    why = "quality setting 'ssaa' = " + std::to_string(requested) + " needs about " +
          formatBytes(tileBytes(requested)) + " of memory for a tile of the " +
          std::to_string(width * requested) + " x " + std::to_string(height * requested) +
          " frame, with " + formatBytes(available) + " available, for " + std::to_string(width) +
          " x " + std::to_string(height) + " snapshots: " +
          (factor > 1 ? "they are supersampled " + std::to_string(factor) + "x instead"
                      : "they are not supersampled");
  }
  return factor;
}

}  // namespace device
}  // namespace rglvtk
