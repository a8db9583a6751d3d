#pragma once
#include <string>
#include <vector>

#include "export/ExportScene.h"

namespace rglvtk {
namespace vtk {

// VTK's XML formats, which ParaView, PyVista and pvserver read, as the
// files to write: `name` (a basename) ending in ".vtm" gets a multiblock
// file with one block per shape, named after the shape, each block a .vtp
// file "base/base_i.vtp" beside it (VTK's own layout), the .vtm last;
// ".vtp" gets every shape in one polydata. Points carry "RGBA" colours
// (the active scalars), "Normals" and "TCoords" where the shape has them,
// cells a "shape_id". Throws std::runtime_error when VTK cannot write.
struct XmlFile {
  std::string path;  // relative to the directory of `name`
  std::string bytes;
};
std::vector<XmlFile> vtkXmlFiles(const std::vector<exports::ExportedShape>& shapes,
                                 const std::string& name);

// For tests: what VTK's own readers (OBJ, PLY, STL, glTF, VTP, VTM) make of
// a file, so that exports are checked by code that shares nothing with
// the writers. Sums over every block.
struct MeshSummary {
  long points = 0;
  long cells = 0;
  long blocks = 0;
  double bounds[6] = {0, 0, 0, 0, 0, 0};
  std::vector<std::string> pointArrays;  // names, of the first block that has any
};
MeshSummary readWithVtk(const std::string& path);

}  // namespace vtk
}  // namespace rglvtk
