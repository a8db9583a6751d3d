#include "vtk/ShapeActors.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <string>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProp.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkTexture.h>
#include <vtkTypeInt32Array.h>
#include <vtkUniforms.h>

#include "model/Lighting.h"
#include "vtk/DrawStateActor.h"
#include "vtk/DirectMapper.h"
#include "vtk/GeometryDrawing.h"
#include "vtk/ShadingCode.h"

// VTK's polygon fragment-shader template (vtkPolyDataFS.glsl, exported by
// VTK's OpenGL2 library; VTK installs no header for it).
extern const char* vtkPolyDataFS;

namespace rglvtk {
namespace vtk {
namespace {

using model::FaceStyle;

// VTK's template with its "alpha <= 0: discard" test taken out, for opaque,
// untextured shapes, where alpha is 1 and the test never fires. A shader
// that may discard keeps llvmpipe from testing and writing depth early:
// without it 1e6 points render 10 % faster (inst/bench/RESULTS.md). Empty
// when the template is not the one this was written against: VTK's own is
// used then.
const std::string& opaqueFragmentTemplate() {
  static const std::string code = [] {
    std::string fs = vtkPolyDataFS != nullptr ? vtkPolyDataFS : "";
    const std::string tag = "//VTK::TCoord::Impl";
    const std::size_t at = fs.find(tag);
    if (at == std::string::npos || fs.find(tag, at + 1) != std::string::npos) return std::string();
    // The test that follows the tag, whatever the whitespace around it.
    std::size_t p = at + tag.size();
    for (const char* piece : {"if (gl_FragData[0].a <= 0.0)", "{", "discard;", "}"}) {
      while (p < fs.size() && std::isspace(static_cast<unsigned char>(fs[p]))) ++p;
      if (fs.compare(p, std::strlen(piece), piece) != 0) return std::string();
      p += std::strlen(piece);
    }
    fs.erase(at + tag.size(), p - (at + tag.size()));
    return fs;
  }();
  return code;
}

// One actor drawing one side (or both) of the faces.
struct SideActor {
  vtkSmartPointer<vtkActor> actor;
  // Outlines and points of one side only: VTK draws them as line and point
  // primitives, which OpenGL's face culling cannot reach, so the faces
  // turned the wrong way are left out here on the CPU before each render.
  bool cullOnCpu = false;
  bool wantFront = true;
  vtkSmartPointer<vtkPolyData> visible;  // the faces drawn, when cullOnCpu
  // The back faces' outlines or points of a lit shape, lit as OpenGL's
  // two-sided lighting lights the back of a face: with its normal turned
  // round. (VTK draws outlines and points as line and point primitives, which
  // have no back, so it cannot tell them apart itself.)
  bool flipNormals = false;
  std::vector<vtkIdType> visibleIds;
  bool visibleValid = false;
  // Drawn by vtk/DirectMapper (null: VTK's own mapper).
  vtkSmartPointer<DirectMapper> direct;
};

void applyMaterial(vtkProperty* p, const model::Material& m, const ShapeDrawing& d,
                   FaceStyle style) {
  const model::Color& c = d.uniformColor;
  p->SetColor(c.r, c.g, c.b);
  p->SetOpacity(d.scalars ? 1.0 : c.a);
  p->SetDiffuse(1.0);
  // VTK's ambient term would take the vertex colours; ours is added by
  // setLighting() instead.
  p->SetAmbient(0.0);
  if (m.lit) {
    p->LightingOn();
    p->SetSpecular(1.0);
    p->SetSpecularColor(m.specular.r, m.specular.g, m.specular.b);
    p->SetSpecularPower(m.shininess);
  } else {
    p->LightingOff();
    p->SetSpecular(0.0);
  }
  p->SetInterpolation(m.smooth ? VTK_GOURAUD : VTK_FLAT);
  p->SetPointSize(static_cast<float>(m.size));
  p->SetLineWidth(static_cast<float>(m.size));
  switch (style) {
    case FaceStyle::Line: p->SetRepresentationToWireframe(); break;
    case FaceStyle::Point: p->SetRepresentationToPoints(); break;
    default: p->SetRepresentationToSurface(); break;
  }
}

}  // namespace

struct ShapeActors::Impl {
  std::shared_ptr<const model::Shape> shape;
  ShapeDrawing drawing;
  std::vector<SideActor> sides;
  // The fragment-shader additions in force; the shader is rebuilt only when
  // they change.
  bool ambientShader = false;
  model::FogType fog = model::FogType::NoFog;
  // Lights the specular term is computed for (lit shapes only; empty:
  // none), true for a point light.
  std::vector<bool> specularLights;
  // Translucent lit shapes clamp their colour before it is blended, as
  // OpenGL does with any colour written to a fixed-point buffer. Depth
  // peeling blends in floating point and would let highlights brighter than
  // 1 shine through where drawing back to front (and RGL) saturates.
  bool clampColour = false;
  // Lit per vertex (vtk/ShadingCode.h's vertexLightingCode()); otherwise
  // a lit shape takes VTK's per-pixel lighting.
  bool vertexLit = false;
  // Drawn with opaqueFragmentTemplate().
  bool opaqueTemplate = false;
  bool shaderBuilt = false;

