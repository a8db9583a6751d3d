#include "vtk/TextLabels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLTexture.h>
#include <vtkTextureObject.h>
#include <vtkTypeInt32Array.h>
#include <vtkUniforms.h>
#include <vtkUnsignedCharArray.h>

#include "base/Messages.h"
#include "vtk/DrawStateActor.h"
#include "vtk/GlyphLayout.h"
#include "vtk/TileViewport.h"

namespace rglvtk {
namespace vtk {

// Labels from cached glyphs (GlyphLayout) where they can be; false: every
// string through VTK's text renderer (the tests compare the two).
bool glyphsViaFreeType = true;

void setLabelGlyphsViaFreeType(bool on) { glyphsViaFreeType = on; }

namespace {

// Atlas pages: 2048² one-byte texels (4 MB) fit every GL's texture limit and
// keep the last, partly filled page small.
constexpr int kPageSize = 2048;
// An empty texel right and above each piece: a sample that strays past a
// piece's edge reads nothing rather than its neighbour.
constexpr int kPad = 1;
// A label that would cover more pixels than this (a 10,000-character label
// at a few hundred pixels) is left out with a warning rather than making
// VTK's text renderer allocate gigabytes.
constexpr double kMaxLabelPixels = 1 << 24;

// Where a label's text goes, as rgl places FreeType text: its baseline's
// start `adj.x` of its width left of the anchor and `adj.y` of the font's
// ascender below it, then `adj.em` widths of an "m" to the right (pos 2
// and 4). VTK renders each label justified left and bottom, its text box's
// bottom (the font's descent line) at the anchor; the returned offset moves
// it from there, in pixels. Huge adjustments stay representable (a label
// far off screen).
int toPixels(double v) { return static_cast<int>(std::lround(std::clamp(v, -1e6, 1e6))); }

// VTK's box spans the font's line: from the descent line (Descent below the
// baseline) to the ascent line. Its own Ascent is smaller than the font's
// ascender, so that is taken from the box. The baseline sits one pixel lower
// than the box says: VTK rounds the anchor down where rgl's raster position
// does not (measured against rgl's pictures).
struct LineMetrics {
  double baseline;  // above the box's bottom
  double ascender;
};
LineMetrics lineMetrics(const vtkTextRenderer::Metrics& m) {
  return {m.BottomLeft[1] - m.Descent[1] + 1.0,
          (m.TopLeft[1] - m.BottomLeft[1] + 1.0) + m.Descent[1]};
}

std::array<int, 2> rglOffset(vtkTextRenderer* renderer, vtkTextProperty* p,
                             const std::string& text, model::Adjust adj) {
  vtkTextRenderer::Metrics m;
  if (renderer == nullptr || text.empty() || !renderer->GetMetrics(p, vtkStdString(text), m, 72)) {
    return {0, 0};
  }
  const double width = m.TopRight[0] - m.TopLeft[0];
  const LineMetrics line = lineMetrics(m);
  double em = 0.0;
  if (adj.em != 0.0) {
    vtkTextRenderer::Metrics mm;
    if (renderer->GetMetrics(p, vtkStdString("m"), mm, 72)) em = mm.TopRight[0] - mm.TopLeft[0];
  }
  return {toPixels(-adj.x * width - m.BottomLeft[0] + adj.em * em),
          toPixels(-adj.y * line.ascender - line.baseline)};
}

// The text property every label of a style is rendered with. White: the
// atlas holds coverage only, and each label's colour comes from its quad.
// Justified left and bottom: rglOffset() places the text.
void configure(vtkTextProperty* p, const LabelStyle& style, int pixels) {
  if (!style.fontFile.empty()) {
    p->SetFontFamily(VTK_FONT_FILE);
    p->SetFontFile(style.fontFile.c_str());
  }
  p->SetFontSize(pixels);
  p->SetColor(1.0, 1.0, 1.0);
  p->SetOpacity(1.0);
  p->SetJustificationToLeft();
  p->SetVerticalJustificationToBottom();
}

// The next double towards zero (away from it at zero): never overflows.
double beside(double v) { return std::nextafter(v, v == 0.0 ? 1.0 : 0.0); }

std::uint8_t toByte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

// VTK's billboards round the anchor's display position down to a pixel and
// put the text's bottom-left corner at a whole-pixel offset from it
// (vtkBillboardTextActor3D::GenerateQuad); this does the same on the GPU,
// after VTK has computed gl_Position of the anchor. rglCorner is the
// corner's offset in pixels; the uniforms are the renderer's size and
// its display origin as VTK's coordinate conversion uses them. While a tile
// of a supersampled frame renders (vtk/TileViewport.h) they are those of the
// subscene's whole viewport, and rglCrop (scale xy, offset zw) takes its
// normalised device coordinates to the tile's, so that labels land on the
// pixels they have in the untiled frame; (1, 1, 0, 0) otherwise.
const char* kCornerDeclaration =
    "//VTK::Camera::Dec\n"
    "in vec2 rglCorner;\n";
const char* kCornerCode =
    "//VTK::PositionVC::Impl\n"
    "  {\n"
    "    vec2 rglNdc = (gl_Position.xy / gl_Position.w - rglCrop.zw) / rglCrop.xy;\n"
    "    vec2 rglScale = max(rglViewportSize - 1.0, vec2(1.0));\n"
    "    vec2 rglAnchor = floor((rglNdc + 1.0) * 0.5 * rglScale + rglDisplayOffset);\n"
    "    vec2 rglAt = (rglAnchor + rglCorner - rglDisplayOffset) / rglScale * 2.0 - 1.0;\n"
    "    gl_Position.xy = (rglAt * rglCrop.xy + rglCrop.zw) * gl_Position.w;\n"
    "  }\n";
// The atlas holds coverage in its one channel: it becomes the alpha of the
// label's colour (VTK would take a one-channel texture for luminance).
const char* kCoverageCode =
    "  gl_FragData[0] = gl_FragData[0] *\n"
    "      vec4(1.0, 1.0, 1.0, texture(actortexture, tcoordVCVSOutput).r);\n";

// One rectangle of a rendered string in the atlas: the whole string, or a
// tile of one wider or taller than a page.
struct Piece {
  int dx = 0, dy = 0;  // bottom-left corner, pixels from the rounded anchor
  int w = 0, h = 0;
  int page = 0, u = 0, v = 0;  // its texels' bottom-left in the page
};

struct Page {
  // kPageSize wide, row 0 at the bottom; freed once on the GPU.
  std::vector<std::uint8_t> texels;
  int shelfX = 0, shelfY = 0, shelfH = 0;
  int height = 0;  // rows in use
  // One channel on the GPU too: vtkTexture would expand it to RGBA and keep
  // that copy as well (vtkOpenGLTexture::Load), 8 bytes for each texel.
  vtkSmartPointer<vtkTextureObject> onGpu;
  vtkSmartPointer<vtkOpenGLTexture> texture = vtkSmartPointer<vtkOpenGLTexture>::New();
  vtkSmartPointer<vtkActor> actor;
};

vtkSmartPointer<vtkBillboardTextActor3D> newTextActor(const LabelStyle& style, int pixels,
                                                      const std::string& text,
                                                      const double* at, const model::Color& c) {
  auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  // VTK draws it as a textured quad whose actor is lit like any other: a
  // light away from the viewer would grey white text.
  vtkNew<vtkPropCollection> parts;
  label->GetActors(parts);
  parts->InitTraversal();
  while (vtkProp* part = parts->GetNextProp()) {
    if (auto* actor = vtkActor::SafeDownCast(part)) actor->GetProperty()->LightingOff();
  }
  label->SetInput(text.c_str());
  label->SetPosition(at[0], at[1], at[2]);
  vtkTextProperty* p = label->GetTextProperty();
  configure(p, style, pixels);
  p->SetColor(c.r, c.g, c.b);
  p->SetOpacity(c.a);
  std::array<int, 2> offset = rglOffset(vtkTextRenderer::GetInstance(), p, text, style.adj);
  label->SetDisplayOffset(offset.data());
  return label;
}

}  // namespace

struct LabelProp::Impl {
  LabelSource source;
  LabelStyle style;
  double scale = 1.0;
  int builtPixels = 0;  // the pixel size the atlas was rendered at (0: none)
  // Each distinct string's pieces: [first, first + count) of `pieces`.
  std::unordered_map<std::string, std::pair<std::uint32_t, std::uint32_t>> strings;
  std::vector<Piece> pieces;
  std::vector<Page> pages;
  double bounds[6] = {0, 0, 0, 0, 0, 0};
  // The GPU's copies were released (the prop left a renderer) after the
  // texels were freed: the strings are rendered again before they are drawn.
  bool lost = false;

