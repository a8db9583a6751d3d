#pragma once
#include <cstdint>
#include <cstddef>
#include <map>
#include <memory>
#include <vector>

#include "model/Quality.h"
#include "model/Scene.h"
#include "vtk/SubsceneRenderer.h"

class vtkRenderer;
class vtkRenderWindow;

namespace rglvtk {
namespace vtk {

// Keeps a window's renderers in step with a model::Scene's subscene tree:
// one SubsceneRenderer per subscene, made and dropped with the subscenes,
// each in its own viewport, drawn in the tree's order (parents first) in
// one layer, so that nothing window-wide belongs to any one subscene.
class SceneRenderer {
 public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Bring the VTK objects up to date; cheap when nothing changed.
  void sync(const model::Scene& scene, int width, int height);

  // The root subscene's renderer (what the exporters and tests read).
  vtkRenderer* renderer() const;
  // The renderers that draw shapes, one per subscene, in drawing order.
  std::vector<vtkRenderer*> shapeRenderers() const;
  // Subscene `id`'s renderer, or null before it was synced.
  vtkRenderer* rendererOf(int id) const;
  // The subscene drawn by `renderer`, or 0.
  int subsceneOf(vtkRenderer* renderer) const;
  void setQuality(const model::Quality& quality);
  // Sizes in pixels (points, lines, text) times `scale`: for supersampling.
  void setPixelScale(double scale);
  // One tile of a supersampled snapshot (device/SnapshotTiles.h): after
  // sync() for the whole large frame, every subscene draws only its part of
  // the block [x, x + width) x [y, y + height) of that frame into a window
  // frame of width x height, as it looks in the whole frame
  // (SubsceneRenderer::showTile). endTiles() draws whole viewports again.
  void showTile(int x, int y, int width, int height);
  void endTiles();
  // The window the renderers are drawn in.
  void attach(vtkRenderWindow* window);

  // What runs, for rgl.scene(): over every subscene, only what the scene
  // calls for.
  using Pipeline = SubsceneRenderer::Pipeline;
  Pipeline pipeline() const;
  // Number of VTK actors drawing shapes (two for faces whose sides differ).
  std::size_t actorCount() const;

 private:
  void arrange();

  vtkRenderWindow* window_ = nullptr;
  model::Quality quality_;
  double pixelScale_ = 1.0;
  int rootId_ = 0;
  std::map<int, std::unique_ptr<SubsceneRenderer>> subscenes_;
  std::vector<int> order_;
  std::vector<vtkRenderer*> arranged_;
  // What the last sync saw (model::Scene::revision(), lastChange() and the
  // size): with the same revision and size only the local changes after
  // `seenChange_` need a sync.
  std::uint64_t seenRevision_ = 0;
  std::uint64_t seenChange_ = 0;
  int seenWidth_ = -1, seenHeight_ = -1;
  // Syncs the subscenes of the local changes alone; false when one of them
  // is a new subscene that does not go last in the drawing order (then
  // the whole order is taken again).
  bool syncLocal(const model::Scene& scene, int width, int height);
  int tilesShown_ = 0;     // by showTile() since the last endTiles()
  int snapshotTiles_ = 0;  // of the last supersampled snapshot (Pipeline)
};

}  // namespace vtk
}  // namespace rglvtk
