#include "vtk/SubsceneRenderer.h"

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCuller.h>
#include <vtkCullerCollection.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkTexturedActor2D.h>
#include <vtkTransform.h>
#include <vtkOpenGLFXAAPass.h>
#include <vtkRenderStepsPass.h>
#include <vtkCommand.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

#include "model/ShapeSprites.h"
#include "model/Spheres.h"
#include "model/TextureImage.h"
#include "model/Viewpoint.h"
#include "vtk/BBoxActor.h"
#include "base/Messages.h"
#include "vtk/ShapeActors.h"
#include "vtk/Texture.h"
#include "vtk/TileViewport.h"

namespace rglvtk {
namespace vtk {

struct SubsceneRenderer::Impl {
  vtkNew<vtkRenderer> renderer;
  std::uint64_t syncedRevision = 0;
  int syncedWidth = 0;
  int syncedHeight = 0;
  std::map<int, std::unique_ptr<ShapeActors>> shapes;
  std::vector<int> lightIds;
  ShapeActors::Lighting lighting;

  // The background shown (its id; owned or inherited), and with sphere =
  // TRUE a renderer of its own drawn first in the same viewport, whose
  // camera shares only the orientation.
  int backgroundId = 0;
  bool ownBackground = false;
  int viewportWidth = 1;
  int viewportHeight = 1;
  // The inverse of the camera's model transform: view updates need the eye
  // in data coordinates.
  model::Matrix4 worldToData = model::Matrix4::identity();
  model::Matrix4 dataToWorld = model::Matrix4::identity();
  double zoom = 1;  // the viewpoint's, for fixed-size rotating 3D sprites
  model::Background background;
  vtkSmartPointer<vtkRenderer> sphereRenderer;
  std::unique_ptr<ShapeActors> sphere;
  vtkSmartPointer<vtkTexture> flatTexture;
  std::shared_ptr<const model::Image> flatImage;

  int bboxId = 0;
  std::unique_ptr<BBoxActor> bbox;

  // The bounds abclines and planes were drawn for, and the scene's clip
  // planes as VTK's mappers take them (null: none).
  model::Bounds shapeBounds;
  bool clipPlanesBuilt = false;  // the shapes were built for a clipped scene
  model::Vec3 meshScale{1, 1, 1};  // the scale spheres' meshes were built for
  std::vector<model::Plane> clipPlanes;
  vtkSmartPointer<vtkPlaneCollection> clipCollection;

  // The viewport in pixels of the frame last synced, and the camera's
  // projection change (par3d("userProjection"); null: none): the untiled
  // frame's, which each tile crops.
  model::PixelRect wholeRect;
  vtkSmartPointer<vtkTransform> projectionChange;
  // While a tile of a supersampled snapshot renders (showTile()): the crop
  // of normalised device coordinates (x' = scale x + offset) that the
  // cameras put before their projection, VTK's frustum cullers, taken off,
  // and the flat background image drawn by a renderer of its own.
  bool tiled = false;
  TileViewport tile;
  std::vector<vtkSmartPointer<vtkCuller>> cullers;
  vtkSmartPointer<vtkRenderer> flatRenderer;
  vtkSmartPointer<vtkPoints> flatQuad;
  void showTile(int x, int y, int width, int height);
  void endTile();
  void showFlatBackground(int x0, int y0);
  vtkSmartPointer<vtkTransform> cropped(vtkTransform* change) const;

  model::Quality quality;
  bool qualityChanged = true;
  bool peeling = false;  // in force
  bool translucent = false;
  // The scene's one translucent shape is a surface drawn back to front:
  // exact in one pass, without depth peeling.
  bool orderedSurface = false;
  bool orderedSprites = false;
  bool stepsPass = false;  // a vtkRenderStepsPass is installed

  vtkNew<vtkCallbackCommand> beforeRender;
  vtkNew<vtkCallbackCommand> beforeBackground;

  // Viewpoint-relative lights and their directions in eye coordinates. VTK
  // turns a camera light by the camera's model transform too (it lights
  // with the model-view matrix), so a user matrix would turn the headlight
  // with the data: they are scene lights placed anew for every render.
  std::vector<std::pair<vtkSmartPointer<vtkLight>, model::Vec3>> relativeLights;
  // Viewpoint-relative point lights and their eye positions, likewise.
  std::vector<std::pair<vtkSmartPointer<vtkLight>, model::Vec3>> relativePointLights;
  void placeRelativeLights();

