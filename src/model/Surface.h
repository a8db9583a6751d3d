#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "model/Shape.h"

namespace rglvtk {
namespace model {

// A height field (thesis 4.3.3, R's persp()): grid vectors x (nx) and z
// (nz), heights y[i + nx * j]. One vertex per grid node, shared by the quads
// around it; a quad touching a non-finite height or grid value is dropped
// before the normals are computed, so a missing value makes only a hole.
// Every quad's front faces up (+y), whichever way x and z run.
// rgl's given normals and texture coordinates of surface3d(), per node in
// the grid's order (i + nx * j); null: computed.
struct SurfaceGiven {
  const double* normalX = nullptr;
  const double* normalY = nullptr;
  const double* normalZ = nullptr;
  const double* textureS = nullptr;
  const double* textureT = nullptr;
};

class Surface : public Shape {
 public:
  // zUp: rgl 1.x's surface3d(x, y, z): the same grid with its second axis
  // along y and the heights along z (y and z of every vertex swapped), every
  // quad's front facing up (+z).
  static Surface fromGrid(const double* x, std::size_t nx, const double* z, std::size_t nz,
                          const double* y, const ColorSpec& colors, const Material& material,
                          std::shared_ptr<const Image> texture, bool zUp = false,
                          const SurfaceGiven& given = SurfaceGiven());

  // rgl 1.x's surface3d(x, y, z) with matrices (a parametric surface, as
  // persp3d() draws one): node (i, j) at (x, y, z)[i + nx * j], the quads
  // between grid neighbours, normals per node the mean of the kept quads'
  // (oriented as rgl's: (i, j), (i, j + 1), (i + 1, j + 1), (i + 1, j)),
  // colours per node. Not a height field. A texture spans the grid once, as
  // rgl's: s = i / (nx - 1), t = 1 - j / (nz - 1).
  static Surface fromNodes(const double* x, const double* y, const double* z, std::size_t nx,
                           std::size_t nz, const ColorSpec& colors, const Material& material,
                           std::shared_ptr<const Image> texture = nullptr,
                           const SurfaceGiven& given = SurfaceGiven());

  std::size_t vertexCount() const override { return geometry_->vertexCount(); }
  std::size_t primitiveCount() const override { return geometry_->primitiveCount(); }

  std::size_t nx() const { return nx_; }
  std::size_t nz() const { return nz_; }
  // Grid nodes, interleaved xyz; nodes without a finite height hold a
  // finite stand-in that no quad uses.
  const std::vector<double>& xyz() const { return geometry_->positions; }
  // Vertex indices of the quads kept, four a quad, counter-clockwise seen
  // from above, starting at the quad's (i, j) corner (its colour when flat).
  const std::vector<std::uint32_t>& quads() const { return geometry_->indices; }
  // Built with the surface: one vertex per node, shared by the quads around
  // it; normals per node (only when lit) the mean of the kept quads'
  // normals; texture coordinates (only with a texture) x and z mapped onto
  // [0, 1] so the texture spans the grid, its top row at the smallest z;
  // colours per node, recycled in R's order.
  std::shared_ptr<const DrawnGeometry> drawn(const DrawContext&) const override {
    return geometry_;
  }
  void accept(ShapeVisitor& visitor) const override { visitor.visit(*this); }
  // Whether the grid axes x and z are finite and strictly monotone: then no
  // vertical line meets the surface twice and its triangles have a back-to-
  // front order for every eye (model/SurfaceOrder.h).
  bool heightField() const { return heightField_; }
  // The coordinate (1: y, 2: z) that holds the grid's second axis (`z` of
  // fromGrid); the heights are in the other one.
  std::size_t secondAxis() const { return secondAxis_; }

 private:
  std::size_t nx_ = 0;
  std::size_t nz_ = 0;
  bool heightField_ = false;
  std::size_t secondAxis_ = 2;
  std::shared_ptr<const DrawnGeometry> geometry_;
};

}  // namespace model
}  // namespace rglvtk
