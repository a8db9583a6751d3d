#include "model/Describe.h"

#include "model/BBox.h"

namespace rglvtk {
namespace model {
namespace {

SceneDescription::BBoxPart describeBBox(const Scene& scene, const BBoxDecoration& deco,
                                        const CameraFrame& camera) {
  SceneDescription::BBoxPart part;
  part.id = scene.bboxId();
  const Bounds& box = scene.dataBounds();
  if (box.empty) return part;
  part.drawn = true;
  // By the view direction as the renderer chooses it (vtk/BBoxActor).
  const EdgeChoice choice =
      chooseEdges(box, camera.position, true, sub(camera.position, camera.focalPoint));
  part.edges = choice.axisEdge;
  for (std::size_t a = 0; a < 3; ++a) {
    part.ticks[a] = ticksFor(deco.axes[a], box.lo[a], box.hi[a], nullptr).size();
  }
  return part;
}

}  // namespace

SceneDescription describe(const Scene& scene, int width, int height) {
  SceneDescription d;
  for (const auto& e : scene.shapes()) {
    d.shapes.push_back({e.id, e.object->kind(), e.object->vertexCount(),
                        e.object->primitiveCount(), e.object->droppedPrimitives(),
                        e.object->translucent(), e.object->material().lit});
  }
  for (const auto& e : scene.lights()) {
    d.lights.push_back({e.id, e.object->theta, e.object->phi, e.object->viewpointRelative});
  }
  d.viewpointId = scene.viewpointId();
  d.viewpoint = scene.viewpoint();
  d.subscene = scene.currentId();
  const PixelRect view = scene.pixelViewport(scene.currentId(), width, height);
  d.camera = frameCamera(d.viewpoint, scene.framingBounds(), view.width, view.height);
  const Background& bg = scene.background();
  d.background = {scene.backgroundId(), bg.color, bg.sphere, bg.fog};
  if (scene.bbox()) d.bbox = describeBBox(scene, *scene.bbox(), d.camera);
  d.bounds = scene.dataBounds();
  return d;
}

}  // namespace model
}  // namespace rglvtk
