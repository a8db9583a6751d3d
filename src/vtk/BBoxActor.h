#pragma once
#include <memory>
#include <string>

#include "model/BBox.h"
#include "model/geom.h"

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
  // Before each render.
  void updateForView(const model::Vec3& eye, const model::Vec3& towardsEye, bool orthographic);
  // Line width and label size times `scale` (supersampling).
  void setPixelScale(double scale);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtk
}  // namespace rglvtk
