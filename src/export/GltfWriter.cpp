// glTF 2.0 from the exported shapes. The JSON is written by hand: the
// document is a few fixed kinds of records, and the package needs no JSON
// library for it.
#include "export/GltfWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "export/Encoding.h"
#include "model/Spheres.h"

namespace rglvtk {
namespace exports {
namespace {

using model::Vec3;

std::string num(double v) {
  if (!std::isfinite(v)) v = 0;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string list(const double* v, std::size_t n) {
  std::string out = "[";
  for (std::size_t i = 0; i < n; ++i) out += (i ? "," : "") + num(v[i]);
  return out + "]";
}

std::string colorList(const model::Color& c, bool alpha) {
  const double v[4] = {c.r, c.g, c.b, c.a};
  return list(v, alpha ? 4 : 3);
}

// glTF matrices are column-major.
std::string matrixJson(const model::Matrix4& m) {
  double v[16];
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) v[4 * c + r] = m.at(r, c);
  }
  return list(v, 16);
}

Vec3 unit(const Vec3& v) {
  const double n = model::norm(v);
  return n > 0 ? model::scale(v, 1.0 / n) : Vec3{0, 0, 1};
}

// The rigid transform whose local axes are x, y, z and origin o.
model::Matrix4 frame(const Vec3& x, const Vec3& y, const Vec3& z, const Vec3& o) {
  model::Matrix4 m = model::Matrix4::identity();
  for (int r = 0; r < 3; ++r) {
    m.at(r, 0) = x[r];
    m.at(r, 1) = y[r];
    m.at(r, 2) = z[r];
    m.at(r, 3) = o[r];
  }
  return m;
}

// A node that turns local -Z (where a glTF light shines) away from `towards`.
model::Matrix4 facing(const Vec3& towards) {
  const Vec3 z = unit(towards);
  const Vec3 pick = std::fabs(z[1]) < 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
  const Vec3 x = unit(model::cross(pick, z));
  return frame(x, model::cross(z, x), z, {0, 0, 0});
}

// What a viewer needs of a text's font file, read from the file itself:
// family, style and generic family, never the path (saved files travel to
// other machines, and the path tells them about this one).
std::string fontJson(const std::string& file) {
  std::string family, generic = "sans-serif";
  bool bold = false, italic = false;
  FT_Library library = nullptr;
  if (!file.empty() && FT_Init_FreeType(&library) == 0) {
    FT_Face face = nullptr;
    if (FT_New_Face(library, file.c_str(), 0, &face) == 0) {
      if (face->family_name != nullptr) family = face->family_name;
      bold = (face->style_flags & FT_STYLE_FLAG_BOLD) != 0;
      italic = (face->style_flags & FT_STYLE_FLAG_ITALIC) != 0;
      if (FT_IS_FIXED_WIDTH(face)) {
        generic = "monospace";
      } else if (family.find("Serif") != std::string::npos &&
                 family.find("Sans") == std::string::npos) {
        generic = "serif";
      }
      FT_Done_Face(face);
    }
    FT_Done_FreeType(library);
  }
  return "{\"family\":" + jsonString(family) + ",\"generic\":\"" + generic + "\",\"bold\":" +
         (bold ? "true" : "false") + ",\"italic\":" + (italic ? "true" : "false") + "}";
}

class Builder {
 public:
  std::string bin;
  std::vector<std::string> views, accessors, meshes, materials, nodes, images, textures, samplers;
  std::map<std::string, std::string> fonts;  // by file: each is opened once

  const std::string& font(const std::string& file) {
    auto it = fonts.find(file);
    if (it == fonts.end()) it = fonts.emplace(file, fontJson(file)).first;
    return it->second;
  }

  // A buffer view of `bytes`, 4-byte aligned; returns its index.
  int view(const void* data, std::size_t bytes, int target) {
    while (bin.size() % 4) bin += '\0';
    const std::size_t offset = bin.size();
    bin.append(static_cast<const char*>(data), bytes);
    std::string v = "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
                    ",\"byteLength\":" + std::to_string(bytes);
    if (target) v += ",\"target\":" + std::to_string(target);
    views.push_back(v + "}");
    return static_cast<int>(views.size() - 1);
  }

  int accessor(int view, int componentType, std::size_t count, const char* type,
               const std::string& extra = "") {
    accessors.push_back("{\"bufferView\":" + std::to_string(view) + ",\"componentType\":" +
                        std::to_string(componentType) + ",\"count\":" + std::to_string(count) +
                        ",\"type\":\"" + type + "\"" + extra + "}");
    return static_cast<int>(accessors.size() - 1);
  }

