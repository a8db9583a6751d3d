#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "model/Shape.h"

namespace rglvtk {
namespace model {

// Shapes made of items at centres, each with its own size, colour and alpha
// (recycled), optionally textured: spheres and sprites. An item with a
// non-finite centre or size, or a negative size, is dropped.
class CentredSet : public Shape {
 public:
  const std::vector<double>& centres() const { return centres_; }  // xyz interleaved
  // RGBA bytes per item; empty when all have uniformColor().
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }
  const Color& uniformColor() const { return uniformColor_; }
  // The texture image as it modulates the colour (model/TextureImage.h).
  const std::shared_ptr<const Image>& texture() const { return texture_; }

 protected:
  // Fills the set from the user's data. The bounds hold each item as a cube
  // of half-side `extent` times its size around its centre.
  void fill(ShapeKind kind, const double* x, const double* y, const double* z, std::size_t n,
            const std::vector<double>& size, const ColorSpec& colors, const Material& material,
            std::shared_ptr<const Image> texture, double extent);

  // Empty quads drawn in this set's material, colour and texture, one
  // colour per item.
  std::shared_ptr<DrawnGeometry> newQuads() const;

  std::vector<double> centres_;
  std::vector<double> sizes_;
  std::vector<std::uint8_t> rgba_;
  Color uniformColor_;
  std::shared_ptr<const Image> texture_;
};

}  // namespace model
}  // namespace rglvtk
