#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "model/Background.h"
#include "model/Color.h"
#include "model/Scene.h"
#include "model/Shape.h"
#include "model/Viewpoint.h"
#include "model/geom.h"

namespace rglvtk {
namespace model {

// What rgl.scene() reports of a scene, as plain values: the model's answer,
// which api.cpp only converts. A part per slot or stack, so that new parts
// (a subscene tree) are new members, not new arguments.
struct SceneDescription {
  struct ShapeRow {
    int id = 0;
    ShapeKind kind = ShapeKind::Points;
    std::size_t vertices = 0;
    std::size_t primitives = 0;
    std::size_t dropped = 0;  // primitives with a non-finite vertex
    bool translucent = false;
    bool lit = false;
  };
  struct LightRow {
    int id = 0;
    double theta = 0;
    double phi = 0;
    bool viewpointRelative = false;
    bool positional = false;  // a point light at `position`
    Vec3 position{0, 0, 0};
  };
  struct BackgroundPart {
    int id = 0;
    Color color;
    bool sphere = false;
    FogType fog = FogType::NoFog;
  };
  // The decoration as drawn from the model's camera (thesis 5.5.2); `drawn`
  // is false while there are no data to put a box around.
  struct BBoxPart {
    int id = 0;
    bool drawn = false;
    // Per axis, the corner indices of the edge its ticks stand on, or
    // {-1, -1} for none (as EdgeChoice::axisEdge).
    std::array<std::array<int, 2>, 3> edges{};
    std::array<std::size_t, 3> ticks{};
    // rgl 1.x's style (bbox3d()): per axis, the tick direction as a signed
    // axis number (+-1 x, +-2 y, +-3 z; 0 without an edge), the tick
    // lengths per axis, and the settings.
    bool rglStyle = false;
    std::array<int, 3> tickDirection{};
    Vec3 markLength{0, 0, 0};
    double expand = 1.0;
    bool drawFront = false;
  };

  int subscene = 0;  // the current subscene, which the rest describes
  int viewpointId = 0;
  Viewpoint viewpoint;
  CameraFrame camera;  // for the subscene's viewport in a window of the given size
  BackgroundPart background;
  std::optional<BBoxPart> bbox;
  std::vector<ShapeRow> shapes;  // bottom of the stack first
  std::vector<LightRow> lights;
  Bounds bounds;  // of the data; empty without shapes
};

// Describes `scene` as seen in a window of width x height pixels.
SceneDescription describe(const Scene& scene, int width, int height);

}  // namespace model
}  // namespace rglvtk
