#include "vtk/VectorExport.h"

#include <gl2ps.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <vtkActor.h>
#include <vtkPropCollection.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLGL2PSExporter.h>
#include <vtkOpenGLGL2PSHelper.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkUniforms.h>

#include "base/Interrupt.h"
#include "base/Messages.h"
#include "model/Lighting.h"
#include "model/geom.h"
#include "vtk/DirectMapper.h"
#include "vtk/RenderWindow.h"
#include "vtk/SceneRenderer.h"
#include "vtk/TextLabels.h"

namespace rglvtk {
namespace vtk {
namespace {

using model::Vec3;

Vec3 unit(const Vec3& v) {
  const double n = model::norm(v);
  return n > 0 ? model::scale(v, 1.0 / n) : Vec3{0, 0, 1};
}

// One primitive for GL2PS, in window coordinates (pixels, depth in [0, 1]).
struct Primitive {
  GLshort type;
  std::vector<GL2PSvertex> vertices;
  GLfloat width;
};

// How one actor's vertices are coloured.
struct Look {
  bool lit = false;
  model::LitMaterial material;
  double rgba[4] = {1, 1, 1, 1};  // the uniform colour
  bool flat = false;
};

// The projected points of one actor's data and what colours them.
struct Projected {
  std::vector<Vec3> eye;     // eye coordinates
  std::vector<Vec3> window;  // x, y in pixels, z depth
  std::vector<bool> clipped; // outside the depth range, or behind the eye
};

class Vectorizer {
 public:
  // The shapes of `renderer`, drawn in its viewport of a window of
  // width x height pixels.
  Vectorizer(vtkRenderer* renderer, int width, int height) {
    const double* vp = renderer->GetViewport();
    x0_ = vp[0] * width;
    y0_ = vp[1] * height;
    width_ = (vp[2] - vp[0]) * width;
    height_ = (vp[3] - vp[1]) * height;
    vtkCamera* camera = renderer->GetActiveCamera();
    modelView_->DeepCopy(camera->GetModelViewTransformMatrix());
    projection_->DeepCopy(
        camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1));
    vtkLightCollection* lights = renderer->GetLights();
    lights->InitTraversal();
    while (vtkLight* light = lights->GetNextItem()) {
      if (!light->GetSwitch()) continue;
      double p[3], f[3];
      light->GetPosition(p);
      light->GetFocalPoint(f);
      Vec3 towards = unit({p[0] - f[0], p[1] - f[1], p[2] - f[2]});
      if (light->LightTypeIsHeadlight()) {
        towards = {0, 0, 1};
      } else if (light->LightTypeIsSceneLight()) {
        towards = unit(rotate(towards));
      }  // camera lights: camera-light coordinates are eye coordinates
      const double* c = light->GetDiffuseColor();
      const double* sc = light->GetSpecularColor();
      const double i = light->GetIntensity();
      model::EyeLight eyeLight{towards, {c[0] * i, c[1] * i, c[2] * i, 1},
                               {sc[0] * i, sc[1] * i, sc[2] * i, 1}};
      if (light->GetPositional()) {
        // A point light (SubsceneRenderer's are scene lights): its eye position.
        const double w[4] = {p[0], p[1], p[2], 1.0};
        double e[4];
        modelView_->MultiplyPoint(w, e);
        eyeLight.positional = true;
        eyeLight.position = {e[0] / e[3], e[1] / e[3], e[2] / e[3]};
      }
      lights_.push_back(eyeLight);
    }
  }

