#pragma once
#include <string_view>
#include <vector>

namespace rglvtk {
namespace io {

// The corners of an ASCII STL file's triangles, x, y and z of each, three
// corners a facet, in the file's order: what its "vertex" lines give, each
// "facet" starting a triangle; other lines ("outer loop", "endfacet",
// "endsolid") are not needed for that and not checked. One pass over the
// bytes. Throws std::runtime_error saying what is wrong (without naming
// the file), rglvtk::Interrupted on Ctrl-C.
std::vector<double> readAsciiStl(std::string_view bytes);

}  // namespace io
}  // namespace rglvtk
