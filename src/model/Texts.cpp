#include "model/Texts.h"

#include "model/geom.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rglvtk {
namespace model {

TextSet TextSet::fromCoordinates(const double* x, const double* y, const double* z,
                                 std::size_t n, const std::vector<std::string>& texts,
                                 const std::vector<bool>& present, Adjust adj,
                                 const ColorSpec& colors, const Material& material,
                                 std::string fontFile, int fontSize) {
  colors.check();
  if (texts.size() != n || present.size() != n) {
    throw std::invalid_argument("'text' must have one string per anchor");
  }
  TextSet s;
  s.kind_ = ShapeKind::Texts;
  s.material_ = material;
  if (!std::isfinite(adj.x) || !std::isfinite(adj.y) || !std::isfinite(adj.em)) {
    throw std::invalid_argument("'adj' must be finite");
  }
  s.adj_ = adj;
  s.fontFile_ = std::move(fontFile);
  s.fontSize_ = fontSize;
  s.translucent_ = colors.translucent();
  std::size_t beyond = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (present[i]) {
      // Code points: every byte but UTF-8's continuation bytes.
      std::size_t characters = 0;
      for (unsigned char c : texts[i]) characters += (c & 0xC0) != 0x80 ? 1 : 0;
      if (characters > kMaxLabelCharacters) {
        throw std::invalid_argument("'text' has a label of " + std::to_string(characters) +
                                    " characters (label " + std::to_string(i + 1) +
                                    "); at most " + std::to_string(kMaxLabelCharacters) +
                                    " are allowed");
      }
    }
    // Anchors beyond +-kMaxCoordinate too (model/geom.h): a label at 1e308
    // took the camera, and every other shape, with it.
    if (!present[i] || !drawable(x[i]) || !drawable(y[i]) || !drawable(z[i])) {
      ++s.dropped_;
      if (present[i] && (beyondRange(x[i]) || beyondRange(y[i]) || beyondRange(z[i]))) ++beyond;
      continue;
    }
    s.anchors_.insert(s.anchors_.end(), {x[i], y[i], z[i]});
    s.texts_.push_back(texts[i]);
    s.colors_.push_back(colors.at(i));
    s.bounds_.add(&s.anchors_[s.anchors_.size() - 3]);
  }
  warnBeyondRange(beyond, beyond == 1 ? "label" : "labels", "'x', 'y', 'z'");
  return s;
}

TextSet TextSet::fromMargin(const MarginEdge& edge, const std::vector<MarginCoord>& coords,
                            const MarginFrame& frame, const std::vector<std::string>& texts,
                            const std::vector<bool>& present, Adjust adj,
                            const ColorSpec& colors, const Material& material,
                            std::string fontFile, int fontSize) {
  const std::size_t n = coords.size();
  std::vector<double> x(n), y(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 p{0, 0, 0};
    // A floating edge the first view gives no ticks starts on the fixed
    // edge of the same name.
    MarginEdge fixed = edge;
    fixed.floating = false;
    if (!marginPoint(edge, coords[i], frame, &p) && !marginPoint(fixed, coords[i], frame, &p)) {
      throw std::invalid_argument("margin text needs a bounding box with room");
    }
    x[i] = p[0];
    y[i] = p[1];
    z[i] = p[2];
  }
  TextSet s = fromCoordinates(x.data(), y.data(), z.data(), n, texts, present, adj, colors,
                              material, std::move(fontFile), fontSize);
  s.marginEdge_ = edge;
  for (std::size_t i = 0; i < n; ++i) {
    if (present[i]) s.marginCoords_.push_back(coords[i]);
  }
  return s;
}

bool TextSet::marginAnchors(const MarginFrame& frame, std::vector<double>* anchors) const {
  bool moved = false;
  if (anchors->size() != 3 * marginCoords_.size()) *anchors = anchors_;
  for (std::size_t i = 0; i < marginCoords_.size(); ++i) {
    Vec3 p{0, 0, 0};
    if (!marginPoint(marginEdge_, marginCoords_[i], frame, &p)) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      double& v = (*anchors)[3 * i + k];
      if (v != p[k]) {
        v = p[k];
        moved = true;
      }
    }
  }
  return moved;
}

std::shared_ptr<const DrawnGeometry> TextSet::drawn(const DrawContext&) const {
  auto g = std::make_shared<DrawnGeometry>();
  g->primitive = DrawnGeometry::Primitive::Points;
  g->material = material_;
  g->positions = anchors_;
  ColorSpec spec;
  for (const Color& c : colors_) {
    spec.colors.push_back(c);
    spec.alphas.push_back(c.a);
  }
  for (std::size_t i = 0; i < colors_.size(); ++i) spec.appendBytes(i, g->rgba);
  if (!colors_.empty()) g->uniformColor = colors_[0];
  return g;
}

}  // namespace model
}  // namespace rglvtk