  // Back-to-front drawing of a translucent surface: the quads as built, and
  // the view the triangles were last ordered for.
  bool ordered = false;
  vtkSmartPointer<vtkCellArray> quads;
  vtkSmartPointer<vtkDataArray> faceNormals;  // the cells' normals as built
  bool orderValid = false;
  model::Vec3 orderedEye{0, 0, 0}, orderedTowards{0, 0, 0};
  bool orderedOrtho = false;

  void updateVisibleFaces(SideActor& side, const std::vector<vtkIdType>& ids);
  void setVertexUniforms(const ShapeActors::Lighting& lighting);
  void updateOrder(const model::Vec3& eye, const model::Vec3& towardsEye, bool orthographic);
  void updateShader(bool ambient, model::FogType fogType, const std::vector<bool>& lights);
};

// Appends to VTK's lighting code, where gl_FragData[0] holds the lit colour:
// the infinite-viewer specular term, the ambient term (see setLighting) and
// the fog of SPEC 6 (vtk/ShadingCode.h).
void ShapeActors::Impl::updateShader(bool ambient, model::FogType fogType,
                                     const std::vector<bool>& lights) {
  if (shaderBuilt && ambient == ambientShader && fogType == fog && lights == specularLights) {
    return;
  }
  shaderBuilt = true;
  std::string code = "//VTK::Light::Impl\n";
  const bool separate = (vertexLit || !lights.empty()) && drawing.texture;
  VertexLightingCode perVertex;
  if (vertexLit) {
    perVertex = vertexLightingCode(lights, drawing.scalars, !shape->material().smooth, separate);
    code = perVertex.fragmentImpl;
  } else {
    if (!lights.empty()) code += specularCode(lights, separate);
    if (ambient) code += "  gl_FragData[0].rgb += rglAmbient;\n";
  }
  code += fogCode(fogType);
  if (clampColour) code += "  gl_FragData[0] = clamp(gl_FragData[0], 0.0, 1.0);\n";
  for (auto& side : sides) {
    vtkShaderProperty* sp = side.actor->GetShaderProperty();
    sp->ClearAllFragmentShaderReplacements();  // VTK 9.1: the shader code too
    sp->ClearAllVertexShaderReplacements();
    if (opaqueTemplate) sp->SetFragmentShaderCode(opaqueFragmentTemplate().c_str());
    if (vertexLit) {
      sp->AddVertexShaderReplacement("//VTK::Light::Dec", true, perVertex.vertexDeclarations,
                                     false);
      sp->AddVertexShaderReplacement("//VTK::Light::Impl", true, perVertex.vertexImpl, false);
      sp->AddFragmentShaderReplacement("//VTK::Light::Dec", true,
                                       perVertex.fragmentDeclarations, false);
    }
    if (vertexLit || !lights.empty() || ambient || fogType != model::FogType::NoFog ||
        clampColour) {
      // VTK declares custom uniforms itself (//VTK::CustomUniforms::Dec).
      sp->AddFragmentShaderReplacement("//VTK::Light::Impl", true, code, false);
    }
    if (separate) {
      // After VTK's texture code, which takes the place of its tag.
      sp->AddFragmentShaderReplacement("//VTK::TCoord::Impl", true,
                                       "//VTK::TCoord::Impl\n"
                                       "  gl_FragData[0].rgb += rglSeparateSpecular;\n",
                                       false);
    }
  }
  ambientShader = ambient;
  fog = fogType;
  specularLights = lights;
}

ShapeActors::ShapeActors(std::shared_ptr<const model::Shape> shape, ShapeDrawing drawing)
    : impl_(std::make_unique<Impl>()) {
  impl_->shape = std::move(shape);
  impl_->drawing = std::move(drawing);
  const ShapeDrawing& d = impl_->drawing;
  const model::Material& m = impl_->shape->material();
  if (!d.data) return;  // props only

  // Which sides get an actor, drawn how, culling what.
  struct Side {
    FaceStyle style;
    bool cullFront;
    bool cullBack;
  };
  std::vector<Side> sides;
  const bool outlines = m.front == FaceStyle::Line || m.front == FaceStyle::Point;
  const bool hasNormals = d.data->GetPointData()->GetNormals() != nullptr ||
                          d.data->GetCellData()->GetNormals() != nullptr;
  if (!d.faces) {
    sides.push_back({FaceStyle::Fill, false, false});
  } else if (m.front == m.back && outlines && m.lit && hasNormals) {
    // Lit outlines or points of both sides: the back faces' first, with
    // their normals turned (SideActor::flipNormals), then the front faces',
    // which win where an edge of each meets.
    sides.push_back({m.back, true, false});
    sides.push_back({m.front, false, true});
  } else if (m.front == m.back) {
    if (m.front != FaceStyle::Cull) sides.push_back({m.front, false, false});
  } else {
    if (m.front != FaceStyle::Cull) sides.push_back({m.front, false, true});
    if (m.back != FaceStyle::Cull) sides.push_back({m.back, true, false});
  }

  // Which sides fill their buffers from the model directly; the others
  // need the cells on the data.
  auto cullsOnCpu = [](const Side& side) {
    return (side.cullFront || side.cullBack) && side.style != FaceStyle::Fill;
  };
  // RGLVTK_DIRECT_UPLOAD=0 draws through VTK's own mapper: the tests
  // compare the two pictures (test-direct-upload.R).
  const char* directEnv = std::getenv("RGLVTK_DIRECT_UPLOAD");
  const bool directAllowed = directEnv == nullptr || std::string(directEnv) != "0";
  const bool directOk = directAllowed && d.cellsDeferred && d.geometry && !d.makeMapper &&
                        !d.cellScalars && DirectMapper::canDraw(*d.geometry);
  bool needCells = !directOk;
  for (const Side& side : sides) needCells = needCells || cullsOnCpu(side);
  if (d.cellsDeferred && needCells) {
    addCells(d.data, *d.geometry);
    impl_->drawing.cellsDeferred = false;
  }

  // Imposters (spheres) and faces with a normal per face (flat meshes) have
  // no normal at their vertices: VTK lights them per pixel.
  impl_->vertexLit = m.lit && !d.pixelLighting && !d.makeMapper &&
                     d.data->GetPointData()->GetNormals() != nullptr && !d.cellScalars;
  for (const Side& side : sides) {
    SideActor sa;
    sa.cullOnCpu = cullsOnCpu(side);
    sa.wantFront = side.cullBack;
    vtkPolyData* input = d.data;
    if (sa.cullOnCpu) {
      sa.visible = vtkSmartPointer<vtkPolyData>::New();
      sa.visible->SetPoints(d.data->GetPoints());
      sa.visible->GetPointData()->ShallowCopy(d.data->GetPointData());
      sa.visible->SetPolys(vtkSmartPointer<vtkCellArray>::New());
      sa.flipNormals = m.lit && side.cullFront && !side.cullBack;
      vtkDataArray* normals = d.data->GetPointData()->GetNormals();
      if (sa.flipNormals && normals != nullptr) {
        vtkSmartPointer<vtkDataArray> turned;
        turned.TakeReference(normals->NewInstance());
        turned->DeepCopy(normals);
        turned->SetName(normals->GetName());
        for (vtkIdType t = 0; t < turned->GetNumberOfTuples(); ++t) {
          for (int c = 0; c < 3; ++c) turned->SetComponent(t, c, -turned->GetComponent(t, c));
        }
        sa.visible->GetPointData()->SetNormals(turned);
      }
      input = sa.visible;
    }
    vtkSmartPointer<vtkOpenGLPolyDataMapper> mapper;
    if (directOk && !sa.cullOnCpu) {
      sa.direct = vtkSmartPointer<DirectMapper>::New();
      sa.direct->setGeometry(d.geometry);
      mapper = sa.direct;
    } else {
      mapper = d.makeMapper ? d.makeMapper(input) : vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
    }
    mapper->SetInputData(input);
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarVisibility(d.scalars);
    if (d.scalars) {
      if (d.cellScalars) {
        mapper->SetScalarModeToUseCellData();
      } else {
        mapper->SetScalarModeToUsePointData();
      }
    }
    vtkSmartPointer<vtkActor> actor = makeActor(m.drawState);
    actor->SetMapper(mapper);
    applyMaterial(actor->GetProperty(), m, d, side.style);
    if (impl_->vertexLit) {
      // VTK hands the vertex shader the normals only when it interpolates;
      // flat shading is the `flat` colours of vertexLightingCode().
      actor->GetProperty()->SetInterpolation(VTK_GOURAUD);
      actor->GetProperty()->SetSpecular(0.0);
    }
    if (!sa.cullOnCpu) {
      actor->GetProperty()->SetFrontfaceCulling(side.cullFront);
      actor->GetProperty()->SetBackfaceCulling(side.cullBack);
    }
    if (d.texture) actor->SetTexture(d.texture);
    for (const auto& edit : d.geometryShaderEdits) {
      actor->GetShaderProperty()->AddGeometryShaderReplacement(edit.first, true, edit.second,
                                                               true);
    }
    sa.actor = actor;
    impl_->sides.push_back(std::move(sa));
  }
  impl_->opaqueTemplate = !d.makeMapper && !d.texture && !impl_->shape->translucent() &&
                          !opaqueFragmentTemplate().empty();
  impl_->clampColour = m.lit && impl_->shape->translucent();
  if (impl_->vertexLit) impl_->setVertexUniforms(ShapeActors::Lighting{});
  impl_->updateShader(false, model::FogType::NoFog, {});
}

ShapeActors::~ShapeActors() = default;

void ShapeActors::addTo(vtkRenderer* renderer) {
  for (auto& side : impl_->sides) renderer->AddActor(side.actor);
  for (auto& prop : impl_->drawing.props) renderer->AddViewProp(prop);
  for (auto& child : impl_->drawing.children) child->addTo(renderer);
}

void ShapeActors::removeFrom(vtkRenderer* renderer) {
  for (auto& side : impl_->sides) renderer->RemoveActor(side.actor);
  for (auto& prop : impl_->drawing.props) renderer->RemoveViewProp(prop);
  for (auto& child : impl_->drawing.children) child->removeFrom(renderer);
}

std::size_t ShapeActors::actorCount() const {
  std::size_t n = impl_->sides.size() + impl_->drawing.props.size();
  for (const auto& child : impl_->drawing.children) n += child->actorCount();
  return n;
}

bool ShapeActors::followsCamera() const {
  if (impl_->drawing.cameraUpdate) return true;
  for (const auto& child : impl_->drawing.children) {
    if (child->followsCamera()) return true;
  }
  return false;
}

void ShapeActors::updateForCamera(const model::SpriteCamera& camera) {
  if (impl_->drawing.cameraUpdate) impl_->drawing.cameraUpdate(camera);
  for (auto& child : impl_->drawing.children) child->updateForCamera(camera);
}

bool ShapeActors::needsOrderedTranslucency() const {
  for (const auto& child : impl_->drawing.children) {
    if (child->needsOrderedTranslucency()) return true;
  }
  const model::DrawState& st = impl_->shape->material().drawState;
  // Text labels are drawn as translucent geometry (vtk/TextLabels.h).
  const bool translucentDrawing =
      impl_->shape->translucent() || impl_->shape->kind() == model::ShapeKind::Texts;
  return translucentDrawing &&
         (!st.defaultBlend() || st.depthTest != model::DepthTest::Less || !st.depthMask);
}

bool ShapeActors::direct() const {
  if (impl_->sides.empty()) return false;
  for (const auto& side : impl_->sides) {
    if (!side.direct) return false;
  }
  return true;
}

std::size_t ShapeActors::bufferBytes() const {
  std::size_t n = 0;
  for (const auto& side : impl_->sides) {
    if (side.direct) n += side.direct->bufferBytes();
  }
  return n;
}

bool ShapeActors::translucent() const { return impl_->shape->translucent(); }

model::ShapeKind ShapeActors::kind() const { return impl_->shape->kind(); }

bool ShapeActors::orderable() const { return sortable() && !impl_->drawing.centreOrder; }

bool ShapeActors::sortable() const {
  const Impl& s = *impl_;
  if (!s.shape->translucent()) return false;
  if (!s.drawing.order && !s.drawing.farToNear) return false;
  if (s.drawing.cellScalars || s.sides.size() != 1 || s.sides[0].cullOnCpu) return false;
  return s.sides[0].actor->GetProperty()->GetRepresentation() == VTK_SURFACE;
}

void ShapeActors::setOrdered(bool ordered) {
  Impl& s = *impl_;
  if (ordered == s.ordered || (ordered && !sortable())) return;
  if (s.drawing.order) {
    s.drawing.order(ordered);  // sorted by the shape's own view update
    s.ordered = ordered;
    return;
  }
  if (DirectMapper* direct = s.sides[0].direct) {
    // The triangles go to the mapper's index buffer before each render.
    if (!ordered) direct->clearTriangles();
    s.orderValid = false;
    s.ordered = ordered;
    return;
  }
  vtkPolyData* data = s.drawing.data;
  if (ordered) {
    s.quads = data->GetPolys();
    // Normals per face follow their faces' triangles (updateOrder()).
    s.faceNormals = data->GetCellData()->GetNormals();
    s.orderValid = false;  // ordered before the next render
  } else {
    data->SetPolys(s.quads);
    s.quads = nullptr;
    if (s.faceNormals) data->GetCellData()->SetNormals(s.faceNormals);
    s.faceNormals = nullptr;
  }
  s.ordered = ordered;
}

void ShapeActors::Impl::updateOrder(const model::Vec3& eye, const model::Vec3& towardsEye,
                                    bool orthographic) {
  if (orderValid && eye == orderedEye && towardsEye == orderedTowards &&
      orthographic == orderedOrtho) {
    return;
  }
  if (DirectMapper* direct = sides[0].direct) {
    std::vector<std::uint32_t> triangles(3 * drawing.farToNearTriangles);
    drawing.farToNear(eye, towardsEye, orthographic,
                      reinterpret_cast<std::int32_t*>(triangles.data()));
    direct->setTriangles(std::move(triangles));
  } else {
    vtkNew<vtkTypeInt32Array> connectivity;
    connectivity->SetNumberOfValues(static_cast<vtkIdType>(3 * drawing.farToNearTriangles));
    drawing.farToNear(eye, towardsEye, orthographic, connectivity->GetPointer(0));
    vtkNew<vtkCellArray> cells;
    cells->SetData(3, connectivity);
    drawing.data->SetPolys(cells);
    if (faceNormals && drawing.faceVertices > 0) {
      // Independent faces: a triangle's first corner tells its face.
      const vtkIdType n = static_cast<vtkIdType>(drawing.farToNearTriangles);
      vtkNew<vtkFloatArray> normals;
      normals->SetName(faceNormals->GetName());
      normals->SetNumberOfComponents(3);
      normals->SetNumberOfTuples(n);
      const auto per = static_cast<vtkIdType>(drawing.faceVertices);
      for (vtkIdType t = 0; t < n; ++t) {
        normals->SetTuple(t, connectivity->GetValue(3 * t) / per, faceNormals);
      }
      drawing.data->GetCellData()->SetNormals(normals);
    }
  }
  orderValid = true;
  orderedEye = eye;
  orderedTowards = towardsEye;
  orderedOrtho = orthographic;
}

bool ShapeActors::marginText() const { return static_cast<bool>(impl_->drawing.marginUpdate); }

void ShapeActors::updateMargins(const model::MarginFrame& frame) {
  if (impl_->drawing.marginUpdate) impl_->drawing.marginUpdate(frame);
}

bool ShapeActors::needsViewUpdates() const {
  if (impl_->ordered || impl_->drawing.viewUpdate) return true;
  for (const auto& child : impl_->drawing.children) {
    if (child->needsViewUpdates()) return true;
  }
  for (const auto& side : impl_->sides) {
    if (side.cullOnCpu) return true;
  }
  return false;
}

void ShapeActors::updateForView(const model::Vec3& eye, const model::Vec3& towardsEye,
                                bool orthographic, const model::Vec3& up) {
  for (auto& child : impl_->drawing.children) {
    if (child->needsViewUpdates()) child->updateForView(eye, towardsEye, orthographic, up);
  }
  if (impl_->ordered && !impl_->drawing.order) {
    impl_->updateOrder(eye, towardsEye, orthographic);
    return;  // an ordered surface has one filled side: nothing to cull
  }
  if (impl_->drawing.viewUpdate) impl_->drawing.viewUpdate(towardsEye, up);
  bool culled = false;
  for (const auto& side : impl_->sides) culled = culled || side.cullOnCpu;
  if (!culled) return;
  vtkPolyData* data = impl_->drawing.data;
  vtkPoints* points = data->GetPoints();
  vtkCellArray* polys = data->GetPolys();
  std::vector<vtkIdType> front, back;
  front.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()));
  std::vector<double> corners;
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkIdType cell = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell) {
    corners.resize(static_cast<std::size_t>(3 * npts));
    for (vtkIdType k = 0; k < npts; ++k) points->GetPoint(pts[k], &corners[3 * k]);
    const model::Vec3 n = model::polygonNormal(corners.data(), static_cast<std::size_t>(npts));
    // The same test OpenGL makes on the projected winding, done in world
    // coordinates and double precision.
    const double* v = corners.data();
    const model::Vec3 view =
        orthographic ? towardsEye : model::Vec3{eye[0] - v[0], eye[1] - v[1], eye[2] - v[2]};
    (model::dot(n, view) > 0 ? front : back).push_back(cell);
  }
  for (auto& side : impl_->sides) {
    if (side.cullOnCpu) impl_->updateVisibleFaces(side, side.wantFront ? front : back);
  }
}

