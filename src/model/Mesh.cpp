#include "model/Mesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "base/Memory.h"
#include "model/TextureImage.h"

namespace rglvtk {
namespace model {
namespace {

// What one face corner costs once drawn, at its peak during the first
// render, when the vertices are shared (about half as many vertices as
// triangles): indices in the model and in VTK, and a share of the vertex's
// position, normal and GPU buffers.
constexpr double kBytesPerCorner = 40;

}  // namespace

MeshShape MeshShape::fromIndexed(const Input& in, const ColorSpec& colors,
                                 const Material& material, std::shared_ptr<const Image> texture) {
  colors.check();
  std::size_t per = 0;
  DrawnGeometry::Primitive primitive = DrawnGeometry::Primitive::Triangles;
  if (in.kind == ShapeKind::Triangles) {
    per = 3;
  } else if (in.kind == ShapeKind::Quads) {
    per = 4;
    primitive = DrawnGeometry::Primitive::Quads;
  } else {
    throw std::invalid_argument("a mesh's faces must be triangles or quads");
  }
  if (in.vbRows != 3 && in.vbRows != 4) {
    throw std::invalid_argument("'vb' must have 3 or 4 rows");
  }
  const std::size_t corners = per * in.faceCount;
  for (std::size_t k = 0; k < corners; ++k) {
    const int v = in.faces[k];
    if (v < 1 || static_cast<std::size_t>(v) > in.vertices) {
      throw std::invalid_argument("face " + std::to_string(k / per + 1) + " uses vertex " +
                                  std::to_string(v) + ", but the mesh has " +
                                  std::to_string(in.vertices) + " vertices");
    }
  }
  // Faces lit by their own normals (a mesh without normals) take a vertex
  // per corner too, so that the vertex shader lights each corner with its
  // face's normal, as rgl does (SPEC 5).
  const bool facePoints = material.front == FaceStyle::Point || material.back == FaceStyle::Point;
  const bool expand = (in.colorMode != ColorMode::Vertices && !colors.uniform()) ||
                      (material.lit && !in.normals && !facePoints);
  const double verticesDrawn = expand ? static_cast<double>(corners)
                                      : static_cast<double>(in.vertices);
  requireMemory(kBytesPerCorner * static_cast<double>(corners) + 60.0 * verticesDrawn,
                formatCount(static_cast<double>(in.faceCount)) + " mesh faces");

  MeshShape s;
  s.kind_ = in.kind;
  s.material_ = material;
  auto g = std::make_shared<DrawnGeometry>();
  g->primitive = primitive;
  g->material = material;
  // As the other faces, a flat face takes its last corner's colour.
  g->provokingVertex = per - 1;
  g->texture = textureImage(texture, material.textype);
  s.translucent_ = colors.translucent() || (g->texture && translucentTexels(*g->texture));

  // The shared vertices in euclidean coordinates; a vertex that cannot be
  // drawn is marked so that the faces using it are dropped.
  std::vector<double> xyz(3 * in.vertices);
  std::vector<unsigned char> ok(in.vertices, 1);
  std::size_t beyond = 0;
  for (std::size_t v = 0; v < in.vertices; ++v) {
    const double* p = in.vb + in.vbRows * v;
    const double w = in.vbRows == 4 ? p[3] : 1.0;
    for (int c = 0; c < 3; ++c) {
      const double value = w == 1.0 ? p[c] : p[c] / w;
      xyz[3 * v + c] = value;
      if (!drawable(value)) {
        beyond += beyondRange(value) ? 1 : 0;
        ok[v] = 0;
        xyz[3 * v + c] = 0.0;  // finite stand-in; no kept face uses it
      }
    }
  }
  warnBeyondRange(beyond, beyond == 1 ? "vertex coordinate" : "vertex coordinates", "'vb'");

  // The faces kept, as 0-based indices; the user's face numbers of them.
  std::vector<std::uint32_t> kept;
  kept.reserve(corners);
  std::vector<std::size_t> faceOf;
  if (expand) faceOf.reserve(in.faceCount);
  for (std::size_t f = 0; f < in.faceCount; ++f) {
    bool good = true;
    for (std::size_t k = 0; k < per; ++k) good = good && ok[in.faces[per * f + k] - 1];
    if (!good) {
      ++s.dropped_;
      continue;
    }
    // In the mesh's own corner order: DrawnGeometry::faceTriangles() cuts
    // quads as rgl's GL does.
    for (std::size_t k = 0; k < per; ++k) {
      kept.push_back(static_cast<std::uint32_t>(in.faces[per * f + k] - 1));
    }
    if (expand) faceOf.push_back(f);
  }
  for (std::uint32_t v : kept) s.bounds_.add(&xyz[3 * static_cast<std::size_t>(v)]);
  if (material.front == FaceStyle::Line || material.front == FaceStyle::Point ||
      material.back == FaceStyle::Line || material.back == FaceStyle::Point) {
    // Neighbouring faces draw their shared edges (and corners) at the same
    // depth. rgl's depth test "less" keeps the first face's line or point,
    // VTK's "less or equal" the last one's: in reverse order VTK keeps the
    // line rgl keeps, lit as that face lights it.
    const std::size_t kf = kept.size() / per;
    for (std::size_t a = 0, b = kf; a + 1 < b; ++a, --b) {
      std::swap_ranges(kept.begin() + static_cast<std::ptrdiff_t>(per * a),
                       kept.begin() + static_cast<std::ptrdiff_t>(per * (a + 1)),
                       kept.begin() + static_cast<std::ptrdiff_t>(per * (b - 1)));
    }
    std::reverse(faceOf.begin(), faceOf.end());
  }

  auto unitNormal = [&](std::size_t v, float* out) {
    const double* n = in.normals + in.normalRows * v;
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int c = 0; c < 3; ++c) {
      out[c] = len > 0 && std::isfinite(len) ? static_cast<float>(n[c] / len) : 0.0f;
    }
  };
  const bool lit = material.lit;
  const bool texcoords = in.texcoords != nullptr && g->texture != nullptr;