  int pixels() const { return std::max(1, static_cast<int>(style.pixels * scale + 0.5)); }
  void render();
  // Renders one distinct string into the atlas: from cached glyphs where
  // `glyphs` can lay it out, else by VTK's text renderer.
  void renderString(vtkTextRenderer* renderer, vtkTextProperty* p, GlyphLayout& glyphs,
                    const std::string& text, vtkImageData* image, std::size_t& skipped);
  // Copies coverage (`w` x `h`, row 0 at the bottom; byte (x, y) at
  // data[y * rowStride + x * pixelStride]) into atlas pieces whose
  // bottom-left is (dx, dy) pixels from the anchor.
  void placeCoverage(const std::uint8_t* data, int w, int h, std::size_t rowStride,
                     int pixelStride, int dx, int dy);
  bool tooLarge(double area, const std::string& text) const;
  // Where composed labels go, to agree with VTK's: see calibrate().
  void calibrate(vtkTextRenderer* renderer, vtkTextProperty* p, GlyphLayout& glyphs,
                 vtkImageData* image);
  int emWidth = -1;  // of the atlas's font and size; -1: not measured yet
  double ascender = 0;  // of the font's line as rglOffset() takes it, pixels
  std::array<int, 2> glyphShift{0, 0};
  bool useGlyphs = false;
  Piece& place(int w, int h);
  void buildMeshes();
  void rebuild();
  void upload(vtkOpenGLRenderWindow* window);
};

Piece& LabelProp::Impl::place(int w, int h) {
  // Shelves: pieces left to right in rows as high as their tallest.
  if (pages.empty()) pages.emplace_back();
  Page* pg = &pages.back();
  if (pg->shelfX + w + kPad > kPageSize) {
    pg->shelfY += pg->shelfH;
    pg->shelfX = 0;
    pg->shelfH = 0;
  }
  if (pg->shelfY + h + kPad > kPageSize) {
    pages.emplace_back();
    pg = &pages.back();
  }
  if (pg->texels.empty()) pg->texels.assign(static_cast<std::size_t>(kPageSize) * kPageSize, 0);
  Piece piece;
  piece.w = w;
  piece.h = h;
  piece.page = static_cast<int>(pages.size() - 1);
  piece.u = pg->shelfX;
  piece.v = pg->shelfY;
  pg->shelfX += w + kPad;
  pg->shelfH = std::max(pg->shelfH, h + kPad);
  pg->height = std::max(pg->height, pg->shelfY + pg->shelfH);
  pieces.push_back(piece);
  return pieces.back();
}

bool LabelProp::Impl::tooLarge(double area, const std::string& text) const {
  if (area <= kMaxLabelPixels) return false;
  pushMessage("a label of " + std::to_string(text.size()) + " bytes would cover " +
              std::to_string(static_cast<long long>(area)) +
              " pixels at this text size; it is left out");
  return true;
}

void LabelProp::Impl::placeCoverage(const std::uint8_t* data, int w, int h,
                                    std::size_t rowStride, int pixelStride, int dx, int dy) {
  const int tile = kPageSize - kPad;
  for (int y0 = 0; y0 < h; y0 += tile) {
    const int th = std::min(tile, h - y0);
    for (int x0 = 0; x0 < w; x0 += tile) {
      const int tw = std::min(tile, w - x0);
      Piece& piece = place(tw, th);
      piece.dx = dx + x0;
      piece.dy = dy + y0;
      std::uint8_t* out = pages[static_cast<std::size_t>(piece.page)].texels.data();
      for (int y = 0; y < th; ++y) {
        const std::uint8_t* in = data + static_cast<std::size_t>(y0 + y) * rowStride +
                                 static_cast<std::size_t>(x0) * pixelStride;
        std::uint8_t* row = out + static_cast<std::size_t>(piece.v + y) * kPageSize + piece.u;
        for (int x = 0; x < tw; ++x) row[x] = in[static_cast<std::size_t>(pixelStride) * x];
      }
    }
  }
}

// The ink's bottom-left corner of coverage data (as placeCoverage() reads
// it), relative to its own bottom-left; false if it is all empty.
bool inkCorner(const std::uint8_t* data, int w, int h, std::size_t rowStride, int pixelStride,
               std::array<int, 2>& corner) {
  int minX = w, minY = h;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (data[static_cast<std::size_t>(y) * rowStride + static_cast<std::size_t>(x) * pixelStride] == 0) {
        continue;
      }
      minX = std::min(minX, x);
      minY = std::min(minY, y);
    }
  }
  corner = {minX, minY};
  return minX < w;
}

