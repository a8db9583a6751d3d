#pragma once
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "model/Subscene.h"

namespace rglvtk {
namespace model {

// What rgl.pop() and rgl.clear() act on (thesis 4.4.2).
enum class StackType { Shapes, Lights, BBox };

// What an id in a scene names (rgl's ids3d() types).
enum class ObjectType { Shape, Light, BBox, Background, Subscene };

// The scene database of one device (thesis 4.3.2, SPEC 3, rgl 1.x): a
// registry of objects by id and a tree of subscenes that show them. The
// thesis's calls (push, pop, clear, the viewpoint and background slots)
// act on the current subscene, the root unless another was chosen. Pure
// C++: no VTK, no R. Ids count up from 1 per scene and are never reused.
class Scene {
 public:
  static constexpr std::size_t kMaxLights = 8;
  // VTK's mappers take at most 6 clipping planes.
  static constexpr std::size_t kMaxClipPlanes = 6;

  // A new device's scene: classic RGL's first viewpoint (phi 15, fov 90), a
  // black background and one headlight, in the root subscene.
  Scene();

  // --- the subscene tree ---------------------------------------------------
  int rootId() const { return rootId_; }
  int currentId() const { return currentId_; }
  // Throws std::invalid_argument when `id` is no subscene of this scene.
  void setCurrent(int id);
  const Subscene& subscene(int id) const;
  const Subscene* findSubscene(int id) const;
  const Subscene& current() const { return subscene(currentId_); }
  // Every subscene, parents before children, siblings in the order they
  // were made: the order they are drawn in.
  std::vector<int> subsceneIds() const;
  // A new child of `parent` with its own copy of the parent's viewpoint
  // and nothing in it; the current subscene does not change.
  int addSubscene(int parent, const Embeddings& embeddings, bool ignoreExtent);
  void setViewport(int id, const Viewport& viewport);
  void setEmbeddings(int id, const Embeddings& embeddings);
  void setListeners(int id, const std::vector<int>& listeners);

  // What subscene `id` draws with, after its embeddings: the orbit and
  // user matrix of its model source, fov and zoom of its projection source.
  Viewpoint viewpointOf(int id) const;
  // The subscene whose viewpoint holds the model (orbit) part for `id`,
  // and the one holding the projection part.
  int modelSource(int id) const;
  int projectionSource(int id) const;
  // What the camera of `id` frames: the data of its projection source and
  // of the children that count in its extent, or the decorated box.
  Bounds framingBoundsOf(int id) const;
  // The shapes' bounds of `id` and of its children that count in its extent.
  Bounds extentOf(int id) const;
  // The background `id` shows: its own or its nearest ancestor's (whose
  // colour is the fog colour of the subscene).
  const Background& backgroundOf(int id) const;
  PixelRect pixelViewport(int id, int windowWidth, int windowHeight) const;
  // The subscene a mouse event at window pixel (x, y) goes to: the last
  // drawn that contains it, then up its "inherit" mouse embeddings. 0 when
  // none does.
  int subsceneAt(int x, int y, int windowWidth, int windowHeight) const;
  // Changes the viewpoint in place (mouse navigation) where `id` takes its
  // model and projection from: same objects, same ids.
  void updateViewpoint(int id, const Viewpoint& vp);

  // --- the registry ----------------------------------------------------------
  std::optional<ObjectType> typeOf(int id) const;
  // Adds an existing shape, light, bbox or background to subscene `to`.
  // Throws std::invalid_argument, changing nothing, for an unknown id or
  // one the subscene holds already, and std::length_error past the limits.
  void addToSubscene(int to, int id);
  // Takes an object out of subscene `from`, keeping it in the registry
  // (rgl's delFromSubscene3d()); false when the subscene did not hold it.
  bool removeFromSubscene(int from, int id);
  // Removes an object from the registry and from every subscene; a
  // subscene other than the root is removed with its descendants (the
  // current one moves to the removed one's parent). False, changing
  // nothing, if there is no such object.
  bool removeId(int id);
  // Removes from the registry every object no subscene shows, except those
  // in `protect` (rgl's gc3d()); returns how many went.
  std::size_t collectGarbage(const std::vector<int>& protect);

  // --- the current subscene: the thesis's scene interface -------------------
  // The background of the current subscene (inherited when it has none).
  const Background& background() const { return backgroundOf(currentId_); }
  // Replaces the current subscene's background; returns its new id.
  int setBackground(const Background& bg);
  int backgroundId() const { return current().backgroundId(); }

