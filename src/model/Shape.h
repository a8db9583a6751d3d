#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/Clipping.h"
#include "model/Color.h"
#include "model/DrawnGeometry.h"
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

class Shape;
class SphereSet;
class ShapeSprites;
class SpriteSet;
class Surface;
class TextSet;

// For consumers that draw some kinds their own way (the VTK layer: sphere
// imposters, text labels, sprites turned to the screen, ordered surfaces).
// Every overload defaults to visit(const Shape&), so a new kind of shape
// needs no new case anywhere: it is drawn from its drawn() geometry.
class ShapeVisitor {
 public:
  virtual ~ShapeVisitor() = default;
  virtual void visit(const Shape& shape) = 0;
  virtual void visit(const SphereSet& spheres);
  virtual void visit(const SpriteSet& sprites);
  virtual void visit(const ShapeSprites& sprites);
  virtual void visit(const Surface& surface);
  virtual void visit(const TextSet& texts);
};

// What every shape on the scene's stack has: a kind, a material, bounds
// (which the view frames), counts for rgl.scene(), and the geometry it draws.
class Shape {
 public:
  virtual ~Shape() = default;

  // The geometry to draw (model/DrawnGeometry.h). Shapes whose geometry
  // depends only on their data (primitives, surfaces) build it once, when
  // they are made, and return that; the others (spheres' meshes depend on
  // the quality, abclines and planes on the scene's bounds, sprites on the
  // view) build it on each call, which the renderer makes once per actor
  // build. Whoever draws from it keeps the pointer as long as it reads it.
  virtual std::shared_ptr<const DrawnGeometry> drawn(const DrawContext& context) const = 0;
  virtual void accept(ShapeVisitor& visitor) const { visitor.visit(*this); }

  ShapeKind kind() const { return kind_; }
  const Material& material() const { return material_; }
  const Bounds& bounds() const { return bounds_; }
  // The bounds when the subscene draws at `scale` (par3d("scale")): the same
  // for every kind but spheres, which stay round where they are drawn, so
  // that their extent along an axis is their radius over its scale (rgl's
  // rule; aspect3d() iterates over it).
  virtual Bounds boundsAt(const Vec3& scale) const {
    (void)scale;
    return bounds_;
  }
  bool translucent() const { return translucent_; }
  virtual std::size_t vertexCount() const = 0;
  virtual std::size_t primitiveCount() const = 0;
  std::size_t droppedPrimitives() const { return dropped_; }
  // The planes that cut the other shapes of its subscene (rgl.clipplanes());
  // none for every kind but clip planes.
  virtual const std::vector<Plane>& clipPlanes() const {
    static const std::vector<Plane> none;
    return none;
  }

 protected:
  // What every kind's factory starts with: checks the colours (throws
  // std::invalid_argument without one of each) and takes kind, material and
  // whether the colours are translucent.
  void style(ShapeKind kind, const ColorSpec& colors, const Material& material) {
    colors.check();
    kind_ = kind;
    material_ = material;
    translucent_ = colors.translucent();
  }

  ShapeKind kind_ = ShapeKind::Points;
  Material material_;
  Bounds bounds_;
  bool translucent_ = false;
  std::size_t dropped_ = 0;
};

}  // namespace model
}  // namespace rglvtk