  void syncShapes(const model::Subscene& scene, const model::Vec3& scale);
  void syncClipPlanes(const model::Subscene& scene);
  bool syncLights(const model::Subscene& scene);
  void syncBackground(const model::Scene& scene, int id);
  void syncBBox(const model::Subscene& scene, const model::Bounds& extent);
  void syncCamera(const model::Scene& scene, int id, int width, int height);
  void syncViewport(const model::Scene& scene, int id, int width, int height);
  void configurePasses();
  void updateForView();
  void updateBackgroundCamera();
};

namespace {

template <typename F>
void guarded(const char* what, F f) {
  // VTK callbacks: nothing may escape into VTK or R.
  try {
    f();
  } catch (const std::exception& e) {
    pushMessage(std::string(what) + " failed: " + e.what());
  } catch (...) {
    pushMessage(std::string(what) + " failed");
  }
}

}  // namespace

SubsceneRenderer::SubsceneRenderer() : impl_(std::make_unique<Impl>()) {
  vtkRenderer* r = impl_->renderer;
  // An opaque clear: PNGs are written without alpha and must show the colour.
  r->SetBackgroundAlpha(1.0);
  // Only the scene's lights: no automatic headlight when there are none.
  r->AutomaticLightCreationOff();
  r->TwoSidedLightingOn();
  r->LightFollowCameraOn();  // no camera lights are left to move: see placeRelativeLights()
  // Every render, also those VTK's interactors start, first brings the
  // view-dependent parts of the scene up to date.
  impl_->beforeRender->SetClientData(impl_.get());
  impl_->beforeRender->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    guarded("preparing the render", [self] { static_cast<Impl*>(self)->updateForView(); });
  });
  r->AddObserver(vtkCommand::StartEvent, impl_->beforeRender);
  impl_->beforeBackground->SetClientData(impl_.get());
  impl_->beforeBackground->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    guarded("preparing the background",
            [self] { static_cast<Impl*>(self)->updateBackgroundCamera(); });
  });
}

// The window goes first (Device's member order) and removes all renderers.
SubsceneRenderer::~SubsceneRenderer() = default;

void SubsceneRenderer::Impl::updateForView() {
  vtkCamera* cam = renderer->GetActiveCamera();
  double p[3], f[3], range[2], u[3];
  cam->GetPosition(p);
  cam->GetFocalPoint(f);
  cam->GetClippingRange(range);
  cam->GetViewUp(u);
  // The shapes live in data coordinates, under the camera's model
  // transform (the user matrix): so must the eye they face.
  const model::Vec3 eye = model::transformPoint(worldToData, {p[0], p[1], p[2]});
  const model::Vec3 towards =
      model::transformDirection(worldToData, {p[0] - f[0], p[1] - f[1], p[2] - f[2]});
  const model::Vec3 up = model::transformDirection(worldToData, {u[0], u[1], u[2]});
  const bool ortho = cam->GetParallelProjection() != 0;
  placeRelativeLights();
  // 3D sprites are placed with VTK's own matrices, as the GL will draw them.
  model::SpriteCamera spriteCamera;
  bool spriteCameraMade = false;
  auto makeSpriteCamera = [&] {
    vtkMatrix4x4* mv = cam->GetModelViewTransformMatrix();
    vtkMatrix4x4* pr = cam->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        spriteCamera.dataToEye.at(r, c) = mv->GetElement(r, c);
        spriteCamera.eyeToClip.at(r, c) = pr->GetElement(r, c);
      }
    }
    const int* size = renderer->GetSize();
    spriteCamera.width = size[0];
    spriteCamera.height = size[1];
    if (tiled) {
      // Fixed-size sprites are as large as in the whole viewport: placed
      // with its projection (the tile's crop undone) and its size.
      for (int c = 0; c < 4; ++c) {
        const double w = spriteCamera.eyeToClip.at(3, c);
        double& x = spriteCamera.eyeToClip.at(0, c);
        double& y = spriteCamera.eyeToClip.at(1, c);
        x = (x - tile.offsetX * w) / tile.scaleX;
        y = (y - tile.offsetY * w) / tile.scaleY;
      }
      spriteCamera.width = wholeRect.width;
      spriteCamera.height = wholeRect.height;
    }
    spriteCamera.zoom = zoom;
    spriteCameraMade = true;
  };
  for (auto& entry : shapes) {
    if (entry.second->followsCamera()) {
      if (!spriteCameraMade) makeSpriteCamera();
      entry.second->updateForCamera(spriteCamera);
    }
    if (entry.second->needsViewUpdates()) entry.second->updateForView(eye, towards, ortho, up);
    if (entry.second->fogged()) entry.second->setFogRange(range[0], range[1], ortho);
  }
  if (bbox) {
    // The eye's axes in world coordinates (z from the focal point to the
    // eye, y the view-up, x = y cross z), pulled back to data coordinates
    // through the model transform's linear part (its transpose).
    model::Vec3 z = model::sub({p[0], p[1], p[2]}, {f[0], f[1], f[2]});
    const double zn = model::norm(z);
    if (zn > 0) z = model::scale(z, 1 / zn);
    model::Vec3 y{u[0], u[1], u[2]};
    const double yn = model::norm(y);
    if (yn > 0) y = model::scale(y, 1 / yn);
    const model::Vec3 x = model::cross(y, z);
    auto pull = [this](const model::Vec3& w) {
      model::Vec3 out{0, 0, 0};
      for (int k = 0; k < 3; ++k) {
        for (int r = 0; r < 3; ++r) out[k] += dataToWorld.at(r, k) * w[r];
      }
      return out;
    };
    BBoxActor::EyeAxes axes;
    axes.right = pull(x);
    axes.up = pull(y);
    axes.depth = pull(z);
    axes.orthographic = ortho;
    bbox->updateForView(eye, towards, axes);
    bbox->setFogRange(range[0], range[1], ortho);
    // Margin text follows the edges the decoration just chose.
    model::MarginFrame frame;
    if (bbox->marginFrame(&frame)) {
      for (auto& entry : shapes) {
        if (entry.second->marginText()) entry.second->updateMargins(frame);
      }
    }
  }
}