void ShapeActors::Impl::updateVisibleFaces(SideActor& side, const std::vector<vtkIdType>& ids) {
  if (side.visibleValid && ids == side.visibleIds) return;  // the view turned, the faces did not
  side.visibleIds = ids;
  side.visibleValid = true;
  vtkCellArray* all = drawing.data->GetPolys();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType f : ids) {
    all->GetCellAtId(f, cellPoints);
    cells->InsertNextCell(cellPoints);
  }
  side.visible->SetPolys(cells);
  // Cell data (flat colours, normals) for the faces kept, in their order.
  vtkCellData* allData = drawing.data->GetCellData();
  vtkCellData* kept = side.visible->GetCellData();
  kept->Initialize();
  vtkNew<vtkIdList> idList;
  idList->SetNumberOfIds(static_cast<vtkIdType>(ids.size()));
  for (std::size_t i = 0; i < ids.size(); ++i) idList->SetId(static_cast<vtkIdType>(i), ids[i]);
  for (int a = 0; a < allData->GetNumberOfArrays(); ++a) {
    vtkDataArray* source = allData->GetArray(a);
    vtkSmartPointer<vtkDataArray> subset;
    subset.TakeReference(source->NewInstance());
    subset->SetNumberOfComponents(source->GetNumberOfComponents());
    subset->SetNumberOfTuples(static_cast<vtkIdType>(ids.size()));  // GetTuples needs the room
    subset->SetName(source->GetName());
    source->GetTuples(idList, subset);
    if (side.flipNormals && source == allData->GetNormals()) {
      for (vtkIdType t = 0; t < subset->GetNumberOfTuples(); ++t) {
        for (int c = 0; c < 3; ++c) subset->SetComponent(t, c, -subset->GetComponent(t, c));
      }
    }
    kept->AddArray(subset);
  }
  if (allData->GetScalars() != nullptr) kept->SetActiveScalars(allData->GetScalars()->GetName());
  if (allData->GetNormals() != nullptr) kept->SetActiveNormals(allData->GetNormals()->GetName());
  side.visible->Modified();
}