  void add(vtkActor* actor) {
    vtkMapper* mapper = actor->GetMapper();
    vtkPolyData* data = mapper ? vtkPolyData::SafeDownCast(mapper->GetInput()) : nullptr;
    // A mapper that fills its buffers from the model has no cells to walk:
    // the same data with them.
    vtkSmartPointer<vtkPolyData> withCells;
    if (auto* direct = DirectMapper::SafeDownCast(mapper)) {
      withCells = direct->withCells();
      data = withCells;
    }
    if (data == nullptr || data->GetNumberOfPoints() == 0) return;
    vtkProperty* property = actor->GetProperty();
    Look look = lookOf(actor, property);
    const Projected pts = project(actor, data);

    // Colours: point or cell scalars as the mapper uses them, else uniform.
    vtkDataArray* pointColors = nullptr;
    vtkDataArray* cellColors = nullptr;
    if (mapper->GetScalarVisibility()) {
      if (mapper->GetScalarMode() == VTK_SCALAR_MODE_USE_CELL_DATA) {
        cellColors = data->GetCellData()->GetScalars();
      } else {
        pointColors = data->GetPointData()->GetScalars();
        if (pointColors == nullptr) cellColors = data->GetCellData()->GetScalars();
      }
    }
    vtkDataArray* pointNormals = look.flat ? nullptr : data->GetPointData()->GetNormals();
    vtkDataArray* cellNormals = data->GetCellData()->GetNormals();

    const float size = property->GetPointSize();
    const float lineWidth = property->GetLineWidth();
    const int representation = property->GetRepresentation();
    const bool cullBack = property->GetBackfaceCulling() != 0;
    const bool cullFront = property->GetFrontfaceCulling() != 0;

    // Cells are numbered verts, lines, polys, strips (cell data follows it).
    vtkIdType cellId = 0;
    auto base = [&](vtkIdType point, vtkIdType cell, double out[4]) {
      vtkDataArray* a = pointColors ? pointColors : cellColors;
      const vtkIdType at = pointColors ? point : cell;
      if (a == nullptr || at >= a->GetNumberOfTuples()) {
        std::copy(look.rgba, look.rgba + 4, out);
        return;
      }
      const double scale = a->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0 : 1.0;
      const int n = a->GetNumberOfComponents();
      for (int k = 0; k < 4; ++k) {
        out[k] = k < n ? a->GetComponent(at, k) * scale : 1.0;
      }
      if (n < 3) out[1] = out[2] = out[0];
    };
    // A vertex of a point or line: lit as if facing the viewer.
    auto plainVertex = [&](vtkIdType point, vtkIdType cell) {
      double rgba[4];
      base(point, cell, rgba);
      const std::size_t k = static_cast<std::size_t>(point);
      return vertex(pts.window[k], shade(look, pts.eye[k], {0, 0, 1}, rgba));
    };

    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    // Ctrl-C between cells: nothing is written yet (base/Interrupt.h).
    unsigned long step = 0;
    constexpr unsigned long kCheckEvery = 4096;
    vtkCellArray* verts = data->GetVerts();
    for (verts->InitTraversal(); verts->GetNextCell(npts, ids); ++cellId) {
      throwIfInterrupted(step, kCheckEvery);
      for (vtkIdType k = 0; k < npts; ++k) {
        if (pts.clipped[static_cast<std::size_t>(ids[k])]) continue;
        primitives_.push_back({GL2PS_POINT, {plainVertex(ids[k], cellId)}, size});
      }
    }
    vtkCellArray* lines = data->GetLines();
    for (lines->InitTraversal(); lines->GetNextCell(npts, ids); ++cellId) {
      throwIfInterrupted(step, kCheckEvery);
      for (vtkIdType k = 0; k + 1 < npts; ++k) {
        if (pts.clipped[static_cast<std::size_t>(ids[k])] ||
            pts.clipped[static_cast<std::size_t>(ids[k + 1])]) {
          continue;
        }
        primitives_.push_back(
            {GL2PS_LINE, {plainVertex(ids[k], cellId), plainVertex(ids[k + 1], cellId)},
             lineWidth});
      }
    }
    vtkCellArray* polys = data->GetPolys();
    std::vector<GL2PSvertex> corner;
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++cellId) {
      throwIfInterrupted(step, kCheckEvery);
      if (npts < 3) continue;
      bool clipped = false;
      for (vtkIdType k = 0; k < npts; ++k) clipped |= pts.clipped[static_cast<std::size_t>(ids[k])];
      if (clipped) continue;
      // Which side faces the viewer: counter-clockwise on the screen is the front.
      double area = 0;
      for (vtkIdType k = 0; k < npts; ++k) {
        const Vec3& a = pts.window[static_cast<std::size_t>(ids[k])];
        const Vec3& b = pts.window[static_cast<std::size_t>(ids[(k + 1) % npts])];
        area += a[0] * b[1] - b[0] * a[1];
      }
      const bool front = area > 0;
      if ((front && cullFront) || (!front && cullBack)) continue;
      // The face's normal in eye coordinates (Newell), turned to the viewer's side.
      Vec3 faceNormal{0, 0, 0};
      for (vtkIdType k = 0; k < npts; ++k) {
        const Vec3& a = pts.eye[static_cast<std::size_t>(ids[k])];
        const Vec3& b = pts.eye[static_cast<std::size_t>(ids[(k + 1) % npts])];
        faceNormal[0] += (a[1] - b[1]) * (a[2] + b[2]);
        faceNormal[1] += (a[2] - b[2]) * (a[0] + b[0]);
        faceNormal[2] += (a[0] - b[0]) * (a[1] + b[1]);
      }
      faceNormal = unit(faceNormal);
      corner.clear();
      for (vtkIdType k = 0; k < npts; ++k) {
        Vec3 n = faceNormal;
        if (pointNormals != nullptr) {
          n = unit(rotate(tupleOf(pointNormals, ids[k])));
        } else if (cellNormals != nullptr) {
          n = unit(rotate(tupleOf(cellNormals, cellId)));
        }
        if (pointNormals == nullptr && cellNormals == nullptr) {
          // VTK derives a normal facing the viewer for faces without normals.
          if (n[2] < 0) n = {-n[0], -n[1], -n[2]};
        } else if (!front) {
          n = {-n[0], -n[1], -n[2]};  // two-sided lighting
        }
        double rgba[4];
        base(ids[k], cellId, rgba);
        const std::size_t at = static_cast<std::size_t>(ids[k]);
        corner.push_back(vertex(pts.window[at], shade(look, pts.eye[at], n, rgba)));
      }
      if (representation == VTK_POINTS) {
        for (const GL2PSvertex& v : corner) primitives_.push_back({GL2PS_POINT, {v}, size});
      } else if (representation == VTK_WIREFRAME) {
        for (std::size_t k = 0; k < corner.size(); ++k) {
          primitives_.push_back(
              {GL2PS_LINE, {corner[k], corner[(k + 1) % corner.size()]}, lineWidth});
        }
      } else {
        for (std::size_t k = 1; k + 1 < corner.size(); ++k) {
          // Not the empty triangles of quads with two corners in one place
          // (a sphere mesh's poles): GL2PS's BSP takes a plane from them.
          if (sameCorner(corner[0], corner[k]) || sameCorner(corner[k], corner[k + 1]) ||
              sameCorner(corner[0], corner[k + 1])) {
            continue;
          }
          primitives_.push_back({GL2PS_TRIANGLE, {corner[0], corner[k], corner[k + 1]}, 0.0f});
        }
      }
    }
  }

