#include "model/Surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "base/Memory.h"
#include "model/TextureImage.h"

namespace rglvtk {
namespace model {

namespace {

// Each node's normal: the mean of the (up to four) quads' unit normals around
// it (quad (i, j)'s at i + (nx - 1) * j, zero where dropped), gathered in grid
// order rather than scattered quad by quad (one pass, in cache order); `none`
// where they cancel or there are none.
void nodeNormals(const std::vector<Vec3>& quadNormals, std::size_t nx, std::size_t nz,
                 const Vec3& none, DrawnGeometry& g) {
  const std::size_t cellsX = nx - 1;
  g.normals.resize(3 * nx * nz);
  for (std::size_t j = 0; j < nz; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      Vec3 sum{0, 0, 0};
      for (std::size_t qj = (j > 0 ? j - 1 : 0); qj <= j && qj + 1 < nz; ++qj) {
        for (std::size_t qi = (i > 0 ? i - 1 : 0); qi <= i && qi + 1 < nx; ++qi) {
          sum = add(sum, quadNormals[qi + cellsX * qj]);
        }
      }
      const double len = norm(sum);
      const Vec3 u = len > 0 && std::isfinite(len) ? scale(sum, 1.0 / len) : none;
      const std::size_t k = i + nx * j;
      for (int c = 0; c < 3; ++c) g.normals[3 * k + c] = static_cast<float>(u[c]);
    }
  }
}

// Colours per node, recycled in R's order (none when they are all one).
void nodeColors(const ColorSpec& colors, std::size_t n, DrawnGeometry& g) {
  if (!colors.uniform()) {
    g.rgba.reserve(4 * n);
    for (std::size_t k = 0; k < n; ++k) colors.appendBytes(k, g.rgba);
  }
  g.uniformColor = colors.at(0);
}

// Puts rgl's given normals (normalised; a zero or non-finite one keeps the
// computed normal) and texture coordinates into the geometry of n nodes.
void applyGiven(DrawnGeometry& g, std::size_t n, const SurfaceGiven& given, bool zUp) {
  if (given.normalX != nullptr && given.normalY != nullptr && given.normalZ != nullptr &&
      !g.normals.empty()) {
    for (std::size_t k = 0; k < n; ++k) {
      // surface3d()'s normals are in its own (x, y, z); the grid's second
      // axis is y there (zUp), as the positions are.
      Vec3 v{given.normalX[k], given.normalY[k], given.normalZ[k]};
      if (!zUp) v = Vec3{v[0], v[2], v[1]};
      const double len = norm(v);
      if (!(len > 0) || !std::isfinite(len)) continue;
      for (int c = 0; c < 3; ++c) g.normals[3 * k + c] = static_cast<float>(v[c] / len);
    }
  }
  if (given.textureS != nullptr && given.textureT != nullptr && g.texture) {
    g.tcoords.resize(2 * n);
    for (std::size_t k = 0; k < n; ++k) {
      const double s = given.textureS[k], t = given.textureT[k];
      g.tcoords[2 * k] = static_cast<float>(std::isfinite(s) ? s : 0.0);
      g.tcoords[2 * k + 1] = static_cast<float>(std::isfinite(t) ? t : 0.0);
    }
  }
}

}  // namespace

Surface Surface::fromGrid(const double* x, std::size_t nx, const double* z, std::size_t nz,
                          const double* y, const ColorSpec& colors, const Material& material,
                          std::shared_ptr<const Image> texture, bool zUp,
                          const SurfaceGiven& given) {
  colors.check();
  if (nx < 2 || nz < 2) {
    throw std::invalid_argument("a surface needs at least 2 grid values in 'x' and in 'z'");
  }
  if (nx * nz > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("the surface grid has too many nodes");
  }
  // What one grid node costs once drawn, at its peak during the first
  // render: positions, normals, quads, the model's work arrays and VTK's
  // and the GL driver's buffers (measured on a 1732 x 1732 grid: 172 B,
  // 180 B with colours).
  constexpr double kBytesPerNode = 190;
  const double nodes = static_cast<double>(nx) * static_cast<double>(nz);
  requireMemory(kBytesPerNode * nodes, "a " + std::to_string(nx) + " x " + std::to_string(nz) +
                                           " surface's " + formatCount(nodes) + " nodes ('y')");
  Surface s;
  s.kind_ = ShapeKind::Surface;
  s.material_ = material;
  auto g = std::make_shared<DrawnGeometry>();
  g->primitive = DrawnGeometry::Primitive::Quads;
  g->material = material;
  g->provokingVertex = 0;  // the quad's (i, j) corner
  g->indexed = true;
  g->texture = textureImage(texture, material.textype);
  s.translucent_ = colors.translucent() || (g->texture && translucentTexels(*g->texture));
  std::vector<double>& positions = g->positions;
  std::vector<std::uint32_t>& quads = g->indices;
  s.nx_ = nx;
  s.nz_ = nz;
  auto strictlyMonotone = [](const double* v, std::size_t n) {
    bool up = true, down = true;
    for (std::size_t k = 0; k < n; ++k) {
      if (!drawable(v[k])) return false;
      if (k > 0) {
        up = up && v[k] > v[k - 1];
        down = down && v[k] < v[k - 1];
      }
    }
    return up || down;
  };
  s.heightField_ = strictlyMonotone(x, nx) && strictlyMonotone(z, nz);
  const std::size_t n = nx * nz;
  auto node = [nx](std::size_t i, std::size_t j) { return i + nx * j; };
  // A stand-in for missing heights that keeps the vertex array finite and
  // within the data's range.
  double fill = 0.0;
  bool anyFinite = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (drawable(y[k]) && (!anyFinite || y[k] < fill)) {
      fill = y[k];
      anyFinite = true;
    }
  }
  double xFill = 0.0, zFill = 0.0;
  for (std::size_t i = 0; i < nx; ++i) if (drawable(x[i])) { xFill = x[i]; break; }
  for (std::size_t j = 0; j < nz; ++j) if (drawable(z[j])) { zFill = z[j]; break; }

