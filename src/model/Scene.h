#pragma once
#include <cstdint>

#include "model/Background.h"

namespace rglvtk {
namespace model {

// The scene database of one device (thesis 4.3.2): single-object slots and
// stacks. Pure C++: no VTK, no R. The renderer keeps itself in step with it by
// comparing revision numbers, so a change costs work only where it happened.
class Scene {
 public:
  const Background& background() const { return background_; }
  void setBackground(const Background& bg);

  // Bumped on every change; the VTK layer syncs when it differs from its own.
  std::uint64_t revision() const { return revision_; }

 private:
  Background background_;
  std::uint64_t revision_ = 1;
};

}  // namespace model
}  // namespace rglvtk
