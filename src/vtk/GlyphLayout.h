#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace rglvtk {
namespace vtk {

// Lays a label out from its glyphs, each rendered once by FreeType and kept.
//
// VTK's text renderer (vtkTextRenderer::RenderString) lays out and rasterises
// a whole string per call and exposes no glyph metrics, so 1e5 distinct
// labels ("1", "2", ...) cost 1e5 renders (about 1 s, half of it measuring
// the string again for its placement). Here each distinct character is
// rendered once and a label is composed from the cached bitmaps the way VTK
// composes them (vtkFreeTypeTools::RenderLine: hinted glyphs, the pen
// advanced by each glyph's rounded advance and the font's kerning), so the
// labels look as VTK draws them. Strings with a line break or another
// control character, and fonts FreeType cannot open, are left to VTK.
class GlyphLayout;

// Whether labels (vtk/TextLabels) are composed from glyphs cached here (the
// default) or each string rendered by VTK's text renderer: both draw the
// same pictures, the first far faster for many distinct labels; the tests
// compare them. Applies to labels built afterwards. (Declared here, free
// of VTK's headers, for api.cpp.)
void setLabelGlyphsViaFreeType(bool on);

class GlyphLayout {
 public:
  // `fontFile`: a TrueType/OpenType file; `pixels`: the font size, as VTK's
  // (72 dpi, so points are pixels).
  GlyphLayout(const std::string& fontFile, int pixels);
  ~GlyphLayout();
  GlyphLayout(const GlyphLayout&) = delete;
  GlyphLayout& operator=(const GlyphLayout&) = delete;

  // Whether the font opened (else nothing can be laid out here).
  bool ok() const;

  struct Text {
    // Coverage, `width` x `height`, row 0 at the bottom.
    std::vector<std::uint8_t> coverage;
    int width = 0, height = 0;
    // The ink's bottom-left corner relative to the pen's start on the
    // baseline, in pixels (y up).
    int left = 0, bottom = 0;
    // The pen's travel: the width of the text's box.
    int advance = 0;
  };
  // Measures `utf8` and, when its ink box (one pixel wider and higher) covers
  // at most `rasteriseUpTo` pixels, rasterises it into `out` (else, or with
  // 0, `coverage` stays empty: measured only). False: not laid out here (a
  // control character, invalid UTF-8, a glyph FreeType fails on).
  bool layout(const std::string& utf8, Text& out,
              double rasteriseUpTo = std::numeric_limits<double>::infinity());

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtk
}  // namespace rglvtk
