#pragma once
#include <string>

#include "model/Projection.h"

namespace rglvtk {
namespace model {

// Whether the GL can draw `bounds` through the camera `frame` and its
// matrices `p`. The GL works in single precision: a matrix entry or a
// transformed corner beyond ~1e37, a corner sent to infinity (w = 0), or
// near and far planes too close for a float to tell apart makes every
// shape vanish, not just the extreme one. Returns "" when the camera is
// usable, otherwise what is wrong ("the camera's matrices would overflow
// ..."), for an error naming the argument.
std::string cameraTrouble(const CameraFrame& frame, const Projection& p, const Bounds& bounds);

}  // namespace model
}  // namespace rglvtk
