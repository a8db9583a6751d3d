#pragma once
#include <string>
#include <vector>

namespace rglvtk {
namespace vtk {

// A polygon mesh as VTK's PLY reader gives it, flattened for R: 0-based
// indices, polygons of more than four corners split into triangle fans.
struct PlyMesh {
  std::vector<double> points;          // x, y, z per vertex
  std::vector<int> triangles;          // 3 per triangle
  std::vector<int> quads;              // 4 per quad
  std::vector<double> normals;         // empty, or 3 per vertex
  std::vector<double> texcoords;       // empty, or 2 per vertex
  std::vector<unsigned char> colors;   // empty, or colorComponents per vertex
  int colorComponents = 0;             // 3 (RGB) or 4 (RGBA)
};

// Reads the PLY file whose bytes are `bytes` (ASCII or binary, either byte
// order). VTK's PLY parser trusts its input: a count in the header
// allocates before anything is read, and a truncated body or a list count
// longer than its line is read past the end. So the whole file is walked
// here first, element by element, against its real size, and every vertex
// index is checked; only a file that passes goes to vtkPLYReader. Throws
// std::runtime_error saying what is wrong (without naming the file).
PlyMesh readPly(const std::string& bytes);

}  // namespace vtk
}  // namespace rglvtk
