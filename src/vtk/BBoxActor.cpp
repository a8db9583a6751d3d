#include "vtk/BBoxActor.h"

#include <cmath>
#include <memory>
#include <vector>

#include <vtkActor.h>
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

#include "model/Primitive.h"
#include "base/Messages.h"
#include "vtk/ShapeActors.h"
#include "vtk/TextLabels.h"

namespace rglvtk {
namespace vtk {

struct BBoxActor::Impl {
  model::BBoxDecoration deco;
  std::string fontFile;
  int fontSize = 14;
  model::Bounds box;
  // The faces are a quads shape of the decoration's material, drawn by the
  // shape actors (so the box is lit, emissive and fogged like any shape),
  // built again when the box changes.
  std::unique_ptr<ShapeActors> faces;
  ShapeActors::Lighting lighting;
  model::FogType fog = model::FogType::NoFog;
  model::Color fogColor{0, 0, 0, 1};
  vtkSmartPointer<vtkActor> ticks;
  vtkSmartPointer<vtkPolyData> tickData;
  // The tick labels, one prop for all (vtk/TextLabels.h); rgl's style
  // adjusts each axis's labels by the direction of its ticks on the screen,
  // so it has one prop per axis (labels is the x axis's).
  vtkSmartPointer<LabelProp> labels = vtkSmartPointer<LabelProp>::New();
  std::array<vtkSmartPointer<LabelProp>, 2> moreLabels{
      {vtkSmartPointer<LabelProp>::New(), vtkSmartPointer<LabelProp>::New()}};
  std::array<model::Adjust, 3> labelAdj{};
  model::RglEdgeChoice rglChoice;
  vtkRenderer* renderer = nullptr;
  std::array<std::vector<model::Tick>, 3> axisTicks;
  std::array<std::array<int, 2>, 3> edges{};
  bool edgesValid = false;
  // The faces drawn: those whose inside the view direction sees.
  std::array<bool, 6> faceSet{};
  bool facesValid = false;

  void buildFaces();
  // The faces' own view updates (lit outlines of both sides are drawn by two
  // actors that keep the faces turned their way, see ShapeActors).
  void updateFacesForView(const model::Vec3& eye, const model::Vec3& towardsEye,
                          const EyeAxes& axes) {
    if (faces && faces->needsViewUpdates()) {
      faces->updateForView(eye, towardsEye, axes.orthographic, axes.up);
    }
  }
  void buildTicks();
  void buildRglTicks();
  void setLabels(const std::vector<std::pair<model::Vec3, std::string>>& wanted);
  void setLabelsOf(LabelProp* prop, const std::vector<std::pair<model::Vec3, std::string>>& wanted,
                   model::Adjust adj);
};

BBoxActor::BBoxActor(const model::BBoxDecoration& decoration, const std::string& fontFile,
                     int fontSize)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.deco = decoration;
  s.fontFile = fontFile;
  s.fontSize = fontSize;
  for (auto& e : s.edges) e = {-1, -1};

