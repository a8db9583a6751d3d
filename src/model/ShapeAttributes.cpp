#include "model/ShapeAttributes.h"

#include <array>
#include <cmath>
#include <utility>

#include "model/Names.h"
#include "model/Planes.h"
#include "model/ShapeColors.h"
#include "model/ShapeSprites.h"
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
    if (planes(shape)) return;
    if (attrib_ == "vertices" && shape.kind() == ShapeKind::AbcLines) {
      // rgl's: the ends of each line where it crosses the scene's box.
      const std::shared_ptr<const DrawnGeometry> g = shape.drawn(context_);
      if (g) rows = g->positions;
    } else if (attrib_ == "vertices") {
      rows = shapeVertices(shape);
    } else if (attrib_ == "colors") {
      if (shape.kind() != ShapeKind::ClipPlanes) colors(shape);
    } else if (attrib_ == "normals" || attrib_ == "texcoords" || attrib_ == "centers") {
      fromDrawn(shape);
    }
  }
  void visit(const SphereSet& spheres) override { items(spheres, spheres.radii()); }
  void visit(const ShapeSprites& sprites) override {
    const ShapeSprites::Options& o = sprites.options();
    if (attrib_ == "vertices" || attrib_ == "centers") {
      rows = sprites.centres();
    } else if (attrib_ == "radii") {
      rows = givenValues(sprites.radii());
    } else if (attrib_ == "colors") {
      colors(sprites);
    } else if (attrib_ == "ids") {
      rows.assign(sprites.shapeIds().begin(), sprites.shapeIds().end());
    } else if (attrib_ == "types") {
      for (const auto& shape : sprites.shapes()) strings.emplace_back(name(shape->kind()));
    } else if (attrib_ == "usermatrix") {
      // rgl's rows are the model's columns (it reads R's column-major matrix).
      for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) rows.push_back(o.userMatrix.at(r, c));
      }
    } else if (attrib_ == "adj") {
      // rgl 1.0.1: the offset, when the sprites were placed by `pos`.
      if (o.pos.empty()) {
        rows = {o.adj[0], o.adj[1], o.adj[2]};
      } else {
        rows = {o.offset, std::nan(""), std::nan("")};
      }
    } else if (attrib_ == "pos") {
      rows.assign(o.pos.begin(), o.pos.end());
    }
  }
  void visit(const SpriteSet& sprites) override {
    // Squares are drawn centred: rgl 1.0.1's adj of 0.5.
    if (attrib_ == "adj") {
      rows = {0.5, 0.5, 0.5};
    } else {
      items(sprites, sprites.sizes());
    }
  }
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
      // One row for the set, as rgl 1.0.1 reports it.
      if (!texts.texts().empty()) rows = {texts.adj().x, texts.adj().y, 0.5};
    } else if (attrib_ == "cex") {
      // text3d() draws cex 1 at 16 pixels (R/primitives3d.R); one size for
      // the set (a text3d() call with several makes a set per size).
      if (!texts.texts().empty()) rows = {texts.fontSize() / 16.0};
    } else if (attrib_ == "vertices" || attrib_ == "centers") {
      rows = texts.anchors();
    } else if (attrib_ == "colors") {
      colors(texts);
    }
  }

 private:
  // Planes and clip planes: a normal and an offset per plane, as given.
  bool planes(const Shape& shape) {
    const std::vector<Plane>* given = nullptr;
    if (const auto* p = dynamic_cast<const PlaneSet*>(&shape)) given = &p->planes();
    if (const auto* c = dynamic_cast<const ClipPlaneSet*>(&shape)) given = &c->planes();
    if (given == nullptr || (attrib_ != "normals" && attrib_ != "offsets")) return false;
    for (const Plane& plane : *given) {
      if (attrib_ == "normals") {
        rows.insert(rows.end(), {plane.normal[0], plane.normal[1], plane.normal[2]});
      } else {
        rows.push_back(plane.offset);
      }
    }
    return true;
  }
  // rgl reports the colours as given, one for a shape of one colour; the
  // model keeps them per vertex or item.
  void colors(const Shape& shape) {
    const std::vector<Color> all = shapeColors(shape, context_);
    bool one = !all.empty();
    for (const Color& c : all) {
      one = one && c.r == all[0].r && c.g == all[0].g && c.b == all[0].b && c.a == all[0].a;
    }
    for (const Color& c : all) {
      rows.insert(rows.end(), {c.r, c.g, c.b, c.a});
      if (one) break;
    }
  }
  // Values recycled over the items, as rgl reports them: one when all are
  // the same.
  static std::vector<double> givenValues(const std::vector<double>& values) {
    for (double v : values) {
      if (!(v == values[0])) return values;
    }
    return values.empty() ? values : std::vector<double>{values[0]};
  }
  // Spheres and sprites: items at centres, each with a size.
  void items(const CentredSet& set, const std::vector<double>& sizes) {
    if (attrib_ == "vertices" || attrib_ == "centers") {
      rows = set.centres();
    } else if (attrib_ == "radii") {
      rows = givenValues(sizes);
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
