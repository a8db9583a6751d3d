#include "vtk/DirectMapper.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <utility>

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkMatrix3x3.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLCamera.h>
#include <vtkOpenGLHelper.h>
#include <vtkOpenGLIndexBufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>
#include <vtk_glew.h>

#include "vtk/DirectBuffers.h"
#include "vtk/GeometryDrawing.h"
#include "vtk/PointCulling.h"

namespace rglvtk {
namespace vtk {

vtkStandardNewMacro(DirectMapper);

namespace {

using model::DrawnGeometry;

DirectBufferGroup* groupOf(vtkOpenGLVertexBufferObjectGroup* g) {
  return static_cast<DirectBufferGroup*>(g);
}

// VTK's rule (vtkOpenGLVertexBufferObject, AUTO_SHIFT_SCALE): shift and
// scale the points into the unit cube when they are far from the origin for
// their size, or their size is far from 1, so that single precision keeps
// their differences.
bool wantsShiftScale(const double lo[3], const double hi[3]) {
  double diag2 = 0, dist2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double delta = hi[k] - lo[k];
    diag2 += delta * delta;
    const double centre = 0.5 * (hi[k] + lo[k]);
    dist2 += centre * centre;
  }
  return (diag2 > 0 && (std::fabs(dist2) / diag2 > 1.0e6 || std::fabs(std::log10(diag2)) > 3.0)) ||
         (diag2 == 0 && dist2 > 1.0e6);
}

// Whether two vertices are at one place (VTK leaves such triangles out).
bool samePlace(const double* xyz, std::uint32_t a, std::uint32_t b) {
  const double* p = xyz + 3 * static_cast<std::size_t>(a);
  const double* q = xyz + 3 * static_cast<std::size_t>(b);
  return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

// Vertices (or indices) per draw call of a large shape. llvmpipe sorts each
// draw's primitives into screen tiles on this thread while its own threads
// rasterise the tiles sorted before, and it keeps sorting ahead without
// bound: one draw of 1e7 points held 40-70 bytes a point of tile lists at
// once (about 125 bytes a point queued). In pieces, each followed by a
// fence, with at most one piece ahead of the rasteriser, that memory stays
// a few megabytes whatever the shape's size and the threads still overlap
// (1e7 points: 50 bytes a point peak with pieces of 2^18, 39 with 2^15,
// 38 with 2^13).
constexpr GLsizei kDrawPiece = 1 << 15;
// Points in smaller pieces: a piece's tile lists are then still in the
// cache when the rasteriser threads read them. A frame of 1e6 one-pixel
// points took about 370 ms of CPU with pieces of 2^15, 300 with 2^13 and
// 290 with 2^12 (8 runs each, medians); below that the fences begin to cost
// what the cache saves. Surfaces measured no faster (within the noise) and
// keep 2^15.
constexpr GLsizei kPointPiece = 1 << 13;

void drawInPieces(GLenum mode, GLsizei count, bool linear, GLuint last,
                  vtkOpenGLIndexBufferObject* ibo) {
  // Whole primitives in each piece.
  const GLsizei per = mode == GL_TRIANGLES ? 3 : mode == GL_LINES ? 2 : 1;
  const GLsizei piece = mode == GL_POINTS ? kPointPiece : kDrawPiece / per * per;
  if (!linear) ibo->Bind();
  GLsync ahead = nullptr;
  for (GLsizei first = 0; first < count; first += piece) {
    const GLsizei n = std::min(piece, count - first);
    if (linear) {
      glDrawArrays(mode, first, n);
    } else {
      glDrawRangeElements(mode, 0, last, n, GL_UNSIGNED_INT,
                          reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) *
                                                        sizeof(GLuint)));
    }
    if (first + n >= count) break;
    GLsync mark = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    if (ahead != nullptr) {
      while (glClientWaitSync(ahead, GL_SYNC_FLUSH_COMMANDS_BIT, 1000000000) == GL_TIMEOUT_EXPIRED) {
      }
      glDeleteSync(ahead);
    }
    ahead = mark;
  }
  if (ahead != nullptr) glDeleteSync(ahead);
  if (!linear) ibo->Release();
}

}  // namespace

