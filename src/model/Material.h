#pragma once
#include <string>

#include "model/Color.h"
#include "model/DrawState.h"

namespace rglvtk {
namespace model {

// How one side of a face is drawn (thesis table 4.6).
enum class FaceStyle { Fill, Line, Point, Cull };

// What a texture image defines (classic RGL's textype, after OpenGL's
// internal texture formats; see model/TextureImage.h).
enum class TexType { Rgb, Rgba, Alpha, Luminance, LuminanceAlpha };

// OpenGL's texture filters, in RGL's order; magnification takes only the
// first two.
enum class TexFilter {
  Nearest,
  Linear,
  NearestMipmapNearest,
  NearestMipmapLinear,
  LinearMipmapNearest,
  LinearMipmapLinear
};

// Appearance of a shape (SPEC 8). Colours and alpha per vertex live in the
// shape; this holds what is one value per shape.
struct Material {
  bool lit = true;
  Color ambient{0, 0, 0, 1};
  Color specular{1, 1, 1, 1};
  Color emission{0, 0, 0, 1};
  double shininess = 50.0;  // 0..128, OpenGL's specular exponent
  bool smooth = true;
  std::string texture;      // empty: none
  FaceStyle front = FaceStyle::Fill;
  FaceStyle back = FaceStyle::Fill;
  double size = 1.0;        // point size and line width, pixels
  bool fog = true;
  // Texture settings (only with a texture).
  TexType textype = TexType::Rgb;
  bool texmipmap = false;
  TexFilter texminfilter = TexFilter::Linear;
  TexFilter texmagfilter = TexFilter::Linear;

  // --- rgl 1.x's tag (tagged3d(), ids3d(tags = TRUE), pop3d(tag = )): a
  // name the user finds the object by; nothing draws with it. Kept apart
  // from the drawing fields so that merges with them stay easy.
  std::string tag;
  // --- rgl's depth_test, depth_mask, blend, polygon_offset (helper "sprites")
  DrawState drawState;
};

}  // namespace model
}  // namespace rglvtk
