// Reads the model's drawn geometry into exportable parts. Every kind of
// shape, present or to come, exports through Shape::drawn(): only texts,
// whose glyphs the geometry does not hold, need a visit of their own.
#include "export/ExportScene.h"

#include "base/Memory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/Names.h"
#include "model/Texts.h"
#include "model/Viewpoint.h"

namespace rglvtk {
namespace exports {
namespace {

using model::Vec3;

void putColor(const model::Color& c, std::vector<std::uint8_t>& out) {
  auto byte = [](double v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  };
  out.insert(out.end(), {byte(c.r), byte(c.g), byte(c.b), byte(c.a)});
}

class Collector : public model::ShapeVisitor {
 public:
  Collector(const model::DrawContext& context, ExportedShape& out) : context_(context), out_(out) {}
  void visit(const model::Shape& shape) override {
    out_.part = partOf(*shape.drawn(context_), shape.translucent());
  }
  void visit(const model::TextSet& texts) override {
    visit(static_cast<const model::Shape&>(texts));
    out_.labels = texts.texts();
    out_.textAdjX = texts.adj().x;
    out_.textAdjY = texts.adj().y;
    out_.fontSize = texts.fontSize();
    out_.fontFile = texts.fontFile();
    if (texts.isMargin() && texts.marginEdge().floating) {
      out_.marginEdge = texts.marginEdge();
      out_.marginCoords = texts.marginCoords();
    }
  }

