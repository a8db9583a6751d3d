#include "vtk/SelectionBand.h"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

namespace rglvtk {
namespace vtk {

struct SelectionBand::Impl {
  vtkNew<vtkPoints> points;
  vtkNew<vtkPolyData> outline;
  vtkNew<vtkCoordinate> coordinate;
  vtkNew<vtkPolyDataMapper2D> mapper;
  vtkNew<vtkActor2D> actor;
  vtkSmartPointer<vtkRenderer> renderer;  // where the actor is, if anywhere
};

SelectionBand::SelectionBand() : impl_(std::make_unique<Impl>()) {
  impl_->points->SetNumberOfPoints(4);
  vtkNew<vtkCellArray> lines;
  const vtkIdType loop[5] = {0, 1, 2, 3, 0};
  lines->InsertNextCell(5, loop);
  impl_->outline->SetPoints(impl_->points);
  impl_->outline->SetLines(lines);
  impl_->coordinate->SetCoordinateSystemToNormalizedViewport();
  impl_->mapper->SetInputData(impl_->outline);
  impl_->mapper->SetTransformCoordinate(impl_->coordinate);
  impl_->actor->SetMapper(impl_->mapper);
  // Grey reads on rgl's white and on classic RGL's black backgrounds.
  impl_->actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  impl_->actor->GetProperty()->SetLineWidth(1.0);
}

SelectionBand::~SelectionBand() { hide(); }

void SelectionBand::show(vtkRenderer* renderer, double x0, double y0, double x1, double y1) {
  if (renderer == nullptr) return;
  if (impl_->renderer != renderer) {
    hide();
    renderer->AddActor2D(impl_->actor);
    impl_->renderer = renderer;
  }
  impl_->points->SetPoint(0, x0, y0, 0.0);
  impl_->points->SetPoint(1, x1, y0, 0.0);
  impl_->points->SetPoint(2, x1, y1, 0.0);
  impl_->points->SetPoint(3, x0, y1, 0.0);
  impl_->points->Modified();
  impl_->outline->Modified();
}

void SelectionBand::hide() {
  if (impl_->renderer) {
    impl_->renderer->RemoveActor2D(impl_->actor);
    impl_->renderer = nullptr;
  }
}

}  // namespace vtk
}  // namespace rglvtk
