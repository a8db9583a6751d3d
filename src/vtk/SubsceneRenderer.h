#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "model/Quality.h"
#include "model/Scene.h"

class vtkRenderer;

namespace rglvtk {
namespace vtk {

// Keeps one vtkRenderer in step with one subscene of a model::Scene: adds
// and removes exactly the actors of shapes that came or went, rebuilds the
// (at most 8) lights when they changed, draws the subscene's background in
// its viewport, and frames the camera (SPEC 4) from the model.
class SubsceneRenderer {
 public:
  SubsceneRenderer();
  ~SubsceneRenderer();
  SubsceneRenderer(const SubsceneRenderer&) = delete;
  SubsceneRenderer& operator=(const SubsceneRenderer&) = delete;

  // Bring the VTK objects of subscene `id` up to date for a window of
  // width x height pixels; cheap when nothing changed.
  void sync(const model::Scene& scene, int id, int width, int height);
  // Its renderers in drawing order (a background sphere's first).
  void renderersInOrder(std::vector<vtkRenderer*>& out) const;

  vtkRenderer* renderer() const;
  // Changes what the device spends on accuracy; applied at the next sync.
  void setQuality(const model::Quality& quality);
  // Sizes in pixels (points, lines, text) times `scale`: for supersampling.
  void setPixelScale(double scale);
  // Draw only the part of the subscene inside the block [x, x + width) x
  // [y, y + height) of the frame last synced, into a window frame of
  // width x height pixels, as it looks in the whole frame: one tile of a
  // supersampled snapshot (device/SnapshotTiles.h). Call after sync() for
  // the whole frame's size; endTile() draws the whole viewport again. The
  // renderers in order may change (renderersInOrder()).
  void showTile(int x, int y, int width, int height);
  void endTile();

  // What runs, for rgl.scene(): only what the scene calls for.
  struct Pipeline {
    bool translucent = false;
    bool depthPeeling = false;
    int peels = 0;
    double occlusion = 0;
    bool fxaa = false;
    bool ssaa = false;
    bool fifo = false;
    bool orderedSurface = false;  // one translucent surface drawn back to front
    bool orderedSprites = false;  // translucent sprites, the only ones, drawn back to front
    bool backgroundSphere = false;
    bool bbox = false;
    std::size_t foggedShapes = 0;
    std::size_t ambientShaders = 0;
    std::size_t shapesWithNormals = 0;
    std::size_t shapesWithTextureCoordinates = 0;
    std::size_t viewDependentShapes = 0;
    std::size_t sphereImposters = 0;
    // Shapes whose buffers are filled from the model (vtk/DirectMapper),
    // and the GL memory of those buffers in bytes.
    std::size_t directShapes = 0;
    std::size_t bufferBytes = 0;
    // Tiles the last supersampled snapshot was rendered in (1: untiled; 0:
    // none yet): SceneRenderer's.
    int snapshotTiles = 0;
  };
  Pipeline pipeline() const;
  // Number of VTK actors drawing shapes (two for faces whose sides differ).
  std::size_t actorCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtk
}  // namespace rglvtk
