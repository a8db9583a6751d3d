// OBJ, PLY and STL from the exported parts. Text formats print doubles with
// 9 significant digits (float precision and a margin: what readers keep).
#include "export/MeshWriters.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "base/Interrupt.h"

namespace rglvtk {
namespace exports {
namespace {

// Ctrl-C while a large file is composed: every few thousand lines, before
// anything is written (base/Interrupt.h).
unsigned long linesComposed = 0;
void checkInterrupt() { throwIfInterrupted(linesComposed, 8192); }

void put(std::string& out, const char* format, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, a);
  out += buf;
}

void putXyz(std::string& out, const char* prefix, const double* v) {
  checkInterrupt();
  out += prefix;
  // + 0.0: a negative zero (a normal's cross product) prints as 0, not -0.
  for (int k = 0; k < 3; ++k) put(out, " %.9g", v[k] + 0.0);
  out += '\n';
}

void putXyz(std::string& out, const char* prefix, const float* v) {
  const double d[3] = {v[0], v[1], v[2]};
  putXyz(out, prefix, d);
}

template <typename T>
void putBinary(std::string& out, T value, bool bigEndian) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  // The machines R runs on are little-endian; big endian reverses.
  if (bigEndian) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

}  // namespace

std::vector<Part> solidParts(const ExportedShape& shape, const SolidOptions& options) {
  std::vector<Part> out;
  if (!shape.labels.empty() || shape.type == "texts") return out;
  const Part& p = shape.part;
  if (p.kind == Part::Kind::Points && !options.pointsAsPoints) {
    out.push_back(solidPoints(p, options.pointShape, options.pointRadius));
  } else if (p.kind == Part::Kind::Segments && !options.linesAsLines) {
    out.push_back(solidSegments(p, options.lineRadius, options.lineSides));
  } else {
    out.push_back(p);
  }
  return out;
}

std::string writeObj(const std::vector<ExportedShape>& shapes, const SolidOptions& solid,
                     const ObjOptions& options) {
  std::vector<std::pair<const ExportedShape*, Part>> parts;
  bool anyUv = false;
  for (const ExportedShape& shape : shapes) {
    for (Part& p : solidParts(shape, solid)) {
      anyUv = anyUv || (options.withTextures && p.kind == Part::Kind::Triangles &&
                        p.uv.size() == 2 * p.vertexCount() && p.vertexCount() > 0);
      parts.emplace_back(&shape, std::move(p));
    }
  }
  std::string out = "# written by rglvtk\n";
  // OBJ counts vertices (and texture coordinates) from 1, across the file.
  std::size_t base = 1, baseVt = 1;
  for (const auto& [shape, p] : parts) {
    if (options.separateObjects) out += "o " + shape->type + std::to_string(shape->id) + "\n";
    const std::size_t n = p.vertexCount();
    const bool faces = p.kind == Part::Kind::Triangles;
    const bool normals = options.withNormals && p.normals.size() == 3 * n && faces;
    const bool uv = options.withTextures && p.uv.size() == 2 * n && faces;
    // Faces without texture coordinates in a file whose other faces have
    // them share one at (0, 0): some readers (VTK's) fail on a mixed file.
    const bool dummyUv = anyUv && faces && !uv;
    for (std::size_t v = 0; v < n; ++v) putXyz(out, "v", &p.positions[3 * v]);
    if (normals) {
      for (std::size_t v = 0; v < n; ++v) putXyz(out, "vn", &p.normals[3 * v]);
    }
    if (uv) {
      for (std::size_t v = 0; v < n; ++v) {
        out += "vt";
        put(out, " %.9g", p.uv[2 * v]);
        put(out, " %.9g", p.uv[2 * v + 1]);
        out += '\n';
      }
    } else if (dummyUv) {
      out += "vt 0 0\n";
    }
    const char* element = faces ? "f" : p.kind == Part::Kind::Segments ? "l" : "p";
    for (std::size_t k = 0; k < p.primitiveCount(); ++k) {
      checkInterrupt();
      out += element;
      for (std::size_t j = 0; j < p.per(); ++j) {
        const std::size_t local = p.indices[p.per() * k + j];
        const std::string i = std::to_string(base + local);
        out += ' ' + i;
        const std::string t = uv ? std::to_string(baseVt + local)
                                 : dummyUv ? std::to_string(baseVt) : std::string();
        if (normals || !t.empty()) out += '/' + t + (normals ? '/' + i : std::string());
      }
      out += '\n';
    }
    base += n;
    baseVt += uv ? n : dummyUv ? 1 : 0;
  }
  return out;
}

std::string writePly(const std::vector<ExportedShape>& shapes, const SolidOptions& solid,
                     const PlyOptions& options) {
  // One object: every part's vertices, then its faces and its edges (a
  // point is an edge from a vertex to itself).
  std::vector<double> xyz;
  std::vector<float> normals;
  std::vector<std::uint8_t> rgba;
  std::vector<std::uint32_t> faces, edges;
  bool allNormals = true;
  for (const ExportedShape& shape : shapes) {
    for (const Part& p : solidParts(shape, solid)) {
      const auto base = static_cast<std::uint32_t>(xyz.size() / 3);
      xyz.insert(xyz.end(), p.positions.begin(), p.positions.end());
      rgba.insert(rgba.end(), p.rgba.begin(), p.rgba.end());
      if (p.normals.size() == p.positions.size()) {
        normals.insert(normals.end(), p.normals.begin(), p.normals.end());
      } else {
        normals.insert(normals.end(), p.positions.size(), 0.0f);
        if (p.kind == Part::Kind::Triangles) allNormals = false;
      }
      for (std::size_t k = 0; k < p.indices.size(); ++k) {
        const std::uint32_t i = base + p.indices[k];
        if (p.kind == Part::Kind::Triangles) {
          faces.push_back(i);
        } else {
          edges.push_back(i);
          if (p.kind == Part::Kind::Points) edges.push_back(i);
        }
      }
    }
  }
  const bool withNormals = options.withNormals && allNormals;
  const std::size_t n = xyz.size() / 3;
  std::string out = "ply\nformat ";
  out += options.format == PlyFormat::Ascii          ? "ascii"
         : options.format == PlyFormat::LittleEndian ? "binary_little_endian"
                                                     : "binary_big_endian";
  out += " 1.0\ncomment written by rglvtk\nelement vertex " + std::to_string(n) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (withNormals) out += "property float nx\nproperty float ny\nproperty float nz\n";
  if (options.withColors) {
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  }
  out += "element face " + std::to_string(faces.size() / 3) +
         "\nproperty list uchar int vertex_indices\n";
  if (!edges.empty()) {
    out += "element edge " + std::to_string(edges.size() / 2) +
           "\nproperty int vertex1\nproperty int vertex2\n";
  }
  out += "end_header\n";
  const bool ascii = options.format == PlyFormat::Ascii;
  const bool big = options.format == PlyFormat::BigEndian;
  for (std::size_t v = 0; v < n; ++v) {
    checkInterrupt();
    if (ascii) {
      std::string line;
      for (int k = 0; k < 3; ++k) put(line, " %.9g", xyz[3 * v + k]);
      if (withNormals) {
        for (int k = 0; k < 3; ++k) put(line, " %.9g", normals[3 * v + k]);
      }
      if (options.withColors) {
        for (int k = 0; k < 4; ++k) line += ' ' + std::to_string(rgba[4 * v + k]);
      }
      out += line.substr(1) + '\n';
    } else {
      for (int k = 0; k < 3; ++k) putBinary(out, static_cast<float>(xyz[3 * v + k]), big);
      if (withNormals) {
        for (int k = 0; k < 3; ++k) putBinary(out, normals[3 * v + k], big);
      }
      if (options.withColors) {
        for (int k = 0; k < 4; ++k) putBinary(out, rgba[4 * v + k], big);
      }
    }
  }
  for (std::size_t f = 0; f + 2 < faces.size(); f += 3) {
    checkInterrupt();
    if (ascii) {
      out += "3 " + std::to_string(faces[f]) + ' ' + std::to_string(faces[f + 1]) + ' ' +
             std::to_string(faces[f + 2]) + '\n';
    } else {
      putBinary(out, static_cast<std::uint8_t>(3), big);
      for (int k = 0; k < 3; ++k) putBinary(out, static_cast<std::int32_t>(faces[f + k]), big);
    }
  }
  for (std::size_t e = 0; e + 1 < edges.size(); e += 2) {
    if (ascii) {
      out += std::to_string(edges[e]) + ' ' + std::to_string(edges[e + 1]) + '\n';
    } else {
      putBinary(out, static_cast<std::int32_t>(edges[e]), big);
      putBinary(out, static_cast<std::int32_t>(edges[e + 1]), big);
    }
  }
  return out;
}

std::string writeStl(const std::vector<ExportedShape>& shapes, const SolidOptions& solid,
                     bool ascii) {
  SolidOptions faces = solid;
  faces.pointsAsPoints = false;  // STL holds triangles only
  faces.linesAsLines = false;
  std::vector<Part> parts;
  std::size_t count = 0;
  for (const ExportedShape& shape : shapes) {
    for (Part& p : solidParts(shape, faces)) {
      count += p.primitiveCount();
      parts.push_back(std::move(p));
    }
  }
  std::string out;
  if (ascii) {
    out = "solid rglvtk\n";
  } else {
    out.assign(80, ' ');
    const char header[] = "binary STL written by rglvtk";
    out.replace(0, sizeof header - 1, header);
    putBinary(out, static_cast<std::uint32_t>(count), false);
  }
  for (const Part& p : parts) {
    const std::vector<float> normals = faceNormals(p);
    for (std::size_t t = 0; t < p.primitiveCount(); ++t) {
      checkInterrupt();
      if (ascii) {
        putXyz(out, "facet normal", &normals[3 * t]);
        out += "outer loop\n";
        for (int k = 0; k < 3; ++k) putXyz(out, "vertex", &p.positions[3 * p.indices[3 * t + k]]);
        out += "endloop\nendfacet\n";
      } else {
        for (int k = 0; k < 3; ++k) putBinary(out, normals[3 * t + k], false);
        for (int k = 0; k < 3; ++k) {
          for (int j = 0; j < 3; ++j) {
            putBinary(out, static_cast<float>(p.positions[3 * p.indices[3 * t + k] + j]), false);
          }
        }
        putBinary(out, static_cast<std::uint16_t>(0), false);
      }
    }
  }
  if (ascii) out += "endsolid rglvtk\n";
  return out;
}

}  // namespace exports
}  // namespace rglvtk

