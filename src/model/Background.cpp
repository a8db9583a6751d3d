#include "model/Background.h"

#include <algorithm>
#include <cmath>

namespace rglvtk {
namespace model {

double fogFactor(FogType type, double z, double nearPlane, double farPlane) {
  const double rho = farPlane > 0 ? 1.0 / farPlane : 0.0;
  double f = 1.0;
  switch (type) {
    case FogType::NoFog: f = 1.0; break;
    case FogType::Linear:
      f = farPlane > nearPlane ? (farPlane - z) / (farPlane - nearPlane) : 1.0;
      break;
    case FogType::Exp: f = std::exp(-rho * z); break;
    case FogType::Exp2: f = std::exp(-(rho * z) * (rho * z)); break;
  }
  return std::clamp(f, 0.0, 1.0);
}

}  // namespace model
}  // namespace rglvtk
