#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <vtkOpenGLPolyDataMapper.h>
#include <vtkPolyData.h>
#include <vtkProp.h>
#include <vtkSmartPointer.h>
#include <vtkTexture.h>

#include "model/Background.h"
#include "model/Color.h"
#include "model/DrawnGeometry.h"
#include "model/MarginText.h"
#include "model/Material.h"
#include "model/Quality.h"
#include "model/Shape.h"
#include "model/geom.h"

class vtkPlaneCollection;
class vtkRenderer;

namespace rglvtk {
namespace model {
struct SpriteCamera;
}
namespace vtk {

class ShapeActors;

// How a shape's VTK data is to be drawn (made from the shape's drawn
// geometry by ShapeGeometry.cpp).
struct ShapeDrawing {
  vtkSmartPointer<vtkPolyData> data;     // points, cells, colours, normals, tcoords
  bool faces = false;                    // polygons: front/back styles apply
  // Lit with rgl.quality(lighting = "pixel"): VTK's per-pixel lighting.
  bool pixelLighting = false;
  bool cellScalars = false;              // colours per face (flat shading)
  bool scalars = false;                  // colours per vertex or face, else uniformColor
  model::Color uniformColor;
  vtkSmartPointer<vtkTexture> texture;   // or null
  // Makes the mapper; null: VTK's polygon mapper.
  vtkSmartPointer<vtkOpenGLPolyDataMapper> (*makeMapper)(vtkPolyData*) = nullptr;
  std::vector<vtkSmartPointer<vtkProp>> props;  // drawn as they are (text labels)
  // Changes to the mapper's geometry shader: (VTK's text, ours), every
  // occurrence, before VTK's own substitutions.
  std::vector<std::pair<std::string, std::string>> geometryShaderEdits;
  // Geometry that follows the camera (sprites): called before each render
  // with the direction towards the eye and the camera's view-up; it updates
  // `data` in place.
  std::function<void(const model::Vec3& towardsEye, const model::Vec3& up)> viewUpdate;
  // Draws the primitives back to front for each view (on) or in the data's
  // order (off): where that is exact for any view (sprites, parallel to the
  // screen), a translucent shape needs no depth peeling.
  std::function<void(bool)> order;
  // Triangles back to front for a view, three vertex indices each, into
  // room for `farToNearTriangles` of them: the shape's order for every eye
  // (height-field surfaces), drawn in place of its quads when translucent.
  std::function<void(const model::Vec3& eye, const model::Vec3& towardsEye, bool orthographic,
                     std::int32_t* triangles)>
      farToNear;
  std::size_t farToNearTriangles = 0;
  // farToNear is rgl's order by face centres (model/FaceOrder.h), not an
  // exact one: used only where a subscene draws its translucent shapes as
  // rgl does, in stack order, each storing its depth. Faces with normals of
  // their own are independent faces of `faceVertices` vertices each, so
  // that the normals can follow the triangles.
  bool centreOrder = false;
  std::size_t faceVertices = 0;
  // Sizes the props (text labels) for pixels times `scale` (supersampling).
  std::function<void(double scale)> scaleProps;
  // Margin text (rgl 1.x's floating labels): moves its anchors for the
  // view's bbox edges before each render (model/MarginText.h).
  std::function<void(const model::MarginFrame& frame)> marginUpdate;
  // The model geometry whose arrays `data` reads: kept alive with it.
  std::shared_ptr<const model::DrawnGeometry> geometry;
  // 3D sprites (vtk/ShapeSpritesDrawing.h): the actors of the shapes drawn
  // as sprites, which every call on the owner's ShapeActors reaches too, and
  // the update placing their copies for the camera before each render.
  std::vector<std::shared_ptr<ShapeActors>> children;
  std::function<void(const model::SpriteCamera& camera)> cameraUpdate;
  // `data` has no cells yet: actors drawn by vtk/DirectMapper read the
  // geometry instead, the others get them (addCells()) when made.
  bool cellsDeferred = false;
};

// The VTK actors that draw one model::Shape. VTK reads the shape's arrays in
// place, so the shape is kept alive as long as its actors.
//
// A VTK actor has one polygon representation, but RGL lets the front and
// back of faces differ (fill / line / point / cull): differing sides become
// two actors over the same data, each culling the other side.
class ShapeActors {
 public:
  ShapeActors(std::shared_ptr<const model::Shape> shape, ShapeDrawing drawing);
  ~ShapeActors();
  ShapeActors(const ShapeActors&) = delete;
  ShapeActors& operator=(const ShapeActors&) = delete;