 private:
  const model::DrawContext& context_;
  ExportedShape& out_;
};

bool inSubtree(const model::Scene& scene, int id, int root) {
  for (int s = id; s != 0; s = scene.subscene(s).parent()) {
    if (s == root) return true;
  }
  return false;
}

}  // namespace

void Part::append(const Part& other) {
  if (other.kind != kind) throw std::invalid_argument("parts of different kinds");
  const auto base = static_cast<std::uint32_t>(vertexCount());
  const bool hadNormals = !normals.empty() || vertexCount() == 0;
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  if (hadNormals && !other.normals.empty()) {
    normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  } else {
    normals.clear();
  }
  rgba.insert(rgba.end(), other.rgba.begin(), other.rgba.end());
  uv.clear();
  for (std::uint32_t i : other.indices) indices.push_back(base + i);
  translucent = translucent || other.translucent;
}

Part partOf(const model::DrawnGeometry& g, bool translucent) {
  Part p;
  p.material = g.material;
  p.texture = g.texture;
  p.translucent = translucent;
  const std::size_t n = g.vertexCount();
  const bool hasUv = !g.tcoords.empty() && g.tcoords.size() >= 2 * n;
  auto colorOf = [&](std::size_t v, std::vector<std::uint8_t>& out) {
    if (g.rgba.size() >= 4 * n) {
      out.insert(out.end(), g.rgba.begin() + 4 * v, g.rgba.begin() + 4 * v + 4);
    } else {
      putColor(g.uniformColor, out);
    }
  };
  if (g.faces() && g.normalsPerFace) {
    // Each face keeps its normal: its corners become vertices of their own.
    p.kind = Part::Kind::Triangles;
    const std::size_t faces = g.primitiveCount();
    const bool flatColor = !g.material.smooth && !g.colorsPerPrimitive;
    for (std::size_t f = 0; f < faces; ++f) {
      std::uint32_t t[6];
      const std::size_t count = g.faceTriangles(f, t);
      for (std::size_t k = 0; k < count; k += 3) {
        const std::uint32_t c[3] = {t[k], t[k + 1], t[k + 2]};
        const double* a = &g.positions[3 * c[0]];
        const double* b = &g.positions[3 * c[1]];
        const double* d = &g.positions[3 * c[2]];
        auto same = [](const double* x, const double* y) {
          return x[0] == y[0] && x[1] == y[1] && x[2] == y[2];
        };
        if (same(a, b) || same(b, d) || same(a, d)) continue;
        for (std::uint32_t v : c) {
          p.indices.push_back(static_cast<std::uint32_t>(p.vertexCount()));
          p.positions.insert(p.positions.end(), &g.positions[3 * v], &g.positions[3 * v] + 3);
          if (g.normals.size() >= 3 * faces) {
            p.normals.insert(p.normals.end(), &g.normals[3 * f], &g.normals[3 * f] + 3);
          }
          colorOf(flatColor ? g.vertex(f, g.provokingVertex % g.verticesPer()) : v, p.rgba);
          if (hasUv) p.uv.insert(p.uv.end(), &g.tcoords[2 * v], &g.tcoords[2 * v] + 2);
        }
      }
    }
    return p;
  }
  p.positions = g.positions;
  p.rgba.reserve(4 * n);
  for (std::size_t v = 0; v < n; ++v) colorOf(v, p.rgba);
  if (g.normals.size() >= 3 * n && !g.normalsPerFace) p.normals = g.normals;
  if (hasUv) p.uv.assign(g.tcoords.begin(), g.tcoords.begin() + 2 * n);
  if (g.faces()) {
    p.kind = Part::Kind::Triangles;
    p.indices = g.triangles();
  } else {
    p.kind = g.primitive == model::DrawnGeometry::Primitive::Segments ? Part::Kind::Segments
                                                                       : Part::Kind::Points;
    p.normals.clear();
    const std::size_t count = g.primitiveCount() * g.verticesPer();
    p.indices.reserve(count);
    for (std::size_t k = 0; k < g.primitiveCount(); ++k) {
      for (std::size_t v = 0; v < g.verticesPer(); ++v) p.indices.push_back(g.vertex(k, v));
    }
  }
  return p;
}

std::vector<ExportedShape> collectShapes(const model::Scene& scene, int subscene,
                                         const std::vector<int>& ids, int sphereSegments,
                                         int width, int height, bool descendants) {
  std::vector<ExportedShape> out;
  for (int s : scene.subsceneIds()) {
    if (descendants ? !inSubtree(scene, s, subscene) : s != subscene) continue;
    const model::Subscene& sub = scene.subscene(s);
    model::DrawContext context;
    context.sphereSegments = std::max(4, sphereSegments);
    context.sceneBounds = sub.dataBounds();
    if (width > 0 && height > 0) {
      // The screen's axes in data coordinates, as the renderer turns sprites.
      const model::CameraFrame c =
          model::frameCamera(scene.viewpointOf(s), scene.framingBoundsOf(s), width, height);
      const Vec3 back = model::sub(c.position, c.focalPoint);
      const Vec3 right = model::cross(c.viewUp, back);
      const model::Matrix4 toData = model::inverseAffine(c.modelMatrix);
      auto unit = [](Vec3 v) {
        const double n = model::norm(v);
        return n > 0 ? model::scale(v, 1.0 / n) : v;
      };
      const Vec3 r = unit(model::transformDirection(toData, right));
      const Vec3 u = unit(model::transformDirection(toData, c.viewUp));
      if (model::norm(r) > 0 && model::norm(u) > 0) {
        context.right = r;
        context.up = u;
      }
    }
    for (const auto& e : sub.shapes()) {
      if (!ids.empty() && std::find(ids.begin(), ids.end(), e.id) == ids.end()) continue;
      ExportedShape shape;
      shape.id = e.id;
      shape.subscene = s;
      shape.type = model::name(e.object->kind());
      Collector collector(context, shape);
      e.object->accept(collector);
      if (shape.part.empty()) continue;
      out.push_back(std::move(shape));
    }
  }
  return out;
}

double exportedVertices(const model::Scene& scene, int subscene, const std::vector<int>& ids,
                        int sphereSegments, bool descendants, double pointFactor,
                        double segmentFactor) {
  const double segments = std::max(4, sphereSegments);
  const double perSphere = (std::max(2.0, std::floor(segments / 2)) + 1) * (segments + 1);
  double total = 0;
  for (int s : scene.subsceneIds()) {
    if (descendants ? !inSubtree(scene, s, subscene) : s != subscene) continue;
    for (const auto& e : scene.subscene(s).shapes()) {
      if (!ids.empty() && std::find(ids.begin(), ids.end(), e.id) == ids.end()) continue;
      const model::Shape& shape = *e.object;
      const double v = static_cast<double>(shape.vertexCount());
      const double p = static_cast<double>(shape.primitiveCount());
      switch (shape.kind()) {
        case model::ShapeKind::Spheres: total += v * perSphere; break;
        case model::ShapeKind::Points: total += v * pointFactor; break;
        case model::ShapeKind::Lines: total += v * segmentFactor; break;
        // Flat faces get vertices of their own (a mesh3d shares them).
        case model::ShapeKind::Triangles:
        case model::ShapeKind::Surface: total += std::max(v, 3 * p); break;
        case model::ShapeKind::Quads: total += std::max(v, 4 * p); break;
        case model::ShapeKind::Sprites: total += 4 * v; break;
        default: total += v; break;
      }
    }
  }
  return total;
}

void requireExportMemory(double vertices, double bytesPerVertex, const std::string& what) {
  requireMemory(vertices * bytesPerVertex,
                what + " of " + formatCount(vertices) + (vertices == 1 ? " vertex" : " vertices"));
}

Polyhedron icosahedron() {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double s = 1.0 / std::sqrt(1.0 + t * t);  // onto the unit sphere
  Polyhedron p;
  p.positions = {-1, t,  0, 1, t,  0, -1, -t, 0, 1, -t, 0, 0, -1, t,  0, 1, t,
                 0,  -1, -t, 0, 1, -t, t,  0,  -1, t, 0,  1, -t, 0, -1, -t, 0, 1};
  for (double& v : p.positions) v *= s;
  p.triangles = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9,  4, 3,  4,  2, 3, 2, 6, 3,
                 6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6, 2,  10, 8,  6, 7, 9, 8, 1};
  return p;
}

namespace {

// Mean of the unit normals of the faces around each vertex.
std::vector<float> vertexNormals(const std::vector<double>& xyz,
                                 const std::vector<std::uint32_t>& tri) {
  std::vector<double> acc(xyz.size(), 0.0);
  for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
    const Vec3 a{xyz[3 * tri[t]], xyz[3 * tri[t] + 1], xyz[3 * tri[t] + 2]};
    const Vec3 b{xyz[3 * tri[t + 1]], xyz[3 * tri[t + 1] + 1], xyz[3 * tri[t + 1] + 2]};
    const Vec3 c{xyz[3 * tri[t + 2]], xyz[3 * tri[t + 2] + 1], xyz[3 * tri[t + 2] + 2]};
    Vec3 n = model::cross(model::sub(b, a), model::sub(c, a));
    const double len = model::norm(n);
    if (len == 0) continue;
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < 3; ++j) acc[3 * tri[t + k] + j] += n[j] / len;
    }
  }
  std::vector<float> out(acc.size());
  for (std::size_t v = 0; v + 2 < acc.size(); v += 3) {
    const double len = std::sqrt(acc[v] * acc[v] + acc[v + 1] * acc[v + 1] + acc[v + 2] * acc[v + 2]);
    for (int j = 0; j < 3; ++j) out[v + j] = static_cast<float>(len > 0 ? acc[v + j] / len : 0.0);
  }
  return out;
}

