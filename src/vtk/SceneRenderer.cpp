#include "vtk/SceneRenderer.h"

#include <map>
#include <set>
#include <vector>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include "model/Viewpoint.h"
#include "vtk/Messages.h"
#include "vtk/ShapeActors.h"

namespace rglvtk {
namespace vtk {

struct SceneRenderer::Impl {
  vtkNew<vtkRenderer> renderer;
  std::uint64_t syncedRevision = 0;
  int syncedWidth = 0;
  int syncedHeight = 0;
  std::map<int, std::unique_ptr<ShapeActors>> shapes;
  std::vector<int> lightIds;
  model::Color lightAmbient{0, 0, 0, 1};

  vtkNew<vtkCallbackCommand> beforeRender;

  void syncShapes(const model::Scene& scene);
  void updateForView();
  bool syncLights(const model::Scene& scene);
  void syncCamera(const model::Scene& scene, int width, int height);
};

SceneRenderer::SceneRenderer() : impl_(std::make_unique<Impl>()) {
  vtkRenderer* r = impl_->renderer;
  // An opaque clear: PNGs are written without alpha and must show the colour.
  r->SetBackgroundAlpha(1.0);
  // Only the scene's lights: no automatic headlight when there are none.
  r->AutomaticLightCreationOff();
  r->TwoSidedLightingOn();
  r->LightFollowCameraOn();  // moves viewpoint-relative (camera) lights
  // Every render, also those VTK's interactors start, first brings the
  // view-dependent parts of shapes up to date.
  impl_->beforeRender->SetClientData(impl_.get());
  impl_->beforeRender->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    try {
      static_cast<Impl*>(self)->updateForView();
    } catch (const std::exception& e) {
      pushMessage(std::string("preparing the render failed: ") + e.what());
    } catch (...) {
      pushMessage("preparing the render failed");
    }
  });
  r->AddObserver(vtkCommand::StartEvent, impl_->beforeRender);
}

void SceneRenderer::Impl::updateForView() {
  vtkCamera* cam = renderer->GetActiveCamera();
  double p[3], f[3];
  cam->GetPosition(p);
  cam->GetFocalPoint(f);
  const model::Vec3 eye = {p[0], p[1], p[2]};
  const model::Vec3 towards = {p[0] - f[0], p[1] - f[1], p[2] - f[2]};
  const bool ortho = cam->GetParallelProjection() != 0;
  for (auto& entry : shapes) {
    if (entry.second->needsViewUpdates()) entry.second->updateForView(eye, towards, ortho);
  }
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::Impl::syncShapes(const model::Scene& scene) {
  std::set<int> present;
  for (const auto& e : scene.shapes()) present.insert(e.id);
  for (auto it = shapes.begin(); it != shapes.end();) {
    if (present.count(it->first) == 0) {
      it->second->removeFrom(renderer);
      it = shapes.erase(it);
    } else {
      ++it;
    }
  }
  for (const auto& e : scene.shapes()) {
    if (shapes.count(e.id) != 0) continue;
    auto actors = makeShapeActors(e.object);
    actors->setLightAmbient(lightAmbient);
    actors->addTo(renderer);
    shapes.emplace(e.id, std::move(actors));
  }
}

bool SceneRenderer::Impl::syncLights(const model::Scene& scene) {
  std::vector<int> ids;
  for (const auto& e : scene.lights()) ids.push_back(e.id);
  if (ids == lightIds) return false;
  lightIds = ids;
  renderer->RemoveAllLights();
  lightAmbient = {0, 0, 0, 1};
  for (const auto& e : scene.lights()) {
    const model::Light& l = *e.object;
    const model::Vec3 dir = model::orbitDirection(l.theta, l.phi);
    vtkNew<vtkLight> light;
    light->SetPositional(false);
    if (l.viewpointRelative) {
      // Camera-light coordinates: the camera at (0, 0, 1) looking at 0.
      light->SetLightTypeToCameraLight();
    } else {
      light->SetLightTypeToSceneLight();
    }
    light->SetPosition(dir[0], dir[1], dir[2]);
    light->SetFocalPoint(0, 0, 0);
    light->SetIntensity(1.0);
    // VTK's shaders use one colour per light for the diffuse and specular
    // terms; it is the diffuse colour (the specular one is kept for export).
    light->SetDiffuseColor(l.diffuse.r, l.diffuse.g, l.diffuse.b);
    light->SetSpecularColor(l.specular.r, l.specular.g, l.specular.b);
    light->SetAmbientColor(l.ambient.r, l.ambient.g, l.ambient.b);
    renderer->AddLight(light);
    lightAmbient.r += l.ambient.r;
    lightAmbient.g += l.ambient.g;
    lightAmbient.b += l.ambient.b;
  }
  if (scene.lights().empty()) {
    // Without lights VTK stops lighting and shows lit shapes in their full
    // colour; OpenGL (and RGL) shows them black. A black light keeps VTK
    // lighting them.
    vtkNew<vtkLight> black;
    black->SetPositional(false);
    black->SetDiffuseColor(0, 0, 0);
    black->SetSpecularColor(0, 0, 0);
    black->SetAmbientColor(0, 0, 0);
    renderer->AddLight(black);
  }
  return true;
}

void SceneRenderer::Impl::syncCamera(const model::Scene& scene, int width, int height) {
  const model::CameraFrame f =
      model::frameCamera(scene.viewpoint(), scene.dataBounds(), width, height);
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->SetFocalPoint(f.focalPoint[0], f.focalPoint[1], f.focalPoint[2]);
  cam->SetPosition(f.position[0], f.position[1], f.position[2]);
  cam->SetViewUp(f.viewUp[0], f.viewUp[1], f.viewUp[2]);
  cam->SetParallelProjection(f.orthographic);
  cam->SetUseHorizontalViewAngle(f.horizontalAngle);
  if (f.orthographic) {
    // VTK's parallel scale is always half the height.
    const double aspect = height > 0 ? static_cast<double>(height) / width : 1.0;
    cam->SetParallelScale(f.horizontalAngle ? f.parallelScale * aspect : f.parallelScale);
  } else {
    cam->SetViewAngle(f.viewAngle);
  }
  cam->SetClippingRange(f.nearPlane, f.farPlane);
}

void SceneRenderer::sync(const model::Scene& scene, int width, int height) {
  Impl& s = *impl_;
  if (s.syncedRevision == scene.revision() && s.syncedWidth == width &&
      s.syncedHeight == height) {
    return;
  }
  const model::Color& c = scene.background().color;
  s.renderer->SetBackground(c.r, c.g, c.b);
  const bool lightsChanged = s.syncLights(scene);
  s.syncShapes(scene);
  if (lightsChanged) {
    for (auto& entry : s.shapes) entry.second->setLightAmbient(s.lightAmbient);
  }
  s.syncCamera(scene, width, height);
  s.syncedRevision = scene.revision();
  s.syncedWidth = width;
  s.syncedHeight = height;
}

vtkRenderer* SceneRenderer::renderer() const { return impl_->renderer; }

std::size_t SceneRenderer::actorCount() const {
  std::size_t n = 0;
  for (const auto& entry : impl_->shapes) n += entry.second->actorCount();
  return n;
}

}  // namespace vtk
}  // namespace rglvtk