// The vertex shader's uniforms of vertexLightingCode(); VTK's own light
// uniforms it reads are set by VTK.
void ShapeActors::Impl::setVertexUniforms(const ShapeActors::Lighting& lighting) {
  const model::Material& m = shape->material();
  const model::Color ambient = model::litMaterial(m, lighting.ambientSum).ambient;
  auto rgb = [](const model::Color& c) {
    return std::array<float, 3>{static_cast<float>(c.r), static_cast<float>(c.g),
                                static_cast<float>(c.b)};
  };
  for (auto& side : sides) {
    vtkUniforms* u = side.actor->GetShaderProperty()->GetVertexCustomUniforms();
    u->SetUniform3f("rglAmbient", rgb(ambient).data());
    u->SetUniform3f("rglMaterialSpecular", rgb(m.specular).data());
    u->SetUniformf("rglShininess", static_cast<float>(m.shininess));
    if (!drawing.scalars) u->SetUniform3f("rglBaseColor", rgb(drawing.uniformColor).data());
    for (std::size_t i = 0; i < lighting.specular.size(); ++i) {
      u->SetUniform3f(("rglLightSpecular" + std::to_string(i)).c_str(),
                      rgb(lighting.specular[i]).data());
    }
  }
}

void ShapeActors::setLighting(const Lighting& lighting) {
  for (auto& child : impl_->drawing.children) child->setLighting(lighting);
  const model::Material& m = impl_->shape->material();
  if (!m.lit || impl_->sides.empty()) return;
  if (impl_->vertexLit) {
    impl_->setVertexUniforms(lighting);
    std::vector<bool> kinds = lighting.positional;
    kinds.resize(lighting.specular.size(), false);
    // The vertex shader always adds the ambient term; recorded for
    // rgl.scene()$pipeline as the per-pixel path records its addition.
    const model::Color a = model::litMaterial(m, lighting.ambientSum).ambient;
    impl_->updateShader(a.r > 0 || a.g > 0 || a.b > 0, impl_->fog, kinds);
    return;
  }
  const model::Color ambient = model::litMaterial(m, lighting.ambientSum).ambient;
  const float term[3] = {static_cast<float>(ambient.r), static_cast<float>(ambient.g),
                         static_cast<float>(ambient.b)};
  const bool needed = term[0] > 0 || term[1] > 0 || term[2] > 0;
  // The default (no material ambient or emission) adds no ambient code.
  // Points and lines carry no normals: VTK's shader then has no normal for
  // the specular term to use, and keeps its own lighting.
  std::vector<bool> kinds;
  if (hasNormals() || imposters()) {
    kinds = lighting.positional;
    kinds.resize(lighting.specular.size(), false);
  }
  const std::size_t lights = kinds.size();
  impl_->updateShader(needed, impl_->fog, kinds);
  for (auto& side : impl_->sides) {
    vtkUniforms* u = side.actor->GetShaderProperty()->GetFragmentCustomUniforms();
    if (needed) u->SetUniform3f("rglAmbient", term);
    for (std::size_t i = 0; i < lights; ++i) {
      const model::Color& c = lighting.specular[i];
      const float rgb[3] = {static_cast<float>(c.r), static_cast<float>(c.g),
                            static_cast<float>(c.b)};
      u->SetUniform3f(("rglLightSpecular" + std::to_string(i)).c_str(), rgb);
    }
  }
}

