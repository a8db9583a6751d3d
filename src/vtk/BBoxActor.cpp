#include "vtk/BBoxActor.h"

#include <cmath>
#include <vector>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>

#include "vtk/Messages.h"

namespace rglvtk {
namespace vtk {

struct BBoxActor::Impl {
  model::BBoxDecoration deco;
  std::string fontFile;
  int fontSize = 14;
  model::Bounds box;
  vtkSmartPointer<vtkActor> faces;
  vtkSmartPointer<vtkPolyData> faceData;
  vtkSmartPointer<vtkActor> ticks;
  vtkSmartPointer<vtkPolyData> tickData;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> labels;
  vtkRenderer* renderer = nullptr;
  std::array<std::vector<model::Tick>, 3> axisTicks;
  std::array<std::array<int, 2>, 3> edges{};
  bool edgesValid = false;

  void buildFaces();
  void buildTicks();
  void setLabels(const std::vector<std::pair<model::Vec3, std::string>>& wanted);
};

BBoxActor::BBoxActor(const model::BBoxDecoration& decoration, const std::string& fontFile,
                     int fontSize)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.deco = decoration;
  s.fontFile = fontFile;
  s.fontSize = fontSize;
  for (auto& e : s.edges) e = {-1, -1};

  s.faceData = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPolyDataMapper> faceMapper;
  faceMapper->SetInputData(s.faceData);
  faceMapper->ScalarVisibilityOff();
  s.faces = vtkSmartPointer<vtkActor>::New();
  s.faces->SetMapper(faceMapper);
  vtkProperty* p = s.faces->GetProperty();
  const model::Color& c = s.deco.boxColor;
  p->SetColor(c.r, c.g, c.b);
  p->SetOpacity(c.a);
  p->SetAmbient(0.0);
  p->SetDiffuse(1.0);
  const model::Material& m = s.deco.material;
  p->SetLighting(m.lit);
  p->SetSpecular(m.lit ? 1.0 : 0.0);
  p->SetSpecularColor(m.specular.r, m.specular.g, m.specular.b);
  p->SetSpecularPower(m.shininess);
  // Only the inside of the far faces: cull those turned to the viewer.
  p->FrontfaceCullingOn();

  s.tickData = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPolyDataMapper> tickMapper;
  tickMapper->SetInputData(s.tickData);
  tickMapper->ScalarVisibilityOff();
  s.ticks = vtkSmartPointer<vtkActor>::New();
  s.ticks->SetMapper(tickMapper);
  const model::Color& t = s.deco.tickColor;
  s.ticks->GetProperty()->SetColor(t.r, t.g, t.b);
  s.ticks->GetProperty()->SetOpacity(t.a);
  s.ticks->GetProperty()->LightingOff();
  s.ticks->GetProperty()->SetLineWidth(static_cast<float>(m.size));
}

BBoxActor::~BBoxActor() = default;

void BBoxActor::addTo(vtkRenderer* renderer) {
  impl_->renderer = renderer;
  renderer->AddActor(impl_->faces);
  renderer->AddActor(impl_->ticks);
  for (auto& l : impl_->labels) renderer->AddViewProp(l);
}

void BBoxActor::removeFrom(vtkRenderer* renderer) {
  renderer->RemoveActor(impl_->faces);
  renderer->RemoveActor(impl_->ticks);
  for (auto& l : impl_->labels) renderer->RemoveViewProp(l);
  impl_->renderer = nullptr;
}

void BBoxActor::Impl::buildFaces() {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int k = 0; k < 8; ++k) {
    const model::Vec3 c = model::boxCorner(box, k);
    points->InsertNextPoint(c[0], c[1], c[2]);
  }
  // Counter-clockwise seen from outside, with outward normals.
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  for (int a = 0; a < 3; ++a) {
    for (int side = 0; side < 2; ++side) {
      const std::array<int, 4> face = model::boxFace(a, side);
      const vtkIdType q[4] = {face[0], face[1], face[2], face[3]};
      quads->InsertNextCell(4, q);
      float n[3] = {0, 0, 0};
      n[a] = side ? 1.0f : -1.0f;
      normals->InsertNextTypedTuple(n);
    }
  }
  faceData->SetPoints(points);
  faceData->SetPolys(quads);
  faceData->GetCellData()->SetNormals(normals);
  faceData->Modified();
}

