#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/DrawnGeometry.h"
#include "model/MarginText.h"
#include "model/Material.h"
#include "model/Scene.h"

namespace rglvtk {
namespace exports {

// One shape's drawn geometry (model/DrawnGeometry.h) in the form file formats
// want: plain triangles, segments or points over one vertex list whose every
// vertex has its own position, colour and (when it has them) normal and
// texture coordinate. Faces with a normal of their own get their own
// vertices, so that a reader shows them flat as the device does.
struct Part {
  enum class Kind { Triangles = 3, Segments = 2, Points = 1 };
  Kind kind = Kind::Points;
  std::vector<double> positions;     // xyz per vertex
  std::vector<float> normals;        // xyz per vertex, or empty
  std::vector<std::uint8_t> rgba;    // 4 per vertex, always
  std::vector<float> uv;             // 2 per vertex (OpenGL's: v up), or empty
  std::vector<std::uint32_t> indices;  // per(kind) per primitive
  std::shared_ptr<const model::Image> texture;
  model::Material material;
  bool translucent = false;

  std::size_t per() const { return static_cast<std::size_t>(kind); }
  std::size_t vertexCount() const { return positions.size() / 3; }
  std::size_t primitiveCount() const { return indices.size() / per(); }
  bool empty() const { return indices.empty(); }
  // Appends `other` (same kind) with its indices moved past ours.
  void append(const Part& other);
};

// What a shape exports as: its id and rgl type name, its geometry and, for
// texts, the labels at the points' positions (glyphs are the renderer's).
struct ExportedShape {
  int id = 0;
  std::string type;
  int subscene = 0;
  Part part;
  std::vector<std::string> labels;
  double textAdjX = 0.5, textAdjY = 0.5;
  int fontSize = 16;     // pixels
  std::string fontFile;  // empty: the renderer's own
  // Floating margin text (mtext3d(), title3d()): the edge and each label's
  // margin coordinates, for a viewer that moves the labels with the bbox
  // decoration's ticks as the view turns (the positions are the labels'
  // for the view they were drawn in). Empty coords: not floating.
  model::MarginEdge marginEdge;
  std::vector<model::MarginCoord> marginCoords;
};

// The shapes of subscene `subscene` and its descendants, in drawing order,
// whose ids are in `ids` (empty: all), as drawn with `sphereSegments`
// segments around each sphere. Shapes that draw nothing (clip planes) are
// left out.
// Sprites face the screen: `width` x `height` (> 0) is the window they are
// turned for, by the camera of `subscene`; without it, the initial view.
// Without `descendants`, the shapes of `subscene` alone (the web viewer
// draws each subscene in its own viewport).
std::vector<ExportedShape> collectShapes(const model::Scene& scene, int subscene,
                                         const std::vector<int>& ids, int sphereSegments,
                                         int width = 0, int height = 0,
                                         bool descendants = true);

// The vertices an export of those shapes (as collectShapes() takes them)
// holds in its vertex lists at most, counted from the shapes' own vertex and
// primitive counts without building anything: spheres as their meshes of
// `sphereSegments`, faces with vertices of their own. Points and segments
// count `pointFactor` and `segmentFactor` vertices each (the solids the mesh
// formats turn them into; 1 where they stay points and lines).
double exportedVertices(const model::Scene& scene, int subscene, const std::vector<int>& ids,
                        int sphereSegments, bool descendants, double pointFactor = 1,
                        double segmentFactor = 1);

// Throws std::runtime_error before an export starts when `vertices` at
// `bytesPerVertex` (its peak: the parts, the encoded file and R's copy) do
// not fit in the memory left (base/Memory.h): "<what> of <n> vertices need
// about ... of memory, but only ... are available".
void requireExportMemory(double vertices, double bytesPerVertex, const std::string& what);

// Converts drawn geometry (any kind, indexed or not) into a Part.
Part partOf(const model::DrawnGeometry& g, bool translucent);

// A closed mesh of triangles to put at every point (rgl's pointShape):
// vertex positions xyz and triangle indices; normals made when missing.
struct Polyhedron {
  std::vector<double> positions;
  std::vector<std::uint32_t> triangles;
};
Polyhedron icosahedron();

// Points as copies of `shape` scaled by `radius` around each point, and
// segments as capped cylinders of `radius` with `sides` sides (rgl's
// pointRadius, pointShape, lineRadius, lineSides), for formats that hold
// only faces. Colours follow the points' and segments' vertices.
Part solidPoints(const Part& points, const Polyhedron& shape, double radius);
Part solidSegments(const Part& segments, double radius, int sides);

// rgl's scale for those radii: the geometric mean of the bounds' extents,
// 1 when one of them is zero.
double averageScale(const model::Bounds& bounds);

// Face normals of a triangle part, one per triangle (STL), unit length.
std::vector<float> faceNormals(const Part& triangles);

}  // namespace exports
}  // namespace rglvtk