// VTK's metrics place a string from its text box (the font's ascent and
// descent as VTK measures them, not FreeType's size metrics), so one string
// is drawn both ways and the composed labels are moved by the difference of
// their ink: they then land where VTK's rendering of the same string would.
// Should the two disagree on that string's shape, every string goes to VTK.
void LabelProp::Impl::calibrate(vtkTextRenderer* renderer, vtkTextProperty* p,
                                GlyphLayout& glyphs, vtkImageData* image) {
  useGlyphs = false;
  if (!glyphs.ok()) return;
  const std::string probe = "Hg|";
  vtkTextRenderer::Metrics m;
  int dims[2] = {0, 0};
  GlyphLayout::Text laid;
  if (!renderer->GetMetrics(p, vtkStdString(probe), m, 72) ||
      !renderer->RenderString(p, vtkStdString(probe), image, dims, 72) || dims[0] <= 0 ||
      dims[1] <= 0 || !glyphs.layout(probe, laid) || laid.width <= 0) {
    return;
  }
  int extent[6];
  image->GetExtent(extent);
  const auto* rgba = static_cast<const std::uint8_t*>(image->GetScalarPointer());
  std::array<int, 2> vtkInk, glyphInk;
  if (!inkCorner(rgba + 3, dims[0], dims[1],
                 static_cast<std::size_t>(extent[1] - extent[0] + 1) * 4, 4, vtkInk) ||
      !inkCorner(laid.coverage.data(), laid.width, laid.height,
                 static_cast<std::size_t>(laid.width), 1, glyphInk)) {
    return;
  }
  // Both with adj = 0: VTK's box bottom-left at the anchor moved up to the
  // baseline (rglOffset()), the composed text's pen start at the anchor.
  model::Adjust none;
  none.x = none.y = 0.0;
  const std::array<int, 2> offset = rglOffset(renderer, p, probe, none);
  const int vtkX = extent[0] + vtkInk[0] + offset[0];
  const int vtkY = extent[2] + vtkInk[1] + offset[1];
  glyphShift = {vtkX - (laid.left + glyphInk[0]), vtkY - (laid.bottom + glyphInk[1])};
  ascender = lineMetrics(m).ascender;
  useGlyphs = std::abs(glyphShift[0]) <= 2 && std::abs(glyphShift[1]) <= laid.height;
}

