#include "vtk/TileViewport.h"

#include <map>

namespace rglvtk {
namespace vtk {

namespace {

// Only while one snapshot renders its tiles (R's thread, one at a time);
// empty otherwise. Keyed by address: the renderers outlive the snapshot.
std::map<const vtkRenderer*, TileViewport>& tiled() {
  static std::map<const vtkRenderer*, TileViewport> m;
  return m;
}

}  // namespace

void setTileViewport(const vtkRenderer* renderer, const TileViewport& viewport) {
  tiled()[renderer] = viewport;
}

void clearTileViewport(const vtkRenderer* renderer) { tiled().erase(renderer); }

bool tileViewport(const vtkRenderer* renderer, TileViewport* out) {
  const auto it = tiled().find(renderer);
  if (it == tiled().end()) return false;
  *out = it->second;
  return true;
}

}  // namespace vtk
}  // namespace rglvtk