  // The viewport in one colour, behind everything.
  void addBackground(const double rgb[3]) {
    GL2PSvertex v[4];
    const double x1 = x0_ + width_, y1 = y0_ + height_;
    const double xy[4][2] = {{x0_, y0_}, {x1, y0_}, {x1, y1}, {x0_, y1}};
    for (int k = 0; k < 4; ++k) {
      v[k] = vertex({xy[k][0], xy[k][1], 1.0}, {rgb[0], rgb[1], rgb[2], 1.0});
    }
    primitives_.push_back({GL2PS_TRIANGLE, {v[0], v[1], v[2]}, 0.0f});
    primitives_.push_back({GL2PS_TRIANGLE, {v[0], v[2], v[3]}, 0.0f});
  }

  // Into the page GL2PS is writing (between gl2psBeginPage and EndPage).
  void emit() {
    for (Primitive& p : primitives_) {
      gl2psAddPolyPrimitive(p.type, static_cast<GLshort>(p.vertices.size()), p.vertices.data(), 0,
                            0.0f, 0.0f, 0, 0, p.width, GL2PS_LINE_CAP_BUTT,
                            GL2PS_LINE_JOIN_MITER, 0);
    }
  }

 private:

  static Vec3 tupleOf(vtkDataArray* a, vtkIdType i) {
    double t[3] = {0, 0, 0};
    if (i < a->GetNumberOfTuples()) a->GetTuple(i, t);
    return {t[0], t[1], t[2]};
  }