  // The optional bounding-box decoration; popping "bbox" removes it.
  const BBoxDecoration* bbox() const { return current().bbox(); }
  int setBBox(const BBoxDecoration& bbox);
  int bboxId() const { return current().bboxId(); }
  Viewpoint viewpoint() const { return viewpointOf(currentId_); }
  // Replaces the viewpoint (in the subscenes the current one takes it
  // from); returns its new id.
  int setViewpoint(const Viewpoint& vp);
  void updateViewpoint(const Viewpoint& vp) { updateViewpoint(currentId_, vp); }
  int viewpointId() const { return subscene(modelSource(currentId_)).viewpointId(); }

  // rgl's par3d("ignoreExtent"), for the whole device: shapes pushed or
  // added to a subscene while it is true do not count in the bounds (the
  // flag stays with the shape).
  bool ignoreExtent() const { return ignoreExtent_; }
  void setIgnoreExtent(bool ignore) { ignoreExtent_ = ignore; }

  // Returns the new object's id. Throws std::length_error, changing
  // nothing, when a clip-plane shape would bring more than kMaxClipPlanes.
  int pushShape(std::shared_ptr<const Shape> shape);
  // Throws std::length_error, changing nothing, when 8 lights are on the stack.
  int pushLight(const Light& light);

  // Removes the top object; false (and nothing changed) when the stack is empty.
  bool pop(StackType type);
  // Empties the stack; false when it was empty already.
  bool clear(StackType type);
  // The same in subscene `id`, current or not.
  bool clearIn(int id, StackType type);

  const std::vector<Entry<Shape>>& shapes() const { return current().shapes(); }
  const std::vector<Entry<Light>>& lights() const { return current().lights(); }

  const Bounds& dataBounds() const { return current().dataBounds(); }
  const std::vector<Plane>& clipPlanes() const { return current().clipPlanes(); }
  Bounds framingBounds() const { return framingBoundsOf(currentId_); }
  bool hasTranslucentShapes() const { return current().hasTranslucentShapes(); }

  // Bumped on every change that may alter what any subscene draws; the VTK
  // layer syncs every subscene when it differs from its own.
  std::uint64_t revision() const { return revision_; }
  // Changes that alter one subscene alone (a new empty subscene, a light
  // put into one), since the last revision: the VTK layer syncs just those,
  // so that making n subscenes costs O(n), not O(n^2) (each change synced
  // every subscene before). `at` numbers every change of every scene in
  // increasing order; local changes are empty after a revision.
  struct LocalChange {
    std::uint64_t at;
    int subscene;
  };
  const std::vector<LocalChange>& localChanges() const { return localChanges_; }
  std::uint64_t lastChange() const { return lastChange_; }
  // What subscene `id` last changed at: its own local change or the revision.
  std::uint64_t revisionOf(int id) const;

 private:
  struct Object {
    ObjectType type;
    std::shared_ptr<const Shape> shape;
    std::shared_ptr<const Light> light;
    std::shared_ptr<const Background> background;
    std::shared_ptr<const BBoxDecoration> bbox;
    bool ignoreExtent = false;  // a shape pushed under par3d(ignoreExtent = TRUE)
  };

  Subscene& mutableSubscene(int id);
  // Throws std::invalid_argument for a mouse embedding "modify", and for
  // the root anything but "replace" (it has no parent).
  static void checkEmbeddings(const Embeddings& embeddings, bool root);
  // The subscene whose own viewpoint `id` takes `property` from.
  int sourceOf(int id, Embedding Embeddings::*property) const;
  // Registers a new object in the current subscene; returns its id.
  int addToCurrent(Object object);
  // Puts a registered object into a subscene, checking the limits first.
  void place(Subscene& s, int id, const Object& object);
  // Takes every subscene's shape bounds again at the scale it now draws
  // with, where that changed (spheres' extent depends on it).
  void refreshBoundsScales();
  // Takes `id` out of `s`; true if it was there.
  bool unplace(Subscene& s, int id);
  // Objects no subscene shows any more leave the registry.
  void forgetUnused(const std::vector<int>& ids);
  std::unordered_set<int> idsInUse() const;
  // The top object (all: every object) of a stack of subscene `id`; false
  // if it was empty.
  bool remove(int id, StackType type, bool all);
  void collectSubtree(int id, std::vector<int>& out) const;

  std::map<int, Object> objects_;
  std::map<int, Subscene> subscenes_;
  int rootId_ = 0;
  int currentId_ = 0;
  int nextId_ = 1;
  std::uint64_t revision_ = 1;
  std::uint64_t lastChange_ = 1;
  std::vector<LocalChange> localChanges_;
  // The next change's number; `subscene` 0: every subscene may change.
  void changed(int subscene = 0);
  bool ignoreExtent_ = false;
};

}  // namespace model
}  // namespace rglvtk
