#include "model/FaceOrder.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace rglvtk {
namespace model {

std::size_t faceTriangleCount(const DrawnGeometry& g) {
  if (!g.faces()) return 0;
  return g.primitiveCount() * (g.verticesPer() - 2);
}

void facesFarToNear(const DrawnGeometry& g, const Vec3& towardsEye, std::int32_t* triangles) {
  if (!g.faces()) return;
  const std::size_t faces = g.primitiveCount();
  const std::size_t per = g.verticesPer();
  // How far each centre lies towards the eye (its depth, with the sign
  // turned): the mean of the corners, as rgl's getPrimitiveCenter().
  std::vector<double> nearness(faces);
  const double* xyz = g.positions.data();
  for (std::size_t f = 0; f < faces; ++f) {
    double sum = 0;
    for (std::size_t k = 0; k < per; ++k) {
      const double* p = xyz + 3 * static_cast<std::size_t>(g.vertex(f, k));
      sum += p[0] * towardsEye[0] + p[1] * towardsEye[1] + p[2] * towardsEye[2];
    }
    nearness[f] = sum / static_cast<double>(per);
  }
  std::vector<std::size_t> order(faces);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&nearness](std::size_t a, std::size_t b) { return nearness[a] < nearness[b]; });
  for (const std::size_t f : order) {
    std::uint32_t t[6];
    const std::size_t count = g.faceTriangles(f, t);
    for (std::size_t k = 0; k < count; ++k) *triangles++ = static_cast<std::int32_t>(t[k]);
  }
}

}  // namespace model
}  // namespace rglvtk
