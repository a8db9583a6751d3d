#pragma once
#include <string>

namespace rglvtk {
namespace device {

// What a supersampled frame of `factor`^2 times the window's pixels costs
// while it is rendered, per large pixel: llvmpipe's colour and depth
// buffers of VTK's render and display framebuffers and of the hidden X
// window (measured: a 16383^2 frame held 8.4 GB, 31 bytes a pixel).
constexpr double kBytesPerSupersampledPixel = 32.0;

// The largest side of the offscreen frame a supersampled snapshot renders
// at once: the large frame is rendered in tiles of at most this many pixels
// a side (device/SnapshotTiles.h; less when the GL renders less), 4 MB of
// colour. Measured (1500^2 at 3x, tests/testthat/test-snapshot-memory.R):
// 1024 adds 60 to 110 MB while the snapshot renders, 2048 adds 225 to
// 290 MB and is no faster (each tile's pixels are cleared and drawn
// whatever their use); smaller tiles repeat every shape's vertex work for
// more tiles.
constexpr int kSnapshotTileSide = 1024;

// The supersampling factor a snapshot of a width x height window can use:
// `requested`, or less when the memory available (`available` bytes) cannot
// hold one tile of at most `tileSide` pixels a side of the large frame. The
// GL's largest frame does not limit it: no tile is larger. 1 means no
// supersampling. `why` says what reduced it (empty when nothing did),
// naming the 'ssaa' setting.
int supersamplingFactor(int requested, int width, int height, int tileSide, double available,
                        std::string& why);

}  // namespace device
}  // namespace rglvtk