void addVertex(Part& p, const Vec3& x, const Vec3& n, const std::uint8_t* rgba) {
  p.positions.insert(p.positions.end(), x.begin(), x.end());
  for (double v : n) p.normals.push_back(static_cast<float>(v));
  p.rgba.insert(p.rgba.end(), rgba, rgba + 4);
}

}  // namespace

Part solidPoints(const Part& points, const Polyhedron& shape, double radius) {
  Part out;
  out.kind = Part::Kind::Triangles;
  out.material = points.material;
  out.translucent = points.translucent;
  const std::vector<float> normals = vertexNormals(shape.positions, shape.triangles);
  const std::size_t nv = shape.positions.size() / 3;
  for (std::uint32_t i : points.indices) {
    const auto base = static_cast<std::uint32_t>(out.vertexCount());
    const double* c = &points.positions[3 * i];
    for (std::size_t v = 0; v < nv; ++v) {
      const Vec3 x{c[0] + radius * shape.positions[3 * v], c[1] + radius * shape.positions[3 * v + 1],
                   c[2] + radius * shape.positions[3 * v + 2]};
      addVertex(out, x, {normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]},
                &points.rgba[4 * i]);
    }
    for (std::uint32_t t : shape.triangles) out.indices.push_back(base + t);
  }
  return out;
}

