#pragma once
// Colours as the model stores them: components in [0, 1], already checked by R.

namespace rglvtk {
namespace model {

struct Color {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  double a = 1.0;
};

}  // namespace model
}  // namespace rglvtk
