#include "model/ShapeSprites.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "model/Sprites.h"

namespace rglvtk {
namespace model {
namespace {

using Matrix3 = std::array<double, 9>;  // row-major

// The matrix that carries normals under the linear part of `a`: its
// cofactor matrix (the inverse transpose times the determinant), with the
// determinant's sign, so that a mirror keeps normals pointing out.
Matrix3 normalMatrix(const Matrix4& a) {
  auto e = [&a](int r, int c) { return a.at(r, c); };
  Matrix3 cof;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      cof[static_cast<std::size_t>(3 * r + c)] = e(r1, c1) * e(r2, c2) - e(r1, c2) * e(r2, c1);
    }
  }
  double det = 0;
  for (int c = 0; c < 3; ++c) det += e(0, c) * cof[static_cast<std::size_t>(c)];
  if (det < 0) {
    for (double& v : cof) v = -v;
  }
  return cof;
}

Matrix3 times(const Matrix3& a, const Matrix3& b) {
  Matrix3 out{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += a[static_cast<std::size_t>(3 * r + k)] * b[static_cast<std::size_t>(3 * k + c)];
      out[static_cast<std::size_t>(3 * r + c)] = s;
    }
  }
  return out;
}

bool drawableAsSprite(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Points:
    case ShapeKind::Lines:
    case ShapeKind::Triangles:
    case ShapeKind::Quads:
    case ShapeKind::Spheres:
    case ShapeKind::Surface: return true;
    default: return false;
  }
}

}  // namespace

ShapeSprites ShapeSprites::make(const double* x, const double* y, const double* z, std::size_t n,
                                const std::vector<double>& radius,
                                std::vector<std::shared_ptr<const Shape>> shapes,
                                std::vector<int> shapeIds, const Options& options,
                                const Material& material) {
  if (shapes.empty()) throw std::invalid_argument("'shapes' names no shape");
  if (radius.empty()) throw std::invalid_argument("'radius' is empty");
  for (const auto& s : shapes) {
    if (!drawableAsSprite(s->kind())) {
      throw std::invalid_argument(
          "'shapes' must be points, lines, triangles, quads, spheres or surfaces: text, "
          "sprites, abclines, planes and clip planes cannot be drawn as 3D sprites");
    }
  }
  for (int p : options.pos) {
    if (p < 0 || p > 6) throw std::invalid_argument("'pos' must be integers from 0 to 6");
  }
  ShapeSprites s;
  s.kind_ = ShapeKind::Sprites;
  s.material_ = material;
  s.options_ = options;
  s.options_.pos.clear();
  const double extent = 1.0 / std::sqrt(2.0);  // rgl's bounds: radius / 1.414
  for (std::size_t i = 0; i < n; ++i) {
    const double r = radius[i % radius.size()];
    const double c[3] = {x[i], y[i], z[i]};
    if (!drawable(c[0]) || !drawable(c[1]) || !drawable(c[2]) || !drawable(r) || r < 0) {
      ++s.dropped_;
      continue;
    }
    s.centres_.insert(s.centres_.end(), c, c + 3);
    s.radii_.push_back(r);
    if (!options.pos.empty()) s.pos_.push_back(options.pos[i % options.pos.size()]);
    const double lo[3] = {c[0] - extent * r, c[1] - extent * r, c[2] - extent * r};
    const double hi[3] = {c[0] + extent * r, c[1] + extent * r, c[2] + extent * r};
    s.bounds_.add(lo);
    s.bounds_.add(hi);
  }
  for (const auto& shape : shapes) {
    s.translucent_ = s.translucent_ || shape->translucent();
    s.vertices_ += shape->vertexCount() * s.radii_.size();
  }
  s.shapes_ = std::move(shapes);
  s.shapeIds_ = std::move(shapeIds);
  return s;
}

Vec3 ShapeSprites::shift(std::size_t i) const {
  return spriteShift(options_.adj, pos_.empty() ? -1 : pos_[i], options_.offset);
}

Matrix4 ShapeSprites::placement(std::size_t i, const SpriteCamera& camera) const {
  const Vec3 o{centres_[3 * i], centres_[3 * i + 1], centres_[3 * i + 2]};
  // Shape coordinates to the sprite's own: turned by the user matrix,
  // shifted by adj; rgl scales fixed-size sprites by their diameter.
  const Matrix4 local = multiply(translation(shift(i)), options_.userMatrix);
  const double r = options_.fixedSize ? 2 * radii_[i] : radii_[i];
  const double w = std::max(camera.width, 1), h = std::max(camera.height, 1);
  if (options_.rotating) {
    // In data coordinates: the copies turn and scale with the scene.
    double size = r;
    if (options_.fixedSize) {
      size *= camera.zoom * std::sqrt(kFixedSpritePixels / w * kFixedSpritePixels / h) * 4;
    }
    return multiply(translation(o), multiply(scaling({size, size, size}), local));
  }
  if (!options_.fixedSize) {
    // In eye coordinates: at the centre as the eye sees it, unturned.
    const Vec3 eye = transformPoint(camera.dataToEye, o);
    const Matrix4 inEye = multiply(translation(eye), multiply(scaling({r, r, r}), local));
    return multiply(inverseAffine(camera.dataToEye), inEye);
  }
  // In normalised device coordinates, at the centre's projection, a fixed
  // number of pixels per unit.
  const Matrix4 dataToClip = multiply(camera.eyeToClip, camera.dataToEye);
  double clip[4];
  for (int k = 0; k < 4; ++k) {
    clip[k] = dataToClip.at(k, 0) * o[0] + dataToClip.at(k, 1) * o[1] +
              dataToClip.at(k, 2) * o[2] + dataToClip.at(k, 3);
  }
  if (!(std::fabs(clip[3]) > 0)) clip[3] = 1;
  const Vec3 ndc{clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]};
  const double sx = kFixedSpritePixels / w, sy = kFixedSpritePixels / h;
  const Matrix4 inNdc = multiply(translation(ndc),
                                 multiply(scaling({sx * r, sy * r, (sx + sy) / 2 * r}), local));
  return multiply(inverse(dataToClip), inNdc);
}

