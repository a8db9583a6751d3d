#pragma once
#include <string>
#include <vector>

#include "export/ExportScene.h"

namespace rglvtk {
namespace exports {

// How points and lines become faces for formats (or readers) that hold
// only faces: rgl's pointRadius, pointShape, lineRadius and lineSides, the
// radii already in data units (times averageScale()).
struct SolidOptions {
  bool pointsAsPoints = false;  // keep points as points (OBJ "p", PLY edges)
  bool linesAsLines = false;    // keep segments as segments
  double pointRadius = 0.005;
  double lineRadius = 0.005;
  int lineSides = 20;
  Polyhedron pointShape = icosahedron();
};

// The parts a shape writes as after those conversions (texts write none:
// these formats hold no text).
std::vector<Part> solidParts(const ExportedShape& shape, const SolidOptions& options);

// Each writer returns the file's bytes; R writes them to the file or
// connection. OBJ holds no colours (as rgl's writeOBJ); PLY combines all
// shapes into one object (the format holds one); STL holds triangles only.
struct ObjOptions {
  bool withNormals = true;
  bool withTextures = true;
  bool separateObjects = true;
};
std::string writeObj(const std::vector<ExportedShape>& shapes, const SolidOptions& solid,
                     const ObjOptions& options);

enum class PlyFormat { LittleEndian, BigEndian, Ascii };
struct PlyOptions {
  PlyFormat format = PlyFormat::LittleEndian;
  bool withColors = true;
  bool withNormals = true;
};
std::string writePly(const std::vector<ExportedShape>& shapes, const SolidOptions& solid,
                     const PlyOptions& options);

std::string writeStl(const std::vector<ExportedShape>& shapes, const SolidOptions& solid,
                     bool ascii);

}  // namespace exports
}  // namespace rglvtk

namespace rglvtk {
namespace exports {

// What R asks for: the format ("obj", "ply", "stl") and its options, the
// radii relative to the scene's scale (averageScale of the current
// subscene's extent), as rgl's writers take them.
struct MeshRequest {
  std::string format;
  std::vector<int> ids;  // empty: every shape
  SolidOptions solid;    // radii relative
  ObjOptions obj;
  PlyOptions ply;
  bool ascii = false;    // STL
};
// Sprites face the screen of a width x height window.
std::string exportMesh(const model::Scene& scene, int sphereSegments, int width, int height,
                       MeshRequest request);

}  // namespace exports
}  // namespace rglvtk
