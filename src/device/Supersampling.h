#pragma once
#include <string>

namespace rglvtk {
namespace device {

// What a supersampled frame of `factor`^2 times the window's pixels costs
// while it is rendered, per large pixel: llvmpipe's colour and depth
// buffers of VTK's render and display framebuffers and of the hidden X
// window (measured: a 16383^2 frame held 8.4 GB, 31 bytes a pixel).
constexpr double kBytesPerSupersampledPixel = 32.0;

// The supersampling factor a snapshot of a width x height window can use:
// `requested`, or less when the large frame would exceed the GL's largest
// frame side (`glLimit`, 0 for unknown) or the memory available
// (`available` bytes). 1 means no supersampling. `why` says what reduced
// it (empty when nothing did), naming the 'ssaa' setting.
int supersamplingFactor(int requested, int width, int height, int glLimit, double available,
                        std::string& why);

}  // namespace device
}  // namespace rglvtk