  const model::Material& m = s.deco.material;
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
  if (impl_->faces) impl_->faces->addTo(renderer);
  renderer->AddActor(impl_->ticks);
  renderer->AddViewProp(impl_->labels);
  for (auto& p : impl_->moreLabels) renderer->AddViewProp(p);
}

void BBoxActor::removeFrom(vtkRenderer* renderer) {
  if (impl_->faces) impl_->faces->removeFrom(renderer);
  renderer->RemoveActor(impl_->ticks);
  renderer->RemoveViewProp(impl_->labels);
  for (auto& p : impl_->moreLabels) renderer->RemoveViewProp(p);
  impl_->renderer = nullptr;
}

void BBoxActor::Impl::buildFaces() {
  if (faces && renderer) faces->removeFrom(renderer);
  faces.reset();
  if (box.empty) return;
  // Counter-clockwise seen from outside; only the far faces, chosen by the
  // view direction (updateForView), are built.
  std::vector<double> x, y, z;
  for (int a = 0; a < 3; ++a) {
    for (int side = 0; side < 2; ++side) {
      if (!faceSet[2 * a + side]) continue;
      for (int k : model::boxFace(a, side)) {
        const model::Vec3 c = model::boxCorner(box, k);
        x.push_back(c[0]);
        y.push_back(c[1]);
        z.push_back(c[2]);
      }
    }
  }
  model::ColorSpec colors;
  colors.colors = {deco.boxColor};
  colors.alphas = {deco.boxColor.a};
  if (x.empty()) return;
  model::Material m = deco.material;
  if (!deco.rglStyle) {
    m.front = model::FaceStyle::Fill;
    m.back = model::FaceStyle::Fill;
  }
  auto shape = std::make_shared<const model::PrimitiveShape>(model::PrimitiveShape::fromCoordinates(
      model::ShapeKind::Quads, x.data(), y.data(), z.data(), x.size(), colors, m));
  faces = makeShapeActors(shape, model::Quality{});
  faces->setLighting(lighting);
  faces->setFog(fog, fogColor);
  if (renderer) faces->addTo(renderer);
}

void BBoxActor::setLighting(const ShapeActors::Lighting& lighting) {
  impl_->lighting = lighting;
  if (impl_->faces) impl_->faces->setLighting(lighting);
}

void BBoxActor::setFog(model::FogType type, const model::Color& color) {
  impl_->fog = type;
  impl_->fogColor = color;
  if (impl_->faces) impl_->faces->setFog(type, color);
}

void BBoxActor::setFogRange(double nearPlane, double farPlane, bool orthographic) {
  if (impl_->faces) impl_->faces->setFogRange(nearPlane, farPlane, orthographic);
}

bool BBoxActor::translucent() const { return impl_->deco.boxColor.a < 1.0; }

void BBoxActor::setBox(const model::Bounds& box) {
  Impl& s = *impl_;
  const bool same = !box.empty && !s.box.empty && box.lo == s.box.lo && box.hi == s.box.hi;
  if (same) return;
  s.box = box;
  s.edgesValid = false;
  s.facesValid = false;
  s.ticks->SetVisibility(!box.empty);
  s.buildFaces();
  if (box.empty) {
    s.setLabels({});
    for (auto& p : s.moreLabels) s.setLabelsOf(p, {}, {0.5, 0.5});
    return;
  }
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
  setLabelsOf(labels, wanted, {0.5, 0.5});  // centred on the point beyond the tick
}

void BBoxActor::Impl::setLabelsOf(LabelProp* prop,
                                  const std::vector<std::pair<model::Vec3, std::string>>& wanted,
                                  model::Adjust adj) {
  // The label prop reads the arrays in place: they live as long as it uses them.
  struct Arrays {
    std::vector<double> anchors;
    std::vector<std::string> texts;
    std::vector<model::Color> colors;
  };
  auto arrays = std::make_shared<Arrays>();
  arrays->anchors.reserve(3 * wanted.size());
  arrays->texts.reserve(wanted.size());
  for (const auto& w : wanted) {
    arrays->anchors.insert(arrays->anchors.end(), {w.first[0], w.first[1], w.first[2]});
    arrays->texts.push_back(w.second);
  }
  // Opaque whatever the ticks' alpha, as the labels have always been drawn.
  model::Color color = deco.tickColor;
  color.a = 1.0;
  arrays->colors.assign(wanted.size(), color);
  LabelSource source;
  source.anchors = arrays->anchors.data();
  source.texts = arrays->texts.data();
  source.colors = arrays->colors.data();
  source.count = wanted.size();
  source.owner = arrays;
  LabelStyle style;
  style.fontFile = fontFile;
  style.pixels = fontSize;
  style.adj = adj;
  prop->setLabels(source, style);
}

namespace {

// rgl's horizontal adjustment of an axis's labels: 0.5 when its ticks point
// mostly up or down the screen, towards 0 (or 1) as they point right (left).
model::Adjust rglLabelAdjust(const model::RglEdgeChoice& choice, int axis,
                             const BBoxActor::EyeAxes& eye) {
  model::Adjust adj{0.5, 0.5};
  const int j = choice.edge[axis];
  if (j < 0) return adj;
  const model::RglEdge& e = model::rglAxisEdges(axis)[static_cast<std::size_t>(j)];
  const double sx = e.tickSign * eye.right[e.tickAxis];
  const double sy = e.tickSign * eye.up[e.tickAxis];
  if (std::fabs(sx) > std::fabs(sy)) {
    adj.x = std::fabs(sy) / std::fabs(sx) / 2;
    if (sx < 0) adj.x = 1 - adj.x;
  }
  return adj;
}

}  // namespace

void BBoxActor::Impl::buildRglTicks() {
  // As rgl 1.x's bbox draws them: from the chosen edge's first corner, a
  // tick of the axis's mark length along the edge's tick direction, the
  // label twice as far out, adjusted by where that direction points on the
  // screen (mostly sideways: away from the box; mostly up or down: centred).
  const model::Vec3 marks = model::markLengths(deco, box);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  LabelProp* props[3] = {labels, moreLabels[0], moreLabels[1]};
  for (int a = 0; a < 3; ++a) {
    std::vector<std::pair<model::Vec3, std::string>> wanted;
    const model::Adjust adj = labelAdj[a];
    const int j = rglChoice.edge[a];
    if (j >= 0) {
      const model::RglEdge& e = model::rglAxisEdges(a)[static_cast<std::size_t>(j)];
      model::Vec3 dir{0, 0, 0};
      dir[e.tickAxis] = e.tickSign * marks[e.tickAxis];
      const model::Vec3 base = model::boxCorner(box, e.from);
      for (const model::Tick& t : axisTicks[a]) {
        model::Vec3 p = base;
        p[a] = t.value;
        const model::Vec3 q = model::add(p, dir);
        const vtkIdType ids[2] = {points->InsertNextPoint(p[0], p[1], p[2]),
                                  points->InsertNextPoint(q[0], q[1], q[2])};
        lines->InsertNextCell(2, ids);
        wanted.push_back({model::add(p, model::scale(dir, 2)), t.label});
      }
    }
    setLabelsOf(props[a], wanted, adj);
  }
  tickData->SetPoints(points);
  tickData->SetLines(lines);
  tickData->Modified();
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
                              const EyeAxes& axes) {
  Impl& s = *impl_;
  if (s.box.empty) return;
  if (s.deco.rglStyle) {
    const model::RglEdgeChoice choice =
        model::chooseRglEdges(s.box, axes.depth, axes.right, s.deco.expand,
                              s.deco.drawFront);
    if (!s.facesValid || choice.drawnFaces != s.faceSet) {
      s.faceSet = choice.drawnFaces;
      s.facesValid = true;
      s.buildFaces();
    }
    s.updateFacesForView(eye, towardsEye, axes);
    // The labels' adjustment follows the view even when the edges do not;
    // the ticks are built again only when either changes.
    std::array<model::Adjust, 3> adj{};
    for (int a = 0; a < 3; ++a) adj[a] = rglLabelAdjust(choice, a, axes);
    bool same = s.edgesValid && choice.edge == s.rglChoice.edge;
    for (int a = 0; a < 3 && same; ++a) {
      same = std::fabs(adj[a].x - s.labelAdj[a].x) < 1e-3;
    }
    if (same) return;
    s.rglChoice = choice;
    s.labelAdj = adj;
    s.edgesValid = true;
    s.buildRglTicks();
    return;
  }
  // As RGL draws it, in perspective too: the faces and edges the view
  // direction sees (with the eye inside the box's slab along an axis, both
  // faces of that axis would be far faces for the eye point; RGL draws one).
  const model::EdgeChoice choice = model::chooseEdges(s.box, eye, true, towardsEye);
  if (!s.facesValid || choice.visibleFaces != s.faceSet) {
    s.faceSet = choice.visibleFaces;
    s.facesValid = true;
    s.buildFaces();
  }
  s.updateFacesForView(eye, towardsEye, axes);
  if (s.edgesValid && choice.axisEdge == s.edges) return;  // same edges: nothing to redo
  s.edges = choice.axisEdge;
  s.edgesValid = true;
  s.buildTicks();
}

bool BBoxActor::marginFrame(model::MarginFrame* out) const {
  const Impl& s = *impl_;
  if (!s.deco.rglStyle || !s.edgesValid || s.box.empty) return false;
  *out = model::marginFrame(s.deco, s.box, s.rglChoice);
  return true;
}

void BBoxActor::setPixelScale(double scale) {
  Impl& s = *impl_;
  s.ticks->GetProperty()->SetLineWidth(static_cast<float>(s.deco.material.size * scale));
  s.labels->setPixelScale(scale);
  for (auto& p : s.moreLabels) p->setPixelScale(scale);
}


}  // namespace vtk
}  // namespace rglvtk
