#include "model/Describe.h"

#include "model/BBox.h"

namespace rglvtk {
namespace model {
namespace {

SceneDescription::BBoxPart describeBBox(const Scene& scene, const BBoxDecoration& deco,
                                        const CameraFrame& camera) {
  SceneDescription::BBoxPart part;
  part.id = scene.bboxId();
  // The box the renderer decorates: the subscene's extent, its children's
  // data included (a plot3d() whose data is in a clip region).
  const Bounds box = scene.extentOf(scene.currentId());
  if (box.empty) return part;
  part.drawn = true;
  if (deco.rglStyle) {
    // As the renderer chooses them (vtk/BBoxActor, vtk/SubsceneRenderer):
    // the eye's z axis pulled back to data coordinates.
    Vec3 z = sub(camera.position, camera.focalPoint);
    const double n = norm(z);
    if (n > 0) z = scale(z, 1 / n);
    Vec3 y = camera.viewUp;
    const double yn = norm(y);
    if (yn > 0) y = scale(y, 1 / yn);
    const Vec3 x = cross(y, z);
    Vec3 depth{0, 0, 0}, right{0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      for (int r = 0; r < 3; ++r) {
        depth[k] += camera.modelMatrix.at(r, k) * z[r];
        right[k] += camera.modelMatrix.at(r, k) * x[r];
      }
    }
    const RglEdgeChoice rgl = chooseRglEdges(box, depth, right, deco.expand, deco.drawFront);
    part.rglStyle = true;
    part.expand = deco.expand;
    part.drawFront = deco.drawFront;
    part.markLength = markLengths(deco, box);
    for (int a = 0; a < 3; ++a) {
      part.edges[a] = {-1, -1};
      const std::size_t i = static_cast<std::size_t>(a);
      if (rgl.edge[i] >= 0) {
        const RglEdge& e = rglAxisEdges(a)[static_cast<std::size_t>(rgl.edge[i])];
        part.edges[i] = {e.from, e.to};
        part.tickDirection[i] = e.tickSign * (e.tickAxis + 1);
      }
      part.ticks[i] = ticksFor(deco.axes[i], box.lo[i], box.hi[i], nullptr).size();
    }
    return part;
  }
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
    const Light& l = *e.object;
    d.lights.push_back({e.id, l.theta, l.phi, l.viewpointRelative, l.positional, l.position});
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
