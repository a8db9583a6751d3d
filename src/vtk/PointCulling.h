#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rglvtk {
namespace vtk {

// Which one-pixel points of a large opaque point set can show in a frame.
//
// Why: llvmpipe's cost for points is per point (vertex shader, set-up,
// binning and a shader stamp per point), and a scatter of 1e6 points on an
// 800 x 800 view covers some 5e4 pixels: nearly all points lose the depth
// test to another point of their own pixel. A point that cannot be the
// nearest of its pixel changes nothing -- neither the colour nor the depth
// left there -- when the GL tests depth with LESS or LEQUAL, writes depth and
// replaces colour (opaque, no additive blending), so leaving it out gives
// the same frame.
//
// "Cannot" is decided with the GL's own error in mind: the GL computes in
// single precision from the shifted and scaled float positions, snaps the
// window position to 1/256 pixel and keeps 24 bits of depth. A point whose
// pixel, or whose place inside the view volume, is not certain within
// those errors is always kept and never counts against another; a point is
// left out only when its depth exceeds that of another certain point of its
// pixel by more than both points' depth errors. Ties within the errors are
// kept, so the GL resolves them in draw order as before.
struct PointCullView {
  // Clip coordinates of the GL's positions: clip = gl * (p', 1), row-major,
  // where p' = (p - shift) * scale is what the vertex buffer holds.
  double gl[16];
  double shift[3] = {0, 0, 0};
  double scale[3] = {1, 1, 1};
  // The largest |p'| of the points along each axis (their error bound).
  double largest[3] = {1, 1, 1};
  // The viewport in pixels.
  int width = 1;
  int height = 1;
  int x0 = 0;
  int y0 = 0;
};

// Appends to `kept` the indices (in order) of the points of `xyz` (n points,
// interleaved doubles) that can show. Returns false, with `kept` cleared,
// as soon as more than `maxKept` would be kept, and when the viewport has
// more than 4 pixels a point or the eye is near the points' box. `nearest` is scratch for a
// depth per pixel of the viewport.
bool visiblePoints(const double* xyz, std::size_t n, const PointCullView& view,
                   std::size_t maxKept, std::vector<std::uint32_t>* kept,
                   std::vector<float>* nearest);

// How many draws of the process were culled, and their points before and
// after (for the tests, through rglvtk:::rglvtk_point_culling()).
struct PointCullingCounts {
  double draws = 0;
  double points = 0;
  double kept = 0;
};
void countVisiblePointsDraw(std::size_t points, std::size_t kept);
PointCullingCounts pointCullingCounts();

}  // namespace vtk
}  // namespace rglvtk