  positions.resize(3 * n);
  for (std::size_t j = 0; j < nz; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = node(i, j);
      positions[3 * k] = drawable(x[i]) ? x[i] : xFill;
      positions[3 * k + 1] = drawable(y[k]) ? y[k] : fill;
      positions[3 * k + 2] = drawable(z[j]) ? z[j] : zFill;
    }
  }

  // Quads with four finite corners within +-kMaxCoordinate (model/geom.h),
  // turned to face up. Node tests and the bounds are done once per node, not
  // once per quad corner.
  std::vector<unsigned char> finite(n), used(n, 0);
  std::size_t beyond = 0;
  for (std::size_t j = 0; j < nz; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t k = node(i, j);
      finite[k] = drawable(x[i]) && drawable(z[j]) && drawable(y[k]);
      beyond += beyondRange(x[i]) || beyondRange(z[j]) || beyondRange(y[k]) ? 1 : 0;
    }
  }
  warnBeyondRange(beyond, beyond == 1 ? "grid node" : "grid nodes", "'x', 'y', 'z'");
  // Quad (i, j)'s unit normal at i + (nx - 1) * j; zero where dropped.
  const std::size_t cellsX = nx - 1;
  std::vector<Vec3> quadNormals(cellsX * (nz - 1), Vec3{0, 0, 0});
  quads.reserve(4 * cellsX * (nz - 1));
  const double* xyz = positions.data();
  for (std::size_t j = 0; j + 1 < nz; ++j) {
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      std::array<std::uint32_t, 4> q = {static_cast<std::uint32_t>(node(i, j)),
                                        static_cast<std::uint32_t>(node(i, j + 1)),
                                        static_cast<std::uint32_t>(node(i + 1, j + 1)),
                                        static_cast<std::uint32_t>(node(i + 1, j))};
      if (!(finite[q[0]] && finite[q[1]] && finite[q[2]] && finite[q[3]])) {
        ++s.dropped_;
        continue;
      }
      Vec3 normal = quadNormal(xyz + 3 * q[0], xyz + 3 * q[1], xyz + 3 * q[2], xyz + 3 * q[3]);
      if (normal[1] < 0) {
        std::swap(q[1], q[3]);  // same first corner, the other way round
        normal = scale(normal, -1.0);
      }
      quads.insert(quads.end(), q.begin(), q.end());
      quadNormals[i + cellsX * j] = normal;
      for (std::uint32_t v : q) used[v] = 1;
    }
  }
  if (zUp) {
    // The mirror image in the plane y = z: heights along z, the grid's
    // second axis along y; the mirror turns each quad over, so its corners
    // go the other way round to keep the front up.
    s.secondAxis_ = 1;
    for (std::size_t k = 0; k < n; ++k) std::swap(positions[3 * k + 1], positions[3 * k + 2]);
    for (std::size_t q = 0; q < quads.size(); q += 4) std::swap(quads[q + 1], quads[q + 3]);
    for (Vec3& normal : quadNormals) std::swap(normal[1], normal[2]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (used[k]) s.bounds_.add(xyz + 3 * k);
  }

  if (material.lit) nodeNormals(quadNormals, nx, nz, zUp ? Vec3{0, 0, 1} : Vec3{0, 1, 0}, *g);

  if (g->texture) {
    const double xlo = std::min(xyz[0], xyz[3 * (nx - 1)]);
    const double xhi = std::max(xyz[0], xyz[3 * (nx - 1)]);
    const std::size_t a = s.secondAxis_;
    const double zlo = std::min(xyz[a], xyz[3 * node(0, nz - 1) + a]);
    const double zhi = std::max(xyz[a], xyz[3 * node(0, nz - 1) + a]);
    const double dx = xhi > xlo ? xhi - xlo : 1.0;
    const double dz = zhi > zlo ? zhi - zlo : 1.0;
    g->tcoords.resize(2 * n);
    for (std::size_t k = 0; k < n; ++k) {
      g->tcoords[2 * k] = static_cast<float>((xyz[3 * k] - xlo) / dx);
      g->tcoords[2 * k + 1] = static_cast<float>((zhi - xyz[3 * k + a]) / dz);
    }
  }
  applyGiven(*g, n, given, zUp);
  nodeColors(colors, n, *g);
  s.geometry_ = std::move(g);
  return s;
}

