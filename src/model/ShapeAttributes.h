#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "model/DrawnGeometry.h"
#include "model/Shape.h"

namespace rglvtk {
namespace model {

// One attribute of a shape as rgl's rgl.attrib() reports it: a matrix of
// `rows()` rows and `columns` columns, numbers (column-major order, as R
// stores them) or, for "texts", strings.
struct ShapeAttribute {
  std::size_t columns = 0;
  std::vector<double> numbers;
  std::vector<std::string> strings;
  std::size_t rows() const {
    if (columns == 0) return 0;
    return (strings.empty() ? numbers.size() : strings.size()) / columns;
  }
};

// The attributes rglvtk keeps, by rgl's names: "vertices" (primitives'
// kept vertices, the centres of spheres and sprites, the anchors of
// labels), "normals" (per vertex of lit faces and surfaces), "colors" (as
// shapeColors()), "texcoords" (per vertex of textured faces and surfaces),
// "dim" (a surface's grid), "texts", "adj", "cex" (labels), "radii" (spheres;
// sprites' sides) and "centers" (each primitive's centroid; centres of
// items and anchors of labels). Any other name, or one the shape does not
// have, gives no rows with the attribute's columns. `context` is what
// drawn() needs.
ShapeAttribute shapeAttribute(const Shape& shape, const std::string& attrib,
                              const DrawContext& context);

// The columns rgl gives `attrib` (0 for a name it does not know).
std::size_t attributeColumns(const std::string& attrib);

}  // namespace model
}  // namespace rglvtk