  int texture(const model::Image& image, const model::Material& m) {
    const std::string png = encodePng(image);
    const int v = view(png.data(), png.size(), 0);
    images.push_back("{\"bufferView\":" + std::to_string(v) + ",\"mimeType\":\"image/png\"}");
    // OpenGL's filter constants, in TexFilter's order.
    static const int minFilters[] = {9728, 9729, 9984, 9986, 9985, 9987};
    const int mag = m.texmagfilter == model::TexFilter::Nearest ? 9728 : 9729;
    const int min = minFilters[static_cast<int>(m.texmipmap ? m.texminfilter
                                                             : (m.texminfilter == model::TexFilter::Nearest
                                                                    ? model::TexFilter::Nearest
                                                                    : model::TexFilter::Linear))];
    samplers.push_back("{\"magFilter\":" + std::to_string(mag) +
                       ",\"minFilter\":" + std::to_string(min) + "}");
    textures.push_back("{\"sampler\":" + std::to_string(samplers.size() - 1) +
                       ",\"source\":" + std::to_string(images.size() - 1) + "}");
    return static_cast<int>(textures.size() - 1);
  }

  // The material of a part: returns its index; sets `unlit` when used.
  int material(const Part& p, const std::string& name, bool& unlitUsed) {
    const model::Material& m = p.material;
    const bool unlit = !m.lit || p.kind != Part::Kind::Triangles || p.normals.empty();
    // Blinn-Phong exponent n to GGX: alpha = sqrt(2 / (n + 2)), roughness = sqrt(alpha).
    const double roughness = std::sqrt(std::sqrt(2.0 / (std::max(0.0, m.shininess) + 2.0)));
    std::string s = "{\"name\":" + jsonString(name) +
                    ",\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,1,1,1],\"metallicFactor\":0"
                    ",\"roughnessFactor\":" + num(roughness);
    if (p.texture && p.uv.size() == 2 * p.vertexCount()) {
      s += ",\"baseColorTexture\":{\"index\":" + std::to_string(texture(*p.texture, m)) + "}";
    }
    s += "}";
    if (m.emission.r > 0 || m.emission.g > 0 || m.emission.b > 0) {
      s += ",\"emissiveFactor\":" + colorList(m.emission, false);
    }
    if (p.translucent) s += ",\"alphaMode\":\"BLEND\"";
    const bool cullFront = m.front == model::FaceStyle::Cull;
    const bool cullBack = m.back == model::FaceStyle::Cull;
    if (!cullBack || cullFront) s += ",\"doubleSided\":true";
    if (unlit) {
      s += ",\"extensions\":{\"KHR_materials_unlit\":{}}";
      unlitUsed = true;
    }
    s += ",\"extras\":{\"size\":" + num(m.size) + ",\"lit\":" + (m.lit ? "true" : "false") +
         ",\"smooth\":" + (m.smooth ? "true" : "false") +
         ",\"front\":\"" + styleName(m.front) + "\",\"back\":\"" + styleName(m.back) +
         "\",\"ambient\":" + colorList(m.ambient, false) +
         ",\"specular\":" + colorList(m.specular, false) + ",\"shininess\":" + num(m.shininess) +
         ",\"fog\":" + (m.fog ? "true" : "false") + "}}";
    materials.push_back(s);
    return static_cast<int>(materials.size() - 1);
  }

  static const char* styleName(model::FaceStyle f) {
    switch (f) {
      case model::FaceStyle::Fill: return "fill";
      case model::FaceStyle::Line: return "line";
      case model::FaceStyle::Point: return "point";
      case model::FaceStyle::Cull: return "cull";
    }
    return "fill";
  }