void SubsceneRenderer::Impl::placeRelativeLights() {
  if (!relativePointLights.empty()) {
    // VTK takes a point light's position to eye coordinates by the
    // model-view matrix: the world position is its inverse times the eye's.
    vtkNew<vtkMatrix4x4> inverse;
    vtkMatrix4x4::Invert(renderer->GetActiveCamera()->GetModelViewTransformMatrix(), inverse);
    for (auto& entry : relativePointLights) {
      const model::Vec3& e = entry.second;
      const double eye[4] = {e[0], e[1], e[2], 1.0};
      double w[4];
      inverse->MultiplyPoint(eye, w);
      entry.first->SetPosition(w[0] / w[3], w[1] / w[3], w[2] / w[3]);
    }
  }
  if (relativeLights.empty()) return;
  // VTK takes a scene light's direction to eye coordinates as a normal, by
  // the inverse transpose of the model-view matrix (3 x 3): the world
  // direction is that matrix's transpose times the eye direction.
  vtkMatrix4x4* mv = renderer->GetActiveCamera()->GetModelViewTransformMatrix();
  model::Matrix4 transpose = model::Matrix4::identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) transpose.at(r, c) = mv->GetElement(c, r);
  }
  for (auto& entry : relativeLights) {
    const model::Vec3 w = model::transformDirection(transpose, entry.second);
    entry.first->SetPosition(w[0], w[1], w[2]);
    entry.first->SetFocalPoint(0, 0, 0);
  }
}

void SubsceneRenderer::Impl::updateBackgroundCamera() {
  if (!sphereRenderer) return;
  vtkCamera* main = renderer->GetActiveCamera();
  vtkCamera* cam = sphereRenderer->GetActiveCamera();
  double p[3], f[3];
  main->GetPosition(p);
  main->GetFocalPoint(f);
  // At the sphere's centre, looking the way the scene's camera looks: the
  // sphere turns with the view but never moves with it.
  // In data directions: the sphere turns with the user matrix too.
  const model::Vec3 look =
      model::transformDirection(worldToData, {f[0] - p[0], f[1] - p[1], f[2] - p[2]});
  const double* wu = main->GetViewUp();
  const model::Vec3 up = model::transformDirection(worldToData, {wu[0], wu[1], wu[2]});
  cam->SetPosition(0, 0, 0);
  cam->SetFocalPoint(look[0], look[1], look[2]);
  cam->SetViewUp(up[0], up[1], up[2]);
  cam->SetViewAngle(main->GetParallelProjection() ? 60.0 : main->GetViewAngle());
  cam->SetUseHorizontalViewAngle(main->GetUseHorizontalViewAngle());
  cam->SetClippingRange(0.01, 10.0);
  if (tiled) {
    cam->SetExplicitAspectRatio(static_cast<double>(wholeRect.width) / wholeRect.height);
    cam->UseExplicitAspectRatioOn();
    cam->SetUserTransform(cropped(nullptr));
  } else {
    cam->UseExplicitAspectRatioOff();
    if (cam->GetUserTransform() != nullptr) cam->SetUserTransform(nullptr);
  }
  if (sphere && sphere->needsViewUpdates()) {
    sphere->updateForView({0, 0, 0}, model::scale(look, -1.0), false, up);
  }
}

void SubsceneRenderer::Impl::syncShapes(const model::Subscene& scene, const model::Vec3& scale) {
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
  // Built again: abclines and planes, drawn for the bounds of the other
  // shapes, when those change; spheres when clip planes come or go (VTK's
  // clipping planes do not reach the imposters' ray-cast pixels: with clip
  // planes spheres are meshes).
  const model::Bounds& b = scene.dataBounds();
  const bool boundsChanged =
      b.empty != shapeBounds.empty || b.lo != shapeBounds.lo || b.hi != shapeBounds.hi;
  const bool clipping = !scene.clipPlanes().empty();
  const bool clippingChanged = clipping != clipPlanesBuilt;
  // Spheres drawn as meshes are built round for the subscene's scale.
  const bool scaleChanged = scale != meshScale;
  shapeBounds = b;
  clipPlanesBuilt = clipping;
  meshScale = scale;
  bool rebuilt = false;
  for (const auto& e : scene.shapes()) {
    const model::ShapeKind kind = e.object->kind();
    const bool spheres = kind == model::ShapeKind::Spheres;
    if (!(boundsChanged && model::clippedToScene(kind)) &&
        !(spheres && (clippingChanged || scaleChanged))) {
      continue;
    }
    auto it = shapes.find(e.id);
    if (it == shapes.end()) continue;
    // Imposters are round at any scale: a new scale alone rebuilds meshes only.
    if (spheres && !clippingChanged && it->second->imposters()) continue;
    it->second->removeFrom(renderer);
    shapes.erase(it);
    rebuilt = true;
  }
  model::Quality shapeQuality = quality;
  if (clipping) shapeQuality.spheres = model::Quality::Spheres::Mesh;
  for (const auto& e : scene.shapes()) {
    if (shapes.count(e.id) != 0) continue;
    auto actors = makeShapeActors(e.object, shapeQuality, scene.dataBounds(), scale);
    actors->setLighting(lighting);
    actors->setFog(background.fog, background.color);
    actors->addTo(renderer);
    shapes.emplace(e.id, std::move(actors));
  }
  if (rebuilt) {
    // The renderer draws in the order actors were added, which FIFO
    // translucency shows: put the rebuilt ones back in their stack place.
    for (const auto& e : scene.shapes()) shapes.at(e.id)->removeFrom(renderer);
    for (const auto& e : scene.shapes()) shapes.at(e.id)->addTo(renderer);
  }
}

