#include "model/Primitive.h"

#include "base/Interrupt.h"

#include <cmath>
#include <memory>
#include <utility>
#include <stdexcept>

#include "base/Memory.h"
#include "model/Names.h"

namespace rglvtk {
namespace model {
namespace {

DrawnGeometry::Primitive drawnPrimitive(ShapeKind kind) {
  switch (verticesPerPrimitive(kind)) {
    case 2: return DrawnGeometry::Primitive::Segments;
    case 3: return DrawnGeometry::Primitive::Triangles;
    case 4: return DrawnGeometry::Primitive::Quads;
    default: return DrawnGeometry::Primitive::Points;
  }
}

// Independent faces: each vertex carries its face's normal, so that the
// vertex shader lights every corner (SPEC 5: per vertex) whether the face is
// smooth or flat.
void addFaceNormals(DrawnGeometry& g) {
  const std::size_t per = g.verticesPer();
  const std::size_t n = g.primitiveCount();
  g.normalsPerFace = false;
  g.normals.resize(3 * n * per);
  const double* xyz = g.positions.data();
  for (std::size_t c = 0; c < n; ++c) {
    const Vec3 nrm = polygonNormal(xyz + 3 * per * c, per);
    for (std::size_t v = 0; v < per; ++v) {
      for (int k = 0; k < 3; ++k) g.normals[3 * (per * c + v) + k] = static_cast<float>(nrm[k]);
    }
  }
}

// What one vertex costs once drawn, at its peak during the first render:
// the model's copy, VTK's cells and arrays, its vertex and index buffers
// and the GL driver's copies of them (measured with 3e6 vertices: 125 B
// for points, 139 for lines, 146 for coloured points, 152 for triangles).
constexpr double kBytesPerVertex = 160;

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
                                name(kind));
  }
  colors.check();
  requireMemory(kBytesPerVertex * static_cast<double>(n),
                formatCount(static_cast<double>(n)) +
                    (kind == ShapeKind::Points ? " points" : " vertices") + " ('x', 'y', 'z')");
  PrimitiveShape s;
  s.kind_ = kind;
  s.material_ = material;
  auto g = std::make_shared<DrawnGeometry>();
  g->primitive = drawnPrimitive(kind);
  g->material = material;
  // Flat: the face takes its LAST vertex's colour, OpenGL's provoking
  // vertex, as RGL shipped it (the thesis, 4.3.8, prints the first).
  g->provokingVertex = per - 1;
  std::vector<double>& xyz = g->positions;
  std::vector<std::uint8_t>& rgba = g->rgba;
  const bool uniform = colors.uniform();
  s.translucent_ = colors.translucent();

  // One pass per coordinate vector (vectorised): its range, and whether it
  // is all finite -- the usual case, where nothing needs to be dropped.
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool allFinite = n > 0;
  const double* in[3] = {x, y, z};
  // Ctrl-C between the passes over the data (1e8 points take about a
  // second in all), and every million vertices where a pass is not a
  // vectorised one (base/Interrupt.h): nothing is added to the scene.
  unsigned long step = 0;
  constexpr unsigned long kCheckEvery = 1ul << 20;
  for (int k = 0; k < 3 && allFinite; ++k) {
    throwIfInterrupted();
    const double* c = in[k];
    double mn = c[0], mx = c[0], sum = 0;
    for (std::size_t v = 0; v < n; ++v) {
      mn = c[v] < mn ? c[v] : mn;
      mx = c[v] > mx ? c[v] : mx;
      sum += c[v] * 0.0;  // NaN if any value is NaN or infinite
    }
    allFinite = sum == 0 && drawable(mn) && drawable(mx);
    lo[k] = mn;
    hi[k] = mx;
  }
  if (allFinite) {
    // Nothing dropped (the usual case): straight copies, no per-vertex tests.
    xyz.resize(3 * n);
    double* out = xyz.data();
    for (std::size_t v = 0; v < n; ++v) {
      out[3 * v] = x[v];
      out[3 * v + 1] = y[v];
      out[3 * v + 2] = z[v];
    }
    throwIfInterrupted();
    if (!uniform) {
      rgba.reserve(4 * n);
      for (std::size_t v = 0; v < n; ++v) {
        throwIfInterrupted(step, kCheckEvery);
        colors.appendBytes(v, rgba);
      }
    }
    s.bounds_.lo = {lo[0], lo[1], lo[2]};
    s.bounds_.hi = {hi[0], hi[1], hi[2]};
    s.bounds_.empty = false;
  } else {
    // A primitive is kept only if all its vertices are finite and within
    // +-kMaxCoordinate (model/geom.h).
    auto finitePrimitive = [&](std::size_t p) {
      for (std::size_t v = p; v < p + per; ++v) {
        if (!(drawable(x[v]) && drawable(y[v]) && drawable(z[v]))) return false;
      }
      return true;
    };
    // Count first, so the one allocation is exact.
    std::size_t kept = 0, beyond = 0;
    for (std::size_t p = 0; p < n; p += per) kept += finitePrimitive(p) ? per : 0;
    for (std::size_t v = 0; v < n; ++v) {
      beyond += beyondRange(x[v]) || beyondRange(y[v]) || beyondRange(z[v]) ? 1 : 0;
    }
    warnBeyondRange(beyond, beyond == 1 ? "vertex" : "vertices", "'x', 'y', 'z'");
    s.dropped_ = (n - kept) / per;
    xyz.reserve(3 * kept);
    if (!uniform) rgba.reserve(4 * kept);
    for (std::size_t p = 0; p < n; p += per) {
      throwIfInterrupted(step, kCheckEvery);
      if (!finitePrimitive(p)) continue;
      for (std::size_t v = p; v < p + per; ++v) {
        xyz.push_back(x[v]);
        xyz.push_back(y[v]);
        xyz.push_back(z[v]);
        s.bounds_.add(&xyz[xyz.size() - 3]);
        if (!uniform) {
          // Recycled by the vertex's position in the user's data, so dropping
          // a primitive does not shift the colours of the others.
          colors.appendBytes(v, rgba);
        }
      }
    }
  }
  g->uniformColor = colors.at(0);
  if (material.lit && g->faces()) addFaceNormals(*g);
  s.geometry_ = std::move(g);
  return s;
}

}  // namespace model
}  // namespace rglvtk