void BBoxActor::setBox(const model::Bounds& box) {
  Impl& s = *impl_;
  const bool same = !box.empty && !s.box.empty && box.lo == s.box.lo && box.hi == s.box.hi;
  if (same) return;
  s.box = box;
  s.edgesValid = false;
  s.faces->SetVisibility(!box.empty);
  s.ticks->SetVisibility(!box.empty);
  if (box.empty) {
    s.setLabels({});
    return;
  }
  s.buildFaces();
  for (int a = 0; a < 3; ++a) {
    bool capped = false;
    s.axisTicks[a] = model::ticksFor(s.deco.axes[a], box.lo[a], box.hi[a], &capped);
    if (capped) {
      pushMessage(std::string("bbox: the ") + "xyz"[a] +
                  " unit asks for more than " + std::to_string(model::kMaxTicks) +
                  " ticks; using len ticks instead");
    }
  }
}

void BBoxActor::Impl::setLabels(const std::vector<std::pair<model::Vec3, std::string>>& wanted) {
  while (labels.size() > wanted.size()) {
    if (renderer) renderer->RemoveViewProp(labels.back());
    labels.pop_back();
  }
  while (labels.size() < wanted.size()) {
    auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    vtkTextProperty* p = label->GetTextProperty();
    if (!fontFile.empty()) {
      p->SetFontFamily(VTK_FONT_FILE);
      p->SetFontFile(fontFile.c_str());
    }
    p->SetFontSize(fontSize);
    p->SetColor(deco.tickColor.r, deco.tickColor.g, deco.tickColor.b);
    p->SetJustificationToCentered();
    p->SetVerticalJustificationToCentered();
    if (renderer) renderer->AddViewProp(label);
    labels.push_back(label);
  }
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    const model::Vec3& at = wanted[i].first;
    labels[i]->SetPosition(at[0], at[1], at[2]);
    labels[i]->SetInput(wanted[i].second.c_str());
  }
}

void BBoxActor::Impl::buildTicks() {
  const double length = model::tickLength(deco, box);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  std::vector<std::pair<model::Vec3, std::string>> wanted;
  const double diagonal = std::sqrt(0.5);
  for (int a = 0; a < 3; ++a) {
    const auto& e = edges[a];
    if (e[0] < 0) continue;
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    // Away from the box, diagonally between the two faces meeting at the edge.
    model::Vec3 out{0, 0, 0};
    out[b] = (e[0] >> b & 1) ? diagonal : -diagonal;
    out[c] = (e[0] >> c & 1) ? diagonal : -diagonal;
    const model::Vec3 base = model::boxCorner(box, e[0]);
    for (const model::Tick& t : axisTicks[a]) {
      model::Vec3 p = base;
      p[a] = t.value;
      const model::Vec3 q = model::add(p, model::scale(out, length));
      const vtkIdType ids[2] = {points->InsertNextPoint(p[0], p[1], p[2]),
                                points->InsertNextPoint(q[0], q[1], q[2])};
      lines->InsertNextCell(2, ids);
      wanted.push_back({model::add(p, model::scale(out, 2.5 * length)), t.label});
    }
  }
  tickData->SetPoints(points);
  tickData->SetLines(lines);
  tickData->Modified();
  setLabels(wanted);
}

void BBoxActor::updateForView(const model::Vec3& eye, const model::Vec3& towardsEye,
                              bool orthographic) {
  Impl& s = *impl_;
  if (s.box.empty) return;
  const model::EdgeChoice choice = model::chooseEdges(s.box, eye, orthographic, towardsEye);
  if (s.edgesValid && choice.axisEdge == s.edges) return;  // same edges: nothing to redo
  s.edges = choice.axisEdge;
  s.edgesValid = true;
  s.buildTicks();
}

void BBoxActor::setPixelScale(double scale) {
  Impl& s = *impl_;
  s.ticks->GetProperty()->SetLineWidth(static_cast<float>(s.deco.material.size * scale));
  for (auto& l : s.labels) {
    l->GetTextProperty()->SetFontSize(static_cast<int>(s.fontSize * scale + 0.5));
  }
}


}  // namespace vtk
}  // namespace rglvtk