  // Directions from world to eye coordinates (the camera is rigid).
  Vec3 rotate(const Vec3& v) const {
    Vec3 out{0, 0, 0};
    for (int r = 0; r < 3; ++r) {
      out[static_cast<std::size_t>(r)] = modelView_->GetElement(r, 0) * v[0] +
                                          modelView_->GetElement(r, 1) * v[1] +
                                          modelView_->GetElement(r, 2) * v[2];
    }
    return out;
  }

  Look lookOf(vtkActor* actor, vtkProperty* p) const {
    Look look;
    look.lit = p->GetLighting();
    look.flat = p->GetInterpolation() == VTK_FLAT;
    const double* c = p->GetColor();
    const double d = p->GetDiffuse();
    look.rgba[0] = c[0] * d;
    look.rgba[1] = c[1] * d;
    look.rgba[2] = c[2] * d;
    look.rgba[3] = p->GetOpacity();
    const double* s = p->GetSpecularColor();
    const double ks = p->GetSpecular();
    look.material.specular = {s[0] * ks, s[1] * ks, s[2] * ks, 1};
    look.material.shininess = p->GetSpecularPower();
    // The ambient and emission term ShapeActors adds in its fragment shader
    // (VTK has neither), when that code is in force.
    vtkShaderProperty* sp = actor->GetShaderProperty();
    bool ambientCode = false;
    for (int i = 0; sp != nullptr && i < sp->GetNumberOfShaderReplacements(); ++i) {
      std::string name, value;
      bool first = false, all = false;
      sp->GetNthShaderReplacement(i, name, first, value, all);
      ambientCode |= value.find("rglAmbient") != std::string::npos;
    }
    float a[3] = {0, 0, 0};
    if (ambientCode && sp->GetFragmentCustomUniforms()->GetUniform3f("rglAmbient", a)) {
      look.material.ambient = {a[0], a[1], a[2], 1};
    }
    return look;
  }

  Projected project(vtkActor* actor, vtkPolyData* data) const {
    vtkNew<vtkMatrix4x4> toEye;
    vtkMatrix4x4::Multiply4x4(modelView_, actor->GetMatrix(), toEye);
    const vtkIdType n = data->GetNumberOfPoints();
    Projected out;
    out.eye.resize(static_cast<std::size_t>(n));
    out.window.resize(static_cast<std::size_t>(n));
    out.clipped.resize(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) {
      double p[4] = {0, 0, 0, 1};
      data->GetPoint(i, p);
      double e[4], c[4];
      toEye->MultiplyPoint(p, e);
      projection_->MultiplyPoint(e, c);
      const std::size_t k = static_cast<std::size_t>(i);
      out.eye[k] = {e[0], e[1], e[2]};
      if (!(c[3] > 0)) {
        out.clipped[k] = true;
        continue;
      }
      const double z = c[2] / c[3];
      out.clipped[k] = z < -1.0 || z > 1.0 || !std::isfinite(z);
      out.window[k] = {x0_ + (c[0] / c[3] + 1.0) * 0.5 * width_,
                       y0_ + (c[1] / c[3] + 1.0) * 0.5 * height_,
                       (z + 1.0) * 0.5};
    }
    return out;
  }

