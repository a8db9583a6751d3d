#include "model/ShapeAttributes.h"

#include <array>
#include <utility>

#include "model/ShapeColors.h"
#include "model/ShapeVertices.h"
#include "model/Spheres.h"
#include "model/Sprites.h"
#include "model/Surface.h"
#include "model/Texts.h"

namespace rglvtk {
namespace model {

namespace {

// rgl's attribute names and their columns (rgl.attrib's help page; "adj"
// has three, as rgl 1.0.1 returns).
constexpr std::array<std::pair<const char*, std::size_t>, 21> kColumns{{
    {"vertices", 3}, {"normals", 3}, {"colors", 4}, {"texcoords", 2}, {"dim", 2},
    {"texts", 1}, {"cex", 1}, {"adj", 3}, {"radii", 1}, {"centers", 3}, {"ids", 1},
    {"usermatrix", 4}, {"types", 1}, {"flags", 1}, {"offsets", 1}, {"family", 1},
    {"font", 1}, {"pos", 1}, {"fogscale", 1}, {"axes", 3}, {"indices", 1},
}};

// Rows of `columns` values (row-major, as the model keeps them) into R's
// column-major order.
std::vector<double> columnMajor(const std::vector<double>& rows, std::size_t columns) {
  const std::size_t n = rows.size() / columns;
  std::vector<double> out(n * columns);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < columns; ++c) out[c * n + i] = rows[i * columns + c];
  }
  return out;
}

class AttributeReader : public ShapeVisitor {
 public:
  AttributeReader(const std::string& attrib, const DrawContext& context)
      : attrib_(attrib), context_(context) {}
  std::vector<double> rows;  // row-major
  std::vector<std::string> strings;

  void visit(const Shape& shape) override {
    if (attrib_ == "vertices") {
      rows = shapeVertices(shape);
    } else if (attrib_ == "colors") {
      colors(shape);
    } else if (attrib_ == "normals" || attrib_ == "texcoords" || attrib_ == "centers") {
      fromDrawn(shape);
    }
  }
  void visit(const SphereSet& spheres) override { items(spheres, spheres.radii()); }
  void visit(const SpriteSet& sprites) override { items(sprites, sprites.sizes()); }
  void visit(const Surface& surface) override {
    if (attrib_ == "dim") {
      rows = {static_cast<double>(surface.nx()), static_cast<double>(surface.nz())};
    } else {
      visit(static_cast<const Shape&>(surface));
    }
  }
  void visit(const TextSet& texts) override {
    if (attrib_ == "texts") {
      strings = texts.texts();
    } else if (attrib_ == "adj") {
      for (std::size_t i = 0; i < texts.texts().size(); ++i) {
        rows.insert(rows.end(), {texts.adj().x, texts.adj().y, 0.5});
      }
    } else if (attrib_ == "cex") {
      // text3d() draws cex 1 at 16 pixels (R/primitives3d.R).
      rows.assign(texts.texts().size(), texts.fontSize() / 16.0);
    } else if (attrib_ == "vertices" || attrib_ == "centers") {
      rows = texts.anchors();
    } else if (attrib_ == "colors") {
      colors(texts);
    }
  }

 private:
  void colors(const Shape& shape) {
    for (const Color& c : shapeColors(shape, context_)) rows.insert(rows.end(), {c.r, c.g, c.b, c.a});
  }
  // Spheres and sprites: items at centres, each with a size.
  void items(const CentredSet& set, const std::vector<double>& sizes) {
    if (attrib_ == "vertices" || attrib_ == "centers") {
      rows = set.centres();
    } else if (attrib_ == "radii") {
      rows = sizes;
    } else if (attrib_ == "colors") {
      colors(set);
    }
  }
  void fromDrawn(const Shape& shape) {
    const std::shared_ptr<const DrawnGeometry> g = shape.drawn(context_);
    if (!g) return;
    const std::size_t n = g->vertexCount();
    if (attrib_ == "normals") {
      if (!g->faces() || g->normals.empty()) return;
      if (!g->normalsPerFace) {
        rows.assign(g->normals.begin(), g->normals.end());
        return;
      }
      // One normal per face: each of its vertices has it.
      std::vector<double> perVertex(3 * n);
      for (std::size_t p = 0; p < g->primitiveCount(); ++p) {
        for (std::size_t v = 0; v < g->verticesPer(); ++v) {
          const std::uint32_t k = g->vertex(p, v);
          for (std::size_t c = 0; c < 3; ++c) perVertex[3 * k + c] = g->normals[3 * p + c];
        }
      }
      rows = std::move(perVertex);
    } else if (attrib_ == "texcoords") {
      if (g->tcoords.size() == 2 * n) rows.assign(g->tcoords.begin(), g->tcoords.end());
    } else {  // centers: each primitive's centroid
      const std::size_t per = g->verticesPer();
      for (std::size_t p = 0; p < g->primitiveCount(); ++p) {
        std::array<double, 3> sum{0, 0, 0};
        for (std::size_t v = 0; v < per; ++v) {
          const std::uint32_t k = g->vertex(p, v);
          for (std::size_t c = 0; c < 3; ++c) sum[c] += g->positions[3 * k + c];
        }
        rows.insert(rows.end(), {sum[0] / per, sum[1] / per, sum[2] / per});
      }
    }
  }

  const std::string& attrib_;
  const DrawContext& context_;
};

}  // namespace

std::size_t attributeColumns(const std::string& attrib) {
  for (const auto& [name, columns] : kColumns) {
    if (attrib == name) return columns;
  }
  return 0;
}

ShapeAttribute shapeAttribute(const Shape& shape, const std::string& attrib,
                              const DrawContext& context) {
  ShapeAttribute out;
  out.columns = attributeColumns(attrib);
  if (out.columns == 0) return out;
  AttributeReader reader(attrib, context);
  shape.accept(reader);
  if (!reader.strings.empty()) {
    out.strings = std::move(reader.strings);
  } else {
    out.numbers = columnMajor(reader.rows, out.columns);
  }
  return out;
}

}  // namespace model
}  // namespace rglvtk
