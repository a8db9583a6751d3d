#include "model/ShapeColors.h"

#include <cstddef>
#include <cstdint>

#include "model/CentredSet.h"
#include "model/Spheres.h"
#include "model/Sprites.h"
#include "model/Texts.h"

namespace rglvtk {
namespace model {

namespace {

std::vector<Color> fromBytes(const std::vector<std::uint8_t>& rgba, const Color& uniform) {
  if (rgba.empty()) return {uniform};
  std::vector<Color> out;
  out.reserve(rgba.size() / 4);
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
    out.push_back(Color{rgba[i] / 255.0, rgba[i + 1] / 255.0, rgba[i + 2] / 255.0,
                        rgba[i + 3] / 255.0});
  }
  return out;
}

class ColorReader : public ShapeVisitor {
 public:
  explicit ColorReader(const DrawContext& context) : context_(context) {}
  std::vector<Color> colors;

  void visit(const Shape& shape) override {
    const std::shared_ptr<const DrawnGeometry> g = shape.drawn(context_);
    colors = g ? fromBytes(g->rgba, g->uniformColor) : std::vector<Color>{};
  }
  // Spheres and sprites keep a colour per item; their drawn meshes repeat it
  // over every vertex of the item.
  void visit(const SphereSet& spheres) override { fromItems(spheres); }
  void visit(const SpriteSet& sprites) override { fromItems(sprites); }
  void visit(const TextSet& texts) override { colors = texts.colors(); }

 private:
  void fromItems(const CentredSet& set) { colors = fromBytes(set.rgba(), set.uniformColor()); }
  const DrawContext& context_;
};

}  // namespace

std::vector<Color> shapeColors(const Shape& shape, const DrawContext& context) {
  ColorReader reader(context);
  shape.accept(reader);
  return reader.colors;
}

}  // namespace model
}  // namespace rglvtk
