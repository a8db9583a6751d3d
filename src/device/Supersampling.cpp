#include "device/Supersampling.h"

#include "base/Memory.h"

namespace rglvtk {
namespace device {

int supersamplingFactor(int requested, int width, int height, int glLimit, double available,
                        std::string& why) {
  why.clear();
  const int side = width > height ? width : height;
  int factor = requested;
  auto frameBytes = [&](int k) {
    return kBytesPerSupersampledPixel * static_cast<double>(width) * k *
           static_cast<double>(height) * k;
  };
  std::string reason;
  if (glLimit > 0 && factor > 1 && static_cast<double>(side) * factor > glLimit) {
    reason = "a " + std::to_string(width * factor) + " x " + std::to_string(height * factor) +
             " frame, larger than the GL renders (at most " + std::to_string(glLimit) +
             " pixels a side)";
    while (factor > 1 && static_cast<double>(side) * factor > glLimit) --factor;
  }
  if (factor > 1 && frameBytes(factor) > available) {
    reason = (reason.empty() ? "" : reason + ", and ") + "about " +
             formatBytes(frameBytes(factor)) + " of memory for the " +
             std::to_string(width * factor) + " x " + std::to_string(height * factor) +
             " frame, with " + formatBytes(available) + " available";
    while (factor > 1 && frameBytes(factor) > available) --factor;
  }
  if (factor != requested) {
    why = "quality setting 'ssaa' = " + std::to_string(requested) + " needs " + reason + " for " +
          std::to_string(width) + " x " + std::to_string(height) + " snapshots: " +
          (factor > 1 ? "they are supersampled " + std::to_string(factor) + "x instead"
                      : "they are not supersampled");
  }
  return factor;
}

}  // namespace device
}  // namespace rglvtk