void LabelProp::Impl::renderString(vtkTextRenderer* renderer, vtkTextProperty* p,
                                   GlyphLayout& glyphs, const std::string& text,
                                   vtkImageData* image, std::size_t& skipped) {
  GlyphLayout::Text laid;
  // Measured and rasterised in one pass, unless it is too large to draw.
  if (useGlyphs && glyphs.layout(text, laid, kMaxLabelPixels)) {
    if (laid.width == 0 || laid.height == 0) return;  // only spaces: nothing to draw
    if (tooLarge((laid.width + 1.0) * (laid.height + 1.0), text)) return;
    // rgl's placement (see rglOffset()): the baseline's start adj.x of the
    // box's width left of the anchor, adj.y of the ascender below it.
    const model::Adjust adj = style.adj;
    if (adj.em != 0.0 && emWidth < 0) {
      GlyphLayout::Text m;
      emWidth = glyphs.layout("m", m, 0.0) ? std::max(m.advance - 1, 0) : 0;
    }
    // VTK's metrics give a box's width as its last pixel column, one less
    // than the pen's travel.
    const int width = std::max(laid.advance - 1, 0);
    const int x = toPixels(-adj.x * width + adj.em * std::max(emWidth, 0));
    const int y = toPixels(-adj.y * ascender);
    placeCoverage(laid.coverage.data(), laid.width, laid.height,
                  static_cast<std::size_t>(laid.width), 1, laid.left + x + glyphShift[0],
                  laid.bottom + y + glyphShift[1]);
    return;
  }
  const vtkStdString str(text);
  // A long string is measured first: rendering it would allocate its whole
  // image (rounded up to powers of two), four bytes a pixel.
  if (static_cast<double>(text.size()) * pixels() > 65536.0) {
    int box[4] = {0, 0, 0, 0};
    if (!renderer->GetBoundingBox(p, str, box, 72)) {
      ++skipped;
      return;
    }
    if (tooLarge((box[1] - box[0] + 1.0) * (box[3] - box[2] + 1.0), text)) return;
  }
  int dims[2] = {0, 0};
  if (!renderer->RenderString(p, str, image, dims, 72)) {
    ++skipped;
    return;
  }
  if (dims[0] <= 0 || dims[1] <= 0) return;
  int extent[6];
  image->GetExtent(extent);
  const int rowLength = extent[1] - extent[0] + 1;
  const std::array<int, 2> offset = rglOffset(renderer, p, text, style.adj);
  const auto* rgba = static_cast<const std::uint8_t*>(image->GetScalarPointer());
  // The image starts at the text's bounding box, relative to the anchor (its
  // extent), as VTK's billboards place it; coverage is its alpha.
  placeCoverage(rgba + 3, dims[0], dims[1], static_cast<std::size_t>(rowLength) * 4, 4,
                extent[0] + offset[0], extent[2] + offset[1]);
}

