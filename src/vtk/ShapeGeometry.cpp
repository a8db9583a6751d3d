// Builds the VTK data of any shape from its drawn geometry; the few kinds
// VTK draws its own way (sphere imposters, text labels, sprites turned to the
// screen, ordered surfaces) add to it through model::ShapeVisitor.
#include <utility>

#include "model/FaceOrder.h"
#include "model/Shape.h"
#include "model/ShapeSprites.h"
#include "model/Surface.h"
#include "model/SurfaceOrder.h"
#include "vtk/GeometryDrawing.h"
#include "vtk/ShapeActors.h"
#include "vtk/ShapeSpritesDrawing.h"
#include "vtk/SphereGeometry.h"
#include "vtk/SpriteGeometry.h"
#include "vtk/TextLabels.h"

namespace rglvtk {
namespace vtk {
namespace {

class DrawingBuilder : public model::ShapeVisitor {
 public:
  DrawingBuilder(const model::Quality& quality, const model::DrawContext& context)
      : quality_(quality), context_(context) {}

  ShapeDrawing take() { return std::move(drawing_); }

  void visit(const model::Shape& shape) override {
    auto geometry = shape.drawn(context_);
    drawing_ = geometryDrawing(geometry);
    centreOrder(std::move(geometry));
  }
  void visit(const model::SphereSet& spheres) override {
    drawing_ = sphereDrawing(spheres, quality_, context_);
  }
  void visit(const model::SpriteSet& sprites) override {
    drawing_ = spriteDrawing(sprites, context_);
  }
  void visit(const model::ShapeSprites& sprites) override {
    drawing_ = shapeSpritesDrawing(sprites, context_);
  }
  void visit(const model::Surface& surface) override {
    drawing_ = geometryDrawing(surface.drawn(context_));
    if (surface.heightField()) {
      // The surface outlives its actors' drawing.
      const model::Surface* s = &surface;
      drawing_.farToNear = [s](const model::Vec3& eye, const model::Vec3& towardsEye,
                               bool orthographic, std::int32_t* triangles) {
        model::surfaceTrianglesFarToNear(*s, eye, towardsEye, orthographic, triangles);
      };
      drawing_.farToNearTriangles = surface.quads().size() / 2;
    } else {
      centreOrder(surface.drawn(context_));
    }
  }
  void visit(const model::TextSet& texts) override { drawing_ = textDrawing(texts); }

 private:
  // rgl's order of translucent faces (model/FaceOrder.h) for faces that have
  // no exact one. Not for indexed faces with normals per face, whose
  // triangles cannot tell their face's normal.
  void centreOrder(std::shared_ptr<const model::DrawnGeometry> geometry) {
    if (!geometry || !geometry->faces()) return;
    const bool faceNormals = geometry->normalsPerFace && !geometry->normals.empty();
    if (faceNormals && geometry->indexed) return;
    drawing_.farToNearTriangles = model::faceTriangleCount(*geometry);
    drawing_.centreOrder = true;
    drawing_.faceVertices = faceNormals ? geometry->verticesPer() : 0;
    drawing_.farToNear = [geometry](const model::Vec3&, const model::Vec3& towardsEye, bool,
                                    std::int32_t* triangles) {
      model::facesFarToNear(*geometry, towardsEye, triangles);
    };
  }

  const model::Quality& quality_;
  const model::DrawContext& context_;
  ShapeDrawing drawing_;
};

}  // namespace

std::unique_ptr<ShapeActors> makeShapeActors(std::shared_ptr<const model::Shape> shape,
                                             const model::Quality& quality,
                                             const model::Bounds& sceneBounds,
                                             const model::Vec3& scale) {
  model::DrawContext context;
  context.sphereSegments = quality.sphereSegments;
  context.sceneBounds = sceneBounds;
  context.scale = scale;
  DrawingBuilder builder(quality, context);
  shape->accept(builder);
  ShapeDrawing drawing = builder.take();
  drawing.pixelLighting = quality.lighting == model::Quality::Lighting::Pixel;
  return std::make_unique<ShapeActors>(std::move(shape), std::move(drawing));
}

}  // namespace vtk
}  // namespace rglvtk
