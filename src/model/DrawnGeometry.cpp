#include "model/DrawnGeometry.h"

#include <algorithm>

namespace rglvtk {
namespace model {

std::size_t DrawnGeometry::primitiveCount() const {
  return (indexed ? indices.size() : vertexCount()) / verticesPer();
}

std::size_t DrawnGeometry::faceTriangles(std::size_t p, std::uint32_t* out) const {
  if (primitive == Primitive::Triangles) {
    for (std::size_t k = 0; k < 3; ++k) out[k] = vertex(p, k);
    return 3;
  }
  // Mesa, which draws rgl's pictures, cuts GL_QUADS and GL_QUAD_STRIP cells
  // this way (with OpenGL's last-vertex convention): along the diagonal from
  // the second corner to the fourth, the fourth last in both triangles, so
  // that a flat quad takes its provoking vertex's colour in both halves.
  const std::uint32_t v0 = vertex(p, 0), v1 = vertex(p, 1), v2 = vertex(p, 2), v3 = vertex(p, 3);
  const std::uint32_t t[6] = {v0, v1, v3, v1, v2, v3};
  std::copy_n(t, 6, out);
  return 6;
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
    std::uint32_t t[6];
    const std::size_t count = faceTriangles(p, t);
    for (std::size_t k = 0; k < count; k += 3) {
      const std::uint32_t a = t[k], b = t[k + 1], c = t[k + 2];
      if (samePlace(a, b) || samePlace(b, c) || samePlace(a, c)) continue;
      out.insert(out.end(), {a, b, c});
    }
  }
  return out;
}

}  // namespace model
}  // namespace rglvtk