void ShapeActors::setFog(model::FogType type, const model::Color& color) {
  for (auto& child : impl_->drawing.children) child->setFog(type, color);
  if (!impl_->shape->material().fog) type = model::FogType::NoFog;
  impl_->updateShader(impl_->ambientShader, type, impl_->specularLights);
  if (type == model::FogType::NoFog) return;
  const float c[3] = {static_cast<float>(color.r), static_cast<float>(color.g),
                      static_cast<float>(color.b)};
  for (auto& side : impl_->sides) {
    side.actor->GetShaderProperty()->GetFragmentCustomUniforms()->SetUniform3f("rglFogColor", c);
  }
}

void ShapeActors::setFogRange(double nearPlane, double farPlane, bool orthographic) {
  for (auto& child : impl_->drawing.children) child->setFogRange(nearPlane, farPlane, orthographic);
  if (impl_->fog == model::FogType::NoFog) return;
  for (auto& side : impl_->sides) {
    vtkUniforms* u = side.actor->GetShaderProperty()->GetFragmentCustomUniforms();
    u->SetUniformf("rglFogNear", static_cast<float>(nearPlane));
    u->SetUniformf("rglFogFar", static_cast<float>(farPlane));
    u->SetUniformf("rglFogOrtho", orthographic ? 1.0f : 0.0f);
  }
}

