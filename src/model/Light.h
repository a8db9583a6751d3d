#pragma once
#include "model/Color.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// A light (SPEC 5). A directional light's direction is that of an orbit
// position (theta, phi); a point light (rgl's light3d(x, y, z)) shines
// from `position` in every direction without attenuation, as OpenGL's
// default positional light did. viewpointRelative lights move with the
// camera: their direction or position is in eye coordinates (the eye at
// the origin looking down -z), the others' in data coordinates.
struct Light {
  double theta = 0.0;
  double phi = 0.0;
  // RGL's default light, a headlight, moves with the viewer (SPEC 3, 12).
  bool viewpointRelative = true;
  bool positional = false;
  Vec3 position{0.0, 0.0, 0.0};  // point lights only
  Color ambient{1, 1, 1, 1};
  Color diffuse{1, 1, 1, 1};
  Color specular{1, 1, 1, 1};
};

}  // namespace model
}  // namespace rglvtk