void LabelProp::Impl::render() {
  strings.clear();
  pieces.clear();
  pages.clear();
  builtPixels = pixels();
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  if (renderer == nullptr) throw std::runtime_error("VTK's text renderer is not available");
  vtkNew<vtkTextProperty> p;
  configure(p, style, builtPixels);
  vtkNew<vtkImageData> image;
  GlyphLayout glyphs(glyphsViaFreeType ? style.fontFile : std::string(), builtPixels);
  emWidth = -1;
  calibrate(renderer, p, glyphs, image);
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < source.count; ++i) {
    const std::string& text = source.texts[i];
    auto hit = strings.try_emplace(text, static_cast<std::uint32_t>(pieces.size()), 0);
    if (!hit.second) continue;  // rendered once for every label showing it
    // An empty label draws nothing (as VTK's text actors).
    if (!text.empty()) renderString(renderer, p, glyphs, text, image, skipped);
    hit.first->second.second = static_cast<std::uint32_t>(pieces.size()) - hit.first->second.first;
  }
  if (skipped > 0) {
    pushMessage("VTK's text renderer could not render " + std::to_string(skipped) +
                " label" + (skipped == 1 ? "" : "s"));
  }
  // The last page only as high as its rows in use.
  for (Page& pg : pages) {
    pg.texels.resize(static_cast<std::size_t>(kPageSize) * std::max(1, pg.height));
    pg.texels.shrink_to_fit();
  }
}

