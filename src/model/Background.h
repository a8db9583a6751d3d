#pragma once
#include <memory>

#include "model/Color.h"
#include "model/Material.h"
#include "model/Shape.h"

namespace rglvtk {
namespace model {

enum class FogType { NoFog, Linear, Exp, Exp2 };

// The background slot of a scene (thesis 4.3.6, SPEC 6): always present,
// replaced as a whole. `color` clears the window and is the fog colour; with
// `sphere`, an environment sphere seen from inside, in `sphereColor` (and
// `texture`), drawn with `material` (its back side is the one seen).
struct Background {
  Color color{0.0, 0.0, 0.0, 1.0};
  bool sphere = false;
  Color sphereColor{1.0, 1.0, 1.0, 1.0};
  FogType fog = FogType::NoFog;
  Material material;
  std::shared_ptr<const Image> texture;
};

// Fog factor f of a fragment at eye distance z (SPEC 6): the colour is
// f * c + (1 - f) * fog colour. Linear: (far - z) / (far - near); exp:
// exp(-rho z); exp2: exp(-(rho z)^2), with rho = 1 / far, so that fog thins
// the near side of the data sphere a little and its far side by e^-1.
double fogFactor(FogType type, double z, double nearPlane, double farPlane);

}  // namespace model
}  // namespace rglvtk