  // The mesh of one shape; returns its index.
  int mesh(const ExportedShape& shape, bool& unlitUsed) {
    const Part& p = shape.part;
    const std::size_t n = p.vertexCount();
    std::vector<float> xyz(p.positions.begin(), p.positions.end());
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::numeric_limits<double>::infinity();
      hi[k] = -lo[k];
    }
    for (std::size_t v = 0; v < n; ++v) {
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], static_cast<double>(xyz[3 * v + k]));
        hi[k] = std::max(hi[k], static_cast<double>(xyz[3 * v + k]));
      }
    }
    std::string attrs = "\"POSITION\":" +
                        std::to_string(accessor(view(xyz.data(), 4 * xyz.size(), 34962), 5126, n,
                                                "VEC3", ",\"min\":" + list(lo, 3) +
                                                            ",\"max\":" + list(hi, 3)));
    if (p.kind == Part::Kind::Triangles && p.normals.size() == 3 * n) {
      attrs += ",\"NORMAL\":" +
               std::to_string(accessor(view(p.normals.data(), 4 * p.normals.size(), 34962), 5126,
                                       n, "VEC3"));
    }
    attrs += ",\"COLOR_0\":" +
             std::to_string(accessor(view(p.rgba.data(), p.rgba.size(), 34962), 5121, n, "VEC4",
                                     ",\"normalized\":true"));
    if (p.uv.size() == 2 * n && p.texture) {
      // glTF's v runs down the image, OpenGL's up.
      std::vector<float> uv(p.uv);
      for (std::size_t v = 1; v < uv.size(); v += 2) uv[v] = 1.0f - uv[v];
      attrs += ",\"TEXCOORD_0\":" +
               std::to_string(accessor(view(uv.data(), 4 * uv.size(), 34962), 5126, n, "VEC2"));
    }
    const int indices = accessor(view(p.indices.data(), 4 * p.indices.size(), 34963), 5125,
                                 p.indices.size(), "SCALAR");
    const int mode = p.kind == Part::Kind::Triangles ? 4 : p.kind == Part::Kind::Segments ? 1 : 0;
    const std::string name = shape.type + std::to_string(shape.id);
    const int mat = material(p, name, unlitUsed);
    meshes.push_back("{\"name\":" + jsonString(name) + ",\"primitives\":[{\"attributes\":{" +
                     attrs + "},\"indices\":" + std::to_string(indices) + ",\"material\":" +
                     std::to_string(mat) + ",\"mode\":" + std::to_string(mode) + "}]}");
    return static_cast<int>(meshes.size() - 1);
  }

  int node(const std::string& body) {
    nodes.push_back("{" + body + "}");
    return static_cast<int>(nodes.size() - 1);
  }
};

std::string joined(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + items[i];
  return out + "]";
}

std::string indexList(const std::vector<int>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + std::to_string(v[i]);
  return out + "]";
}

std::string boundsJson(const model::Bounds& b) {
  return "{\"lo\":" + list(b.lo.data(), 3) + ",\"hi\":" + list(b.hi.data(), 3) + "}";
}

std::string bboxJson(const GltfScene& scene) {
  const model::BBoxDecoration& d = scene.bbox;
  std::string axes = "[";
  for (int a = 0; a < 3; ++a) {
    bool capped = false;
    const std::vector<model::Tick> ticks =
        model::ticksFor(d.axes[a], scene.bboxBounds.lo[a], scene.bboxBounds.hi[a], &capped);
    std::string values = "[", labels = "[";
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      values += (i ? "," : "") + num(ticks[i].value);
      labels += (i ? "," : "") + jsonString(ticks[i].label);
    }
    // bbox3d()'s candidate edges (model::rglAxisEdges): corners, tick axis and sign.
    std::string edges = "[";
    if (d.rglStyle) {
      const std::vector<model::RglEdge>& table = model::rglAxisEdges(a);
      for (std::size_t j = 0; j < table.size(); ++j) {
        const model::RglEdge& e = table[j];
        edges += std::string(j ? "," : "") + "[" + std::to_string(e.from) + "," +
                 std::to_string(e.to) + "," + std::to_string(e.tickAxis) + "," +
                 std::to_string(e.tickSign) + "]";
      }
    }
    axes += std::string(a ? "," : "") + "{\"at\":" + values + "],\"labels\":" + labels +
            "],\"edges\":" + edges + "]}";
  }
  const model::Vec3 marks = model::markLengths(d, scene.bboxBounds);
  return "{\"box\":" + boundsJson(scene.bboxBounds) + ",\"color\":" +
         colorList(d.boxColor, true) + ",\"tickColor\":" + colorList(d.tickColor, true) +
         ",\"tickLength\":" + num(model::tickLength(d, scene.bboxBounds)) +
         ",\"fontSize\":" + std::to_string(d.fontSize) + ",\"font\":" +
         fontJson(d.fontFile) + ",\"rglStyle\":" + (d.rglStyle ? "true" : "false") +
         ",\"drawFront\":" + (d.drawFront ? "true" : "false") + ",\"expand\":" +
         num(d.expand) + ",\"marks\":" + list(marks.data(), 3) +
         ",\"fog\":" + (d.material.fog ? "true" : "false") + ",\"lit\":" +
         (d.material.lit ? "true" : "false") + ",\"specular\":" +
         colorList(d.material.specular, false) + ",\"shininess\":" + num(d.material.shininess) +
         ",\"emission\":" + colorList(d.material.emission, false) + ",\"axes\":" + axes + "]}";
}