void SubsceneRenderer::Impl::syncClipPlanes(const model::Subscene& scene) {
  if (scene.clipPlanes() != clipPlanes) {
    clipPlanes = scene.clipPlanes();
    clipCollection = nullptr;
    if (!clipPlanes.empty()) {
      // A new collection: the mappers see the change and rebuild their shaders.
      clipCollection = vtkSmartPointer<vtkPlaneCollection>::New();
      for (const model::Plane& p : clipPlanes) {
        // VTK's plane function is n . (x - origin): the origin is the point
        // of the plane nearest 0, so that it equals a x + b y + c z + d.
        const double s = -p.offset / model::dot(p.normal, p.normal);
        vtkNew<vtkPlane> plane;
        plane->SetNormal(p.normal[0], p.normal[1], p.normal[2]);
        plane->SetOrigin(s * p.normal[0], s * p.normal[1], s * p.normal[2]);
        clipCollection->AddItem(plane);
      }
    }
  }
  for (auto& entry : shapes) entry.second->setClippingPlanes(clipCollection);
}

bool SubsceneRenderer::Impl::syncLights(const model::Subscene& scene) {
  std::vector<int> ids;
  for (const auto& e : scene.lights()) ids.push_back(e.id);
  if (ids == lightIds) return false;
  lightIds = ids;
  renderer->RemoveAllLights();
  relativeLights.clear();
  relativePointLights.clear();
  lighting = ShapeActors::Lighting{};
  for (const auto& e : scene.lights()) {
    const model::Light& l = *e.object;
    const model::Vec3 dir = model::orbitDirection(l.theta, l.phi);
    vtkNew<vtkLight> light;
    light->SetPositional(l.positional);
    // Viewpoint-relative lights: `dir` in eye coordinates (the camera at
    // (0, 0, 1) looking at 0), placed for each render (placeRelativeLights).
    light->SetLightTypeToSceneLight();
    if (l.positional) {
      // A point light: a cone of 180 degrees is no spot light, and OpenGL's
      // default attenuation (constant 1) none. Scene lights are in data
      // coordinates, which VTK takes through the camera's model transform.
      light->SetConeAngle(180.0);
      light->SetAttenuationValues(1.0, 0.0, 0.0);
      light->SetPosition(l.position[0], l.position[1], l.position[2]);
      if (l.viewpointRelative) relativePointLights.emplace_back(light.GetPointer(), l.position);
    } else {
      if (l.viewpointRelative) relativeLights.emplace_back(light.GetPointer(), dir);
      light->SetPosition(dir[0], dir[1], dir[2]);
      light->SetFocalPoint(0, 0, 0);
    }
    light->SetIntensity(1.0);
    // VTK's shaders use one colour per light for the diffuse and specular
    // terms: the diffuse colour. The specular term is computed again with
    // the light's specular colour (ShapeActors::Lighting).
    light->SetDiffuseColor(l.diffuse.r, l.diffuse.g, l.diffuse.b);
    light->SetSpecularColor(l.specular.r, l.specular.g, l.specular.b);
    light->SetAmbientColor(l.ambient.r, l.ambient.g, l.ambient.b);
    renderer->AddLight(light);
    lighting.ambientSum.r += l.ambient.r;
    lighting.ambientSum.g += l.ambient.g;
    lighting.ambientSum.b += l.ambient.b;
    lighting.specular.push_back(l.specular);
    lighting.positional.push_back(l.positional);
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
    lighting.specular.push_back(model::Color{0, 0, 0, 1});
  }
  if (sphereRenderer) sphereRenderer->SetLightCollection(renderer->GetLights());
  return true;
}

