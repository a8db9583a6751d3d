#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <vtkOpenGLIndexBufferObject.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "model/DrawnGeometry.h"

namespace rglvtk {
namespace vtk {

// VTK's polygon mapper with its buffers filled straight from a shape's drawn
// geometry (model/DrawnGeometry.h) instead of from cells of its polydata.
//
// VTK's own mapper rebuilds every buffer from the polydata: it walks the
// cells to make index lists (a cell array of 16 bytes a point, then 4 bytes
// an index), converts the points to floats in a packed copy it keeps (12
// bytes a point), and uploads both. This one writes the float positions
// (with VTK's shift and scale, so far-from-origin data keeps its precision)
// straight into the GL's buffer, uploads normals, colours and texture
// coordinates as the model holds them, draws points, segments and
// independent triangles without an index buffer, and a shape with shared
// vertices (surfaces) with one index list of its triangles.
//
// The input polydata carries the points and point arrays (VTK reads them for
// its shaders' choices, the bounds and lighting) but no cells; withCells()
// builds them for those that walk cells (the vector exporter). Everything
// else -- shaders, lighting, clipping planes, textures, depth peeling, wide
// lines -- is VTK's. Not for per-face colours or normals (VTK's cell
// textures), nor geometry rewritten per view (sprites).
class DirectMapper : public vtkOpenGLPolyDataMapper {
 public:
  static DirectMapper* New();
  vtkTypeMacro(DirectMapper, vtkOpenGLPolyDataMapper);

  // Whether this mapper can draw `g` (point normals and colours only).
  static bool canDraw(const model::DrawnGeometry& g);
  void setGeometry(std::shared_ptr<const model::DrawnGeometry> geometry);

  // Triangles to draw instead of the faces, three vertex indices each (a
  // translucent surface's back-to-front order); empty: the faces.
  void setTriangles(std::vector<std::uint32_t> triangles);
  void clearTriangles();

  // The input with the geometry's cells, as VTK's generic path would draw it.
  vtkSmartPointer<vtkPolyData> withCells() const;

  // GL memory of this mapper's vertex and index buffers, in bytes.
  std::size_t bufferBytes() const;

  void ReleaseGraphicsResources(vtkWindow* window) override;

 protected:
  DirectMapper();
  ~DirectMapper() override;

  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  void BuildIBO(vtkRenderer* ren, vtkActor* act, vtkPolyData* poly) override;
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;
  void ComputeBounds() override;
  bool GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;

 private:
  void buildVertexBuffers(vtkActor* act);
  // Draws, of a large set of one-pixel points, those that can show in this
  // frame (vtk/PointCulling.h); false (nothing drawn) where the frame could
  // then differ or it would not pay.
  bool drawVisiblePoints(vtkRenderer* ren, vtkActor* act, unsigned last);
  bool pointsOpaque();
  void buildIndexBuffers(int representation);
  // Smallest and largest x, y, z of all the positions (xmin, xmax, ...).
  const double* positionRange();

  std::shared_ptr<const model::DrawnGeometry> geometry_;
  std::vector<std::uint32_t> triangles_;
  bool ordered_ = false;
  // Drawn without an index buffer: the primitive's vertices in order.
  bool linear_[PrimitiveEnd] = {};
  // What the vertex buffers were built with (normals, colours, texture
  // coordinates; -1: nothing yet) and the index buffers for.
  int vertexKey_ = -1;
  int builtRepresentation_ = -1;
  bool builtOrdered_ = false;
  bool indicesDirty_ = false;
  std::size_t indexBytes_ = 0;
  bool rangeValid_ = false;
  double range_[6] = {0, 0, 0, 0, 0, 0};
  // The GL's positions are (p - shift_) * scale_.
  double shift_[3] = {0, 0, 0};
  double scale_[3] = {1, 1, 1};
  // The points drawVisiblePoints() drew last, and for which view.
  vtkSmartPointer<vtkOpenGLIndexBufferObject> visibleIBO_;
  std::vector<double> visibleKey_;
  int opaqueColors_ = -1;  // -1: not yet known
  bool boundsValid_ = false;
  bool hasBounds_ = false;
  double bounds_[6] = {0, 0, 0, 0, 0, 0};

  DirectMapper(const DirectMapper&) = delete;
  void operator=(const DirectMapper&) = delete;
};

}  // namespace vtk
}  // namespace rglvtk
