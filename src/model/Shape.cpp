#include "model/Shape.h"

#include "model/ShapeSprites.h"
#include "model/Spheres.h"
#include "model/Sprites.h"
#include "model/Surface.h"
#include "model/Texts.h"

#include <cmath>
#include <stdexcept>

namespace rglvtk {
namespace model {
namespace {

std::uint8_t toByte(double v) {
  const double c = v < 0 ? 0 : (v > 1 ? 1 : v);
  return static_cast<std::uint8_t>(std::lround(c * 255.0));
}

}  // namespace

bool clippedToScene(ShapeKind kind) {
  return kind == ShapeKind::AbcLines || kind == ShapeKind::Planes;
}

void ShapeVisitor::visit(const SphereSet& spheres) {
  visit(static_cast<const Shape&>(spheres));
}
void ShapeVisitor::visit(const SpriteSet& sprites) {
  visit(static_cast<const Shape&>(sprites));
}
void ShapeVisitor::visit(const ShapeSprites& sprites) {
  visit(static_cast<const Shape&>(sprites));
}
void ShapeVisitor::visit(const Surface& surface) {
  visit(static_cast<const Shape&>(surface));
}
void ShapeVisitor::visit(const TextSet& texts) { visit(static_cast<const Shape&>(texts)); }

bool ColorSpec::translucent() const {
  for (double a : alphas) {
    if (a < 1.0) return true;
  }
  return false;
}

Color ColorSpec::at(std::size_t i) const {
  Color c = colors[i % colors.size()];
  c.a = alphas[i % alphas.size()];
  return c;
}

void ColorSpec::appendBytes(std::size_t i, std::vector<std::uint8_t>& out) const {
  const Color& c = colors[i % colors.size()];
  out.push_back(toByte(c.r));
  out.push_back(toByte(c.g));
  out.push_back(toByte(c.b));
  out.push_back(toByte(alphas[i % alphas.size()]));
}

void ColorSpec::check() const {
  if (colors.empty() || alphas.empty()) {
    throw std::invalid_argument("at least one colour and one alpha are needed");
  }
}

}  // namespace model
}  // namespace rglvtk
