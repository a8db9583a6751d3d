#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <optional>

#include "model/BBox.h"
#include "model/Background.h"
#include "model/Clipping.h"
#include "model/Light.h"
#include "model/Shape.h"
#include "model/Viewpoint.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// What rgl.pop() and rgl.clear() act on (thesis 4.4.2).
enum class StackType { Shapes, Lights, BBox };

// An object on a stack, with the id rgl.ids() reports.
template <typename T>
struct Entry {
  int id;
  std::shared_ptr<const T> object;
};

// The scene database of one device (thesis 4.3.2, SPEC 3): single-object
// slots for viewpoint and background, stacks of shapes and lights. Pure C++:
// no VTK, no R. Ids count up from 1 per scene and are never reused.
class Scene {
 public:
  static constexpr std::size_t kMaxLights = 8;
  // VTK's mappers take at most 6 clipping planes.
  static constexpr std::size_t kMaxClipPlanes = 6;

  // A new device's scene: classic RGL's first viewpoint (phi 15, fov 90), a
  // black background and one headlight.
  Scene();

  const Background& background() const { return background_; }
  // Replaces the background; returns its new id.
  int setBackground(const Background& bg);
  int backgroundId() const { return backgroundId_; }

  // The optional bounding-box decoration; popping "bbox" removes it.
  const std::optional<BBoxDecoration>& bbox() const { return bbox_; }
  int setBBox(const BBoxDecoration& bbox);
  int bboxId() const { return bboxId_; }
  const Viewpoint& viewpoint() const { return viewpoint_; }
  // Replaces the viewpoint; returns its new id.
  int setViewpoint(const Viewpoint& vp);
  // Changes the viewpoint in place (mouse navigation): same object, same id.
  void updateViewpoint(const Viewpoint& vp);
  int viewpointId() const { return viewpointId_; }

  // Returns the new object's id. Throws std::length_error, changing
  // nothing, when a clip-plane shape would bring more than kMaxClipPlanes.
  int pushShape(std::shared_ptr<const Shape> shape);
  // Throws std::length_error, changing nothing, when 8 lights are on the stack.
  int pushLight(const Light& light);

  // Removes the top object; false (and nothing changed) when the stack is empty.
  bool pop(StackType type);
  // Empties the stack; false when it was empty already.
  bool clear(StackType type);
  // Removes the shape or light with this id wherever it is on its stack
  // (classic RGL's rgl.pop(id = )); false, changing nothing, if there is none.
  bool removeId(int id);

  const std::vector<Entry<Shape>>& shapes() const { return shapes_; }
  const std::vector<Entry<Light>>& lights() const { return lights_; }

  // Bounds of all shapes: grown on push, recomputed on pop and clear; with
  // clip planes, of the part of them that is kept (as rgl does).
  const Bounds& dataBounds() const { return dataBounds_; }
  // The planes of every clip-plane shape, oldest first.
  const std::vector<Plane>& clipPlanes() const { return clipPlanes_; }
  // What the view frames: the data, or the decorated box with its ticks.
  Bounds framingBounds() const;
  bool hasTranslucentShapes() const;

  // Bumped on every change; the VTK layer syncs when it differs from its own.
  std::uint64_t revision() const { return revision_; }

 private:
  // The top object (all: every object) of a stack; false if it was empty.
  bool remove(StackType type, bool all);
  void recomputeBounds();

  Viewpoint viewpoint_;
  int viewpointId_ = 0;
  Background background_;
  int backgroundId_ = 0;
  std::optional<BBoxDecoration> bbox_;
  int bboxId_ = 0;
  std::vector<Entry<Shape>> shapes_;
  std::vector<Entry<Light>> lights_;
  Bounds dataBounds_;
  Bounds unclippedBounds_;
  std::vector<Plane> clipPlanes_;
  int nextId_ = 1;
  std::uint64_t revision_ = 1;
};

}  // namespace model
}  // namespace rglvtk
