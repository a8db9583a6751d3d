#pragma once

namespace rglvtk {
namespace model {

// What a device spends on accuracy (per device, not per scene). Each knob's
// cost is measured by inst/bench/accuracy.R.
struct Quality {
  enum class Transparency { Fifo, Peel };
  enum class AntiAlias { Off, Fxaa, Ssaa };
  enum class Spheres { Imposter, Mesh };
  enum class Lighting { Vertex, Pixel };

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
  // Vertex: RGL's fixed-function lighting, evaluated at the vertices and
  // interpolated (SPEC 5). Pixel: the same lights evaluated per pixel with
  // the normal interpolated, and an infinite viewer (rglvtk's lighting
  // before SPEC 5 was corrected): smoother highlights on coarse meshes, and
  // no longer RGL's pictures.
  Lighting lighting = Lighting::Vertex;
};

}  // namespace model
}  // namespace rglvtk
