#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "model/Color.h"
#include "model/Material.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

enum class ShapeKind {
  Points,
  Lines,
  Triangles,
  Quads,
  Spheres,
  Surface,
  Texts,
  Sprites,
  AbcLines,
  Planes,
  ClipPlanes
};

// Shapes drawn where they cut the bounds of the others (abclines, planes):
// built again when those bounds change; they do not count in them.
bool clippedToScene(ShapeKind kind);

// Colours as R gave them: a palette and a vector of alphas, each recycled
// over the vertices or items (SPEC 8).
struct ColorSpec {
  std::vector<Color> colors;   // at least one; their alpha is ignored
  std::vector<double> alphas;  // at least one
  bool uniform() const { return colors.size() == 1 && alphas.size() == 1; }
  bool translucent() const;
  // Colour of item i, with its alpha, recycled.
  Color at(std::size_t i) const;
  // The same as RGBA bytes, appended to `out`.
  void appendBytes(std::size_t i, std::vector<std::uint8_t>& out) const;
  // Throws std::invalid_argument unless there is at least one of each.
  void check() const;
};

// A decoded texture image: RGBA rows, bottom row first (as OpenGL wants).
// `channels` says what the file held, which textype's conversion needs
// (model/TextureImage.h): 1 grey, 3 colour, 4 with alpha (grey or colour).
struct Image {
  int width = 0;
  int height = 0;
  int channels = 4;
  std::vector<std::uint8_t> rgba;
};

// What every shape on the scene's stack has: a kind, a material, bounds
// (which the view frames) and counts for rgl.scene().
class Shape {
 public:
  virtual ~Shape() = default;

  ShapeKind kind() const { return kind_; }
  const Material& material() const { return material_; }
  const Bounds& bounds() const { return bounds_; }
  bool translucent() const { return translucent_; }
  virtual std::size_t vertexCount() const = 0;
  virtual std::size_t primitiveCount() const = 0;
  std::size_t droppedPrimitives() const { return dropped_; }

 protected:
  ShapeKind kind_ = ShapeKind::Points;
  Material material_;
  Bounds bounds_;
  bool translucent_ = false;
  std::size_t dropped_ = 0;
};

}  // namespace model
}  // namespace rglvtk