void LabelProp::Impl::buildMeshes() {
  std::vector<std::size_t> quads(pages.size(), 0);
  const std::pair<std::uint32_t, std::uint32_t> none{0, 0};
  std::vector<const std::pair<std::uint32_t, std::uint32_t>*> ranges(source.count, &none);
  for (std::size_t i = 0; i < source.count; ++i) {
    auto it = strings.find(source.texts[i]);
    if (it == strings.end()) continue;
    ranges[i] = &it->second;
    for (std::uint32_t k = 0; k < it->second.second; ++k) {
      ++quads[static_cast<std::size_t>(pieces[it->second.first + k].page)];
    }
  }
  struct Arrays {
    double* xyz;
    std::uint8_t* rgba;
    float* st;
    float* corner;
    std::int32_t* cells;
    std::int32_t next = 0;
  };
  std::vector<Arrays> arrays(pages.size());
  for (std::size_t pgi = 0; pgi < pages.size(); ++pgi) {
    Page& pg = pages[pgi];
    const vtkIdType vertices = static_cast<vtkIdType>(4 * quads[pgi]);
    vtkNew<vtkDoubleArray> xyz;
    xyz->SetNumberOfComponents(3);
    xyz->SetNumberOfTuples(vertices);
    vtkNew<vtkPoints> points;
    points->SetData(xyz);
    vtkNew<vtkUnsignedCharArray> rgba;
    rgba->SetName("rglColors");
    rgba->SetNumberOfComponents(4);
    rgba->SetNumberOfTuples(vertices);
    vtkNew<vtkFloatArray> st;
    st->SetName("rglTCoords");
    st->SetNumberOfComponents(2);
    st->SetNumberOfTuples(vertices);
    vtkNew<vtkFloatArray> corner;
    corner->SetName("rglCorner");
    corner->SetNumberOfComponents(2);
    corner->SetNumberOfTuples(vertices);
    vtkNew<vtkTypeInt32Array> connectivity;
    connectivity->SetNumberOfValues(vertices);
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->GetPointData()->SetScalars(rgba);
    data->GetPointData()->SetTCoords(st);
    data->GetPointData()->AddArray(corner);
    arrays[pgi] = {xyz->GetPointer(0), rgba->GetPointer(0), st->GetPointer(0),
                   corner->GetPointer(0), connectivity->GetPointer(0)};
    for (vtkIdType k = 0; k < vertices; ++k) connectivity->SetValue(k, static_cast<std::int32_t>(k));
    cells->SetData(4, connectivity);
    data->SetPolys(cells);

    vtkNew<vtkOpenGLPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointData();
    // Shifted to the data's centre for float precision, but never scaled:
    // the corners' one-ulp spread (below) would be scaled up to the whole
    // range of a float when all labels share an anchor.
    mapper->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::AUTO_SHIFT);
    mapper->MapDataArrayToVertexAttribute("rglCorner", "rglCorner",
                                          vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
    pg.actor = makeActor(style.drawState);  // the texts' depth_test, blend, ...
    pg.actor->SetMapper(mapper);
    pg.actor->SetTexture(pg.texture);
    vtkProperty* property = pg.actor->GetProperty();
    property->LightingOff();  // labels are unlit, as RGL's were
    property->SetAmbient(0.0);
    property->SetDiffuse(1.0);
    // Coverage makes every label partly transparent: drawn with the
    // translucent geometry, blended, as VTK's text actors are.
    pg.actor->ForceTranslucentOn();
    vtkShaderProperty* sp = pg.actor->GetShaderProperty();
    sp->AddVertexShaderReplacement("//VTK::Camera::Dec", true, kCornerDeclaration, false);
    sp->AddVertexShaderReplacement("//VTK::PositionVC::Impl", true, kCornerCode, false);
    sp->AddFragmentShaderReplacement("//VTK::TCoord::Impl", true, kCoverageCode, false);
    const float zero[2] = {0.0f, 0.0f};
    sp->GetVertexCustomUniforms()->SetUniform2f("rglViewportSize", zero);
    sp->GetVertexCustomUniforms()->SetUniform2f("rglDisplayOffset", zero);
    const float identity[4] = {1.0f, 1.0f, 0.0f, 0.0f};
    sp->GetVertexCustomUniforms()->SetUniform4f("rglCrop", identity);
  }

  for (std::size_t i = 0; i < source.count; ++i) {
    const double* at = source.anchors + 3 * i;
    const model::Color& c = source.colors[i];
    const std::uint8_t rgba[4] = {toByte(c.r), toByte(c.g), toByte(c.b), toByte(c.a)};
    const auto& range = *ranges[i];
    for (std::uint32_t k = 0; k < range.second; ++k) {
      const Piece& piece = pieces[range.first + k];
      Arrays& a = arrays[static_cast<std::size_t>(piece.page)];
      const Page& pg = pages[static_cast<std::size_t>(piece.page)];
      const float height = static_cast<float>(std::max(1, pg.height));
      const float u0 = static_cast<float>(piece.u) / kPageSize;
      const float u1 = static_cast<float>(piece.u + piece.w) / kPageSize;
      const float v0 = static_cast<float>(piece.v) / height;
      const float v1 = static_cast<float>(piece.v + piece.h) / height;
      // VTK's corner order: bottom left, top left, top right, bottom right.
      const float corners[4][4] = {{0, 0, u0, v0}, {0, 1, u0, v1}, {1, 1, u1, v1}, {1, 0, u1, v0}};
      for (const auto& q : corners) {
        const std::size_t n = static_cast<std::size_t>(a.next++);
        // Every corner at the anchor, but VTK drops triangles whose corners
        // coincide (vtkOpenGLIndexBufferObject): the corners differ by one
        // ulp of x or y, far below what the GPU's floats can tell apart
        // (unless VTK scales the coordinates up: see the mapper).
        a.xyz[3 * n] = q[0] != 0 ? beside(at[0]) : at[0];
        a.xyz[3 * n + 1] = q[1] != 0 ? beside(at[1]) : at[1];
        a.xyz[3 * n + 2] = at[2];
        std::copy(rgba, rgba + 4, a.rgba + 4 * n);
        a.st[2 * n] = q[2];
        a.st[2 * n + 1] = q[3];
        a.corner[2 * n] = static_cast<float>(piece.dx + q[0] * piece.w);
        a.corner[2 * n + 1] = static_cast<float>(piece.dy + q[1] * piece.h);
      }
    }
  }
}