DirectMapper::DirectMapper() {
  // Attributes set by name, not through VTK's cache of data arrays.
  this->VBOs->Delete();
  this->VBOs = DirectBufferGroup::New();
}

DirectMapper::~DirectMapper() = default;

bool DirectMapper::canDraw(const DrawnGeometry& g) {
  if (g.normalsPerFace && !g.normals.empty()) return false;
  // 32-bit counts and indices.
  return g.vertexCount() < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) &&
         g.indices.size() < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
}

void DirectMapper::setGeometry(std::shared_ptr<const DrawnGeometry> geometry) {
  geometry_ = std::move(geometry);
  boundsValid_ = false;
  rangeValid_ = false;
  vertexKey_ = -1;
  builtRepresentation_ = -1;
  opaqueColors_ = -1;
  visibleKey_.clear();
  this->Modified();
}

void DirectMapper::setTriangles(std::vector<std::uint32_t> triangles) {
  // The triangles VTK would have drawn from these cells: without those
  // with two corners at one place.
  const double* xyz = geometry_->positions.data();
  std::size_t kept = 0;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const std::uint32_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
    if (samePlace(xyz, a, b) || samePlace(xyz, b, c) || samePlace(xyz, a, c)) continue;
    triangles[kept++] = a;
    triangles[kept++] = b;
    triangles[kept++] = c;
  }
  triangles.resize(kept);
  triangles_ = std::move(triangles);
  ordered_ = true;
  indicesDirty_ = true;
}

void DirectMapper::clearTriangles() {
  if (!ordered_) return;
  ordered_ = false;
  triangles_.clear();
  triangles_.shrink_to_fit();
  indicesDirty_ = true;
}

bool DirectMapper::GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act) {
  // Not Modified(): that would rebuild the shaders too.
  const bool vtkWants = this->Superclass::GetNeedToRebuildBufferObjects(ren, act);
  return vtkWants || indicesDirty_;
}

void DirectMapper::ReleaseGraphicsResources(vtkWindow* window) {
  vertexKey_ = -1;
  builtRepresentation_ = -1;
  indexBytes_ = 0;
  if (visibleIBO_) visibleIBO_->ReleaseGraphicsResources();
  visibleKey_.clear();
  this->Superclass::ReleaseGraphicsResources(window);
}

vtkSmartPointer<vtkPolyData> DirectMapper::withCells() const {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkPolyData* input = const_cast<DirectMapper*>(this)->GetInput();
  if (input != nullptr) {
    data->SetPoints(input->GetPoints());
    data->GetPointData()->ShallowCopy(input->GetPointData());
    data->GetCellData()->ShallowCopy(input->GetCellData());
  }
  if (geometry_) addCells(data, *geometry_);
  return data;
}

std::size_t DirectMapper::bufferBytes() const {
  return groupOf(this->VBOs)->bytes() + indexBytes_;
}

const double* DirectMapper::positionRange() {
  if (!rangeValid_) {
    const DrawnGeometry& g = *geometry_;
    const double* xyz = g.positions.data();
    const std::size_t n = g.vertexCount();
    for (int k = 0; k < 3; ++k) range_[2 * k] = range_[2 * k + 1] = n > 0 ? xyz[k] : 0.0;
    for (std::size_t v = 1; v < n; ++v) {
      for (int k = 0; k < 3; ++k) {
        range_[2 * k] = std::min(range_[2 * k], xyz[3 * v + k]);
        range_[2 * k + 1] = std::max(range_[2 * k + 1], xyz[3 * v + k]);
      }
    }
    rangeValid_ = true;
  }
  return range_;
}