// Floating margin text for the viewer: the edge's axis and sides, and per
// label [at, line, level], `at` null for the edge's middle and "lo" or "hi"
// for its ends (JSON has no NaN or infinities).
std::string marginJson(const ExportedShape& shape) {
  const model::MarginEdge& e = shape.marginEdge;
  std::string coords = "[";
  for (std::size_t i = 0; i < shape.marginCoords.size(); ++i) {
    const model::MarginCoord& c = shape.marginCoords[i];
    const std::string at = std::isnan(c.at)   ? "null"
                           : std::isinf(c.at) ? (c.at < 0 ? "\"lo\"" : "\"hi\"")
                                              : num(c.at);
    coords += std::string(i ? "," : "") + "[" + at + "," + num(c.line) + "," + num(c.level) + "]";
  }
  return "{\"coord\":" + std::to_string(e.coord) + ",\"signs\":[" + std::to_string(e.signs[0]) +
         "," + std::to_string(e.signs[1]) + "," + std::to_string(e.signs[2]) +
         "],\"coords\":" + coords + "]}";
}

const char* fogName(model::FogType f) {
  switch (f) {
    case model::FogType::Linear: return "linear";
    case model::FogType::Exp: return "exp";
    case model::FogType::Exp2: return "exp2";
    case model::FogType::NoFog: break;
  }
  return "none";
}

// The background sphere (bg3d(sphere = TRUE)) of a subscene with a
// background of its own, for viewers that draw it: a mesh (the unit sphere
// the device draws around its camera, seen from inside) that no node
// places. Empty without one.
std::string sphereJson(Builder& b, const GltfScene& scene, bool& unlitUsed) {
  const model::Background& bg = scene.backgroundSlot;
  if (!scene.ownBackground || !bg.sphere) return "";
  model::ColorSpec colors;
  colors.colors = {bg.sphereColor};
  colors.alphas = {bg.sphereColor.a};
  model::Material m = bg.material;
  m.front = model::FaceStyle::Cull;  // seen from inside: only the back side shows
  const double origin[3] = {0, 0, 0};
  const model::SphereSet sphere = model::SphereSet::fromCoordinates(
      origin, origin + 1, origin + 2, 1, {1.0}, colors, m, bg.texture);
  model::DrawContext context;
  context.sphereSegments = std::max(4, scene.sphereSegments);
  ExportedShape shape;
  shape.type = "background";
  shape.part = partOf(*sphere.drawn(context), bg.sphereColor.a < 1);
  return ",\"sphere\":{\"mesh\":" + std::to_string(b.mesh(shape, unlitUsed)) + "}";
}

}  // namespace

