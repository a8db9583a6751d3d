#include "vtk/GlyphLayout.h"

#include <algorithm>
#include <climits>
#include <unordered_map>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace rglvtk {
namespace vtk {

namespace {

// The next code point of `s` from `i` (advanced past it); -1 for invalid
// UTF-8.
long nextCodePoint(const std::string& s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  int extra = 0;
  long cp = 0;
  if (c < 0x80) {
    ++i;
    return c;
  } else if ((c & 0xE0) == 0xC0) {
    extra = 1;
    cp = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    extra = 2;
    cp = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    extra = 3;
    cp = c & 0x07;
  } else {
    return -1;
  }
  if (i + extra >= s.size()) return -1;
  for (int k = 1; k <= extra; ++k) {
    const unsigned char d = byte(i + k);
    if ((d & 0xC0) != 0x80) return -1;
    cp = (cp << 6) | (d & 0x3F);
  }
  i += static_cast<std::size_t>(extra) + 1;
  return cp;
}

struct Glyph {
  FT_UInt index = 0;
  int left = 0, top = 0;  // bitmap's top-left relative to the pen, y up
  int width = 0, rows = 0;
  int advance = 0;
  std::vector<std::uint8_t> bitmap;  // rows top-down
};

}  // namespace

struct GlyphLayout::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  bool kerning = false;
  std::unordered_map<long, Glyph> glyphs;
  std::unordered_map<long, bool> failed;

  const Glyph* glyph(long cp) {
    auto hit = glyphs.find(cp);
    if (hit != glyphs.end()) return &hit->second;
    if (failed.count(cp)) return nullptr;
    Glyph g;
    g.index = FT_Get_Char_Index(face, static_cast<FT_ULong>(cp));
    // As VTK's glyph cache loads them: hinted, rendered to 8-bit coverage.
    if (FT_Load_Glyph(face, g.index, FT_LOAD_DEFAULT) != 0 ||
        FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL) != 0) {
      failed[cp] = true;
      return nullptr;
    }
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    if (bm.pixel_mode != FT_PIXEL_MODE_GRAY && bm.rows > 0 && bm.width > 0) {
      failed[cp] = true;
      return nullptr;
    }
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.width = static_cast<int>(bm.width);
    g.rows = static_cast<int>(bm.rows);
    g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
    g.bitmap.resize(static_cast<std::size_t>(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r) {
      const unsigned char* row = bm.buffer + static_cast<std::ptrdiff_t>(r) * bm.pitch;
      std::copy(row, row + g.width, g.bitmap.begin() + static_cast<std::ptrdiff_t>(r) * g.width);
    }
    return &glyphs.emplace(cp, std::move(g)).first->second;
  }
};

GlyphLayout::GlyphLayout(const std::string& fontFile, int pixels) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  if (fontFile.empty() || FT_Init_FreeType(&s.library) != 0) return;
  if (FT_New_Face(s.library, fontFile.c_str(), 0, &s.face) != 0 ||
      FT_Set_Char_Size(s.face, static_cast<FT_F26Dot6>(pixels) * 64,
                       static_cast<FT_F26Dot6>(pixels) * 64, 72, 72) != 0) {
    if (s.face != nullptr) FT_Done_Face(s.face);
    s.face = nullptr;
    return;
  }
  s.kerning = FT_HAS_KERNING(s.face);
}

GlyphLayout::~GlyphLayout() {
  if (impl_->face != nullptr) FT_Done_Face(impl_->face);
  if (impl_->library != nullptr) FT_Done_FreeType(impl_->library);
}

bool GlyphLayout::ok() const { return impl_->face != nullptr; }

bool GlyphLayout::layout(const std::string& utf8, Text& out, double rasteriseUpTo) {
  Impl& s = *impl_;
  if (s.face == nullptr) return false;
  struct Placed {
    const Glyph* glyph;
    long x;
  };
  std::vector<Placed> placed;
  placed.reserve(utf8.size());
  long pen = 0;
  FT_UInt previous = 0;
  long minX = LONG_MAX, maxX = LONG_MIN, minY = LONG_MAX, maxY = LONG_MIN;
  for (std::size_t i = 0; i < utf8.size();) {
    const long cp = nextCodePoint(utf8, i);
    if (cp < 0x20 || cp == 0x7F) return false;  // line breaks, tabs, invalid: VTK's
    const Glyph* g = s.glyph(cp);
    if (g == nullptr) return false;
    if (s.kerning && previous != 0 && g->index != 0) {
      FT_Vector delta;
      if (FT_Get_Kerning(s.face, previous, g->index, FT_KERNING_DEFAULT, &delta) == 0) {
        pen += delta.x >> 6;
      }
    }
    if (g->width > 0 && g->rows > 0) {
      placed.push_back({g, pen});
      minX = std::min(minX, pen + g->left);
      maxX = std::max(maxX, pen + g->left + g->width);
      minY = std::min<long>(minY, g->top - g->rows);
      maxY = std::max<long>(maxY, g->top);
    }
    pen += g->advance;
    previous = g->index;
    if (pen > INT_MAX / 4 || pen < -(INT_MAX / 4)) return false;
  }
  out.advance = static_cast<int>(pen);
  if (placed.empty()) {
    out.width = out.height = out.left = out.bottom = 0;
    out.coverage.clear();
    return true;
  }
  out.left = static_cast<int>(minX);
  out.bottom = static_cast<int>(minY);
  out.width = static_cast<int>(maxX - minX);
  out.height = static_cast<int>(maxY - minY);
  out.coverage.clear();
  if ((out.width + 1.0) * (out.height + 1.0) > rasteriseUpTo) return true;
  out.coverage.assign(static_cast<std::size_t>(out.width) * out.height, 0);
  for (const Placed& p : placed) {
    const Glyph& g = *p.glyph;
    const int x0 = static_cast<int>(p.x + g.left - minX);
    for (int r = 0; r < g.rows; ++r) {
      // Bitmap row r (from the top) is y = top - 1 - r above the baseline.
      const int y = static_cast<int>(g.top - 1 - r - minY);
      std::uint8_t* dst = out.coverage.data() + static_cast<std::size_t>(y) * out.width + x0;
      const std::uint8_t* src = g.bitmap.data() + static_cast<std::size_t>(r) * g.width;
      // Overlapping glyphs (kerned pairs) keep the larger coverage.
      for (int c = 0; c < g.width; ++c) dst[c] = std::max(dst[c], src[c]);
    }
  }
  return true;
}

}  // namespace vtk
}  // namespace rglvtk