  if (!expand) {
    g->indexed = true;
    g->positions = std::move(xyz);
    g->indices = std::move(kept);
    if (!colors.uniform()) {
      g->rgba.reserve(4 * in.vertices);
      for (std::size_t v = 0; v < in.vertices; ++v) colors.appendBytes(v, g->rgba);
    }
    if (lit && in.normals) {
      g->normals.resize(3 * in.vertices);
      for (std::size_t v = 0; v < in.vertices; ++v) unitNormal(v, &g->normals[3 * v]);
    }
    if (texcoords) {
      g->tcoords.resize(2 * in.vertices);
      for (std::size_t v = 0; v < 2 * in.vertices; ++v) {
        g->tcoords[v] = static_cast<float>(in.texcoords[v]);
      }
    }
  } else {
    // A vertex per corner, each in its face's (or its own) colour.
    const std::size_t n = kept.size();
    g->positions.resize(3 * n);
    g->rgba.reserve(4 * n);
    g->colorsPerPrimitive = in.colorMode == ColorMode::Faces;
    if (lit && in.normals) g->normals.resize(3 * n);
    if (texcoords) g->tcoords.resize(2 * n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t v = kept[k];
      const std::size_t face = faceOf[k / per];
      for (int c = 0; c < 3; ++c) g->positions[3 * k + c] = xyz[3 * v + c];
      const std::size_t corner = k % per;
      const std::size_t which = in.colorMode == ColorMode::Faces      ? face
                                : in.colorMode == ColorMode::Vertices ? v
                                                                      : per * face + corner;
      if (!colors.uniform()) colors.appendBytes(which, g->rgba);
      if (lit && in.normals) unitNormal(v, &g->normals[3 * k]);
      if (texcoords) {
        g->tcoords[2 * k] = static_cast<float>(in.texcoords[2 * v]);
        g->tcoords[2 * k + 1] = static_cast<float>(in.texcoords[2 * v + 1]);
      }
    }
  }
  g->uniformColor = colors.at(0);

  if (lit && !in.normals) {
    // rgl lights a mesh without normals face by face.
    const std::size_t nf = g->primitiveCount();
    std::vector<float> faceNormals(3 * nf);
    double corner[12];
    for (std::size_t f = 0; f < nf; ++f) {
      for (std::size_t k = 0; k < per; ++k) {
        const double* p = &g->positions[3 * static_cast<std::size_t>(g->vertex(f, k))];
        for (int c = 0; c < 3; ++c) corner[3 * k + c] = p[c];
      }
      const Vec3 nrm = polygonNormal(corner, per);
      for (int c = 0; c < 3; ++c) faceNormals[3 * f + c] = static_cast<float>(nrm[c]);
    }
    if (material.front == FaceStyle::Point || material.back == FaceStyle::Point) {
      // VTK cannot draw faces as points with normals per face (it crashes),
      // so each vertex takes the normal of the face whose point rgl shows:
      // rgl draws a point per face corner, and its depth test "less" keeps
      // the first face's, which is drawn last here (the faces are reversed
      // above).
      const std::size_t nv = g->vertexCount();
      g->normals.assign(3 * nv, 0.0f);
      std::vector<unsigned char> seen(nv, 0);
      for (std::size_t f = nf; f-- > 0;) {
        for (std::size_t k = 0; k < per; ++k) {
          const std::size_t v = g->vertex(f, k);
          if (seen[v]) continue;
          seen[v] = 1;
          for (int c = 0; c < 3; ++c) g->normals[3 * v + c] = faceNormals[3 * f + c];
        }
      }
    } else if (!g->indexed) {
      // A vertex per corner: each takes its face's normal.
      g->normals.resize(3 * nf * per);
      for (std::size_t f = 0; f < nf; ++f) {
        for (std::size_t k = 0; k < per; ++k) {
          std::copy_n(&faceNormals[3 * f], 3, &g->normals[3 * (per * f + k)]);
        }
      }
    } else {
      g->normalsPerFace = true;
      g->normals = std::move(faceNormals);
    }
  }
  s.geometry_ = std::move(g);
  return s;
}

}  // namespace model
}  // namespace rglvtk
