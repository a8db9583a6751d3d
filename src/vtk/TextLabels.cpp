#include "vtk/TextLabels.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

namespace rglvtk {
namespace vtk {

namespace {

// VTK's own justification where adj says left, centre or right (bottom,
// centre, top): exact, whatever the text's metrics.
bool justifyByVtk(vtkTextProperty* p, model::Adjust adj) {
  auto one = [](double a) { return a == 0.0 || a == 0.5 || a == 1.0; };
  if (!one(adj.x) || !one(adj.y)) return false;
  if (adj.x == 0.0) p->SetJustificationToLeft();
  if (adj.x == 0.5) p->SetJustificationToCentered();
  if (adj.x == 1.0) p->SetJustificationToRight();
  if (adj.y == 0.0) p->SetVerticalJustificationToBottom();
  if (adj.y == 0.5) p->SetVerticalJustificationToCentered();
  if (adj.y == 1.0) p->SetVerticalJustificationToTop();
  return true;
}

}  // namespace

vtkSmartPointer<vtkBillboardTextActor3D> newLabel() {
  auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  vtkNew<vtkPropCollection> parts;
  label->GetActors(parts);
  parts->InitTraversal();
  while (vtkProp* part = parts->GetNextProp()) {
    if (auto* actor = vtkActor::SafeDownCast(part)) actor->GetProperty()->LightingOff();
  }
  return label;
}

void sizeLabel(vtkBillboardTextActor3D* label, int pixels, model::Adjust adj) {
  vtkTextProperty* p = label->GetTextProperty();
  p->SetFontSize(pixels);
  if (justifyByVtk(p, adj)) return;
  // Any other adj: anchored at the bottom left and moved by the fraction of
  // the text's extent that adj asks for.
  p->SetJustificationToLeft();
  p->SetVerticalJustificationToBottom();
  int box[4] = {0, 0, 0, 0};
  vtkTextRenderer* text = vtkTextRenderer::GetInstance();
  if (text == nullptr || label->GetInput() == nullptr ||
      !text->GetBoundingBox(p, label->GetInput(), box, 72)) {
    return;
  }
  const double w = box[1] - box[0] + 1;
  const double h = box[3] - box[2] + 1;
  // Huge adj values stay representable (a label far off screen).
  auto toPixels = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, -1e6, 1e6)));
  };
  int offset[2] = {toPixels(-adj.x * w), toPixels(-adj.y * h)};
  label->SetDisplayOffset(offset);
}

ShapeDrawing textDrawing(const model::TextSet& texts) {
  const std::string& fontFile = texts.fontFile();
  const int pixels = texts.fontSize();
  ShapeDrawing d;
  const std::vector<double>& at = texts.anchors();
  for (std::size_t i = 0; i < texts.texts().size(); ++i) {
    auto label = newLabel();
    label->SetInput(texts.texts()[i].c_str());
    label->SetPosition(at[3 * i], at[3 * i + 1], at[3 * i + 2]);
    vtkTextProperty* p = label->GetTextProperty();
    if (!fontFile.empty()) {
      p->SetFontFamily(VTK_FONT_FILE);
      p->SetFontFile(fontFile.c_str());
    }
    const model::Color& c = texts.colors()[i];
    p->SetColor(c.r, c.g, c.b);
    p->SetOpacity(c.a);
    sizeLabel(label, pixels, texts.adj());
    d.props.push_back(label);
  }
  // The labels outlive neither the drawing nor the texts.
  std::vector<vtkSmartPointer<vtkProp>> labels = d.props;
  const model::Adjust adj = texts.adj();
  d.scaleProps = [labels, pixels, adj](double scale) {
    for (const auto& prop : labels) {
      if (auto* label = vtkBillboardTextActor3D::SafeDownCast(prop)) {
        sizeLabel(label, static_cast<int>(pixels * scale + 0.5), adj);
      }
    }
  };
  return d;
}

}  // namespace vtk
}  // namespace rglvtk