  // The lighting the shapes are drawn with, per vertex (at `eye`, where
  // point lights shine from): the model's, seen along +z in eye coordinates
  // (an infinite viewer).
  std::array<double, 4> shade(const Look& look, const Vec3& eye, const Vec3& normal,
                              const double rgba[4]) const {
    if (!look.lit) return {rgba[0], rgba[1], rgba[2], rgba[3]};
    const model::Color c = model::lightPoint(eye, normal, {0, 0, 1},
                                              {rgba[0], rgba[1], rgba[2], rgba[3]},
                                              look.material, lights_);
    return {c.r, c.g, c.b, c.a};
  }

  static bool sameCorner(const GL2PSvertex& a, const GL2PSvertex& b) {
    return a.xyz[0] == b.xyz[0] && a.xyz[1] == b.xyz[1] && a.xyz[2] == b.xyz[2];
  }

  static GL2PSvertex vertex(const Vec3& window, const std::array<double, 4>& rgba) {
    GL2PSvertex v;
    for (int k = 0; k < 3; ++k) v.xyz[k] = static_cast<GLfloat>(window[static_cast<std::size_t>(k)]);
    for (int k = 0; k < 4; ++k) v.rgba[k] = static_cast<GLfloat>(rgba[static_cast<std::size_t>(k)]);
    return v;
  }

  // The viewport in window pixels.
  double x0_ = 0, y0_ = 0, width_ = 1, height_ = 1;
  vtkNew<vtkMatrix4x4> modelView_;
  vtkNew<vtkMatrix4x4> projection_;
  std::vector<model::EyeLight> lights_;
  std::vector<Primitive> primitives_;
};

}  // namespace

const char* vectorExtension(VectorFormat format) {
  switch (format) {
    case VectorFormat::Ps: return "ps";
    case VectorFormat::Eps: return "eps";
    case VectorFormat::Pdf: return "pdf";
    case VectorFormat::Tex: return "tex";
    case VectorFormat::Svg: return "svg";
  }
  throw std::invalid_argument("unknown vector format");
}

