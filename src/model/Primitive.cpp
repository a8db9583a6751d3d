#include "model/Primitive.h"

#include <cmath>
#include <stdexcept>

namespace rglvtk {
namespace model {
namespace {

}  // namespace

std::size_t verticesPerPrimitive(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Points: return 1;
    case ShapeKind::Lines: return 2;
    case ShapeKind::Triangles: return 3;
    case ShapeKind::Quads: return 4;
    default: return 1;
  }
}

PrimitiveShape PrimitiveShape::fromCoordinates(ShapeKind kind, const double* x, const double* y, const double* z,
                             std::size_t n, const ColorSpec& colors, const Material& material) {
  const std::size_t per = verticesPerPrimitive(kind);
  if (n % per != 0) {
    throw std::invalid_argument("the number of vertices (" + std::to_string(n) +
                                ") must be a multiple of " + std::to_string(per) + " for " +
                                shapeKindName(kind));
  }
  colors.check();
  PrimitiveShape s;
  s.kind_ = kind;
  s.material_ = material;
  const bool uniform = colors.uniform();
  s.translucent_ = colors.translucent();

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
        colors.appendBytes(v, s.rgba_);
      }
    }
  }
  s.uniformColor_ = colors.at(0);
  return s;
}

}  // namespace model
}  // namespace rglvtk