void SubsceneRenderer::Impl::syncBackground(const model::Scene& scene, int id) {
  // The background this subscene shows: its own, or (for the fog colour
  // and for nothing else) its nearest ancestor's.
  const model::Subscene* owner = &scene.subscene(id);
  while (owner->background() == nullptr) owner = &scene.subscene(owner->parent());
  const bool own = owner->id() == id;
  if (owner->backgroundId() == backgroundId && own == ownBackground) return;
  backgroundId = owner->backgroundId();
  ownBackground = own;
  background = *owner->background();
  const model::Color& c = background.color;
  renderer->SetBackground(c.r, c.g, c.b);
  // Without a background of its own a subscene is drawn over the picture
  // below it, as rgl draws it: neither colour nor depth is cleared.
  renderer->SetPreserveColorBuffer(own ? 0 : 1);
  renderer->SetPreserveDepthBuffer(own ? 0 : 1);
  for (auto& entry : shapes) entry.second->setFog(background.fog, background.color);
  if (bbox) bbox->setFog(background.fog, background.color);

  if (sphereRenderer) {
    if (sphere) sphere->removeFrom(sphereRenderer);
    sphere.reset();
    sphereRenderer->RemoveObserver(beforeBackground);
    sphereRenderer = nullptr;
  }
  // rgl's flat background image (bg3d(texture = ), sphere = FALSE, as
  // bgplot3d() makes): the texture fills the viewport, under everything.
  renderer->TexturedBackgroundOff();
  renderer->SetBackgroundTexture(nullptr);
  flatTexture = nullptr;
  flatImage.reset();
  if (own && !background.sphere && background.texture) {
    // In the form a texture multiplies the colour by (textype), kept as long
    // as the VTK texture reads it.
    flatImage = model::textureImage(background.texture, background.material.textype);
    flatTexture = makeTexture(flatImage, background.material);
    renderer->SetBackgroundTexture(flatTexture);
    renderer->TexturedBackgroundOn();
  }
  if (!own || !background.sphere) return;
  // A renderer of its own, drawn just before the subscene's in the same
  // viewport (SceneRenderer orders them), clears to the colour and draws the
  // sphere; the subscene's renderer then keeps that colour buffer.
  sphereRenderer = vtkSmartPointer<vtkRenderer>::New();
  sphereRenderer->SetBackground(c.r, c.g, c.b);
  sphereRenderer->SetBackgroundAlpha(1.0);
  sphereRenderer->AutomaticLightCreationOff();
  sphereRenderer->TwoSidedLightingOn();
  sphereRenderer->SetLightCollection(renderer->GetLights());
  sphereRenderer->InteractiveOff();
  sphereRenderer->AddObserver(vtkCommand::StartEvent, beforeBackground);
  renderer->SetPreserveColorBuffer(1);

  model::ColorSpec colors;
  colors.colors = {background.sphereColor};
  colors.alphas = {background.sphereColor.a};
  model::Material m = background.material;
  m.front = model::FaceStyle::Cull;  // seen from inside: only the back side shows
  const double origin[3] = {0, 0, 0};
  auto shape = std::make_shared<const model::SphereSet>(model::SphereSet::fromCoordinates(
      origin, origin + 1, origin + 2, 1, {1.0}, colors, m, background.texture));
  sphere = makeShapeActors(shape, quality);
  sphere->setLighting(lighting);
  sphere->addTo(sphereRenderer);
}

void SubsceneRenderer::Impl::syncBBox(const model::Subscene& scene, const model::Bounds& extent) {
  if (scene.bboxId() != bboxId) {
    if (bbox) bbox->removeFrom(renderer);
    bbox.reset();
    bboxId = scene.bboxId();
    if (scene.bbox()) {
      const model::BBoxDecoration& deco = *scene.bbox();
      bbox = std::make_unique<BBoxActor>(deco, deco.fontFile, deco.fontSize);
      bbox->setLighting(lighting);
      bbox->setFog(background.fog, background.color);
      bbox->addTo(renderer);
    }
  }
  if (bbox) bbox->setBox(extent);
}

void SubsceneRenderer::Impl::syncViewport(const model::Scene& scene, int id, int width,
                                          int height) {
  const model::PixelRect r = scene.pixelViewport(id, width, height);
  const double w = std::max(width, 1), h = std::max(height, 1);
  renderer->SetViewport(r.x / w, r.y / h, (r.x + r.width) / w, (r.y + r.height) / h);
  if (sphereRenderer) sphereRenderer->SetViewport(renderer->GetViewport());
  wholeRect = r;
  viewportWidth = r.width;
  viewportHeight = r.height;
}

void SubsceneRenderer::Impl::syncCamera(const model::Scene& scene, int id, int width,
                                        int height) {
  const model::Viewpoint viewpoint = scene.viewpointOf(id);
  zoom = viewpoint.zoom;
  const model::CameraFrame f =
      model::frameCamera(viewpoint, scene.framingBoundsOf(id), width, height);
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
  cam->SetWindowCenter(f.windowCenterX, f.windowCenterY);
  // par3d("userProjection"): VTK multiplies a camera's user transform onto
  // the frustum's matrix from the left, as rgl does.
  bool identity = true;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      identity = identity && f.projectionChange.at(r, c) == (r == c ? 1.0 : 0.0);
    }
  }
  if (identity) {
    projectionChange = nullptr;
    if (cam->GetUserTransform() != nullptr) cam->SetUserTransform(nullptr);
  } else {
    projectionChange = vtkSmartPointer<vtkTransform>::New();
    vtkNew<vtkMatrix4x4> pm;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) pm->SetElement(r, c, f.projectionChange.at(r, c));
    }
    projectionChange->SetMatrix(pm);
    cam->SetUserTransform(projectionChange);
  }
  // The user matrix and scale move the data, not the camera: VTK applies
  // a camera's model transform to every actor it sees.
  vtkNew<vtkMatrix4x4> m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, f.modelMatrix.at(r, c));
  }
  cam->SetModelTransformMatrix(m);
  worldToData = model::inverseAffine(f.modelMatrix);
  dataToWorld = f.modelMatrix;
}

