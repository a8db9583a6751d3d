#pragma once
#include <memory>

class vtkRenderer;

namespace rglvtk {
namespace vtk {

// The rectangle rgl draws while a "selecting" drag is under way: a 2D
// outline over the subscene's renderer, in fractions of its viewport.
class SelectionBand {
 public:
  SelectionBand();
  ~SelectionBand();
  SelectionBand(const SelectionBand&) = delete;
  SelectionBand& operator=(const SelectionBand&) = delete;

  // Shows the outline from (x0, y0) to (x1, y1) over `renderer` (moving it
  // there from another renderer if need be).
  void show(vtkRenderer* renderer, double x0, double y0, double x1, double y1);
  void hide();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtk
}  // namespace rglvtk
