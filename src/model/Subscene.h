#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "model/BBox.h"
#include "model/Background.h"
#include "model/Clipping.h"
#include "model/Light.h"
#include "model/Shape.h"
#include "model/Viewpoint.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// An object in a subscene, with the id rgl.ids() reports.
template <typename T>
struct Entry {
  int id;
  std::shared_ptr<const T> object;
  // False for a shape added while par3d(ignoreExtent = TRUE): it is drawn
  // but its subscene's bounds leave it out (rgl).
  bool countsInExtent = true;
};

// How a subscene takes a property from its parent (rgl 1.x): "inherit"
// uses the parent's, "modify" combines its own with the parent's, and
// "replace" uses its own alone.
enum class Embedding { Inherit, Modify, Replace };

// The four embeddings of a subscene, in rgl's order.
struct Embeddings {
  Embedding viewport = Embedding::Replace;
  Embedding projection = Embedding::Replace;
  Embedding model = Embedding::Replace;
  Embedding mouse = Embedding::Inherit;
};

// A viewport as fractions: of the window when the viewport embedding is
// "replace", of the parent's viewport otherwise (as in rgl).
struct Viewport {
  double x = 0.0;
  double y = 0.0;
  double width = 1.0;
  double height = 1.0;
};

// A viewport resolved to pixels, from the window's bottom-left corner.
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 1;
  int height = 1;
  bool contains(int px, int py) const {
    return px >= x && px < x + width && py >= y && py < y + height;
  }
};

// One node of a scene's subscene tree: where it is drawn, what it takes
// from its parent, and the objects it shows. The objects are shared with
// the scene's registry (an object may be in several subscenes); only the
// Scene changes a subscene, so that ids, bounds and revisions stay true.
class Subscene {
 public:
  int id() const { return id_; }
  // 0 for the root.
  int parent() const { return parent_; }
  const std::vector<int>& children() const { return children_; }
  const Embeddings& embeddings() const { return embeddings_; }
  const Viewport& viewport() const { return viewport_; }
  // Whether the parent's bounds leave this subscene's shapes out.
  bool ignoreExtent() const { return ignoreExtent_; }
  // The subscenes a mouse drag here also moves (rgl's par3d("listeners"));
  // empty: only this one.
  const std::vector<int>& listeners() const { return listeners_; }

  // Its own viewpoint; what it shows depends on the embeddings
  // (Scene::viewpointOf).
  const Viewpoint& ownViewpoint() const { return viewpoint_; }
  int viewpointId() const { return viewpointId_; }

  // A subscene without a background of its own is drawn over its parent's
  // picture without clearing it (rgl); the root always has one.
  const Background* background() const { return background_.get(); }
  int backgroundId() const { return backgroundId_; }
  const BBoxDecoration* bbox() const { return bbox_.get(); }
  int bboxId() const { return bboxId_; }

  const std::vector<Entry<Shape>>& shapes() const { return shapes_; }
  const std::vector<Entry<Light>>& lights() const { return lights_; }
  bool contains(int id) const;
  // The ids of its shapes, lights, bbox and background.
  std::vector<int> objectIds() const;

  // Bounds of this subscene's own shapes; with clip planes, of the part of
  // them that is kept (as rgl does).
  const Bounds& dataBounds() const { return dataBounds_; }
  const std::vector<Plane>& clipPlanes() const { return clipPlanes_; }
  bool hasTranslucentShapes() const;

 private:
  friend class Scene;
  void recomputeBounds();

  int id_ = 0;
  int parent_ = 0;
  std::vector<int> children_;
  Embeddings embeddings_;
  Viewport viewport_;
  bool ignoreExtent_ = false;
  std::vector<int> listeners_;
  Viewpoint viewpoint_;
  // The scale the shapes' bounds were taken at (Shape::boundsAt): the one
  // this subscene draws with, kept up to date by Scene.
  Vec3 boundsScale_{1, 1, 1};
  int viewpointId_ = 0;
  std::shared_ptr<const Background> background_;
  int backgroundId_ = 0;
  std::shared_ptr<const BBoxDecoration> bbox_;
  int bboxId_ = 0;
  std::vector<Entry<Shape>> shapes_;
  std::vector<Entry<Light>> lights_;
  Bounds dataBounds_;
  Bounds unclippedBounds_;
  std::vector<Plane> clipPlanes_;
  std::uint64_t localRevision_ = 0;  // Scene::revisionOf()
};

}  // namespace model
}  // namespace rglvtk
