#pragma once
#include <string>
#include <vector>

#include "export/ExportScene.h"
#include "model/BBox.h"
#include "model/Background.h"
#include "model/Light.h"
#include "model/Viewpoint.h"

namespace rglvtk {
namespace exports {

// What a glTF file holds besides the shapes: the camera as the device
// frames it, the lights, and (as extras for viewers that read them, the
// web viewer among them) the background, the bbox decoration and the
// window size.
struct GltfScene {
  std::vector<ExportedShape> shapes;
  model::CameraFrame camera;
  int width = 256;
  int height = 256;
  model::Color background{1, 1, 1, 1};
  // The subscene's own background (false: drawn over its parent's picture
  // without clearing it, as the device draws it), its fog and sphere.
  bool ownBackground = true;
  model::Background backgroundSlot;
  int sphereSegments = 32;
  std::vector<model::Light> lights;
  bool hasBBox = false;
  model::BBoxDecoration bbox;
  model::Bounds bboxBounds;  // the data the box is drawn around
  model::Bounds framing;     // what the camera frames
};

// glTF 2.0 (https://registry.khronos.org/glTF/specs/2.0/glTF-2.0.html): one
// mesh and node per shape under a node holding the viewpoint's model
// matrix; vertex colours as COLOR_0 (RGBA bytes), normals, texture
// coordinates and the texture as an embedded PNG; materials from the
// shape's (metallic 0, roughness from shininess, emission, blending when
// translucent, KHR_materials_unlit when unlit, one- or double-sided from
// front/back culling); the camera; directional lights
// (KHR_lights_punctual), those that move with the viewer under the camera.
// Texts are their anchors as points, their labels in the node's extras.
struct Gltf {
  std::string json;  // without the buffer's uri
  std::string bin;   // the one buffer
};
Gltf buildGltf(const GltfScene& scene);

// Peak bytes per exported vertex of a glTF export (requireExportMemory):
// measured 92 for a .glb, 112 for a .gltf (base64) and 95 for the web
// viewer (1e6 triangles, 2e5 points, 1e5 segments).
constexpr double kGltfBytesPerVertex = 130;

// The binary container (.glb), and the .gltf text with the buffer as a
// base64 data: URI.
std::string glbOf(const Gltf& gltf);
std::string gltfTextOf(const Gltf& gltf);

}  // namespace exports
}  // namespace rglvtk

namespace rglvtk {
namespace exports {

// The glTF scene of subscene `subscene` (and, with `descendants`, its
// descendants' shapes) as a viewport of width x height shows it.
GltfScene gltfSceneOf(const model::Scene& scene, int subscene, const std::vector<int>& ids,
                      int sphereSegments, int width, int height, bool descendants = true);

}  // namespace exports
}  // namespace rglvtk
