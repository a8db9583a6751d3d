#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "model/Clipping.h"
#include "model/Primitive.h"
#include "model/Shape.h"

namespace rglvtk {
namespace model {

// The planes a x + b y + c z + d = 0 of classic RGL's planes and clip
// planes, normals and offsets recycled to the longer. A plane with a
// non-finite coefficient or a zero normal is dropped (counted in
// droppedPrimitives()).
std::vector<Plane> planesFromCoefficients(const double* a, const double* b, const double* c,
                                          std::size_t nNormal, const double* d,
                                          std::size_t nOffset, std::vector<std::size_t>* index,
                                          std::size_t* dropped);

// Classic RGL's planes: drawn where they cut the bounding box of the other
// shapes (Scene::dataBounds()), which they do not enlarge; the front side
// is the one the normal (a, b, c) points to. Colour and alpha per plane.
class PlaneSet : public Shape {
 public:
  static PlaneSet fromCoefficients(const double* a, const double* b, const double* c,
                                   std::size_t nNormal, const double* d, std::size_t nOffset,
                                   const ColorSpec& colors, const Material& material);

  std::size_t vertexCount() const override { return 0; }  // depends on the box
  std::size_t primitiveCount() const override { return planes_.size(); }
  const std::vector<Plane>& planes() const { return planes_; }

  // Each plane's polygon inside `box` as a fan of triangles, counter-
  // clockwise seen from the front (planes that miss the box are left out).
  PrimitiveShape triangles(const Bounds& box) const;
  // triangles(context.sceneBounds)'s geometry.
  std::shared_ptr<const DrawnGeometry> drawn(const DrawContext& context) const override;

 private:
  std::vector<Plane> planes_;
  std::vector<std::size_t> index_;  // the plane's place in the user's data
  ColorSpec colors_;
};

// Clip planes: every shape of the scene keeps only its part where
// a x + b y + c z + d >= 0 (Scene::clipPlanes()). Nothing is drawn.
class ClipPlaneSet : public Shape {
 public:
  static ClipPlaneSet fromCoefficients(const double* a, const double* b, const double* c,
                                       std::size_t nNormal, const double* d, std::size_t nOffset);

  std::size_t vertexCount() const override { return 0; }
  std::size_t primitiveCount() const override { return planes_.size(); }
  const std::vector<Plane>& planes() const { return planes_; }
  const std::vector<Plane>& clipPlanes() const override { return planes_; }
  // Nothing: the renderer clips the other shapes.
  std::shared_ptr<const DrawnGeometry> drawn(const DrawContext& context) const override;

 private:
  std::vector<Plane> planes_;
};

}  // namespace model
}  // namespace rglvtk