void SubsceneRenderer::setQuality(const model::Quality& quality) {
  Impl& s = *impl_;
  // Spheres and lit shapes are built for one way of drawing them.
  const bool sphereChange = quality.spheres != s.quality.spheres ||
                            quality.sphereSegments != s.quality.sphereSegments ||
                            quality.lighting != s.quality.lighting;
  s.quality = quality;
  s.qualityChanged = true;
  if (sphereChange) {
    // Spheres are built for one way of drawing them: build them all again.
    for (auto& entry : s.shapes) entry.second->removeFrom(s.renderer);
    s.shapes.clear();
    s.backgroundId = 0;
  }
  s.syncedRevision = 0;
}

// Pay for what the scene uses: depth peeling only while it holds a
// translucent shape, anti-aliasing only when asked for.
void SubsceneRenderer::Impl::configurePasses() {
  const bool fifo = quality.transparency == model::Quality::Transparency::Fifo;
  // Exact translucency: one translucent height-field surface (the common
  // case: a translucent persp() surface over opaque shapes) or one set of
  // translucent sprites (particles) is drawn back to front in one pass;
  // anything else is depth-peeled.
  ShapeActors* only = nullptr;
  std::size_t translucentShapes = 0;
  for (auto& entry : shapes) {
    if (entry.second->translucent()) {
      ++translucentShapes;
      only = entry.second.get();
    }
  }
  const bool ordered = !fifo && translucentShapes == 1 && only->orderable();
  // A shape drawing translucent geometry with its own blend factors, depth
  // test or depth mask (vtk/DrawStateActor.h) needs plain drawing in stack
  // order, as rgl draws: depth peeling and VTK's order-independent blending
  // composite with operators of their own. Then each translucent shape puts
  // its faces back to front too, as rgl sorts them (model/FaceOrder.h), for
  // they store their depth (unless depth_mask = FALSE).
  bool stateOrdered = false;
  for (auto& entry : shapes) stateOrdered = stateOrdered || entry.second->needsOrderedTranslucency();
  for (auto& entry : shapes) {
    ShapeActors* a = entry.second.get();
    a->setOrdered((ordered && a == only) || (stateOrdered && !fifo && a->translucent()));
  }
  orderedSurface = ordered && only->kind() == model::ShapeKind::Surface;
  orderedSprites = ordered && only->kind() == model::ShapeKind::Sprites;
  const bool peel = translucent && !fifo && !ordered && !stateOrdered;
  const bool inOrder = fifo || ordered || stateOrdered;
  if (!qualityChanged && peel == peeling && inOrder == stepsPass) return;
  qualityChanged = false;
  peeling = peel;
  stepsPass = inOrder;
  const bool fxaa = quality.antialias == model::Quality::AntiAlias::Fxaa;
  renderer->SetMaximumNumberOfPeels(quality.peels);
  renderer->SetOcclusionRatio(quality.occlusion);
  if (!inOrder) {
    renderer->SetPass(nullptr);
    renderer->SetUseDepthPeeling(peel);
    renderer->SetUseFXAA(fxaa);
    return;
  }
  // The thesis's order: VTK's plain steps draw translucent shapes in stack
  // order with a read-only depth buffer (without a pass of its own, VTK 9
  // blends them order-independently, which is approximate in another way).
  // An ordered surface is drawn the same way, its triangles back to front.
  renderer->SetUseDepthPeeling(false);
  renderer->SetUseFXAA(false);  // only honoured without a custom pass
  vtkNew<vtkRenderStepsPass> steps;
  if (fxaa) {
    vtkNew<vtkOpenGLFXAAPass> antialiased;
    antialiased->SetDelegatePass(steps);
    renderer->SetPass(antialiased);
  } else {
    renderer->SetPass(steps);
  }
}

void SubsceneRenderer::sync(const model::Scene& scene, int id, int width, int height) {
  Impl& s = *impl_;
  if (s.syncedRevision == scene.revisionOf(id) && s.syncedWidth == width &&
      s.syncedHeight == height) {
    return;
  }
  const model::Subscene& sub = scene.subscene(id);
  const bool lightsChanged = s.syncLights(sub);
  s.syncBackground(scene, id);
  s.syncShapes(sub, scene.viewpointOf(id).scale);
  s.syncClipPlanes(sub);
  if (lightsChanged) {
    for (auto& entry : s.shapes) entry.second->setLighting(s.lighting);
    if (s.sphere) s.sphere->setLighting(s.lighting);
    if (s.bbox) s.bbox->setLighting(s.lighting);
  }
  s.syncBBox(sub, scene.extentOf(id));
  s.translucent = sub.hasTranslucentShapes() || (s.bbox && s.bbox->translucent());
  s.configurePasses();
  s.syncViewport(scene, id, width, height);
  s.syncCamera(scene, id, s.viewportWidth, s.viewportHeight);
  s.syncedRevision = scene.revisionOf(id);
  s.syncedWidth = width;
  s.syncedHeight = height;
}

