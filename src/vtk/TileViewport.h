#pragma once

class vtkRenderer;

namespace rglvtk {
namespace vtk {

// While a supersampled snapshot renders its large frame tile by tile
// (device/SnapshotTiles.h), a renderer's VTK viewport is only the part of its
// subscene's viewport inside the tile, and its projection is cropped to that
// part (SubsceneRenderer::showTile). What places things in pixels of the
// viewport (text labels: vtk/TextLabels) must still use the whole viewport,
// as the untiled frame has it: this is it, in pixels of the tile's frame (it
// may reach beyond the frame), with the crop that takes its normalised
// device coordinates to the tile's (ndc in the tile = scale * ndc + offset).
struct TileViewport {
  double x = 0, y = 0, width = 1, height = 1;
  double scaleX = 1, scaleY = 1, offsetX = 0, offsetY = 0;
};

void setTileViewport(const vtkRenderer* renderer, const TileViewport& viewport);
void clearTileViewport(const vtkRenderer* renderer);
// False (and `out` unchanged) unless `renderer` is drawing a tile.
bool tileViewport(const vtkRenderer* renderer, TileViewport* out);

}  // namespace vtk
}  // namespace rglvtk