Part solidSegments(const Part& segments, double radius, int sides) {
  Part out;
  out.kind = Part::Kind::Triangles;
  out.material = segments.material;
  out.translucent = segments.translucent;
  sides = std::max(3, sides);
  const double pi = std::acos(-1.0);
  for (std::size_t s = 0; s + 1 < segments.indices.size(); s += 2) {
    const std::uint32_t ia = segments.indices[s], ib = segments.indices[s + 1];
    const Vec3 a{segments.positions[3 * ia], segments.positions[3 * ia + 1], segments.positions[3 * ia + 2]};
    const Vec3 b{segments.positions[3 * ib], segments.positions[3 * ib + 1], segments.positions[3 * ib + 2]};
    const Vec3 axis = model::sub(b, a);
    const double len = model::norm(axis);
    if (len == 0) continue;
    const Vec3 w = model::scale(axis, 1.0 / len);
    // Any unit vector across the axis, and the one across both.
    const Vec3 pick = std::fabs(w[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    Vec3 u = model::cross(w, pick);
    u = model::scale(u, 1.0 / model::norm(u));
    const Vec3 v = model::cross(w, u);
    const auto base = static_cast<std::uint32_t>(out.vertexCount());
    const std::uint8_t* ca = &segments.rgba[4 * ia];
    const std::uint8_t* cb = &segments.rgba[4 * ib];
    for (int k = 0; k < sides; ++k) {
      const double phi = 2 * pi * k / sides;
      const Vec3 n = model::add(model::scale(u, std::cos(phi)), model::scale(v, std::sin(phi)));
      addVertex(out, model::add(a, model::scale(n, radius)), n, ca);
      addVertex(out, model::add(b, model::scale(n, radius)), n, cb);
    }
    for (int k = 0; k < sides; ++k) {
      const auto k2 = static_cast<std::uint32_t>(2 * k), n2 = static_cast<std::uint32_t>(2 * ((k + 1) % sides));
      out.indices.insert(out.indices.end(), {base + k2, base + n2, base + k2 + 1});
      out.indices.insert(out.indices.end(), {base + n2, base + n2 + 1, base + k2 + 1});
    }
    // Caps: a fan around each end's centre, facing outwards.
    for (int end = 0; end < 2; ++end) {
      const Vec3& centre = end == 0 ? a : b;
      const Vec3 n = end == 0 ? model::scale(w, -1.0) : w;
      const auto c = static_cast<std::uint32_t>(out.vertexCount());
      addVertex(out, centre, n, end == 0 ? ca : cb);
      for (int k = 0; k < sides; ++k) {
        const double phi = 2 * pi * k / sides;
        const Vec3 r = model::add(model::scale(u, std::cos(phi)), model::scale(v, std::sin(phi)));
        addVertex(out, model::add(centre, model::scale(r, radius)), n, end == 0 ? ca : cb);
      }
      for (int k = 0; k < sides; ++k) {
        const auto p = static_cast<std::uint32_t>(c + 1 + k);
        const auto q = static_cast<std::uint32_t>(c + 1 + (k + 1) % sides);
        if (end == 0) {
          out.indices.insert(out.indices.end(), {c, q, p});
        } else {
          out.indices.insert(out.indices.end(), {c, p, q});
        }
      }
    }
  }
  return out;
}

double averageScale(const model::Bounds& bounds) {
  if (bounds.empty) return 1.0;
  double logSum = 0;
  for (int k = 0; k < 3; ++k) {
    const double range = bounds.hi[k] - bounds.lo[k];
    if (!(range > 0)) return 1.0;
    logSum += std::log(range);
  }
  return std::exp(logSum / 3.0);
}

std::vector<float> faceNormals(const Part& p) {
  std::vector<float> out;
  out.reserve(p.indices.size());
  for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    Vec3 x[3];
    for (int k = 0; k < 3; ++k) {
      const double* q = &p.positions[3 * p.indices[t + k]];
      x[k] = {q[0], q[1], q[2]};
    }
    Vec3 n = model::cross(model::sub(x[1], x[0]), model::sub(x[2], x[0]));
    const double len = model::norm(n);
    for (int j = 0; j < 3; ++j) out.push_back(static_cast<float>(len > 0 ? n[j] / len : 0.0));
  }
  return out;
}

}  // namespace exports
}  // namespace rglvtk
