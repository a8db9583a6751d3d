#pragma once
#include <memory>
#include <string>

#include "model/BBox.h"
#include "model/Background.h"
#include "model/MarginText.h"
#include "model/geom.h"
#include "vtk/ShapeActors.h"

class vtkRenderer;

namespace rglvtk {
namespace vtk {

// The bounding-box decoration (thesis 4.3.7, 5.5.2): the inside of the far
// faces of the box around all shapes, and for each axis tick marks and
// labels on the contour edge nearest the viewer, chosen again whenever the
// view changes (model::chooseEdges). VTK's vtkCubeAxesActor places its axes
// by other rules (fly modes, outer edges), so this is an actor of our own.
class BBoxActor {
 public:
  BBoxActor(const model::BBoxDecoration& decoration, const std::string& fontFile, int fontSize);
  ~BBoxActor();
  BBoxActor(const BBoxActor&) = delete;
  BBoxActor& operator=(const BBoxActor&) = delete;

  void addTo(vtkRenderer* renderer);
  void removeFrom(vtkRenderer* renderer);
  // After every change of the shapes: the box to decorate (the data bounds).
  void setBox(const model::Bounds& box);
  // The eye's axes as covectors in data coordinates (eye x = dot(right, p)
  // + const, and so on): what rgl's bbox3d() rule reads.
  struct EyeAxes {
    model::Vec3 right{1, 0, 0};
    model::Vec3 up{0, 1, 0};
    model::Vec3 depth{0, 0, 1};
    bool orthographic = false;
  };
  // Before each render: the faces and edges follow the view direction, in
  // perspective too, as RGL's do.
  void updateForView(const model::Vec3& eye, const model::Vec3& towardsEye, const EyeAxes& axes);
  // For rgl-style decorations, after updateForView(): where margin text
  // goes in this view (the edges the ticks were put on). False for classic
  // decorations, an empty box, or before the first view.
  bool marginFrame(model::MarginFrame* out) const;
  // Line width and label size times `scale` (supersampling).
  void setPixelScale(double scale);
  // The box's faces are lit and fogged like shapes (ShapeActors).
  void setLighting(const ShapeActors::Lighting& lighting);
  void setFog(model::FogType type, const model::Color& color);
  void setFogRange(double nearPlane, double farPlane, bool orthographic);
  // Whether the faces are translucent (alpha < 1).
  bool translucent() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtk
}  // namespace rglvtk