void DirectMapper::ComputeBounds() {
  if (!geometry_) {
    this->Superclass::ComputeBounds();
    return;
  }
  if (!boundsValid_) {
    // The vertices the primitives use, as VTK's cell bounds (a surface's
    // stand-ins for missing heights are no vertex of any quad).
    const DrawnGeometry& g = *geometry_;
    const double* xyz = g.positions.data();
    double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[3] = {-lo[0], -lo[1], -lo[2]};
    auto add = [&](std::size_t v) {
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], xyz[3 * v + k]);
        hi[k] = std::max(hi[k], xyz[3 * v + k]);
      }
    };
    if (g.indexed) {
      for (std::uint32_t v : g.indices) add(v);
    } else if (g.vertexCount() > 0) {
      const double* range = positionRange();  // every vertex is used
      for (int k = 0; k < 3; ++k) {
        lo[k] = range[2 * k];
        hi[k] = range[2 * k + 1];
      }
    }
    if (lo[0] <= hi[0]) {
      for (int k = 0; k < 3; ++k) {
        bounds_[2 * k] = lo[k];
        bounds_[2 * k + 1] = hi[k];
      }
      hasBounds_ = true;
    } else {
      hasBounds_ = false;
    }
    boundsValid_ = true;
  }
  if (hasBounds_) {
    std::copy(bounds_, bounds_ + 6, this->Bounds);
  } else {
    vtkMath::UninitializeBounds(this->Bounds);
  }
}

void DirectMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act) {
  if (!geometry_) {
    this->Superclass::BuildBufferObjects(ren, act);
    return;
  }
  // Colours and normals per vertex only: VTK's cell textures stay unused.
  this->HaveCellScalars = false;
  this->HaveCellNormals = false;
  buildVertexBuffers(act);
  buildIndexBuffers(act->GetProperty()->GetRepresentation());
  this->VBOBuildTime.Modified();
}

void DirectMapper::BuildIBO(vtkRenderer* ren, vtkActor* act, vtkPolyData* poly) {
  if (!geometry_) {
    this->Superclass::BuildIBO(ren, act, poly);
    return;
  }
  buildIndexBuffers(act->GetProperty()->GetRepresentation());
}