void SubsceneRenderer::renderersInOrder(std::vector<vtkRenderer*>& out) const {
  if (impl_->sphereRenderer) out.push_back(impl_->sphereRenderer);
  if (impl_->flatRenderer) out.push_back(impl_->flatRenderer);
  out.push_back(impl_->renderer);
}

vtkRenderer* SubsceneRenderer::renderer() const { return impl_->renderer; }

void SubsceneRenderer::setPixelScale(double scale) {
  for (auto& entry : impl_->shapes) entry.second->setPixelScale(scale);
  if (impl_->bbox) impl_->bbox->setPixelScale(scale);
}

void SubsceneRenderer::showTile(int x, int y, int width, int height) {
  impl_->showTile(x, y, width, height);
}

void SubsceneRenderer::endTile() { impl_->endTile(); }

// Tiles: what VTK offers, and why it is not used.
// * vtkRenderLargeImage renders a magnified image as tiles, but into one
//   vtkImageData of the whole large image (the memory this is meant to
//   save), moving one camera's window centre and narrowing its view angle
//   by asin(sin(angle / 2) / magnification), which is not the tile's
//   sub-frustum, and moving VTK's 2D actors by hand; rglvtk's subscenes
//   have a camera each, and its labels and sprites are not 2D actors.
// * vtkWindow::SetTileViewport / SetTileScale: VTK's renderers intersect
//   their viewports with the tile (GetTiledSizeAndOrigin) and its 2D actors
//   scale by it, but the cameras ignore it (vtkCamera's projection knows
//   only an aspect ratio), the textured background would be stretched over
//   the tile (vtkOpenGLRenderer::Clear), and rglvtk draws no VTK 2D actors
//   in a snapshot.
// * vtkCamera::SetWindowCenter shifts the frustum, but the model's framing
//   already uses it (CameraFrame::windowCenter), the view angle would have
//   to narrow with it, and orthographic and user projections would need
//   their own arithmetic.
// Instead each renderer's viewport is set to its part of the tile, and its
// camera keeps the whole viewport's frustum (UseExplicitAspectRatio with the
// whole viewport's aspect) with a crop of normalised device coordinates
// before it (the user transform VTK puts leftmost): exact for perspective,
// orthographic and user projections alike, and depth (z, w) is untouched,
// so fog and depth tests are as in the whole frame.
vtkSmartPointer<vtkTransform> SubsceneRenderer::Impl::cropped(vtkTransform* change) const {
  vtkNew<vtkMatrix4x4> crop;
  crop->SetElement(0, 0, tile.scaleX);
  crop->SetElement(0, 3, tile.offsetX);
  crop->SetElement(1, 1, tile.scaleY);
  crop->SetElement(1, 3, tile.offsetY);
  if (change != nullptr) vtkMatrix4x4::Multiply4x4(crop, change->GetMatrix(), crop);
  auto t = vtkSmartPointer<vtkTransform>::New();
  t->SetMatrix(crop);
  return t;
}

void SubsceneRenderer::Impl::showTile(int x, int y, int width, int height) {
  const model::PixelRect& r = wholeRect;
  const int x0 = std::max(r.x, x), x1 = std::min(r.x + r.width, x + width);
  const int y0 = std::max(r.y, y), y1 = std::min(r.y + r.height, y + height);
  const bool visible = x1 > x0 && y1 > y0;
  if (!tiled) {
    // VTK's culler would test each prop against the tile's frustum and drop
    // a shape whose anchors lie beyond the tile though its labels reach into
    // it; what lies outside the whole frustum is clipped anyway.
    vtkCullerCollection* all = renderer->GetCullers();
    all->InitTraversal();
    while (vtkCuller* c = all->GetNextItem()) cullers.emplace_back(c);
    all->RemoveAllItems();
  }
  tiled = true;
  renderer->SetDraw(visible);
  if (sphereRenderer) sphereRenderer->SetDraw(visible);
  if (flatRenderer) flatRenderer->SetDraw(visible);
  if (!visible) {
    clearTileViewport(renderer);
    return;
  }
  const double w = width, h = height;
  renderer->SetViewport((x0 - x) / w, (y0 - y) / h, (x1 - x) / w, (y1 - y) / h);
  if (sphereRenderer) sphereRenderer->SetViewport(renderer->GetViewport());
  const double vw = x1 - x0, vh = y1 - y0;
  tile.x = r.x - x;
  tile.y = r.y - y;
  tile.width = r.width;
  tile.height = r.height;
  tile.scaleX = r.width / vw;
  tile.scaleY = r.height / vh;
  tile.offsetX = (2.0 * (r.x - x0) + r.width) / vw - 1.0;
  tile.offsetY = (2.0 * (r.y - y0) + r.height) / vh - 1.0;
  setTileViewport(renderer, tile);
  // VTK's own aspect for the whole viewport (its usize / vsize).
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->SetExplicitAspectRatio(static_cast<double>(r.width) / r.height);
  cam->UseExplicitAspectRatioOn();
  cam->SetUserTransform(cropped(projectionChange));
  if (flatTexture) showFlatBackground(x0, y0);
}