void ShapeSprites::place(const DrawnGeometry& shape, const SpriteCamera& camera, double* positions,
                         float* normals) const {
  const std::size_t n = radii_.size();
  const std::size_t vertices = shape.vertexCount();
  const double* in = shape.positions.data();
  for (std::size_t i = 0; i < n; ++i) {
    const Matrix4 m = placement(i, camera);
    const bool projective = m.at(3, 0) != 0 || m.at(3, 1) != 0 || m.at(3, 2) != 0 || m.at(3, 3) != 1;
    for (std::size_t v = 0; v < vertices; ++v) {
      const double* p = in + 3 * v;
      double out[4];
      for (int k = 0; k < 4; ++k) {
        out[k] = m.at(k, 0) * p[0] + m.at(k, 1) * p[1] + m.at(k, 2) * p[2] + m.at(k, 3);
      }
      const double wk = projective && std::fabs(out[3]) > 0 ? out[3] : 1;
      *positions++ = out[0] / wk;
      *positions++ = out[1] / wk;
      *positions++ = out[2] / wk;
    }
  }
  if (normals == nullptr || shape.normals.empty()) return;
  // The same turn for every copy: the user matrix's, and for copies in eye
  // coordinates the eye's back to the data's.
  Matrix3 turn = normalMatrix(options_.userMatrix);
  if (!options_.rotating) {
    Matrix3 eyeToData{};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        // Normals go back from eye to data by the transpose of the linear
        // part of data-to-eye (the inverse transpose of eye-to-data).
        eyeToData[static_cast<std::size_t>(3 * r + c)] = camera.dataToEye.at(c, r);
      }
    }
    turn = times(eyeToData, turn);
  }
  const std::size_t count = shape.normals.size() / 3;
  std::vector<float> one(3 * count);
  for (std::size_t k = 0; k < count; ++k) {
    const float* nin = &shape.normals[3 * k];
    double t[3];
    for (int r = 0; r < 3; ++r) {
      t[r] = turn[static_cast<std::size_t>(3 * r)] * nin[0] +
             turn[static_cast<std::size_t>(3 * r + 1)] * nin[1] +
             turn[static_cast<std::size_t>(3 * r + 2)] * nin[2];
    }
    const double len = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    const double s = len > 0 ? 1 / len : 0;
    for (int r = 0; r < 3; ++r) one[3 * k + static_cast<std::size_t>(r)] = static_cast<float>(t[r] * s);
  }
  for (std::size_t i = 0; i < n; ++i) normals = std::copy(one.begin(), one.end(), normals);
}

std::shared_ptr<DrawnGeometry> ShapeSprites::copies(const DrawnGeometry& shape,
                                                    const SpriteCamera& camera) const {
  const std::size_t n = radii_.size();
  auto c = std::make_shared<DrawnGeometry>();
  c->primitive = shape.primitive;
  c->indexed = shape.indexed;
  c->normalsPerFace = shape.normalsPerFace;
  c->uniformColor = shape.uniformColor;
  c->provokingVertex = shape.provokingVertex;
  c->colorsPerPrimitive = shape.colorsPerPrimitive;
  c->texture = shape.texture;
  c->material = shape.material;
  const std::size_t vertices = shape.vertexCount();
  if (shape.indexed) {
    c->indices.reserve(n * shape.indices.size());
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t base = static_cast<std::uint32_t>(i * vertices);
      for (std::uint32_t k : shape.indices) c->indices.push_back(base + k);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    c->rgba.insert(c->rgba.end(), shape.rgba.begin(), shape.rgba.end());
    c->tcoords.insert(c->tcoords.end(), shape.tcoords.begin(), shape.tcoords.end());
  }
  c->positions.resize(3 * vertices * n);
  c->normals.resize(shape.normals.size() * n);
  place(shape, camera, c->positions.data(), c->normals.empty() ? nullptr : c->normals.data());
  return c;
}

std::shared_ptr<const DrawnGeometry> ShapeSprites::drawn(const DrawContext&) const {
  auto g = std::make_shared<DrawnGeometry>();
  g->material = material_;
  return g;
}

}  // namespace model
}  // namespace rglvtk
