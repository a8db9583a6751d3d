#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "model/Primitive.h"
#include "model/Shape.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// Classic RGL's abclines: the lines base + s * direction, drawn where they
// cross the bounding box of the other shapes (Scene::dataBounds()), which
// they do not enlarge. Bases and directions are recycled to the longer;
// colour and alpha are per line. A line with a non-finite coordinate or a
// zero direction is dropped.
class AbcLineSet : public Shape {
 public:
  static AbcLineSet fromCoordinates(const double* x, const double* y, const double* z,
                                    std::size_t nBase, const double* a, const double* b,
                                    const double* c, std::size_t nDirection,
                                    const ColorSpec& colors, const Material& material);

  std::size_t vertexCount() const override { return 2 * lineCount(); }
  std::size_t primitiveCount() const override { return lineCount(); }
  std::size_t lineCount() const { return index_.size(); }

  // The segments inside `box`, as line segments to draw (lines that miss it
  // are left out), each coloured as its line.
  PrimitiveShape segments(const Bounds& box) const;
  // segments(context.sceneBounds)'s geometry.
  std::shared_ptr<const DrawnGeometry> drawn(const DrawContext& context) const override;

 private:
  std::vector<double> bases_;       // xyz per kept line
  std::vector<double> directions_;  // xyz per kept line
  std::vector<std::size_t> index_;  // the line's place in the user's data
  ColorSpec colors_;
};

}  // namespace model
}  // namespace rglvtk
