#pragma once
#include "model/Color.h"

namespace rglvtk {
namespace model {

// A directional light (SPEC 5): its direction is that of an orbit position
// (theta, phi); viewpointRelative lights move with the camera.
struct Light {
  double theta = 0.0;
  double phi = 0.0;
  // RGL's default light, a headlight, moves with the viewer (SPEC 3, 12).
  bool viewpointRelative = true;
  Color ambient{1, 1, 1, 1};
  Color diffuse{1, 1, 1, 1};
  Color specular{1, 1, 1, 1};
};

}  // namespace model
}  // namespace rglvtk