Gltf buildGltf(const GltfScene& scene) {
  Builder b;
  bool unlitUsed = false;
  std::vector<int> dataChildren;
  for (const ExportedShape& shape : scene.shapes) {
    const int mesh = b.mesh(shape, unlitUsed);
    std::string extras = "\"extras\":{\"id\":" + std::to_string(shape.id) + ",\"type\":\"" +
                         shape.type + "\",\"subscene\":" + std::to_string(shape.subscene);
    // rgl 1.x's tag, for readers that find objects by it.
    const std::string& tag = shape.part.material.tag;
    if (!tag.empty()) extras += ",\"tag\":" + jsonString(tag);
    if (!shape.labels.empty()) {
      std::string labels = "[";
      for (std::size_t i = 0; i < shape.labels.size(); ++i) {
        labels += (i ? "," : "") + jsonString(shape.labels[i]);
      }
      extras += ",\"labels\":" + labels + "],\"adj\":[" + num(shape.textAdjX) + "," +
                num(shape.textAdjY) + "],\"fontSize\":" + std::to_string(shape.fontSize) +
                ",\"font\":" + b.font(shape.fontFile);
    }
    if (!shape.marginCoords.empty()) extras += ",\"margin\":" + marginJson(shape);
    extras += "}";
    dataChildren.push_back(b.node("\"name\":" + jsonString(shape.type + std::to_string(shape.id)) +
                                  ",\"mesh\":" + std::to_string(mesh) + "," + extras));
  }

  // Lights: directional or point lights (no attenuation: the range is left
  // out), the viewer's under the camera, the others with the data.
  std::vector<std::string> lights;
  std::vector<int> cameraChildren;
  for (const model::Light& l : scene.lights) {
    const std::string where =
        l.positional ? ",\"x\":" + num(l.position[0]) + ",\"y\":" + num(l.position[1]) +
                           ",\"z\":" + num(l.position[2])
                     : ",\"theta\":" + num(l.theta) + ",\"phi\":" + num(l.phi);
    lights.push_back(std::string("{\"type\":\"") + (l.positional ? "point" : "directional") +
                     "\",\"color\":" + colorList(l.diffuse, false) +
                     ",\"intensity\":1,\"extras\":{\"ambient\":" + colorList(l.ambient, false) +
                     ",\"specular\":" + colorList(l.specular, false) + where + ",\"viewpoint\":" +
                     (l.viewpointRelative ? "true" : "false") + "}}");
    const std::string place =
        l.positional ? "\"translation\":[" + num(l.position[0]) + "," + num(l.position[1]) + "," +
                           num(l.position[2]) + "]"
                     : "\"matrix\":" + matrixJson(facing(model::orbitDirection(l.theta, l.phi)));
    const int node = b.node("\"name\":\"light" + std::to_string(lights.size()) + "\"," + place +
                            ",\"extensions\":{\"KHR_lights_punctual\":{\"light\":" +
                            std::to_string(lights.size() - 1) + "}}");
    (l.viewpointRelative ? cameraChildren : dataChildren).push_back(node);
  }

  // Readers should see the data's own coordinates: when the model matrix
  // is rigid (the orbit and user matrix without scaling) it moves to the
  // camera instead, whose node must not scale.
  const model::Matrix4& mm = scene.camera.modelMatrix;
  bool rigid = true;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double d = 0;
      for (int k = 0; k < 3; ++k) d += mm.at(k, i) * mm.at(k, j);
      if (std::fabs(d - (i == j ? 1.0 : 0.0)) > 1e-9) rigid = false;
    }
  }
  const model::Matrix4 dataMatrix = rigid ? model::Matrix4::identity() : mm;
  const model::Matrix4 worldToData = rigid ? model::inverseAffine(mm) : model::Matrix4::identity();
  const int dataNode = b.node("\"name\":\"data\",\"matrix\":" + matrixJson(dataMatrix) +
                              (dataChildren.empty() ? "" : ",\"children\":" + indexList(dataChildren)));

  // The camera, as the device frames the window's size.
  const model::CameraFrame& c = scene.camera;
  const double aspect = static_cast<double>(scene.width) / std::max(1, scene.height);
  std::string camera;
  if (c.orthographic) {
    const double ymag = c.horizontalAngle ? c.parallelScale / aspect : c.parallelScale;
    camera = "{\"type\":\"orthographic\",\"orthographic\":{\"xmag\":" + num(ymag * aspect) +
             ",\"ymag\":" + num(ymag) + ",\"znear\":" + num(c.nearPlane) + ",\"zfar\":" +
             num(c.farPlane) + "}}";
  } else {
    const double pi = std::acos(-1.0);
    double half = c.viewAngle * pi / 360.0;
    if (c.horizontalAngle) half = std::atan(std::tan(half) / aspect);
    camera = "{\"type\":\"perspective\",\"perspective\":{\"aspectRatio\":" + num(aspect) +
             ",\"yfov\":" + num(2 * half) + ",\"znear\":" + num(c.nearPlane) + ",\"zfar\":" +
             num(c.farPlane) + "}}";
  }
  const Vec3 back = unit(model::sub(c.position, c.focalPoint));
  const Vec3 right = unit(model::cross(c.viewUp, back));
  const Vec3 up = model::cross(back, right);
  const Vec3 focal = model::transformPoint(worldToData, c.focalPoint);
  const int cameraNode =
      b.node("\"name\":\"camera\",\"camera\":0,\"matrix\":" +
             matrixJson(model::multiply(worldToData, frame(right, up, back, c.position))) +
             (cameraChildren.empty() ? "" : ",\"children\":" + indexList(cameraChildren)) +
             ",\"extras\":{\"focalPoint\":" + list(focal.data(), 3) + "}");

  std::string extras = "{\"generator\":\"rglvtk\",\"width\":" + std::to_string(scene.width) +
                       ",\"height\":" + std::to_string(scene.height) +
                       ",\"background\":" + colorList(scene.background, true) +
                       ",\"ownBackground\":" + (scene.ownBackground ? "true" : "false") +
                       ",\"fog\":\"" + fogName(scene.backgroundSlot.fog) + "\"" +
                       sphereJson(b, scene, unlitUsed) +
                       ",\"framing\":" + boundsJson(scene.framing);
  if (scene.hasBBox) extras += ",\"bbox\":" + bboxJson(scene);
  extras += "}";

  std::vector<std::string> used;
  if (unlitUsed) used.push_back("\"KHR_materials_unlit\"");
  if (!lights.empty()) used.push_back("\"KHR_lights_punctual\"");

  while (b.bin.size() % 4) b.bin += '\0';
  std::string json = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"rglvtk\"}";
  if (!used.empty()) json += ",\"extensionsUsed\":" + joined(used);
  if (!lights.empty()) json += ",\"extensions\":{\"KHR_lights_punctual\":{\"lights\":" + joined(lights) + "}}";
  json += ",\"scene\":0,\"scenes\":[{\"name\":\"rglvtk\",\"nodes\":[" + std::to_string(dataNode) +
          "," + std::to_string(cameraNode) + "],\"extras\":" + extras + "}]";
  json += ",\"nodes\":" + joined(b.nodes) + ",\"cameras\":[" + camera + "]";
  if (!b.meshes.empty()) json += ",\"meshes\":" + joined(b.meshes);
  if (!b.materials.empty()) json += ",\"materials\":" + joined(b.materials);
  if (!b.images.empty()) {
    json += ",\"images\":" + joined(b.images) + ",\"samplers\":" + joined(b.samplers) +
            ",\"textures\":" + joined(b.textures);
  }
  if (!b.accessors.empty()) json += ",\"accessors\":" + joined(b.accessors);
  if (!b.views.empty()) json += ",\"bufferViews\":" + joined(b.views);
  if (!b.bin.empty()) json += ",\"buffers\":[{\"byteLength\":" + std::to_string(b.bin.size()) + "}]";
  json += "}";
  return Gltf{json, b.bin};
}

