#pragma once
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "model/MarginText.h"
#include "model/Shape.h"

namespace rglvtk {
namespace model {

// Where a label sits against its anchor, as R's text(adj = ): x = 0 starts
// the text at the anchor, 1 ends it there, 0.5 centres it; y likewise from
// the bottom (0) to the top (1). Any value works (1.5 leaves a gap).
struct Adjust {
  double x = 0.5;
  double y = 0.5;
  // Then this many widths of an "m" to the right: rgl's pos = 2 and 4
  // offsets (adj says where the text's own extent goes).
  double em = 0.0;
};

// The longest label, in characters (UTF-8 code points): each distinct label
// is rendered to an image, so one of 1e7 characters took minutes and
// gigabytes. R checks it first (R/checks.R); this keeps the model whole.
constexpr std::size_t kMaxLabelCharacters = 10000;

// Screen-aligned text labels at 3D anchors (thesis 4.3.3), one colour per
// label. A label with an NA text or a non-finite anchor is skipped.
class TextSet : public Shape {
 public:
  // `present[i]` is false for an NA text.
  static TextSet fromCoordinates(const double* x, const double* y, const double* z,
                                 std::size_t n, const std::vector<std::string>& texts,
                                 const std::vector<bool>& present, Adjust adj,
                                 const ColorSpec& colors, const Material& material,
                                 std::string fontFile, int fontSize);

  // rgl 1.x's margin text: labels at margin coordinates against `edge`,
  // their first anchors placed in `frame` (the view's when drawn); the
  // renderer moves them for every view (marginAnchors()). Every label needs
  // a place in `frame` (its box not empty).
  static TextSet fromMargin(const MarginEdge& edge, const std::vector<MarginCoord>& coords,
                            const MarginFrame& frame, const std::vector<std::string>& texts,
                            const std::vector<bool>& present, Adjust adj,
                            const ColorSpec& colors, const Material& material,
                            std::string fontFile, int fontSize);

  std::size_t vertexCount() const override { return texts_.size(); }
  std::size_t primitiveCount() const override { return texts_.size(); }

  const std::vector<double>& anchors() const { return anchors_; }  // xyz interleaved
  const std::vector<std::string>& texts() const { return texts_; }  // UTF-8
  const std::vector<Color>& colors() const { return colors_; }
  Adjust adj() const { return adj_; }
  // A TrueType file (empty: the renderer's built-in font) and pixel height.
  const std::string& fontFile() const { return fontFile_; }
  int fontSize() const { return fontSize_; }

  // Margin text: its edge and one margin coordinate per label kept.
  bool isMargin() const { return !marginCoords_.empty(); }
  const MarginEdge& marginEdge() const { return marginEdge_; }
  const std::vector<MarginCoord>& marginCoords() const { return marginCoords_; }
  // The anchors for `frame` into `anchors` (xyz interleaved, one per label);
  // a label without a place there keeps its value. False when none moved.
  bool marginAnchors(const MarginFrame& frame, std::vector<double>* anchors) const;

  // The anchors as points in the labels' colours. The glyphs themselves are
  // drawn by the renderer's font engine, facing the screen at a fixed pixel
  // size (vtk/TextLabels.h), so they are not part of the model's geometry.
  std::shared_ptr<const DrawnGeometry> drawn(const DrawContext& context) const override;
  void accept(ShapeVisitor& visitor) const override { visitor.visit(*this); }

 private:
  std::vector<double> anchors_;
  std::vector<std::string> texts_;
  std::vector<Color> colors_;
  Adjust adj_;
  std::string fontFile_;
  int fontSize_ = 16;
  MarginEdge marginEdge_;
  std::vector<MarginCoord> marginCoords_;
};

}  // namespace model
}  // namespace rglvtk
