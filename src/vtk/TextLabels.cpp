#include "vtk/TextLabels.h"

#include <vtkBillboardTextActor3D.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>

namespace rglvtk {
namespace vtk {

ShapeDrawing textDrawing(const model::TextSet& texts, const std::string& fontFile, int pixels) {
  ShapeDrawing d;
  const std::vector<double>& at = texts.anchors();
  for (std::size_t i = 0; i < texts.texts().size(); ++i) {
    auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    label->SetInput(texts.texts()[i].c_str());
    label->SetPosition(at[3 * i], at[3 * i + 1], at[3 * i + 2]);
    vtkTextProperty* p = label->GetTextProperty();
    if (!fontFile.empty()) {
      p->SetFontFamily(VTK_FONT_FILE);
      p->SetFontFile(fontFile.c_str());
    }
    p->SetFontSize(pixels);
    const model::Color& c = texts.colors()[i];
    p->SetColor(c.r, c.g, c.b);
    p->SetOpacity(c.a);
    p->SetVerticalJustificationToCentered();
    switch (texts.justify()) {
      case model::Justify::Left: p->SetJustificationToLeft(); break;
      case model::Justify::Right: p->SetJustificationToRight(); break;
      default: p->SetJustificationToCentered(); break;
    }
    d.props.push_back(label);
  }
  return d;
}

}  // namespace vtk
}  // namespace rglvtk
