#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rglvtk {
namespace model {

// The spheres worth drawing of a set whose exact copies (same centre,
// radius and RGBA) draw the same fragments: opaque spheres with the
// default drawing state, which VTK draws with the depth test "less or
// equal", so at each pixel the last sphere drawn at the nearest depth
// wins. That winner is always the last of its copies, so drawing only the
// last copy of each keeps every pixel. Each imposter covers its whole area
// in shading: 1e6 spheres at one spot took 178 s for a 64 x 64 picture.
// `centres` holds x, y, z per sphere, `rgba` 4 bytes per sphere or is
// empty (one colour for all). Returns the indices of the last of each set
// of copies, in increasing order; all of them when there are no copies.
std::vector<std::size_t> lastOfEachCopy(const std::vector<double>& centres,
                                         const std::vector<double>& radii,
                                         const std::vector<std::uint8_t>& rgba);

}  // namespace model
}  // namespace rglvtk