  void addTo(vtkRenderer* renderer);
  void removeFrom(vtkRenderer* renderer);

  // The light-dependent part of a lit material (SPEC 5). OpenGL's ambient
  // term is the material ambient times the sum of the lights' ambient
  // colours, plus emission; VTK has neither, so it is added here. VTK's
  // specular term assumes a local viewer and the light's diffuse colour;
  // OpenGL's (and RGL's) assumes an infinite viewer and the light's own
  // specular colour, so lit shapes compute it again that way.
  struct Lighting {
    model::Color ambientSum{0, 0, 0, 1};
    // One per VTK light, in the renderer's order.
    std::vector<model::Color> specular;
    // Whether each of those is a point light (the shader reads its position).
    std::vector<bool> positional;
  };
  void setLighting(const Lighting& lighting);

  // Fog of the background (only shapes whose material has fog = TRUE take
  // it; others, and fog "none", carry no fog shader code).
  void setFog(model::FogType type, const model::Color& color);
  // Before each render: the camera's depth range the fog is measured in.
  void setFogRange(double nearPlane, double farPlane, bool orthographic);
  bool fogged() const;
  // What this shape's actors carry, for rgl.scene()$pipeline.
  bool ambientShader() const;
  bool hasNormals() const;
  bool hasTextureCoordinates() const;
  bool imposters() const;
  // Point sizes, line widths and text sizes times `scale` (supersampling).
  void setPixelScale(double scale);
  // The scene's clip planes (null: none) on every mapper: VTK keeps the side
  // where each plane's function is >= 0.
  void setClippingPlanes(vtkPlaneCollection* planes);

  std::size_t actorCount() const;
  // Whether every actor of the shape fills its GL buffers from the model
  // (vtk/DirectMapper), and the bytes of those buffers.
  bool direct() const;
  std::size_t bufferBytes() const;

  bool translucent() const;
  model::ShapeKind kind() const;
  // Whether this shape can be drawn exactly without depth peeling: a
  // translucent height-field surface drawn by one filled actor, without
  // per-face colours, whose triangles are put back to front before each
  // render (model/SurfaceOrder.h), or translucent filled sprites, sorted
  // likewise (ShapeDrawing::order).
  bool orderable() const;
  // Whether this shape can be drawn back to front at all: orderable(), or a
  // translucent shape of faces drawn by one filled actor in rgl's order of
  // face centres (ShapeDrawing::centreOrder), as rgl draws translucency.
  bool sortable() const;
  // Draw back to front (true; ignored unless sortable()) or in the stack's
  // cell order (false).
  void setOrdered(bool ordered);

  // Margin text: placed for the bbox decoration's edges of the view, before
  // each render (after the decoration's own update).
  bool marginText() const;
  void updateMargins(const model::MarginFrame& frame);

  // Whether updateForView() has work to do (outlines or points of one side,
  // an ordered surface, or geometry that faces the camera).
  bool needsViewUpdates() const;
  // Before each render: the camera's eye point, the direction towards it
  // (orthographic) and the projection, to keep only the faces turned the
  // way each one-sided outline or point actor draws; `up` is the camera's
  // view-up, which sprites are aligned with.
  void updateForView(const model::Vec3& eye, const model::Vec3& towardsEye, bool orthographic,
                     const model::Vec3& up);
  // 3D sprites: whether their copies move with the camera, and placing them
  // for it before each render (ShapeDrawing::cameraUpdate).
  bool followsCamera() const;
  void updateForCamera(const model::SpriteCamera& camera);
  // Whether the material's blend, depth_test or depth_mask apply to
  // translucent drawing (translucent shapes, text labels): those must be
  // drawn in stack order, not depth-peeled (vtk/DrawStateActor.h).
  bool needsOrderedTranslucency() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Builds the VTK data of any shape (ShapeGeometry.cpp); abclines and planes
// are drawn where they cut `sceneBounds` (model::clippedToScene()), spheres'
// meshes round after the subscene's `scale`.
std::unique_ptr<ShapeActors> makeShapeActors(std::shared_ptr<const model::Shape> shape,
                                             const model::Quality& quality,
                                             const model::Bounds& sceneBounds = {},
                                             const model::Vec3& scale = {1, 1, 1});

}  // namespace vtk
}  // namespace rglvtk
