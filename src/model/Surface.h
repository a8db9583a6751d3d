#pragma once
#include <array>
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
class Surface : public Shape {
 public:
  static Surface fromGrid(const double* x, std::size_t nx, const double* z, std::size_t nz,
                          const double* y, const ColorSpec& colors, const Material& material,
                          std::shared_ptr<const Image> texture);

  std::size_t vertexCount() const override { return xyz_.size() / 3; }
  std::size_t primitiveCount() const override { return quads_.size(); }

  std::size_t nx() const { return nx_; }
  std::size_t nz() const { return nz_; }
  // Grid nodes, interleaved xyz; nodes without a finite height hold a
  // finite stand-in that no quad uses.
  const std::vector<double>& xyz() const { return xyz_; }
  // Vertex indices of the quads kept, counter-clockwise seen from above,
  // starting at the quad's (i, j) corner (its colour when flat).
  const std::vector<std::array<std::uint32_t, 4>>& quads() const { return quads_; }
  // Unit normals per node (empty unless lit): the mean of the kept quads' normals.
  const std::vector<float>& normals() const { return normals_; }
  // Texture coordinates per node (empty without texture): x and z mapped
  // onto [0, 1] so the texture spans the grid, its top row at the smallest z.
  const std::vector<float>& textureCoordinates() const { return tcoords_; }
  // RGBA bytes per node, recycled in R's order; empty when uniform.
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }
  const Color& uniformColor() const { return uniformColor_; }
  const std::shared_ptr<const Image>& texture() const { return texture_; }
  // Whether the grid axes x and z are finite and strictly monotone: then no
  // vertical line meets the surface twice and its triangles have a back-to-
  // front order for every eye (model/SurfaceOrder.h).
  bool heightField() const { return heightField_; }

 private:
  std::size_t nx_ = 0;
  std::size_t nz_ = 0;
  bool heightField_ = false;
  std::vector<double> xyz_;
  std::vector<std::array<std::uint32_t, 4>> quads_;
  std::vector<float> normals_;
  std::vector<float> tcoords_;
  std::vector<std::uint8_t> rgba_;
  Color uniformColor_;
  std::shared_ptr<const Image> texture_;
};

}  // namespace model
}  // namespace rglvtk
