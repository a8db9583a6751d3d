#include "model/Spheres.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "base/Memory.h"

namespace rglvtk {
namespace model {

SphereSet SphereSet::fromCoordinates(const double* x, const double* y, const double* z,
                                     std::size_t n, const std::vector<double>& radius,
                                     const ColorSpec& colors, const Material& material,
                                     std::shared_ptr<const Image> texture) {
  SphereSet s;
  s.fill(ShapeKind::Spheres, x, y, z, n, radius, colors, material, std::move(texture), 1.0);
  return s;
}

double SphereSet::meshBytes(std::size_t n, int segments, bool lit, bool textured, bool coloured) {
  // Measured at the peak of the first render (inst/bench/sphere-meshes.R):
  // per quad its indices in the model, VTK's cell array and the GL's
  // triangles; per vertex the positions (doubles, then floats in the GL),
  // 24 B more for normals, 16 for texture coordinates, 8 for colours; per
  // sphere its imposter-sized share.
  const int rings = std::max(2, segments / 2);
  const double vertices = static_cast<double>(rings + 1) * (segments + 1);
  const double quads = static_cast<double>(rings) * segments;
  const double perVertex = 10.0 + (lit ? 24.0 : 0.0) + (textured ? 16.0 : 0.0) +
                           (coloured ? 8.0 : 0.0);
  // (Re-measured with the heap settings of base/FrameHeap.h, which let the
  // renderer reuse freed memory: 0.8 of the first measurement.)
  return 0.8 * static_cast<double>(n) * (300.0 + perVertex * vertices + 130.0 * quads);
}

Bounds SphereSet::boundsAt(const Vec3& scale) const {
  if (scale[0] == 1.0 && scale[1] == 1.0 && scale[2] == 1.0) return bounds_;
  Bounds b;
  for (std::size_t k = 0; k < sizes_.size(); ++k) {
    const double* c = &centres_[3 * k];
    const double r = sizes_[k];
    const double lo[3] = {c[0] - r / scale[0], c[1] - r / scale[1], c[2] - r / scale[2]};
    const double hi[3] = {c[0] + r / scale[0], c[1] + r / scale[1], c[2] + r / scale[2]};
    b.add(lo);
    b.add(hi);
  }
  return b;
}

std::shared_ptr<const DrawnGeometry> SphereSet::drawn(const DrawContext& context) const {
  constexpr double kPi = 3.14159265358979323846;
  const int segments = std::max(4, context.sphereSegments);
  const int rings = std::max(2, segments / 2);
  const std::size_t n = sizes_.size();
  const std::size_t perSphere = static_cast<std::size_t>((rings + 1) * (segments + 1));
  requireMemory(meshBytes(n, segments, material_.lit, static_cast<bool>(texture_), !rgba_.empty()),
                formatCount(static_cast<double>(n)) + (n == 1 ? " sphere" : " spheres") +
                    " drawn as meshes of " + std::to_string(segments) + " segments");
  const std::shared_ptr<DrawnGeometry> g = newQuads();
  g->indexed = true;
  const bool lit = material_.lit;
  const bool textured = static_cast<bool>(texture_);
  g->positions.reserve(3 * n * perSphere);
  if (lit) g->normals.reserve(3 * n * perSphere);
  if (textured) g->tcoords.reserve(2 * n * perSphere);
  if (!rgba_.empty()) g->rgba.reserve(4 * n * perSphere);
  g->indices.reserve(4 * n * static_cast<std::size_t>(rings * segments));
  // Round after the subscene's scale: offsets divided by it, normals (which
  // the GL turns by the inverse transpose) multiplied.
  const Vec3 s = context.scale;
  const bool scaled = s[0] != 1.0 || s[1] != 1.0 || s[2] != 1.0;
  std::uint32_t p = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double* c = &centres_[3 * k];
    const double r = sizes_[k];
    const std::uint32_t first = p;
    for (int j = 0; j <= rings; ++j) {
      const double phi = -kPi / 2 + kPi * j / rings;
      // Exactly 0 at the poles, so that their vertices coincide.
      const double cosPhi = j == 0 || j == rings ? 0.0 : std::cos(phi);
      for (int i = 0; i <= segments; ++i, ++p) {
        const double theta = 2 * kPi * i / segments;
        // Directions as in SPEC 4: theta about y from +z, phi up.
        const double u[3] = {cosPhi * std::sin(theta), std::sin(phi), cosPhi * std::cos(theta)};
        g->positions.insert(g->positions.end(),
                            {c[0] + r * u[0] / s[0], c[1] + r * u[1] / s[1], c[2] + r * u[2] / s[2]});
        if (lit) {
          double nv[3] = {u[0], u[1], u[2]};
          if (scaled) {
            const double len = std::sqrt(u[0] * u[0] * s[0] * s[0] + u[1] * u[1] * s[1] * s[1] +
                                         u[2] * u[2] * s[2] * s[2]);
            for (int a = 0; a < 3; ++a) nv[a] = len > 0 ? u[a] * s[a] / len : u[a];
          }
          g->normals.insert(g->normals.end(), {static_cast<float>(nv[0]), static_cast<float>(nv[1]),
                                               static_cast<float>(nv[2])});
        }
        if (textured) {
          g->tcoords.insert(g->tcoords.end(), {static_cast<float>(static_cast<double>(i) / segments),
                                               static_cast<float>(static_cast<double>(j) / rings)});
        }
        if (!rgba_.empty()) g->rgba.insert(g->rgba.end(), &rgba_[4 * k], &rgba_[4 * k] + 4);
      }
    }
    auto at = [&](int i, int j) {
      return first + static_cast<std::uint32_t>(j * (segments + 1) + i);
    };
    for (int j = 0; j < rings; ++j) {
      for (int i = 0; i < segments; ++i) {
        // Counter-clockwise seen from outside. At the top pole the quad
        // starts at its second corner, so that the triangle the GPU fans
        // first (corners 0 1 2) is the empty one at the pole, and the one
        // drawn is the cap's triangle (i, j), (i + 1, j), (i, j + 1).
        if (j == rings - 1) {
          g->indices.insert(g->indices.end(), {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), at(i, j)});
        } else {
          g->indices.insert(g->indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
      }
    }
  }
  return g;
}

}  // namespace model
}  // namespace rglvtk
