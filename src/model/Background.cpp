#include "model/Background.h"

#include <algorithm>
#include <cmath>

namespace rglvtk {
namespace model {

const char* fogTypeName(FogType type) {
  switch (type) {
    case FogType::NoFog: return "none";
    case FogType::Linear: return "linear";
    case FogType::Exp: return "exp";
    case FogType::Exp2: return "exp2";
  }
  return "none";
}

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