void DirectMapper::buildVertexBuffers(vtkActor* act) {
  const DrawnGeometry& g = *geometry_;
  const std::size_t n = g.vertexCount();
  // What VTK's generic build would upload (vtkOpenGLPolyDataMapper::
  // BuildBufferObjects): normals unless flat, colours when scalars are
  // visible, texture coordinates when there are some.
  const bool normals = !g.normals.empty() && act->GetProperty()->GetInterpolation() != VTK_FLAT;
  const bool colors = this->ScalarVisibility && !g.rgba.empty();
  const bool tcoords = !g.tcoords.empty();
  const int key = (normals ? 1 : 0) + (colors ? 2 : 0) + (tcoords ? 4 : 0);
  DirectBufferGroup* group = groupOf(this->VBOs);
  if (key == vertexKey_ && (n == 0 || group->GetVBO("vertexMC") != nullptr)) return;
  vertexKey_ = key;
  if (n == 0) {
    for (const char* name : {"vertexMC", "normalMC", "scalarColor", "tcoord"}) {
      group->set(name, nullptr);
    }
    return;
  }

  // Positions: floats, shifted and scaled as VTK would.
  const double* xyz = g.positions.data();
  const double* range = positionRange();
  const double lo[3] = {range[0], range[2], range[4]}, hi[3] = {range[1], range[3], range[5]};
  const int method = this->ShiftScaleMethod;
  const bool shiftScale = vtkOpenGLVertexBufferObject::GetGlobalCoordShiftAndScaleEnabled() &&
                          ((method == vtkOpenGLVertexBufferObject::AUTO_SHIFT_SCALE &&
                            wantsShiftScale(lo, hi)) ||
                           method == vtkOpenGLVertexBufferObject::ALWAYS_AUTO_SHIFT_SCALE);
  double shift[3] = {0, 0, 0}, scale[3] = {1, 1, 1};
  if (shiftScale) {
    for (int k = 0; k < 3; ++k) {
      shift[k] = 0.5 * (hi[k] + lo[k]);
      const double delta = hi[k] - lo[k];
      scale[k] = delta > 0 ? 1.0 / delta : 1.0;
    }
  }
  std::copy(shift, shift + 3, shift_);
  std::copy(scale, scale + 3, scale_);
  visibleKey_.clear();
  vtkSmartPointer<DirectVertexBuffer> positions = vtkSmartPointer<DirectVertexBuffer>::New();
  if (shiftScale) {
    positions->SetShift(shift[0], shift[1], shift[2]);
    positions->SetScale(scale[0], scale[1], scale[2]);
  }
  positions->upload(VTK_FLOAT, 3, n, [&](std::size_t first, std::size_t count, void* out) {
    float* f = static_cast<float*>(out);
    const double* p = xyz + 3 * first;
    if (shiftScale) {
      for (std::size_t i = 0; i < 3 * count; i += 3) {
        f[i] = static_cast<float>((p[i] - shift[0]) * scale[0]);
        f[i + 1] = static_cast<float>((p[i + 1] - shift[1]) * scale[1]);
        f[i + 2] = static_cast<float>((p[i + 2] - shift[2]) * scale[2]);
      }
    } else {
      for (std::size_t i = 0; i < 3 * count; ++i) f[i] = static_cast<float>(p[i]);
    }
  });
  group->set("vertexMC", positions);
  if (positions->GetCoordShiftAndScaleEnabled()) {
    this->VBOInverseTransform->Identity();
    this->VBOInverseTransform->Translate(shift[0], shift[1], shift[2]);
    this->VBOInverseTransform->Scale(1.0 / scale[0], 1.0 / scale[1], 1.0 / scale[2]);
    this->VBOInverseTransform->GetTranspose(this->VBOShiftScale);
  }

  auto raw = [&](const char* name, bool wanted, int type, unsigned components, const void* data) {
    if (!wanted) {
      group->set(name, nullptr);
      return;
    }
    vtkSmartPointer<DirectVertexBuffer> b = vtkSmartPointer<DirectVertexBuffer>::New();
    b->uploadRaw(type, components, n, data);
    group->set(name, b);
  };
  raw("normalMC", normals, VTK_FLOAT, 3, g.normals.data());
  raw("scalarColor", colors, VTK_UNSIGNED_CHAR, 4, g.rgba.data());
  raw("tcoord", tcoords, VTK_FLOAT, 2, g.tcoords.data());
}

void DirectMapper::buildIndexBuffers(int representation) {
  if (!indicesDirty_ && representation == builtRepresentation_ && ordered_ == builtOrdered_) {
    return;
  }
  indicesDirty_ = false;
  builtRepresentation_ = representation;
  builtOrdered_ = ordered_;
  const DrawnGeometry& g = *geometry_;
  const std::size_t per = g.verticesPer();
  const std::size_t primitives = g.primitiveCount();
  std::size_t counts[PrimitiveEnd] = {};
  // The index buffer of `target`, when not linear: `built`, or the model's
  // own indices.
  std::vector<std::uint32_t> built;
  const std::vector<std::uint32_t>* list = &built;
  int target = PrimitivePoints;
  bool linear = false;
  switch (g.primitive) {
    case DrawnGeometry::Primitive::Points: target = PrimitivePoints; break;
    case DrawnGeometry::Primitive::Segments: target = PrimitiveLines; break;
    default: target = PrimitiveTris; break;
  }
  // The vertices in VTK's order for this representation (vtkOpenGLIndex-
  // BufferObject's Create*IndexBuffer): each primitive's vertices for
  // points and segments, its edges for a wireframe, its triangles (a fan
  // from its first corner, without degenerate ones) for a surface.
  if (target != PrimitiveTris || representation == VTK_POINTS) {
    if (g.indexed) {
      list = &g.indices;
    } else {
      linear = true;
      counts[target] = g.vertexCount();
    }
  } else if (representation == VTK_WIREFRAME) {
    built.reserve(2 * per * primitives);
    for (std::size_t p = 0; p < primitives; ++p) {
      for (std::size_t k = 0; k < per; ++k) {
        built.push_back(g.vertex(p, k));
        built.push_back(g.vertex(p, (k + 1) % per));
      }
    }
  } else if (ordered_) {
    list = &triangles_;
  } else if (g.primitive == DrawnGeometry::Primitive::Triangles && !g.indexed) {
    // Independent triangles in order; a degenerate one covers no pixel.
    linear = true;
    counts[target] = g.vertexCount();
  } else {
    built = g.triangles();
  }
  indexBytes_ = 0;
  for (int i = PrimitiveStart; i < PrimitiveEnd; ++i) {
    linear_[i] = false;
    vtkOpenGLIndexBufferObject* ibo = this->Primitives[i].IBO;
    if (i == target && linear) {
      // No index buffer: the count tells VTK's shader set-up there is
      // something to draw, RenderPieceDraw draws the vertices in order.
      if (ibo->GetHandle() != 0) ibo->ReleaseGraphicsResources();
      ibo->IndexCount = counts[i];
      linear_[i] = true;
    } else if (i == target) {
      indexBytes_ += uploadIndices(ibo, list->data(), list->size());
    } else if (ibo->IndexCount != 0 || ibo->GetHandle() != 0) {
      uploadIndices(ibo, nullptr, 0);
    }
  }
}

void DirectMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* act) {
  if (!geometry_) {
    this->Superclass::RenderPieceDraw(ren, act);
    return;
  }
  // vtkOpenGLPolyDataMapper::RenderPieceDraw without selection and edges
  // (not used here), and without an index buffer where there is none.
  const int representation = act->GetProperty()->GetRepresentation();
  vtkOpenGLRenderWindow* window = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  const GLuint last = static_cast<GLuint>(std::max<std::size_t>(geometry_->vertexCount(), 1) - 1);
  for (int i = PrimitiveStart; i <= PrimitiveTriStrips; ++i) {
    this->DrawingVertices = false;
    this->DrawingSelection = false;
    vtkOpenGLHelper& cells = this->Primitives[i];
    if (cells.IBO->IndexCount == 0) continue;
    const GLenum mode = static_cast<GLenum>(this->GetOpenGLMode(representation, i));
    this->UpdateShaders(cells, ren, act);
    if (mode == GL_LINES && !this->HaveWideLines(ren, act)) {
      state->vtkglLineWidth(act->GetProperty()->GetLineWidth());
    }
    if (mode == GL_POINTS && i == PrimitivePoints && drawVisiblePoints(ren, act, last)) continue;
    const GLsizei count = static_cast<GLsizei>(cells.IBO->IndexCount);
    drawInPieces(mode, count, linear_[i], last, cells.IBO);
  }
}

bool DirectMapper::pointsOpaque() {
  if (opaqueColors_ < 0) {
    const std::vector<std::uint8_t>& rgba = geometry_->rgba;
    bool opaque = true;
    for (std::size_t k = 3; k < rgba.size() && opaque; k += 4) opaque = rgba[k] == 255;
    opaqueColors_ = opaque ? 1 : 0;
  }
  return opaqueColors_ == 1;
}