void LabelProp::Impl::rebuild() {
  render();
  buildMeshes();
  lost = false;
}

void LabelProp::Impl::upload(vtkOpenGLRenderWindow* window) {
  for (Page& pg : pages) {
    if (pg.onGpu) continue;
    if (pg.texels.empty()) {
      lost = true;  // released by VTK, and no copy left here
      continue;
    }
    auto texture = vtkSmartPointer<vtkTextureObject>::New();
    texture->SetContext(window);
    if (!texture->Create2DFromRaw(kPageSize, std::max(1, pg.height), 1, VTK_UNSIGNED_CHAR,
                                  pg.texels.data())) {
      throw std::runtime_error("the labels' texture could not be made");
    }
    // Texel for pixel, as VTK's text actors sample theirs.
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
    pg.onGpu = texture;
    pg.texture->SetTextureObject(texture);
    std::vector<std::uint8_t>().swap(pg.texels);
  }
}

vtkStandardNewMacro(LabelProp);

LabelProp::LabelProp() : impl_(std::make_unique<Impl>()) {}

LabelProp::~LabelProp() = default;

void LabelProp::setLabels(const LabelSource& labels, const LabelStyle& style) {
  Impl& s = *impl_;
  const bool sameStyle = style.fontFile == s.style.fontFile && style.pixels == s.style.pixels &&
                         style.adj.x == s.style.adj.x && style.adj.y == s.style.adj.y &&
                         style.adj.em == s.style.adj.em;
  bool rendered = sameStyle && s.builtPixels == s.pixels() && !s.lost;
  for (std::size_t i = 0; rendered && i < labels.count; ++i) {
    rendered = s.strings.count(labels.texts[i]) != 0;
  }
  s.source = labels;
  s.style = style;
  // Labels moved (the bbox's, as the view turns) reuse the strings drawn.
  if (rendered) {
    s.buildMeshes();
  } else {
    s.rebuild();
  }
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (std::size_t i = 0; i < labels.count; ++i) {
    for (int k = 0; k < 3; ++k) {
      const double v = labels.anchors[3 * i + static_cast<std::size_t>(k)];
      lo[k] = i == 0 ? v : std::min(lo[k], v);
      hi[k] = i == 0 ? v : std::max(hi[k], v);
    }
  }
  for (int k = 0; k < 3; ++k) {
    s.bounds[2 * k] = lo[k];
    s.bounds[2 * k + 1] = hi[k];
  }
  Modified();
}

void LabelProp::setPixelScale(double scale) {
  Impl& s = *impl_;
  s.scale = scale;
  if (s.builtPixels == s.pixels()) return;
  s.rebuild();
  Modified();
}

std::size_t LabelProp::labelCount() const { return impl_->source.count; }

std::size_t LabelProp::pageCount() const { return impl_->pages.size(); }

std::vector<vtkSmartPointer<vtkProp>> LabelProp::textActors() const {
  const Impl& s = *impl_;
  std::vector<vtkSmartPointer<vtkProp>> actors;
  actors.reserve(s.source.count);
  for (std::size_t i = 0; i < s.source.count; ++i) {
    if (s.source.texts[i].empty()) continue;
    actors.push_back(newTextActor(s.style, s.pixels(), s.source.texts[i],
                                  s.source.anchors + 3 * i, s.source.colors[i]));
  }
  return actors;
}

int LabelProp::RenderOpaqueGeometry(vtkViewport*) { return 0; }

vtkTypeBool LabelProp::HasTranslucentPolygonalGeometry() {
  return !impl_->pages.empty() && GetVisibility() ? 1 : 0;
}

