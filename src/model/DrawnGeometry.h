#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "model/Color.h"
#include "model/Material.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

struct Image;

// What a shape's geometry depends on besides the shape itself.
struct DrawContext {
  // Spheres drawn as meshes: segments around, half as many rings (Quality).
  int sphereSegments = 32;
  // Abclines and planes are drawn where they cut these bounds (the other
  // shapes', Scene::dataBounds()).
  Bounds sceneBounds;
  // Sprites face the screen: its axes in world coordinates (unit vectors).
  // The default is the initial view; the renderer turns them before each
  // render (SpriteSet::corners()).
  Vec3 right{1, 0, 0};
  Vec3 up{0, 1, 0};
  // The scale the subscene draws with (par3d("scale")): spheres' meshes
  // divide their radii by it, axis by axis, so that they are round where
  // they are drawn, as the imposters and rgl's spheres are.
  Vec3 scale{1, 1, 1};
};

// The geometry a shape draws, in plain C++: what the VTK layer maps onto
// its data and what exporters (OBJ, PLY, glTF, ...) write, so that both see
// the same triangles, normals and colours.
//
// Every primitive has `verticesPer()` vertices; one kind per shape. Quads
// are kept as quads (a wireframe draws their four edges, not a diagonal);
// triangles() splits them for exporters as the GPU does.
struct DrawnGeometry {
  enum class Primitive { Points = 1, Segments = 2, Triangles = 3, Quads = 4 };

  Primitive primitive = Primitive::Points;
  std::vector<double> positions;       // xyz per vertex
  // With `indexed`, vertex indices, verticesPer() per primitive; without,
  // the vertices in order, 0, 1, 2, ... (independent primitives, the usual
  // case, where an index list would only repeat the vertex numbers).
  bool indexed = false;
  std::vector<std::uint32_t> indices;
  // Unit normals, xyz per vertex, or per primitive when normalsPerFace
  // (independent faces: each face's normal is all of its vertices'); empty
  // when unlit or for points and segments.
  std::vector<float> normals;
  bool normalsPerFace = false;
  // RGBA bytes per vertex; empty: every vertex has uniformColor (with its
  // alpha). Flat shading colours a face with its vertex `provokingVertex`
  // (OpenGL's provoking vertex: the last for RGL's primitives).
  std::vector<std::uint8_t> rgba;
  Color uniformColor;
  std::size_t provokingVertex = 0;
  // Every vertex of a primitive has the same colour (spheres, sprites): a
  // flat face needs no colour of its own.
  bool colorsPerPrimitive = false;
  // Texture coordinates, uv per vertex; empty without a texture.
  std::vector<float> tcoords;
  std::shared_ptr<const Image> texture;  // as it modulates the colour, or null
  Material material;

  std::size_t verticesPer() const { return static_cast<std::size_t>(primitive); }
  std::size_t vertexCount() const { return positions.size() / 3; }
  std::size_t primitiveCount() const;
  bool faces() const { return primitive == Primitive::Triangles || primitive == Primitive::Quads; }
  // Vertex v of primitive p.
  std::uint32_t vertex(std::size_t p, std::size_t v) const {
    const std::size_t k = verticesPer() * p + v;
    return indexed ? indices[k] : static_cast<std::uint32_t>(k);
  }
  // The faces as triangles, three vertex indices each: quads split as
  // faceTriangles() splits them (0 1 3, 1 2 3), as rgl's GL does;
  // triangles with two corners at the same position (a sphere's poles) are
  // left out. Empty for points and segments.
  // Primitive p's triangles (faces only), three vertex indices each, into
  // `out` (room for 6); returns how many indices it wrote.
  std::size_t faceTriangles(std::size_t p, std::uint32_t* out) const;
  std::vector<std::uint32_t> triangles() const;
};

}  // namespace model
}  // namespace rglvtk