bool DirectMapper::drawVisiblePoints(vtkRenderer* ren, vtkActor* act, unsigned last) {
  // Below this many points the set-up costs what it saves.
  constexpr std::size_t kFewest = 1 << 16;
  const DrawnGeometry& g = *geometry_;
  const std::size_t n = g.vertexCount();
  if (n < kFewest || g.primitive != DrawnGeometry::Primitive::Points || g.indexed ||
      !linear_[PrimitivePoints] || !g.tcoords.empty()) {
    return false;
  }
  // RGLVTK_POINT_CULLING=0 draws every point (the tests compare both).
  const char* env = std::getenv("RGLVTK_POINT_CULLING");
  if (env != nullptr && std::strcmp(env, "0") == 0) return false;
  vtkProperty* property = act->GetProperty();
  if (property->GetPointSize() > 1 || property->GetRenderPointsAsSpheres() ||
      property->GetOpacity() < 1 || (this->ScalarVisibility && !pointsOpaque()) ||
      (this->ClippingPlanes != nullptr && this->ClippingPlanes->GetNumberOfItems() > 0) ||
      ren->GetSelector() != nullptr) {
    return false;
  }
  // What makes a left-out point change nothing: depth tested with LESS or
  // LEQUAL and written, colour replaced.
  vtkOpenGLState* state = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow())->GetState();
  unsigned char depthMask = 0;
  int depthFunc = 0;
  state->vtkglGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
  state->vtkglGetIntegerv(GL_DEPTH_FUNC, &depthFunc);
  if (!state->GetEnumState(GL_DEPTH_TEST) || !depthMask ||
      (depthFunc != GL_LESS && depthFunc != GL_LEQUAL) || glIsEnabled(GL_DEPTH_CLAMP)) {
    return false;
  }
  if (state->GetEnumState(GL_BLEND)) {
    int blend[4] = {0, 0, 0, 0};  // source and destination factors: colour, alpha
    state->GetBlendFuncState(blend);
    for (int k = 0; k < 4; k += 2) {
      if ((blend[k] != GL_SRC_ALPHA && blend[k] != GL_ONE) ||
          (blend[k + 1] != GL_ONE_MINUS_SRC_ALPHA && blend[k + 1] != GL_ZERO)) {
        return false;
      }
    }
  }

  // The GL's matrix from its shifted and scaled positions to clip
  // coordinates, as vtkOpenGLPolyDataMapper sets it (VTK keeps its key
  // matrices transposed).
  vtkMatrix4x4 *wcvc = nullptr, *vcdc = nullptr, *wcdc = nullptr;
  vtkMatrix3x3* normals = nullptr;
  static_cast<vtkOpenGLCamera*>(ren->GetActiveCamera())->GetKeyMatrices(ren, wcvc, normals, vcdc, wcdc);
  double toClip[16];
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) toClip[4 * r + c] = wcdc->GetElement(c, r);
  }
  if (!act->GetIsIdentity()) {
    double model[16], product[16];
    vtkMatrix4x4::DeepCopy(model, act->GetMatrix());
    vtkMatrix4x4::Multiply4x4(toClip, model, product);
    std::copy(product, product + 16, toClip);
  }
  PointCullView view;
  for (int r = 0; r < 4; ++r) {
    const double* m = toClip + 4 * r;
    double* out = view.gl + 4 * r;
    out[3] = m[3];
    for (int k = 0; k < 3; ++k) {
      out[k] = m[k] / scale_[k];
      out[3] += m[k] * shift_[k];
    }
  }
  std::copy(shift_, shift_ + 3, view.shift);
  std::copy(scale_, scale_ + 3, view.scale);
  const double* range = positionRange();
  for (int k = 0; k < 3; ++k) {
    view.largest[k] = std::max(std::fabs(range[2 * k] - shift_[k]),
                               std::fabs(range[2 * k + 1] - shift_[k])) * scale_[k];
  }
  int viewport[4] = {0, 0, 0, 0};
  state->vtkglGetIntegerv(GL_VIEWPORT, viewport);
  view.x0 = viewport[0];
  view.y0 = viewport[1];
  view.width = viewport[2];
  view.height = viewport[3];

  std::vector<double> key(view.gl, view.gl + 16);
  key.insert(key.end(), {double(viewport[0]), double(viewport[1]), double(viewport[2]),
                         double(viewport[3])});
  if (key != visibleKey_) {
    visibleKey_.clear();
    std::vector<std::uint32_t> kept;
    std::vector<float> nearest;
    if (!visiblePoints(g.positions.data(), n, view, n / 4 * 3, &kept, &nearest)) return false;
    if (!visibleIBO_) visibleIBO_ = vtkSmartPointer<vtkOpenGLIndexBufferObject>::New();
    uploadIndices(visibleIBO_, kept.data(), kept.size());
    visibleKey_ = std::move(key);
  }
  const GLsizei count = static_cast<GLsizei>(visibleIBO_->IndexCount);
  if (count > 0) drawInPieces(GL_POINTS, count, false, last, visibleIBO_);
  countVisiblePointsDraw(n, static_cast<std::size_t>(count));
  return true;
}

}  // namespace vtk
}  // namespace rglvtk