void exportVector(RenderWindow& window, const SceneRenderer& scene, const std::string& prefix,
                  VectorFormat format, bool text) {
  vtkRenderer* renderer = scene.renderer();
  int width = 0, height = 0;
  window.size(width, height);
  if (width <= 0 || height <= 0) throw std::runtime_error("the window has no pixels");

  // The shapes' primitives of every subscene, in drawing order, from the
  // frame as last rendered.
  std::vector<std::unique_ptr<Vectorizer>> subscenes;
  std::vector<vtkActor*> hidden;
  // Batched labels (vtk/TextLabels.h) are drawn as textured quads, which
  // GL2PS cannot write as text: for the export they are VTK's text actors,
  // which it can.
  struct TextProps {
    vtkRenderer* renderer;
    LabelProp* labels;
    std::vector<vtkSmartPointer<vtkProp>> actors;
  };
  std::vector<TextProps> textProps;
  for (vtkRenderer* r : scene.shapeRenderers()) {
    subscenes.push_back(std::make_unique<Vectorizer>(r, width, height));
    Vectorizer& shapes = *subscenes.back();
    // A subscene that clears its viewport shows its background colour.
    if (format == VectorFormat::Svg && !r->GetPreserveColorBuffer()) {
      shapes.addBackground(r->GetBackground());
    }
    // The actors added to the renderer itself: GetActors() would also list
    // the textured quads text actors draw with, which are not the text.
    vtkPropCollection* props = r->GetViewProps();
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp()) {
      if (auto* labels = LabelProp::SafeDownCast(prop)) {
        if (labels->GetVisibility()) textProps.push_back({r, labels, {}});
        continue;
      }
      vtkActor* actor = vtkActor::SafeDownCast(prop);
      if (actor == nullptr || !actor->GetVisibility()) continue;
      shapes.add(actor);
      hidden.push_back(actor);
    }
  }
  // Out of VTK's raster background while it exports; back whatever happens.
  struct Show {
    std::vector<vtkActor*>& actors;
    ~Show() {
      for (vtkActor* a : actors) a->VisibilityOn();
    }
  } show{hidden};
  for (vtkActor* a : hidden) a->VisibilityOff();
  struct Restore {
    std::vector<TextProps>& props;
    ~Restore() {
      for (TextProps& t : props) {
        for (auto& a : t.actors) t.renderer->RemoveViewProp(a);
        t.labels->VisibilityOn();
      }
    }
  } restore{textProps};
  for (TextProps& t : textProps) {
    t.labels->VisibilityOff();
    t.actors = t.labels->textActors();
    for (auto& a : t.actors) t.renderer->AddViewProp(a);
  }

  // Into the page while VTK's exporter captures its vector props (text).
  vtkNew<vtkCallbackCommand> inject;
  inject->SetClientData(&subscenes);
  inject->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    vtkOpenGLGL2PSHelper* gl2ps = vtkOpenGLGL2PSHelper::GetInstance();
    if (gl2ps == nullptr || gl2ps->GetActiveState() != vtkOpenGLGL2PSHelper::Capture) return;
    try {
      for (auto& shapes : *static_cast<std::vector<std::unique_ptr<Vectorizer>>*>(client)) {
        shapes->emit();
      }
    } catch (...) {
      pushMessage("adding the shapes to the vector graphics failed");
    }
  });
  const unsigned long tag = renderer->AddObserver(vtkCommand::EndEvent, inject);
  struct Unobserve {
    vtkRenderer* r;
    unsigned long tag;
    ~Unobserve() { r->RemoveObserver(tag); }
  } unobserve{renderer, tag};

  // The OpenGL2 exporter itself, not the factory's choice: it needs the
  // GL2PS helper that vtkRenderingGL2PSOpenGL2 registers (vtk/ModuleInit.cpp).
  vtkNew<vtkOpenGLGL2PSExporter> exporter;
  exporter->SetRenderWindow(window.vtkWindow());
  exporter->SetFilePrefix(prefix.c_str());
  switch (format) {
    case VectorFormat::Ps: exporter->SetFileFormatToPS(); break;
    case VectorFormat::Eps: exporter->SetFileFormatToEPS(); break;
    case VectorFormat::Pdf: exporter->SetFileFormatToPDF(); break;
    case VectorFormat::Tex: exporter->SetFileFormatToTeX(); break;
    case VectorFormat::Svg: exporter->SetFileFormatToSVG(); break;
  }
  exporter->SetTitle("rglvtk");
  exporter->CompressOff();           // the file has the name it was given
  // Back to front as classic RGL asked GL2PS: a BSP tree, which splits
  // faces that cross. GL2PS 1.4.2 turns the text of a BSP-sorted PDF into
  // streaks of lines (and VTK's text-as-path PDF code writes broken files),
  // so PDFs with text are sorted by each primitive's mean depth instead.
  if (format == VectorFormat::Pdf && text) {
    exporter->SetSortToSimple();
  } else {
    exporter->SetSortToBSP();
  }
  exporter->SetOcclusionCull(1);     // without what is hidden
  exporter->SetBestRoot(1);
  exporter->SetSimpleLineOffset(1);  // lines on faces stay visible
  exporter->SetSilent(1);            // GL2PS's own chatter would go to stderr
  exporter->SetText(text ? 1 : 0);
  exporter->SetTextAsPath(false);    // text stays text
  exporter->Write();
}

}  // namespace vtk
}  // namespace rglvtk
