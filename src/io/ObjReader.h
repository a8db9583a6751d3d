#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rglvtk {
namespace io {

// What an OBJ file's lines give, before R builds the mesh from it.
struct ObjData {
  std::vector<double> v;   // x, y, z per vertex
  std::vector<double> w;   // per vertex: 1 unless the line has exactly 4 numbers
  std::vector<double> vt;  // u, v per texture coordinate (v is 0 when missing)
  std::vector<double> vn;  // x, y, z per normal
  std::vector<int> corners;     // per face of 3 or more corners: how many
  std::vector<int> vi, ti, ni;  // per corner, 1-based and resolved; ti, ni 0 when absent
  std::size_t shortFaces = 0;       // faces of fewer than 3 corners, dropped
  std::size_t firstShortLine = 0;   // the first one's line
  std::vector<std::string> ignored;  // the first 10 keywords not read, in order
  std::size_t ignoredCount = 0;      // how many distinct ones there are
};

// Reads the lines of an OBJ file: v, vt, vn and f; faces' corners as v,
// v/vt, v//vn or v/vt/vn, negative indices counted back from the last one
// defined before the face; '#' starts a comment. Every index is checked
// against what the file defines. Two passes over the lines, each linear.
// Throws std::runtime_error ("line 12: ...", without naming the file),
// rglvtk::Interrupted on Ctrl-C.
ObjData readObj(const std::vector<std::string_view>& lines);

}  // namespace io
}  // namespace rglvtk