namespace rglvtk {
namespace exports {

std::string exportMesh(const model::Scene& scene, int sphereSegments, int width, int height,
                       MeshRequest request) {
  // Peak bytes per exported vertex, measured (1e6 triangles, 2e5 points,
  // 1e5 segments, solid or not): OBJ 90-190, ASCII PLY 157, binary PLY 98,
  // ASCII STL 137, binary STL 40; the parts, the encoded text and R's copy.
  const double perVertex = request.format == "obj"                       ? 200
                           : request.format == "stl" && request.ascii    ? 150
                           : request.format == "ply" && request.ply.format == PlyFormat::Ascii ? 170
                                                                         : 110;
  // Flat solids: each point a copy of the polyhedron, each segment a capped
  // cylinder (2 x sides side triangles and 2 x sides cap triangles), with
  // three vertices a triangle.
  const double pointFactor =
      request.solid.pointsAsPoints ? 1.0
                                   : static_cast<double>(request.solid.pointShape.triangles.size());
  const double segmentFactor =
      request.solid.linesAsLines ? 1.0 : 6.0 * std::max(3, request.solid.lineSides);
  std::string format = request.format;
  for (char& c : format) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  requireExportMemory(exportedVertices(scene, scene.currentId(), request.ids, sphereSegments, true,
                                       pointFactor, segmentFactor),
                      perVertex, "the " + format + " file");
  const std::vector<ExportedShape> shapes =
      collectShapes(scene, scene.currentId(), request.ids, sphereSegments, width, height);
  const double s = averageScale(scene.extentOf(scene.currentId()));
  request.solid.pointRadius *= s;
  request.solid.lineRadius *= s;
  if (request.format == "obj") return writeObj(shapes, request.solid, request.obj);
  if (request.format == "ply") return writePly(shapes, request.solid, request.ply);
  if (request.format == "stl") return writeStl(shapes, request.solid, request.ascii);
  throw std::invalid_argument("unknown mesh format '" + request.format + "'");
}

}  // namespace exports
}  // namespace rglvtk