// VTK draws a textured background over the renderer's viewport (its
// Clear()), here the tile's part: the image would be squeezed into every
// tile. A renderer of its own, drawn just before the subscene's, clears to
// the colour and draws the image as VTK does, over the whole viewport's
// rectangle, of which the tile shows its part; the subscene keeps that
// colour buffer.
void SubsceneRenderer::Impl::showFlatBackground(int x0, int y0) {
  if (!flatRenderer) {
    flatRenderer = vtkSmartPointer<vtkRenderer>::New();
    const model::Color& c = background.color;
    flatRenderer->SetBackground(c.r, c.g, c.b);
    flatRenderer->SetBackgroundAlpha(1.0);
    flatRenderer->AutomaticLightCreationOff();
    flatRenderer->InteractiveOff();
    flatQuad = vtkSmartPointer<vtkPoints>::New();
    flatQuad->SetNumberOfPoints(4);
    vtkNew<vtkCellArray> triangles;
    const vtkIdType first[3] = {0, 1, 2}, second[3] = {0, 2, 3};
    triangles->InsertNextCell(3, first);
    triangles->InsertNextCell(3, second);
    vtkNew<vtkFloatArray> tcoords;
    tcoords->SetNumberOfComponents(2);
    const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const auto& t : uv) tcoords->InsertNextTypedTuple(t);
    vtkNew<vtkPolyData> quad;
    quad->SetPoints(flatQuad);
    quad->SetPolys(triangles);
    quad->GetPointData()->SetTCoords(tcoords);
    vtkNew<vtkPolyDataMapper2D> mapper;
    mapper->SetInputData(quad);
    vtkNew<vtkTexturedActor2D> image;
    image->SetMapper(mapper);
    flatTexture->InterpolateOn();  // as VTK's Clear() sets it
    image->SetTexture(flatTexture);
    flatRenderer->AddActor2D(image);
    renderer->TexturedBackgroundOff();
    renderer->SetPreserveColorBuffer(1);
  }
  flatRenderer->SetViewport(renderer->GetViewport());
  // In pixels from the viewport's lower-left corner (the tile's part).
  const model::PixelRect& r = wholeRect;
  const double left = r.x - x0, bottom = r.y - y0;
  flatQuad->SetPoint(0, left, bottom, 0);
  flatQuad->SetPoint(1, left + r.width, bottom, 0);
  flatQuad->SetPoint(2, left + r.width, bottom + r.height, 0);
  flatQuad->SetPoint(3, left, bottom + r.height, 0);
  flatQuad->Modified();
}

void SubsceneRenderer::Impl::endTile() {
  if (!tiled) return;
  tiled = false;
  tile = TileViewport{};
  clearTileViewport(renderer);
  for (auto& c : cullers) renderer->AddCuller(c);
  cullers.clear();
  renderer->DrawOn();
  if (sphereRenderer) sphereRenderer->DrawOn();
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->UseExplicitAspectRatioOff();
  cam->SetUserTransform(projectionChange);
  if (flatRenderer) {
    flatRenderer = nullptr;
    flatQuad = nullptr;
    if (flatTexture) {
      renderer->SetBackgroundTexture(flatTexture);
      renderer->TexturedBackgroundOn();
      renderer->SetPreserveColorBuffer(0);  // a flat image is the subscene's own
    }
  }
  const double w = std::max(syncedWidth, 1), h = std::max(syncedHeight, 1);
  const model::PixelRect& r = wholeRect;
  renderer->SetViewport(r.x / w, r.y / h, (r.x + r.width) / w, (r.y + r.height) / h);
  if (sphereRenderer) sphereRenderer->SetViewport(renderer->GetViewport());
}

std::size_t SubsceneRenderer::actorCount() const {
  std::size_t n = 0;
  for (const auto& entry : impl_->shapes) n += entry.second->actorCount();
  return n;
}

SubsceneRenderer::Pipeline SubsceneRenderer::pipeline() const {
  const Impl& s = *impl_;
  Pipeline p;
  p.translucent = s.translucent;
  p.depthPeeling = s.peeling;
  p.peels = s.peeling ? s.quality.peels : 0;
  p.occlusion = s.quality.occlusion;
  p.fxaa = s.quality.antialias == model::Quality::AntiAlias::Fxaa;
  p.ssaa = s.quality.antialias == model::Quality::AntiAlias::Ssaa;
  p.fifo = s.quality.transparency == model::Quality::Transparency::Fifo;
  p.orderedSurface = s.orderedSurface;
  p.orderedSprites = s.orderedSprites;
  p.backgroundSphere = static_cast<bool>(s.sphereRenderer);
  p.bbox = static_cast<bool>(s.bbox);
  for (const auto& entry : s.shapes) {
    const ShapeActors& a = *entry.second;
    p.foggedShapes += a.fogged() ? 1 : 0;
    p.ambientShaders += a.ambientShader() ? 1 : 0;
    p.shapesWithNormals += a.hasNormals() ? 1 : 0;
    p.shapesWithTextureCoordinates += a.hasTextureCoordinates() ? 1 : 0;
    p.viewDependentShapes += a.needsViewUpdates() ? 1 : 0;
    p.sphereImposters += a.imposters() ? 1 : 0;
    p.directShapes += a.direct() ? 1 : 0;
    p.bufferBytes += a.bufferBytes();
  }
  return p;
}

}  // namespace vtk
}  // namespace rglvtk
