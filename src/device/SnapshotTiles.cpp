#include "device/SnapshotTiles.h"

#include <algorithm>
#include <cmath>

namespace rglvtk {
namespace device {

namespace {

struct Span {
  int render = 0, keep = 0, length = 0;
};

// One axis: `n` large pixels in spans of a whole number of blocks of f,
// each rendered from `margin` before it.
std::vector<Span> spans(int n, int factor, int side, int margin, int& frame) {
  std::vector<Span> out;
  if (n <= side) {
    frame = n;
    out.push_back({0, 0, n});
    return out;
  }
  const int step = std::max(factor, (side - 2 * margin) / factor * factor);
  frame = std::max(side, step + 2 * margin);
  for (int at = 0; at < n; at += step) out.push_back({at - margin, at, std::min(step, n - at)});
  return out;
}

}  // namespace

SnapshotTiling tileSnapshot(int width, int height, int factor, int side, int margin) {
  SnapshotTiling t;
  const std::vector<Span> xs = spans(width * factor, factor, side, margin, t.frameWidth);
  const std::vector<Span> ys = spans(height * factor, factor, side, margin, t.frameHeight);
  for (const Span& y : ys) {
    for (const Span& x : xs) {
      SnapshotTile tile;
      tile.renderX = x.render;
      tile.renderY = y.render;
      tile.keepX = x.keep;
      tile.keepY = y.keep;
      tile.keepWidth = x.length;
      tile.keepHeight = y.length;
      t.tiles.push_back(tile);
    }
  }
  return t;
}

int tileMargin(const model::Scene& scene, int factor, int side) {
  double widest = 1;
  for (int id : scene.subsceneIds()) {
    const model::Subscene& sub = scene.subscene(id);
    for (const auto& e : sub.shapes()) widest = std::max(widest, e.object->material().size);
    if (sub.bbox() != nullptr) widest = std::max(widest, sub.bbox()->material.size);
  }
  if (!std::isfinite(widest)) widest = 1;
  const double margin = std::ceil(widest * factor / 2) + factor;
  return static_cast<int>(std::min(margin, side / 4.0));
}

void downsampleInto(const unsigned char* tile, int tileWidth, int tileHeight, int factor,
                    unsigned char* out, int width, int outX, int outY) {
  const int columns = tileWidth / factor;
  const std::size_t tileRow = static_cast<std::size_t>(tileWidth) * 3;
  const int n = factor * factor;
  std::vector<int> sums(static_cast<std::size_t>(columns) * 3);
  for (int y = 0; y < tileHeight / factor; ++y) {
    std::fill(sums.begin(), sums.end(), 0);
    for (int dy = 0; dy < factor; ++dy) {
      const unsigned char* row = tile + static_cast<std::size_t>(y * factor + dy) * tileRow;
      for (int x = 0; x < columns; ++x) {
        int* s = &sums[static_cast<std::size_t>(x) * 3];
        for (int dx = 0; dx < factor; ++dx) {
          const unsigned char* p = row + static_cast<std::size_t>(x * factor + dx) * 3;
          s[0] += p[0];
          s[1] += p[1];
          s[2] += p[2];
        }
      }
    }
    unsigned char* o =
        out + (static_cast<std::size_t>(outY + y) * width + static_cast<std::size_t>(outX)) * 3;
    for (std::size_t i = 0; i < sums.size(); ++i) {
      o[i] = static_cast<unsigned char>((sums[i] + n / 2) / n);
    }
  }
}

}  // namespace device
}  // namespace rglvtk
