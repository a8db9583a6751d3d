#pragma once
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <vtkProp.h>
#include <vtkSmartPointer.h>

#include "model/Color.h"
#include "model/Texts.h"
#include "vtk/ShapeActors.h"

class vtkViewport;
class vtkWindow;

namespace rglvtk {
namespace vtk {

// Screen-aligned labels at 3D anchors, drawn by VTK's FreeType text at the
// texts' fixed pixel size. Their font file names a TrueType font (VTK's
// built-in font has no Greek); empty: VTK's Arial.
ShapeDrawing textDrawing(const model::TextSet& texts);

// The labels of one shape (or of the bbox decoration), as arrays the owner
// keeps alive.
struct LabelSource {
  std::shared_ptr<const void> owner;
  const double* anchors = nullptr;      // xyz interleaved
  const std::string* texts = nullptr;   // UTF-8
  const model::Color* colors = nullptr;
  std::size_t count = 0;
};

struct LabelStyle {
  std::string fontFile;  // empty: VTK's Arial
  int pixels = 16;
  model::Adjust adj;
  model::DrawState drawState;  // the page actors' (vtk/DrawStateActor.h)
};

// Many labels as one prop. A VTK text actor per label costs a prop, an actor,
// a texture and a draw call each, and vtkRenderer's prop list makes adding
// and removing them quadratic (1e5 labels: minutes). Here each distinct
// string is rendered once by VTK's text renderer (the same glyphs, metrics
// and justification vtkBillboardTextActor3D gets), its coverage packed into
// one-channel atlas pages, and every label is a quad of one mesh per page,
// textured from the atlas and coloured per vertex. The quad's corners are
// pixel offsets from the anchor that the vertex shader adds in screen space
// (rounded to a pixel as VTK's billboards round), so a turn or zoom of the
// view needs no work on the CPU. Unlit and unfogged, depth-tested at the
// anchor's depth, drawn with the translucent geometry as VTK's were.
class LabelProp : public vtkProp {
 public:
  static LabelProp* New();
  vtkTypeMacro(LabelProp, vtkProp);

  // Builds the atlas and the meshes (strings already rendered are kept when
  // the style and scale are unchanged).
  void setLabels(const LabelSource& labels, const LabelStyle& style);
  // Pixel size times `scale` (supersampling): renders the strings again.
  void setPixelScale(double scale);
  std::size_t labelCount() const;
  std::size_t pageCount() const;

  // For the vector exporters, which write VTK's text actors as text: one
  // vtkBillboardTextActor3D per label, placed as this prop places them.
  std::vector<vtkSmartPointer<vtkProp>> textActors() const;

  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  int RenderTranslucentPolygonalGeometry(vtkViewport* viewport) override;
  vtkTypeBool HasTranslucentPolygonalGeometry() override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  double* GetBounds() override;

  LabelProp(const LabelProp&) = delete;
  LabelProp& operator=(const LabelProp&) = delete;

 protected:
  LabelProp();
  ~LabelProp() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtk
}  // namespace rglvtk
