#pragma once

namespace rglvtk {
namespace model {

// What a device spends on accuracy (per device, not per scene). Each knob's
// cost is measured by inst/bench/accuracy.R.
struct Quality {
  enum class Transparency { Fifo, Peel };
  enum class AntiAlias { Off, Fxaa, Ssaa };
  enum class Spheres { Imposter, Mesh };

  // Fifo: the thesis's order of the stack with a read-only depth buffer;
  // Peel: exact per-pixel compositing by (dual) depth peeling, used only
  // while the scene holds a translucent shape.
  Transparency transparency = Transparency::Peel;
  int peels = 8;           // at most this many peels (VTK: 0 would mean none)
  double occlusion = 0.0;  // stop when fewer than this share of pixels change
  // Ssaa: snapshots of offscreen devices render ssaaFactor times larger and
  // average blocks; Fxaa: VTK's post-process, also on screen.
  AntiAlias antialias = AntiAlias::Off;
  int ssaaFactor = 3;
  Spheres spheres = Spheres::Imposter;
  int sphereSegments = 32;  // for meshes: segments around, half as many rings
  int pngLevel = 1;         // zlib level of snapshots
};

}  // namespace model
}  // namespace rglvtk
