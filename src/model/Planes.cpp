#include "model/Planes.h"

#include <algorithm>
#include <cmath>

namespace rglvtk {
namespace model {

std::vector<Plane> planesFromCoefficients(const double* a, const double* b, const double* c,
                                          std::size_t nNormal, const double* d,
                                          std::size_t nOffset, std::vector<std::size_t>* index,
                                          std::size_t* dropped) {
  std::vector<Plane> planes;
  if (nNormal == 0 || nOffset == 0) return planes;
  const std::size_t n = std::max(nNormal, nOffset);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t p = i % nNormal;
    Plane plane;
    plane.normal = {a[p], b[p], c[p]};
    plane.offset = d[i % nOffset];
    bool ok = std::isfinite(plane.offset) && norm(plane.normal) > 0;
    for (int k = 0; k < 3; ++k) ok = ok && std::isfinite(plane.normal[k]);
    if (!ok) {
      if (dropped != nullptr) ++*dropped;
      continue;
    }
    planes.push_back(plane);
    if (index != nullptr) index->push_back(i);
  }
  return planes;
}

PlaneSet PlaneSet::fromCoefficients(const double* a, const double* b, const double* c,
                                    std::size_t nNormal, const double* d, std::size_t nOffset,
                                    const ColorSpec& colors, const Material& material) {
  PlaneSet s;
  s.style(ShapeKind::Planes, colors, material);
  s.colors_ = colors;
  s.planes_ = planesFromCoefficients(a, b, c, nNormal, d, nOffset, &s.index_, &s.dropped_);
  return s;  // empty bounds: the planes follow the scene, they do not frame it
}

PrimitiveShape PlaneSet::triangles(const Bounds& box) const {
  std::vector<double> x, y, z;
  ColorSpec perVertex;
  const bool uniform = colors_.uniform();
  if (uniform) perVertex = colors_;
  for (std::size_t i = 0; i < planes_.size(); ++i) {
    const std::vector<Vec3> polygon = planePolygon(planes_[i], box);
    const Color colour = colors_.at(index_[i]);
    for (std::size_t t = 1; t + 1 < polygon.size(); ++t) {
      for (const Vec3* v : {&polygon[0], &polygon[t], &polygon[t + 1]}) {
        x.push_back((*v)[0]);
        y.push_back((*v)[1]);
        z.push_back((*v)[2]);
        if (!uniform) {
          perVertex.colors.push_back(colour);
          perVertex.alphas.push_back(colour.a);
        }
      }
    }
  }
  if (perVertex.colors.empty()) perVertex = colors_;
  return PrimitiveShape::fromCoordinates(ShapeKind::Triangles, x.data(), y.data(), z.data(),
                                         x.size(), perVertex, material_);
}

ClipPlaneSet ClipPlaneSet::fromCoefficients(const double* a, const double* b, const double* c,
                                            std::size_t nNormal, const double* d,
                                            std::size_t nOffset) {
  ClipPlaneSet s;
  s.kind_ = ShapeKind::ClipPlanes;
  s.material_.lit = false;
  s.planes_ = planesFromCoefficients(a, b, c, nNormal, d, nOffset, nullptr, &s.dropped_);
  return s;
}

std::shared_ptr<const DrawnGeometry> PlaneSet::drawn(const DrawContext& context) const {
  return triangles(context.sceneBounds).drawn(context);
}

std::shared_ptr<const DrawnGeometry> ClipPlaneSet::drawn(const DrawContext&) const {
  auto g = std::make_shared<DrawnGeometry>();
  g->material = material_;
  return g;
}

}  // namespace model
}  // namespace rglvtk
