#pragma once
#include <string_view>
#include <vector>

namespace rglvtk {
namespace io {

// A polygon mesh read from a PLY file, flattened for R: 0-based indices,
// polygons of more than four corners split into triangle fans from their
// first corner, faces of fewer than three corners dropped.
struct PlyMesh {
  std::vector<double> points;          // x, y, z per vertex
  std::vector<int> triangles;          // 3 per triangle
  std::vector<int> quads;              // 4 per quad
  std::vector<double> normals;         // empty, or 3 per vertex
  std::vector<double> texcoords;       // empty, or 2 per vertex
  std::vector<unsigned char> colors;   // empty, or colorComponents per vertex
  int colorComponents = 0;             // 3 (RGB) or 4 (RGBA)
};

// Reads the PLY file whose bytes are `bytes`: ASCII or binary of either
// byte order, its elements in any order, any other elements and
// properties (lists too) skipped. Every count is compared with the bytes
// that are really there before anything is allocated from it, and every
// vertex index is checked, so any byte sequence gives a mesh or an error.
// Throws std::runtime_error saying what is wrong (without naming the
// file), rglvtk::Interrupted on Ctrl-C.
PlyMesh readPly(std::string_view bytes);

}  // namespace io
}  // namespace rglvtk
