#include "model/Surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rglvtk {
namespace model {

Surface Surface::fromGrid(const double* x, std::size_t nx, const double* z, std::size_t nz,
                          const double* y, const ColorSpec& colors, const Material& material,
                          std::shared_ptr<const Image> texture) {
  colors.check();
  if (nx < 2 || nz < 2) {
    throw std::invalid_argument("a surface needs at least 2 grid values in 'x' and in 'z'");
  }
  if (nx * nz > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("the surface grid has too many nodes");
  }
  Surface s;
  s.kind_ = ShapeKind::Surface;
  s.material_ = material;
  s.texture_ = std::move(texture);
  s.translucent_ = colors.translucent();
  s.nx_ = nx;
  s.nz_ = nz;
  const std::size_t n = nx * nz;
  auto node = [nx](std::size_t i, std::size_t j) { return i + nx * j; };
  auto finiteNode = [&](std::size_t i, std::size_t j) {
    return std::isfinite(x[i]) && std::isfinite(z[j]) && std::isfinite(y[node(i, j)]);
  };

  // A stand-in for missing heights that keeps the vertex array finite and
  // within the data's range.
  double fill = 0.0;
  bool anyFinite = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (std::isfinite(y[k]) && (!anyFinite || y[k] < fill)) {
      fill = y[k];
      anyFinite = true;
    }
  }
  double xFill = 0.0, zFill = 0.0;
  for (std::size_t i = 0; i < nx; ++i) if (std::isfinite(x[i])) { xFill = x[i]; break; }
  for (std::size_t j = 0; j < nz; ++j) if (std::isfinite(z[j])) { zFill = z[j]; break; }

  s.xyz_.resize(3 * n);
  for (std::size_t j = 0; j < nz; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = node(i, j);
      s.xyz_[3 * k] = std::isfinite(x[i]) ? x[i] : xFill;
      s.xyz_[3 * k + 1] = std::isfinite(y[k]) ? y[k] : fill;
      s.xyz_[3 * k + 2] = std::isfinite(z[j]) ? z[j] : zFill;
    }
  }

  // Quads with four finite corners, turned to face up.
  std::vector<Vec3> quadNormals;
  for (std::size_t j = 0; j + 1 < nz; ++j) {
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      if (!finiteNode(i, j) || !finiteNode(i + 1, j) || !finiteNode(i + 1, j + 1) ||
          !finiteNode(i, j + 1)) {
        ++s.dropped_;
        continue;
      }
      std::array<std::uint32_t, 4> q = {static_cast<std::uint32_t>(node(i, j)),
                                        static_cast<std::uint32_t>(node(i, j + 1)),
                                        static_cast<std::uint32_t>(node(i + 1, j + 1)),
                                        static_cast<std::uint32_t>(node(i + 1, j))};
      double corners[12];
      for (int c = 0; c < 4; ++c) std::copy_n(&s.xyz_[3 * q[c]], 3, corners + 3 * c);
      Vec3 normal = polygonNormal(corners, 4);
      if (normal[1] < 0) {
        std::swap(q[1], q[3]);  // same first corner, the other way round
        normal = scale(normal, -1.0);
      }
      s.quads_.push_back(q);
      quadNormals.push_back(normal);
      for (int c = 0; c < 4; ++c) s.bounds_.add(&s.xyz_[3 * q[c]]);
    }
  }

  if (material.lit) {
    std::vector<Vec3> sum(n, Vec3{0, 0, 0});
    for (std::size_t f = 0; f < s.quads_.size(); ++f) {
      for (std::uint32_t v : s.quads_[f]) sum[v] = add(sum[v], quadNormals[f]);
    }
    s.normals_.resize(3 * n);
    for (std::size_t k = 0; k < n; ++k) {
      const double len = norm(sum[k]);
      const Vec3 u = len > 0 && std::isfinite(len) ? scale(sum[k], 1.0 / len) : Vec3{0, 1, 0};
      for (int c = 0; c < 3; ++c) s.normals_[3 * k + c] = static_cast<float>(u[c]);
    }
  }

  if (s.texture_) {
    const double xlo = std::min(s.xyz_[0], s.xyz_[3 * (nx - 1)]);
    const double xhi = std::max(s.xyz_[0], s.xyz_[3 * (nx - 1)]);
    const double zlo = std::min(s.xyz_[2], s.xyz_[3 * node(0, nz - 1) + 2]);
    const double zhi = std::max(s.xyz_[2], s.xyz_[3 * node(0, nz - 1) + 2]);
    const double dx = xhi > xlo ? xhi - xlo : 1.0;
    const double dz = zhi > zlo ? zhi - zlo : 1.0;
    s.tcoords_.resize(2 * n);
    for (std::size_t k = 0; k < n; ++k) {
      s.tcoords_[2 * k] = static_cast<float>((s.xyz_[3 * k] - xlo) / dx);
      s.tcoords_[2 * k + 1] = static_cast<float>((zhi - s.xyz_[3 * k + 2]) / dz);
    }
  }

  if (!colors.uniform()) {
    s.rgba_.reserve(4 * n);
    for (std::size_t k = 0; k < n; ++k) colors.appendBytes(k, s.rgba_);
  }
  s.uniformColor_ = colors.at(0);
  return s;
}

}  // namespace model
}  // namespace rglvtk
