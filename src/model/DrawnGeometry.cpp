#include "model/DrawnGeometry.h"

namespace rglvtk {
namespace model {

std::size_t DrawnGeometry::primitiveCount() const {
  return (indexed ? indices.size() : vertexCount()) / verticesPer();
}

std::vector<std::uint32_t> DrawnGeometry::triangles() const {
  std::vector<std::uint32_t> out;
  if (!faces()) return out;
  const std::size_t n = primitiveCount();
  out.reserve(3 * n * (verticesPer() - 2));
  auto samePlace = [this](std::uint32_t a, std::uint32_t b) {
    const double* p = &positions[3 * static_cast<std::size_t>(a)];
    const double* q = &positions[3 * static_cast<std::size_t>(b)];
    return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
  };
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t k = 1; k + 1 < verticesPer(); ++k) {
      const std::uint32_t a = vertex(p, 0), b = vertex(p, k), c = vertex(p, k + 1);
      if (samePlace(a, b) || samePlace(b, c) || samePlace(a, c)) continue;
      out.insert(out.end(), {a, b, c});
    }
  }
  return out;
}

}  // namespace model
}  // namespace rglvtk
