#include "model/Shape.h"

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

const char* shapeKindName(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Points: return "points";
    case ShapeKind::Lines: return "lines";
    case ShapeKind::Triangles: return "triangles";
    case ShapeKind::Quads: return "quads";
  }
  return "unknown";
}

std::size_t verticesPerPrimitive(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Points: return 1;
    case ShapeKind::Lines: return 2;
    case ShapeKind::Triangles: return 3;
    case ShapeKind::Quads: return 4;
  }
  return 1;
}

const char* faceStyleName(FaceStyle style) {
  switch (style) {
    case FaceStyle::Fill: return "fill";
    case FaceStyle::Line: return "line";
    case FaceStyle::Point: return "point";
    case FaceStyle::Cull: return "cull";
  }
  return "unknown";
}

Shape Shape::fromCoordinates(ShapeKind kind, const double* x, const double* y, const double* z,
                             std::size_t n, const ColorSpec& colors, const Material& material) {
  const std::size_t per = verticesPerPrimitive(kind);
  if (n % per != 0) {
    throw std::invalid_argument("the number of vertices (" + std::to_string(n) +
                                ") must be a multiple of " + std::to_string(per) + " for " +
                                shapeKindName(kind));
  }
  if (colors.colors.empty() || colors.alphas.empty()) {
    throw std::invalid_argument("at least one colour and one alpha are needed");
  }
  Shape s;
  s.kind_ = kind;
  s.material_ = material;
  const bool uniform = colors.uniform();
  const std::size_t nc = colors.colors.size();
  const std::size_t na = colors.alphas.size();
  for (double a : colors.alphas) s.translucent_ = s.translucent_ || a < 1.0;

  // Count first, so the one allocation is exact.
  std::size_t kept = 0;
  for (std::size_t p = 0; p < n; p += per) {
    bool finite = true;
    for (std::size_t v = p; v < p + per && finite; ++v) {
      finite = std::isfinite(x[v]) && std::isfinite(y[v]) && std::isfinite(z[v]);
    }
    if (finite) kept += per;
  }
  s.dropped_ = (n - kept) / per;
  s.xyz_.reserve(3 * kept);
  if (!uniform) s.rgba_.reserve(4 * kept);

  for (std::size_t p = 0; p < n; p += per) {
    bool finite = true;
    for (std::size_t v = p; v < p + per && finite; ++v) {
      finite = std::isfinite(x[v]) && std::isfinite(y[v]) && std::isfinite(z[v]);
    }
    if (!finite) continue;
    for (std::size_t v = p; v < p + per; ++v) {
      s.xyz_.push_back(x[v]);
      s.xyz_.push_back(y[v]);
      s.xyz_.push_back(z[v]);
      s.bounds_.add(&s.xyz_[s.xyz_.size() - 3]);
      if (!uniform) {
        // Recycled by the vertex's position in the user's data, so dropping
        // a primitive does not shift the colours of the others.
        const Color& c = colors.colors[v % nc];
        s.rgba_.push_back(toByte(c.r));
        s.rgba_.push_back(toByte(c.g));
        s.rgba_.push_back(toByte(c.b));
        s.rgba_.push_back(toByte(colors.alphas[v % na]));
      }
    }
  }
  s.uniformColor_ = colors.colors[0];
  s.uniformColor_.a = colors.alphas[0];
  return s;
}

}  // namespace model
}  // namespace rglvtk
