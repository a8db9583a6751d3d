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

namespace {

// Whether subscene `id`, the last child of its parent, is the last one in
// drawing order (parents before children): each ancestor is its parent's
// last child too. O(depth).
bool lastInOrder(const model::Scene& scene, int id) {
  for (int at = id; at != scene.rootId();) {
    const int parent = scene.subscene(at).parent();
    const std::vector<int>& siblings = scene.subscene(parent).children();
    if (siblings.empty() || siblings.back() != at) return false;
    at = parent;
  }
  return true;
}

}  // namespace

bool SceneRenderer::syncLocal(const model::Scene& scene, int width, int height) {
  const std::vector<model::Scene::LocalChange>& changes = scene.localChanges();
  // Those after the last sync: the log is in increasing order.
  auto first = std::upper_bound(
      changes.begin(), changes.end(), seenChange_,
      [](std::uint64_t seen, const model::Scene::LocalChange& c) { return seen < c.at; });
  std::vector<int> added;
  for (auto it = first; it != changes.end(); ++it) {
    const int id = it->subscene;
    if (subscenes_.count(id) != 0 || scene.findSubscene(id) == nullptr) continue;
    if (!lastInOrder(scene, id)) return false;
    auto& r = subscenes_[id];
    r = std::make_unique<SubsceneRenderer>();
    r->setQuality(quality_);
    r->setPixelScale(pixelScale_);
    order_.push_back(id);
    added.push_back(id);
  }
  for (auto it = first; it != changes.end(); ++it) {
    const auto r = subscenes_.find(it->subscene);
    if (r != subscenes_.end()) r->second->sync(scene, it->subscene, width, height);
  }
  // New subscenes draw last: their renderers go after the others.
  std::vector<vtkRenderer*> more;
  for (int id : added) subscenes_.at(id)->renderersInOrder(more);
  if (window_ != nullptr) {
    for (vtkRenderer* r : more) window_->AddRenderer(r);
    arranged_.insert(arranged_.end(), more.begin(), more.end());
  }
  return true;
}

void SceneRenderer::sync(const model::Scene& scene, int width, int height) {
  const TextureSharingScope textures(this);
  // A scene restored from a copy (api.cpp's changeScene) goes back to an
  // older lastChange(): then everything is synced again.
  const bool local = scene.revision() == seenRevision_ && width == seenWidth_ &&
                     height == seenHeight_ && scene.lastChange() >= seenChange_ &&
                     !order_.empty() && window_ != nullptr &&
                     arranged_.size() >= order_.size();
  seenRevision_ = scene.revision();
  seenWidth_ = width;
  seenHeight_ = height;
  if (local && syncLocal(scene, width, height)) {
    seenChange_ = scene.lastChange();
    return;
  }
  seenChange_ = scene.lastChange();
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
  seenRevision_ = 0;  // every subscene syncs again, not just the local changes
}

void SceneRenderer::setPixelScale(double scale) {
  pixelScale_ = scale;
  for (auto& entry : subscenes_) entry.second->setPixelScale(scale);
  seenRevision_ = 0;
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
