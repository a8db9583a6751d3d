#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "model/Shape.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// The camera a 3D sprite set is placed for: VTK's model-view matrix (data
// to eye coordinates, the user matrix and scale included), its projection
// (eye to clip coordinates, OpenGL's depth range), the viewport in pixels
// and the viewpoint's zoom.
struct SpriteCamera {
  Matrix4 dataToEye = Matrix4::identity();
  Matrix4 eyeToClip = Matrix4::identity();
  int width = 1;
  int height = 1;
  double zoom = 1;
};

// rgl's 3D sprites (sprites3d(shapes = )): other shapes, taken off the scene,
// drawn again at every sprite centre, scaled by the sprite's radius and
// turned by `userMatrix`. As rgl 1.0.1 draws them:
// * by default (rotating = FALSE) in eye coordinates: each copy keeps the
//   orientation userMatrix gives it however the scene turns, and is as big
//   as `radius` data units would be in the scene (perspective shrinks it);
// * rotating = TRUE in data coordinates: the copies turn with the scene;
// * fixedSize = TRUE a fixed size on the screen (27 pixels per unit of
//   radius times the shape's coordinates, rgl's text-matching constant),
//   or with rotating = TRUE a size from the zoom and the window.
// `adj` (or `pos` and `offset`, as text3d's) moves each copy: its
// coordinates are shifted by (1 - 2 adj) before scaling, so adj = 0.5 puts
// the shapes' origin at the centre. The bounds are rgl's: a sphere of
// radius / sqrt(2) about each centre. A sprite with a non-finite centre or
// radius is dropped.
class ShapeSprites : public Shape {
 public:
  struct Options {
    Matrix4 userMatrix = Matrix4::identity();
    bool fixedSize = false;
    bool rotating = false;
    Vec3 adj{0.5, 0.5, 0.5};
    std::vector<int> pos;  // empty: adj; else per sprite (recycled), 0..6
    double offset = 0.25;
  };

  // Throws std::invalid_argument when a shape cannot be drawn as a sprite
  // (text, sprites, abclines, planes, clip planes) or none is given.
  static ShapeSprites make(const double* x, const double* y, const double* z, std::size_t n,
                           const std::vector<double>& radius,
                           std::vector<std::shared_ptr<const Shape>> shapes,
                           std::vector<int> shapeIds, const Options& options,
                           const Material& material);

  const std::vector<std::shared_ptr<const Shape>>& shapes() const { return shapes_; }
  // The ids the shapes had in the scene (rgl.attrib(id, "ids")).
  const std::vector<int>& shapeIds() const { return shapeIds_; }
  const std::vector<double>& centres() const { return centres_; }
  const std::vector<double>& radii() const { return radii_; }
  const Options& options() const { return options_; }
  std::size_t spriteCount() const { return radii_.size(); }

  // Whether the copies move when the camera does (all but rotating sprites
  // of a size in data units).
  bool followsCamera() const { return options_.fixedSize || !options_.rotating; }

  // The copies of one of the shapes' geometry, one per sprite in sprite
  // order, for `camera`: positions and normals as place() writes them, the
  // rest (colours, texture coordinates, indices) repeated.
  std::shared_ptr<DrawnGeometry> copies(const DrawnGeometry& shape,
                                        const SpriteCamera& camera) const;
  // Writes the copies' positions (xyz per vertex, the shape's vertices for
  // each sprite in turn) and, when `normals` is not null, their normals for
  // `camera`.
  void place(const DrawnGeometry& shape, const SpriteCamera& camera, double* positions,
             float* normals) const;

  // 3D sprites are drawn from their shapes' geometry (vtk/ShapeSprites
  // drawing); this is empty, so exporters leave them out.
  std::shared_ptr<const DrawnGeometry> drawn(const DrawContext& context) const override;
  void accept(ShapeVisitor& visitor) const override { visitor.visit(*this); }
  std::size_t vertexCount() const override { return vertices_; }
  std::size_t primitiveCount() const override { return radii_.size(); }

  // The map from shape coordinates to data coordinates of sprite i
  // (homogeneous: projective for fixed-size sprites facing the viewer).
  Matrix4 placement(std::size_t i, const SpriteCamera& camera) const;

 private:
  // The shift (1 - 2 adj) of sprite i.
  Vec3 shift(std::size_t i) const;

  std::vector<std::shared_ptr<const Shape>> shapes_;
  std::vector<int> shapeIds_;
  std::vector<double> centres_;
  std::vector<double> radii_;
  Options options_;
  std::size_t vertices_ = 0;
  std::vector<int> pos_;  // per sprite kept, when pos is given
};

}  // namespace model
}  // namespace rglvtk