bool ShapeActors::fogged() const {
  for (const auto& child : impl_->drawing.children) {
    if (child->fogged()) return true;
  }
  return impl_->fog != model::FogType::NoFog;
}

bool ShapeActors::ambientShader() const { return impl_->ambientShader; }

bool ShapeActors::hasNormals() const {
  vtkPolyData* d = impl_->drawing.data;
  return d != nullptr &&
         (d->GetPointData()->GetNormals() != nullptr || d->GetCellData()->GetNormals() != nullptr);
}

void ShapeActors::setPixelScale(double scale) {
  for (auto& child : impl_->drawing.children) child->setPixelScale(scale);
  const double size = impl_->shape->material().size * scale;
  for (auto& side : impl_->sides) {
    side.actor->GetProperty()->SetPointSize(static_cast<float>(size));
    side.actor->GetProperty()->SetLineWidth(static_cast<float>(size));
  }
  if (impl_->drawing.scaleProps) impl_->drawing.scaleProps(scale);
}

void ShapeActors::setClippingPlanes(vtkPlaneCollection* planes) {
  for (auto& child : impl_->drawing.children) child->setClippingPlanes(planes);
  for (auto& side : impl_->sides) side.actor->GetMapper()->SetClippingPlanes(planes);
}

bool ShapeActors::imposters() const { return impl_->drawing.makeMapper != nullptr; }

bool ShapeActors::hasTextureCoordinates() const {
  vtkPolyData* d = impl_->drawing.data;
  return d != nullptr && d->GetPointData()->GetTCoords() != nullptr;
}

}  // namespace vtk
}  // namespace rglvtk