Surface Surface::fromNodes(const double* x, const double* y, const double* z, std::size_t nx,
                           std::size_t nz, const ColorSpec& colors, const Material& material,
                           std::shared_ptr<const Image> texture, const SurfaceGiven& given) {
  colors.check();
  if (nx < 2 || nz < 2) throw std::invalid_argument("a surface needs at least 2 x 2 nodes");
  if (nx * nz > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("the surface grid has too many nodes");
  }
  constexpr double kBytesPerNode = 190;  // as fromGrid()
  const double nodes = static_cast<double>(nx) * static_cast<double>(nz);
  requireMemory(kBytesPerNode * nodes, "a " + std::to_string(nx) + " x " + std::to_string(nz) +
                                           " surface's " + formatCount(nodes) + " nodes");
  Surface s;
  s.kind_ = ShapeKind::Surface;
  s.material_ = material;
  s.nx_ = nx;
  s.nz_ = nz;
  s.heightField_ = false;
  auto g = std::make_shared<DrawnGeometry>();
  g->primitive = DrawnGeometry::Primitive::Quads;
  g->material = material;
  g->provokingVertex = 0;
  g->indexed = true;
  g->texture = textureImage(texture, material.textype);
  s.translucent_ = colors.translucent() || (g->texture && translucentTexels(*g->texture));
  const std::size_t n = nx * nz;
  std::vector<unsigned char> finite(n), used(n, 0);
  std::size_t beyond = 0;
  g->positions.resize(3 * n);
  for (std::size_t k = 0; k < n; ++k) {
    finite[k] = drawable(x[k]) && drawable(y[k]) && drawable(z[k]);
    beyond += beyondRange(x[k]) || beyondRange(y[k]) || beyondRange(z[k]) ? 1 : 0;
    // Missing nodes get a finite stand-in that no quad uses.
    g->positions[3 * k] = finite[k] ? x[k] : 0.0;
    g->positions[3 * k + 1] = finite[k] ? y[k] : 0.0;
    g->positions[3 * k + 2] = finite[k] ? z[k] : 0.0;
  }
  warnBeyondRange(beyond, beyond == 1 ? "grid node" : "grid nodes", "'x', 'y', 'z'");
  auto node = [nx](std::size_t i, std::size_t j) { return i + nx * j; };
  const std::size_t cellsX = nx - 1;
  std::vector<Vec3> quadNormals(cellsX * (nz - 1), Vec3{0, 0, 0});
  const double* xyz = g->positions.data();
  for (std::size_t j = 0; j + 1 < nz; ++j) {
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      // rgl's order: it builds the surface in its y-up space (y and z
      // swapped), a mirror, so its fronts are this order's backs. Given
      // normals (a globe's outward ones) light the fronts as in rgl.
      const std::array<std::uint32_t, 4> q = {static_cast<std::uint32_t>(node(i, j)),
                                              static_cast<std::uint32_t>(node(i, j + 1)),
                                              static_cast<std::uint32_t>(node(i + 1, j + 1)),
                                              static_cast<std::uint32_t>(node(i + 1, j))};
      if (!(finite[q[0]] && finite[q[1]] && finite[q[2]] && finite[q[3]])) {
        ++s.dropped_;
        continue;
      }
      const Vec3 normal = quadNormal(xyz + 3 * q[0], xyz + 3 * q[1], xyz + 3 * q[2], xyz + 3 * q[3]);
      g->indices.insert(g->indices.end(), q.begin(), q.end());
      const double len = norm(normal);
      quadNormals[i + cellsX * j] = len > 0 ? scale(normal, 1.0 / len) : Vec3{0, 0, 0};
      for (std::uint32_t v : q) used[v] = 1;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (used[k]) s.bounds_.add(xyz + 3 * k);
  }
  if (material.lit) nodeNormals(quadNormals, nx, nz, Vec3{0, 0, 1}, *g);
  if (g->texture) {
    g->tcoords.resize(2 * n);
    for (std::size_t j = 0; j < nz; ++j) {
      for (std::size_t i = 0; i < nx; ++i) {
        const std::size_t k = node(i, j);
        g->tcoords[2 * k] = static_cast<float>(static_cast<double>(i) / static_cast<double>(nx - 1));
        g->tcoords[2 * k + 1] =
            static_cast<float>(1.0 - static_cast<double>(j) / static_cast<double>(nz - 1));
      }
    }
  }
  applyGiven(*g, n, given, true);
  nodeColors(colors, n, *g);
  s.geometry_ = std::move(g);
  return s;
}

}  // namespace model
}  // namespace rglvtk
