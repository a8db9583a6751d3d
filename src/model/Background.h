#pragma once
#include "model/Color.h"

namespace rglvtk {
namespace model {

// The background slot of a scene: always present, replaced as a whole.
// color clears the window (and will be the fog colour).
struct Background {
  Color color{0.0, 0.0, 0.0, 1.0};
};

}  // namespace model
}  // namespace rglvtk