namespace {
void putLittle32(std::string& out, std::uint32_t v) {
  for (int s = 0; s < 32; s += 8) out += static_cast<char>((v >> s) & 0xFF);
}
}  // namespace

std::string glbOf(const Gltf& gltf) {
  std::string json = gltf.json;
  while (json.size() % 4) json += ' ';
  std::string bin = gltf.bin;
  while (bin.size() % 4) bin += '\0';
  const std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
  std::string out = "glTF";
  putLittle32(out, 2);
  putLittle32(out, static_cast<std::uint32_t>(total));
  putLittle32(out, static_cast<std::uint32_t>(json.size()));
  out += "JSON";
  out += json;
  if (!bin.empty()) {
    putLittle32(out, static_cast<std::uint32_t>(bin.size()));
    out += std::string("BIN\0", 4);
    out += bin;
  }
  return out;
}

std::string gltfTextOf(const Gltf& gltf) {
  std::string json = gltf.json;
  const std::string key = "\"buffers\":[{";
  const std::size_t at = json.find(key);
  if (at != std::string::npos) {
    json.insert(at + key.size(),
                "\"uri\":\"data:application/octet-stream;base64," + base64(gltf.bin) + "\",");
  }
  return json;
}

}  // namespace exports
}  // namespace rglvtk

namespace rglvtk {
namespace exports {

GltfScene gltfSceneOf(const model::Scene& scene, int subscene, const std::vector<int>& ids,
                      int sphereSegments, int width, int height, bool descendants) {
  GltfScene g;
  g.shapes = collectShapes(scene, subscene, ids, sphereSegments, width, height, descendants);
  g.width = width;
  g.height = height;
  g.framing = scene.framingBoundsOf(subscene);
  g.camera = model::frameCamera(scene.viewpointOf(subscene), g.framing, width, height);
  g.sphereSegments = sphereSegments;
  g.background = scene.backgroundOf(subscene).color;
  g.backgroundSlot = scene.backgroundOf(subscene);
  const model::Subscene& s = scene.subscene(subscene);
  g.ownBackground = s.background() != nullptr;
  for (const auto& e : s.lights()) g.lights.push_back(*e.object);
  if (s.bbox() != nullptr) {
    g.hasBBox = true;
    g.bbox = *s.bbox();
    g.bboxBounds = scene.extentOf(subscene);
  }
  return g;
}

}  // namespace exports
}  // namespace rglvtk
