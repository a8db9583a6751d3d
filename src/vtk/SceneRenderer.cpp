#include "vtk/SceneRenderer.h"

#include "vtk/Texture.h"

#include <algorithm>
#include <iterator>
#include <set>

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace rglvtk {
namespace vtk {

SceneRenderer::SceneRenderer() = default;

// The window goes first (Device's member order) and removes all renderers.
SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::attach(vtkRenderWindow* window) { window_ = window; }

void SceneRenderer::sync(const model::Scene& scene, int width, int height) {
  const TextureSharingScope textures(this);
  order_ = scene.subsceneIds();
  rootId_ = scene.rootId();
  const std::set<int> present(order_.begin(), order_.end());
  for (auto it = subscenes_.begin(); it != subscenes_.end();) {
    it = present.count(it->first) == 0 ? subscenes_.erase(it) : std::next(it);
  }
  for (int id : order_) {
    auto& r = subscenes_[id];
    if (!r) {
      r = std::make_unique<SubsceneRenderer>();
      r->setQuality(quality_);
      r->setPixelScale(pixelScale_);
    }
    r->sync(scene, id, width, height);
  }
  arrange();
}

void SceneRenderer::arrange() {
  // A window draws its renderers in the order they were added: parents
  // before children, each background sphere just before its subscene.
  std::vector<vtkRenderer*> wanted;
  for (int id : order_) subscenes_.at(id)->renderersInOrder(wanted);
  if (wanted == arranged_ || window_ == nullptr) return;
  // The window holds a reference to each: those of dropped subscenes are
  // still alive here.
  for (vtkRenderer* r : arranged_) window_->RemoveRenderer(r);
  for (vtkRenderer* r : wanted) window_->AddRenderer(r);
  arranged_ = wanted;
}

void SceneRenderer::showTile(int x, int y, int width, int height) {
  ++tilesShown_;
  for (int id : order_) subscenes_.at(id)->showTile(x, y, width, height);
  arrange();  // a flat background image gets a renderer of its own
}

void SceneRenderer::endTiles() {
  snapshotTiles_ = std::max(1, tilesShown_);
  tilesShown_ = 0;
  for (int id : order_) subscenes_.at(id)->endTile();
  arrange();
}

std::vector<vtkRenderer*> SceneRenderer::shapeRenderers() const {
  std::vector<vtkRenderer*> out;
  for (int id : order_) out.push_back(subscenes_.at(id)->renderer());
  return out;
}

vtkRenderer* SceneRenderer::renderer() const { return rendererOf(rootId_); }

vtkRenderer* SceneRenderer::rendererOf(int id) const {
  const auto it = subscenes_.find(id);
  return it == subscenes_.end() ? nullptr : it->second->renderer();
}

int SceneRenderer::subsceneOf(vtkRenderer* renderer) const {
  for (const auto& entry : subscenes_) {
    if (entry.second->renderer() == renderer) return entry.first;
  }
  return 0;
}

void SceneRenderer::setQuality(const model::Quality& quality) {
  quality_ = quality;
  for (auto& entry : subscenes_) entry.second->setQuality(quality);
}

void SceneRenderer::setPixelScale(double scale) {
  pixelScale_ = scale;
  for (auto& entry : subscenes_) entry.second->setPixelScale(scale);
}

SceneRenderer::Pipeline SceneRenderer::pipeline() const {
  Pipeline all;
  for (const auto& entry : subscenes_) {
    const Pipeline p = entry.second->pipeline();
    all.translucent |= p.translucent;
    all.depthPeeling |= p.depthPeeling;
    all.peels = std::max(all.peels, p.peels);
    all.occlusion = p.occlusion;
    all.fxaa |= p.fxaa;
    all.ssaa |= p.ssaa;
    all.fifo |= p.fifo;
    all.orderedSurface |= p.orderedSurface;
    all.orderedSprites |= p.orderedSprites;
    all.backgroundSphere |= p.backgroundSphere;
    all.bbox |= p.bbox;
    all.foggedShapes += p.foggedShapes;
    all.ambientShaders += p.ambientShaders;
    all.shapesWithNormals += p.shapesWithNormals;
    all.shapesWithTextureCoordinates += p.shapesWithTextureCoordinates;
    all.viewDependentShapes += p.viewDependentShapes;
    all.sphereImposters += p.sphereImposters;
    all.directShapes += p.directShapes;
    all.bufferBytes += p.bufferBytes;
  }
  all.snapshotTiles = snapshotTiles_;
  return all;
}

std::size_t SceneRenderer::actorCount() const {
  std::size_t n = 0;
  for (const auto& entry : subscenes_) n += entry.second->actorCount();
  return n;
}

}  // namespace vtk
}  // namespace rglvtk