int LabelProp::RenderTranslucentPolygonalGeometry(vtkViewport* viewport) {
  // Called by VTK's render: nothing may escape.
  try {
    vtkRenderer* renderer = vtkRenderer::SafeDownCast(viewport);
    auto* window = renderer != nullptr
                       ? vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow())
                       : nullptr;
    if (window == nullptr) return 0;
    // The renderer's size and display origin as VTK's billboards convert
    // world to display coordinates (their FastDepthAwareCoordinateConverter).
    const int* size = renderer->GetSize();
    const int* windowSize = window->GetSize();
    const double* vp = renderer->GetViewport();
    float viewportSize[2] = {static_cast<float>(size[0]), static_cast<float>(size[1])};
    float displayOffset[2] = {static_cast<float>(vp[0] * windowSize[0] + 0.5),
                              static_cast<float>(vp[1] * windowSize[1] + 0.5)};
    float crop[4] = {1.0f, 1.0f, 0.0f, 0.0f};
    TileViewport whole;
    if (tileViewport(renderer, &whole)) {
      viewportSize[0] = static_cast<float>(whole.width);
      viewportSize[1] = static_cast<float>(whole.height);
      displayOffset[0] = static_cast<float>(whole.x + 0.5);
      displayOffset[1] = static_cast<float>(whole.y + 0.5);
      crop[0] = static_cast<float>(whole.scaleX);
      crop[1] = static_cast<float>(whole.scaleY);
      crop[2] = static_cast<float>(whole.offsetX);
      crop[3] = static_cast<float>(whole.offsetY);
    }
    Impl& s = *impl_;
    s.upload(window);
    if (s.lost) {
      // A page the GPU released, and whose texels are gone: all again.
      s.rebuild();
      s.upload(window);
    }
    int drawn = 0;
    for (Page& pg : s.pages) {
      vtkUniforms* u = pg.actor->GetShaderProperty()->GetVertexCustomUniforms();
      u->SetUniform2f("rglViewportSize", viewportSize);
      u->SetUniform2f("rglDisplayOffset", displayOffset);
      u->SetUniform4f("rglCrop", crop);
      // The passes' keys (depth peeling's among them) reach the page actors.
      pg.actor->SetPropertyKeys(GetPropertyKeys());
      drawn += pg.actor->RenderTranslucentPolygonalGeometry(viewport);
    }
    return drawn;
  } catch (const std::exception& e) {
    pushMessage(std::string("drawing text labels failed: ") + e.what());
  } catch (...) {
    pushMessage("drawing text labels failed");
  }
  return 0;
}

void LabelProp::ReleaseGraphicsResources(vtkWindow* window) {
  for (Page& pg : impl_->pages) {
    if (pg.actor) pg.actor->ReleaseGraphicsResources(window);
    if (pg.onGpu) {
      pg.onGpu->ReleaseGraphicsResources(window);
      pg.texture->SetTextureObject(nullptr);
      pg.onGpu = nullptr;
    }
  }
}

double* LabelProp::GetBounds() {
  if (impl_->source.count == 0) return nullptr;
  return impl_->bounds;
}

ShapeDrawing textDrawing(const model::TextSet& texts) {
  ShapeDrawing d;
  auto labels = vtkSmartPointer<LabelProp>::New();
  LabelSource source;
  // The shape outlives its actors' drawing (ShapeActors keeps it).
  source.anchors = texts.anchors().data();
  source.texts = texts.texts().data();
  source.colors = texts.colors().data();
  source.count = texts.texts().size();
  LabelStyle style;
  style.fontFile = texts.fontFile();
  style.pixels = texts.fontSize();
  style.adj = texts.adj();
  style.drawState = texts.material().drawState;
  if (texts.isMargin()) {
    // Margin text moves with the view: its anchors live here, not in the
    // shape, and the strings already rendered are reused (setLabels()).
    auto anchors = std::make_shared<std::vector<double>>(texts.anchors());
    source.anchors = anchors->data();
    source.owner = anchors;
    const model::TextSet* shape = &texts;
    d.marginUpdate = [labels, anchors, shape, source, style](const model::MarginFrame& frame) {
      if (shape->marginAnchors(frame, anchors.get())) labels->setLabels(source, style);
    };
  }
  labels->setLabels(source, style);
  d.props.push_back(labels);
  d.scaleProps = [labels](double scale) { labels->setPixelScale(scale); };
  return d;
}

}  // namespace vtk
}  // namespace rglvtk
