#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "model/CentredSet.h"
#include "model/ShapeSprites.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// rgl 1.x's placement of the squares (sprites3d()'s adj, pos, offset and
// rotating): each square moves by (1 - 2 adj) halves of its side along the
// screen's right, up and towards the viewer (adj = 0.5: centred), or as
// text3d()'s pos puts it (0 to 6, recycled over the user's data, `offset`
// fractions of the side away); rotating squares lie in the data's x-y plane
// and turn with the scene instead of facing the viewer.
struct SpritePlacement {
  Vec3 adj{0.5, 0.5, 0.5};
  std::vector<int> pos;
  double offset = 0.25;
  bool rotating = false;
  // rgl's fixedSize = TRUE: a size on the screen (SpriteSet::fixedCorners()).
  bool fixedSize = false;
};

// rgl's fixed-size sprites, squares and 3D: 27 pixels per unit of radius,
// chosen there so that its plotmath sprites match text3d().
constexpr double kFixedSpritePixels = 27.0;

// The inverse of an invertible 4 x 4 matrix (Gauss-Jordan with partial
// pivoting; throws std::invalid_argument when singular): the fixed-size
// placement of both kinds of sprites undoes a perspective projection.
Matrix4 inverse(const Matrix4& a);


// A sprite's centre shift along each axis, in half-sizes (1 - 2 adj): from
// `adj`, or from text3d's `pos` (1 to 6: below, left, above, right, in front,
// behind; 0 centred) with `offset`; a negative pos (none given) keeps `adj`.
// Both kinds of sprites use it.
Vec3 spriteShift(const Vec3& adj, int pos, double offset);

// Classic RGL's sprites: squares parallel to the screen, centred at their
// points, of side `radius` in data units (RGL's "radius" is the square's side:
// radius 1 draws the 1 by 1 squares its help describes), so they shrink with
// distance in a perspective view. Radius, colour and alpha are recycled, one
// per sprite; a sprite with a non-finite centre or radius is dropped. The
// bounds hold each square however it turns: a sphere of half its diagonal.
class SpriteSet : public CentredSet {
 public:
  using Placement = SpritePlacement;

  static SpriteSet fromCoordinates(const double* x, const double* y, const double* z,
                                   std::size_t n, const std::vector<double>& radius,
                                   const ColorSpec& colors, const Material& material,
                                   std::shared_ptr<const Image> texture,
                                   const Placement& placement = Placement());

  // Rotating squares keep the data's axes: right (1, 0, 0), up (0, 1, 0).
  bool rotating() const { return rotating_; }
  // Fixed-size squares are placed for the camera (fixedCorners()).
  bool fixedSize() const { return fixedSize_; }

  std::size_t vertexCount() const override { return 4 * sizes_.size(); }
  std::size_t primitiveCount() const override { return sizes_.size(); }

  const std::vector<double>& sizes() const { return sizes_; }  // sides

  // The sprites as quads for the screen axes context.right and context.up:
  // corners(), texture coordinates spanning each quad, colours per sprite
  // and, when lit, the normal pointing at the viewer (RGL drew them with the
  // eye-space normal (0, 0, 1)). It holds for that view only: a renderer
  // turns the corners with each view (corners()).
  std::shared_ptr<const DrawnGeometry> drawn(const DrawContext& context) const override;
  void accept(ShapeVisitor& visitor) const override { visitor.visit(*this); }

  // The four corners of every sprite for a camera whose screen axes are
  // `right` and `up` (unit vectors, world coordinates), counter-clockwise as
  // the viewer sees them from the lower left: 12 values per sprite into `out`.
  // Texture coordinates (0, 0), (1, 0), (1, 1), (0, 1) go with them. With
  // `order`, slot k holds sprite order[k].
  template <typename T>
  void corners(const Vec3& right, const Vec3& up, T* out,
               const std::uint32_t* order = nullptr) const;

  // The corners of fixed-size squares for `camera`, as corners() writes them
  // (texture coordinates alike), as rgl 1.0.1 draws them: a square of
  // 27 * radius pixels a side, shifted by adj in halves of that, flat in
  // normalised device coordinates at its centre's projection (so parallel
  // to the screen, and not shrinking with distance or zoom); rotating ones
  // lie in the data's x-y plane, their side 216 * radius * zoom /
  // sqrt(width * height) data units (rgl's approximation of the same size).
  void fixedCorners(const SpriteCamera& camera, double* out,
                    const std::uint32_t* order = nullptr) const;

  // The sprites from the farthest to the nearest for a viewer looking along
  // -towardsEye (any length): exact back-to-front order for drawing
  // translucent sprites, since they all lie parallel to the screen. Ties keep
  // the data's order.
  std::vector<std::uint32_t> farToNear(const Vec3& towardsEye) const;

 private:
  // corners() with half sides of `halfPerSize` times each sprite's size.
  template <typename T>
  void cornersScaled(const Vec3& right, const Vec3& up, double halfPerSize, T* out,
                     const std::uint32_t* order) const;

  // Per sprite the shift (1 - 2 adj), 3 values each; empty when all are
  // centred.
  std::vector<double> shifts_;
  bool rotating_ = false;
  bool fixedSize_ = false;
};

// The screen axes of a camera looking along -towardsEye with view-up `up`:
// right = up x towardsEye and the up vector made orthogonal, both unit.
// False when the directions are degenerate (zero or parallel).
bool screenAxes(const Vec3& towardsEye, const Vec3& up, Vec3& right, Vec3& screenUp);

template <typename T>
void SpriteSet::corners(const Vec3& right, const Vec3& up, T* out,
                        const std::uint32_t* order) const {
  cornersScaled(right, up, 0.5, out, order);
}

template <typename T>
void SpriteSet::cornersScaled(const Vec3& right, const Vec3& up, double halfPerSize, T* out,
                              const std::uint32_t* order) const {
  static const double kSigns[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const std::size_t n = sizes_.size();
  const Vec3 back = cross(right, up);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order != nullptr ? order[k] : k;
    const double h = halfPerSize * sizes_[i];
    Vec3 c{centres_[3 * i], centres_[3 * i + 1], centres_[3 * i + 2]};
    if (!shifts_.empty()) {
      const double* d = &shifts_[3 * i];
      for (int a = 0; a < 3; ++a) c[a] += h * (d[0] * right[a] + d[1] * up[a] + d[2] * back[a]);
    }
    for (const auto& s : kSigns) {
      for (int a = 0; a < 3; ++a) {
        *out++ = static_cast<T>(c[a] + h * (s[0] * right[a] + s[1] * up[a]));
      }
    }
  }
}

}  // namespace model
}  // namespace rglvtk
