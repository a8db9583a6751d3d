#pragma once
#include <cstddef>
#include <vector>

#include "model/Scene.h"

namespace rglvtk {
namespace device {

// A supersampled snapshot of a width x height window at factor f is the
// average of f x f blocks of a large frame f times larger. That frame is
// rendered as tiles, each a bounded offscreen frame, so that the GL's
// buffers (about 32 bytes a pixel, device/Supersampling.h) never hold more
// than one tile whatever the factor: the memory is one tile plus the
// finished picture, and the GL's largest frame no longer limits the factor.
//
// Each tile renders the block [renderX, renderX + frameWidth) x
// [renderY, ...) of the large frame (it may reach beyond the frame's edges)
// and keeps only [keepX, keepX + keepWidth) x ...: the kept blocks cover the
// large frame once, start and end on multiples of f (each output pixel's
// f x f block lies in one tile), and lie at least `margin` pixels inside the
// rendered block wherever a neighbouring tile renders the frame beyond.
// The margin holds what the GL clips by a single vertex: a wide point (or
// a wide line's end) whose centre lies just across a tile's edge is drawn
// by the tile that holds its centre, and it reaches this far into the next.
struct SnapshotTile {
  int renderX = 0, renderY = 0;
  int keepX = 0, keepY = 0;
  int keepWidth = 0, keepHeight = 0;
};

struct SnapshotTiling {
  int frameWidth = 0, frameHeight = 0;  // the offscreen frame each tile renders into
  std::vector<SnapshotTile> tiles;
  bool single() const { return tiles.size() == 1; }
};

// Tiles of at most `side` x `side` pixels (larger only where the margins
// leave no room for one block of f) for a large frame of
// (width * factor) x (height * factor) pixels: one tile when the large
// frame fits. `side` >= 1, `margin` >= 0.
SnapshotTiling tileSnapshot(int width, int height, int factor, int side, int margin);

// The margin, in large pixels, a scene's tiles need at factor f: half its
// widest point or line (material size, in window pixels, times f), and a
// block of f more; at most a quarter of `side`, so that tiles stay in the
// GL's bounds (larger points are clipped at tile edges).
int tileMargin(const model::Scene& scene, int factor, int side);

// Averages the f x f blocks of `tile` (RGB rows, bottom first, `tileWidth`
// x `tileHeight` pixels of the large frame, both multiples of f) into the
// picture `out` (width x ..., RGB, bottom first) from output pixel
// (outX, outY).
void downsampleInto(const unsigned char* tile, int tileWidth, int tileHeight, int factor,
                    unsigned char* out, int width, int outX, int outY);

}  // namespace device
}  // namespace rglvtk
